// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapFlyThroughPath
 * @brief Endoluminal fly-through cameras along a centerline, antegrade (output 0) and
 * retrograde (output 1).
 *
 * A thin wrapper over tubemap::reading::ComputeFlyThrough (Filters/Core/Reading/
 * tubemapFlyThrough.h: positions on the centerline every Step mm, the view direction towards the
 * centerline LookAhead mm ahead turned by at most MaxTurn degrees per mm, up carried by parallel
 * transport, end cameras nearer the wall than MinClearance dropped).
 *
 * Inputs: port 0, vtkPolyData, the centerline as one polyline (mm); port 1 (optional),
 * vtkPolyData, the wall surface (triangles, mm) for the clearance.
 *
 * Outputs (both vtkPolyData): one polyline through the camera positions, in travel order, with
 * point data CameraDirection, CameraUp (3 components), CameraFieldOfView (degrees), ArcLength
 * (mm from the centerline's first point, the same for both directions), CameraClearance (mm,
 * NaN without a wall); field data FlyThrough.Antegrade, FlyThrough.MaxTurnDegreesPerMM (the
 * measured turn), FlyThrough.MinClearance, FlyThrough.ClearanceViolations,
 * FlyThrough.TrimmedFrames. Names in tubemapArrayNames.h.
 *
 * Failure modes (vtkErrorMacro naming the problem, empty outputs): no centerline, not exactly
 * one polyline, fewer than 2 points, non-finite points, a centerline shorter than Step, a wall
 * without triangles, every camera within MinClearance of the wall.
 */
#ifndef vtkTubeMapFlyThroughPath_h
#define vtkTubeMapFlyThroughPath_h

#include "tubemapFiltersModule.h"

#include "vtkTubeMapGlobalFilter.h"
#include "vtkTubeMapSetGet.h"

class TUBEMAPFILTERS_EXPORT vtkTubeMapFlyThroughPath : public vtkTubeMapGlobalFilter
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapFlyThroughPath, vtkTubeMapGlobalFilter);

  enum Ports { AntegradePort = 0, RetrogradePort = 1 };

  vtkTubeMapSetGetClampMacro(Step, double, 1e-3, 1e3);
  vtkTubeMapSetGetClampMacro(FieldOfView, double, 1.0, 179.0);
  vtkTubeMapSetGetClampMacro(MaxTurn, double, 1e-3, 180.0);
  vtkTubeMapSetGetClampMacro(LookAhead, double, 0.0, 1e3);
  vtkTubeMapSetGetClampMacro(MinClearance, double, 0.0, 1e3);
  vtkTubeMapSetGetVector3Macro(UpHint, double);

  /// The optional wall surface (port 1).
  void SetWallConnection(vtkAlgorithmOutput* o) { this->SetInputConnection(1, o); }
  void SetWallData(vtkDataObject* d) { this->SetInputData(1, d); }

protected:
  vtkTubeMapFlyThroughPath();
  ~vtkTubeMapFlyThroughPath() override = default;
  void Execute(vtkInformationVector** inputs, vtkPolyData* const* outputs) override;

private:
  double Step = 1.0;
  double FieldOfView = 90.0;
  double MaxTurn = 3.0;
  double LookAhead = 15.0;
  double MinClearance = 1.0;
  double UpHint[3] = { 0.0, 0.0, 1.0 };
};

#endif
