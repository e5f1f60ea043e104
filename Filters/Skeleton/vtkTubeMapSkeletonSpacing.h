// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapSkeletonSpacing
 * @brief Spaces close sections of a 2D skeleton apart so that every point's radius segment
 * crosses no other section (paper section 3.4).
 *
 * Points move perpendicular to the skeleton; a move that would create an intersection is undone;
 * neighbours are nudged to avoid sharp bends (tubemap::Space). Needs the Radius point array, or
 * DefaultRadius.
 * Input: a 2D skeleton. Output: the spaced skeleton. Field data: Spacing.ViolationsBefore,
 * Spacing.ViolationsAfter, Spacing.MinClearanceBefore, Spacing.MinClearanceAfter (minimum over
 * points of the distance to non-neighbouring sections divided by r_i + r_j).
 * Parameters: RadiusScale (1, half-length of the radius segment in radii), DefaultRadius (0 mm:
 * without radii nothing is spaced), MaxPasses (200).
 */
#ifndef vtkTubeMapSkeletonSpacing_h
#define vtkTubeMapSkeletonSpacing_h

#include "vtkTubeMapSetGet.h"
#include "vtkTubeMapSkeletonFilter.h"

class TUBEMAPFILTERS_EXPORT vtkTubeMapSkeletonSpacing : public vtkTubeMapSkeletonFilter
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapSkeletonSpacing, vtkTubeMapSkeletonFilter);

  vtkTubeMapSetGetClampMacro(RadiusScale, double, 0.0, 100.0);
  vtkTubeMapSetGetClampMacro(DefaultRadius, double, 0.0, 1e6);
  vtkTubeMapSetGetClampMacro(MaxPasses, int, 0, 100000);

protected:
  vtkTubeMapSkeletonSpacing() = default;
  void Execute(vtkPolyData* input, vtkPolyData* output, vtkInformationVector**) override;

private:
  vtkTubeMapSkeletonSpacing(const vtkTubeMapSkeletonSpacing&) = delete;
  void operator=(const vtkTubeMapSkeletonSpacing&) = delete;
  double RadiusScale = 1.0;
  double DefaultRadius = 0.0;
  int MaxPasses = 200;
};

#endif
