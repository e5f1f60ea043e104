// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapSkeletonResampling
 * @brief Resamples a 3D centerline to equal arc-length steps (paper section 3: "all operations
 * are performed on a discretized version of the skeleton with initial equal spacing").
 *
 * Input/output as vtkTubeMapSkeletonFilter. The output has m + 1 points, m = max(2,
 * round(L / Spacing)), its end points are the input's; Radius and OriginalIndex are
 * interpolated linearly in arc length (OriginalIndex: fractional input point index).
 *
 * Parameters: Spacing (mm, default 1, as in the paper).
 * Failure modes: fewer than 3 points, NaN/infinite coordinates, zero length, several
 * polylines, a bad Radius array (see tubemap::Resample).
 */
#ifndef vtkTubeMapSkeletonResampling_h
#define vtkTubeMapSkeletonResampling_h

#include "vtkTubeMapSetGet.h"
#include "vtkTubeMapSkeletonFilter.h"

class TUBEMAPFILTERS_EXPORT vtkTubeMapSkeletonResampling : public vtkTubeMapSkeletonFilter
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapSkeletonResampling, vtkTubeMapSkeletonFilter);

  vtkTubeMapSetGetClampMacro(Spacing, double, 1e-6, 1e6);

protected:
  vtkTubeMapSkeletonResampling() = default;
  void Execute(vtkPolyData* input, vtkPolyData* output, vtkInformationVector**) override;

private:
  double Spacing = 1.0;
};

#endif
