// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapSkeletonSmoothing
 * @brief Iterative neighbour averaging of a 2D skeleton, end points fixed, that never creates a
 * self-intersection (each move that would is refused; paper sections 3.3-3.4).
 *
 * Input: a 2D skeleton. Output: the smoothed skeleton. Field data: Smoothing.MovesApplied,
 * Smoothing.MovesRejected, Smoothing.LengthBefore, Smoothing.LengthAfter (mm).
 * Parameters: Iterations (10), Factor (lambda, 0.5, in (0, 1]), Method (Taubin = 1, default,
 * which barely shrinks; Laplacian = 0, the paper's plain averaging).
 */
#ifndef vtkTubeMapSkeletonSmoothing_h
#define vtkTubeMapSkeletonSmoothing_h

#include "vtkTubeMapSetGet.h"
#include "vtkTubeMapSkeletonFilter.h"

class TUBEMAPFILTERS_EXPORT vtkTubeMapSkeletonSmoothing : public vtkTubeMapSkeletonFilter
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapSkeletonSmoothing, vtkTubeMapSkeletonFilter);

  enum Methods { Laplacian = 0, Taubin = 1 };
  vtkTubeMapSetGetClampMacro(Iterations, int, 0, 100000);
  vtkTubeMapSetGetClampMacro(Factor, double, 1e-6, 1.0);
  vtkTubeMapSetGetClampMacro(Method, int, Laplacian, Taubin);

protected:
  vtkTubeMapSkeletonSmoothing() = default;
  void Execute(vtkPolyData* input, vtkPolyData* output, vtkInformationVector**) override;

private:
  int Iterations = 10;
  double Factor = 0.5;
  int Method = Taubin;
};

#endif
