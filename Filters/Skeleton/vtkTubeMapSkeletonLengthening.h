// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapSkeletonLengthening
 * @brief Restores the projected skeleton's true length (paper section 3.2, eqs. 2-3).
 *
 * Input: the output of vtkTubeMapSkeletonProjection (it needs the Position3D point array).
 * Output: a 2D polyline of straight segments whose lengths equal the 3D segment lengths, turning
 * at each point by the projected turning angle (sign from the 2D cross product, i.e. from the
 * plane normal); a projected segment of (near) zero length reuses its neighbour's direction.
 * 2D length = 3D length. Field data: Lengthening.DegenerateSegments.
 */
#ifndef vtkTubeMapSkeletonLengthening_h
#define vtkTubeMapSkeletonLengthening_h

#include "vtkTubeMapSkeletonFilter.h"

class TUBEMAPFILTERS_EXPORT vtkTubeMapSkeletonLengthening : public vtkTubeMapSkeletonFilter
{
public:
  static vtkTubeMapSkeletonLengthening* New();
  vtkTypeMacro(vtkTubeMapSkeletonLengthening, vtkTubeMapSkeletonFilter);

protected:
  vtkTubeMapSkeletonLengthening() = default;
  void Execute(vtkPolyData* input, vtkPolyData* output, vtkInformationVector**) override;
};

#endif
