// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapSkeletalCorrespondence
 * @brief A position along the skeleton for every boundary vertex of the sliced surface (paper
 * section 4.2).
 *
 * Runs tubemap::ComputeSkeletalCorrespondence, the function the one-step map and
 * vtkTubeMapBoundaryPlacement use: every skeleton point picks its nearest cut-path vertex, the
 * picks are reduced to a consistent increasing chain, the rest interpolated, then smoothed (see
 * tubemapSkeletalCorrespondence.h).
 *
 * Input port 0: the sliced disk (vtkTubeMapSurfaceSlicing's output). Input port 1: the resampled
 * 3D centerline (port 1 of vtkTubeMapSkeletonLayout), the one the slicing used.
 * Output: the disk, everything passed on, with point data SkeletonIndex (fractional index along
 * the centerline, 0 .. m - 1) and SkeletonParameter (mm along it), both NaN at interior vertices;
 * field data Correspondence.CenterlinePoints (m), Correspondence.PickedPathVertices,
 * Correspondence.RejectedMatches (picks dropped as out of order) and
 * Correspondence.SkeletonLength (mm). vtkTubeMapSkeletonRadius and vtkTubeMapBoundaryPlacement
 * read it (the latter then does not compute its own).
 * Parameters: SmoothingIterations (10), SmoothingSegments (4 skeleton segments; 0 =
 * SmoothingIterations only), as vtkTubeMapBoundaryPlacement's SmoothingIterations and
 * CorrespondenceSmoothingSegments.
 * Failure modes (vtkErrorMacro, empty output): no centerline, an input that is not a sliced
 * disk, a centerline of fewer than 2 points or with non-finite points. Progress at the end;
 * an abort before the computation leaves an empty output.
 */
#ifndef vtkTubeMapSkeletalCorrespondence_h
#define vtkTubeMapSkeletalCorrespondence_h

#include "tubemapFiltersModule.h"
#include "vtkTubeMapSetGet.h"

#include "vtkTubeMapGlobalFilter.h"

class TUBEMAPFILTERS_EXPORT vtkTubeMapSkeletalCorrespondence : public vtkTubeMapGlobalFilter
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapSkeletalCorrespondence, vtkTubeMapGlobalFilter);

  vtkTubeMapSetGetClampMacro(SmoothingIterations, int, 0, 10000);
  vtkTubeMapSetGetClampMacro(SmoothingSegments, double, 0.0, 1000.0);

  void SetCenterline3DConnection(vtkAlgorithmOutput* o) { this->SetInputConnection(1, o); }

protected:
  vtkTubeMapSkeletalCorrespondence() : vtkTubeMapGlobalFilter(2) {}
  ~vtkTubeMapSkeletalCorrespondence() override = default;
  void Execute(vtkInformationVector** inputs, vtkPolyData* const* outputs) override;

private:
  int SmoothingIterations = 10;
  double SmoothingSegments = 4.0;
};

#endif
