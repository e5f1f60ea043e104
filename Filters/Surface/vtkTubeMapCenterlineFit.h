// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapCenterlineFit
 * @brief Checks that a centerline belongs to the surface, trims its tails outside it and
 * smooths a zigzag one (before the skeleton layout of paper section 3).
 *
 * Runs tubemap::FitCenterlineToSurface, the one-step vtkTubeMapContextPreservingMap's
 * centerline step: the units (a centerline in metres beside a mesh in mm), inside the surface,
 * end to end, in order (tubemapCenterlineFit.h); end tails outside the surface (past the caps,
 * up to the image border) are trimmed; a rough centerline (a voxel staircase) is smoothed
 * unless the smoothed one fits worse.
 *
 * Input port 0: the closed mesh (vtkTubeMapTopologyRepair's output, mm). Input port 1: the
 * centerline (one polyline; Radius point array optional).
 * Output: the centerline as given (everything passed on) when it needs neither trimming nor
 * smoothing; otherwise a new polyline of the trimmed / smoothed points with the Radius array
 * trimmed alike (other point arrays are not carried: their points are gone). Field data:
 * CenterlineFit.InsideFraction, .Coverage, .TypicalRadius (mm), .TrimmedStart, .TrimmedEnd
 * (mm), .SmoothingPasses, .Changed (0/1).
 * No parameters (the checks' thresholds are the one-step filter's).
 * Failure modes (vtkErrorMacro, empty output): a centerline in other units than the mesh,
 * outside it, out of order, covering only part of the tube (each named), fewer than 3 points
 * left after trimming, several polylines.
 */
#ifndef vtkTubeMapCenterlineFit_h
#define vtkTubeMapCenterlineFit_h

#include "tubemapFiltersModule.h"
#include "vtkTubeMapSetGet.h"

#include "vtkTubeMapGlobalFilter.h"

class TUBEMAPFILTERS_EXPORT vtkTubeMapCenterlineFit : public vtkTubeMapGlobalFilter
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapCenterlineFit, vtkTubeMapGlobalFilter);

  void SetCenterlineConnection(vtkAlgorithmOutput* o) { this->SetInputConnection(1, o); }

protected:
  vtkTubeMapCenterlineFit() : vtkTubeMapGlobalFilter(2) {}
  ~vtkTubeMapCenterlineFit() override = default;
  void Execute(vtkInformationVector** inputs, vtkPolyData* const* outputs) override;
};

#endif
