// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapSkeletonUntangling
 * @brief Removes every self-intersection of a 2D skeleton (paper section 3.3).
 *
 * Finds all intersections (grid-accelerated, robust orientation predicates), classifies them as
 * abutment, loop or crossing as the paper defines them, corrects the first of highest priority
 * (abutment: average of the neighbours; loop: reflection through the line from the intersection
 * to the loop's median point; crossing: reflection of the crossing region through the line
 * through its two intersections), and repeats. Bounded (MaxIterations, 0 = 200 + 20 x the initial
 * count), with stall detection and a documented fallback (tubemap::Untangle) so that it always
 * ends with zero intersections; the report says when the fallback was used.
 *
 * Input: a 2D skeleton (z = 0). Output: the untangled skeleton. Field data:
 * Untangling.InitialIntersections, .FinalIntersections, .Iterations, .Abutments, .Loops,
 * .Crossings, .FallbackCorrections, .LengthBefore, .LengthAfter (mm).
 * Parameters: MaxIterations (0 = automatic), Fallback (on; off runs the paper's loop only and
 * may leave intersections).
 */
#ifndef vtkTubeMapSkeletonUntangling_h
#define vtkTubeMapSkeletonUntangling_h

#include "vtkTubeMapSetGet.h"
#include "vtkTubeMapSkeletonFilter.h"

class TUBEMAPFILTERS_EXPORT vtkTubeMapSkeletonUntangling : public vtkTubeMapSkeletonFilter
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapSkeletonUntangling, vtkTubeMapSkeletonFilter);

  vtkTubeMapSetGetClampMacro(MaxIterations, vtkIdType, 0, VTK_ID_MAX);
  vtkTubeMapSetGetBooleanMacro(Fallback);

protected:
  vtkTubeMapSkeletonUntangling() = default;
  void Execute(vtkPolyData* input, vtkPolyData* output, vtkInformationVector**) override;

private:
  vtkIdType MaxIterations = 0;
  bool Fallback = true;
};

#endif
