// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapSkeletonRadius
 * @brief The lumen radius along the resampled 3D skeleton, measured on the sliced surface
 * (paper section 4.3), for the boundary placement.
 *
 * Runs tubemap::ComputeSkeletonRadius, the function the one-step map and
 * vtkTubeMapBoundaryPlacement use, on the disk's skeletal correspondence. Not to be confused
 * with vtkTubeMapCenterlineRadius: that one measures (slicing, correspondence and radius of its
 * own) along the INPUT centerline before the layout exists, for the layout's spacing step when
 * the centerline has no radius; this one measures along the layout's resampled centerline on the
 * disk the map is made of, the radius of the boundary (eq. 4).
 *
 * Input port 0: the disk with its correspondence (vtkTubeMapSkeletalCorrespondence's output).
 * Input port 1: the same resampled 3D centerline (port 1 of vtkTubeMapSkeletonLayout).
 * Output: the centerline, everything passed on, with point data EstimatedRadius (mm, one per
 * point, before the boundary's local shrinking); field data Radius.SampledPoints,
 * Radius.InterpolatedPoints, Radius.Method (0 slab median, 1 the paper's cut path).
 * vtkTubeMapBoundaryPlacement reads EstimatedRadius from its port 1 (then does not compute its
 * own).
 * Parameters: RadiusMethod (0 = slab median, default; 1 = the paper's cut-path estimator),
 * SmoothingIterations (10), SlabHalfWidth (mm; 0 = the mean skeleton spacing); the first two
 * as vtkTubeMapBoundaryPlacement's.
 * Failure modes (vtkErrorMacro, empty output): no centerline, a disk without a correspondence
 * or with one computed on another centerline (other number of points), no skeleton point with
 * a sample. Progress at the end; an abort before the computation leaves an empty output.
 */
#ifndef vtkTubeMapSkeletonRadius_h
#define vtkTubeMapSkeletonRadius_h

#include "tubemapFiltersModule.h"
#include "vtkTubeMapSetGet.h"

#include "vtkTubeMapGlobalFilter.h"

class TUBEMAPFILTERS_EXPORT vtkTubeMapSkeletonRadius : public vtkTubeMapGlobalFilter
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapSkeletonRadius, vtkTubeMapGlobalFilter);

  vtkTubeMapSetGetClampMacro(RadiusMethod, int, 0, 1);
  vtkTubeMapSetGetClampMacro(SmoothingIterations, int, 0, 10000);
  vtkTubeMapSetGetClampMacro(SlabHalfWidth, double, 0.0, 1e6);

  void SetCenterline3DConnection(vtkAlgorithmOutput* o) { this->SetInputConnection(1, o); }

protected:
  vtkTubeMapSkeletonRadius() : vtkTubeMapGlobalFilter(2) {}
  ~vtkTubeMapSkeletonRadius() override = default;
  void Execute(vtkInformationVector** inputs, vtkPolyData* const* outputs) override;

private:
  int RadiusMethod = 0;
  int SmoothingIterations = 10;
  double SlabHalfWidth = 0.0;
};

#endif
