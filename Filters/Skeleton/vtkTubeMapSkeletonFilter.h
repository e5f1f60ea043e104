// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapSkeletonFilter
 * @brief Abstract base of the skeleton-layout filters (paper section 3).
 *
 * Input port 0: vtkPolyData with exactly one polyline (the centerline or a 2D skeleton), with
 * optional point data Radius (mm), ArcLength (mm) and OriginalIndex (fractional index of the
 * input centerline point it came from).
 * Output: vtkPolyData with one polyline and point data ArcLength, OriginalIndex and (when the
 * input had it) Radius; 2D skeletons lie in z = 0. Field data of the input is passed on and
 * each step adds its figures (named "<Step>.<Figure>").
 *
 * Subclasses implement Execute(). A tubemap::Error from the core becomes a vtkErrorMacro naming
 * the problem and an empty output; an abort request leaves an empty output.
 */
#ifndef vtkTubeMapSkeletonFilter_h
#define vtkTubeMapSkeletonFilter_h

#include "tubemapFiltersModule.h"
#include "vtkTubeMapSetGet.h"

#include <vtkPolyDataAlgorithm.h>

class TUBEMAPFILTERS_EXPORT vtkTubeMapSkeletonFilter : public vtkPolyDataAlgorithm
{
public:
  vtkTubeMapDeclareAbstractMacro(vtkTubeMapSkeletonFilter, vtkPolyDataAlgorithm);

protected:
  vtkTubeMapSkeletonFilter();
  ~vtkTubeMapSkeletonFilter() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// Computes `output` from `input`; throws tubemap::Error (as std::exception) on bad input.
  virtual void Execute(vtkPolyData* input, vtkPolyData* output, vtkInformationVector** inputVector) = 0;

private:
  // Deleted here, so for every subclass too.
  vtkTubeMapSkeletonFilter(const vtkTubeMapSkeletonFilter&) = delete;
  void operator=(const vtkTubeMapSkeletonFilter&) = delete;
};

#endif
