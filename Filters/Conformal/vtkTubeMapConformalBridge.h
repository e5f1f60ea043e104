// SPDX-License-Identifier: BSD-3-Clause
// Private helpers of the section-5 step filters (vtkTubeMapSurfaceRicciFlow ...
// vtkTubeMapMapCameras): planar point arrays, the target triangulation as a vtkPolyData with
// field data, and the Ricci flow's figures. Not wrapped, not installed.
#ifndef vtkTubeMapConformalBridge_h
#define vtkTubeMapConformalBridge_h

#include "tubemapMapDefects.h"
#include "tubemapRicciFlow.h"
#include "tubemapTargetTriangulation.h"
#include "tubemapTypes.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkFieldData;
class vtkPointData;
class vtkPolyData;

namespace tubemap
{
namespace vtkbridge
{
// A 3-component double point array read as (x, y); throws naming `what` (the step that makes
// it) when it is missing or has the wrong size.
Polyline2 GetPlanarArray(vtkPointData* pd, const char* name, Index n, const std::string& what);
// Adds (replaces) a 3-component double point array (x, y, 0).
void AddPlanarArray(vtkPointData* pd, const char* name, const Polyline2& values);
// A shallow copy of `mesh` (cells, point, cell and field data) with its points moved to
// (x, y, 0) of `positions` (double precision).
vtkSmartPointer<vtkPolyData> WithPlanarPoints(vtkPolyData* mesh, const Polyline2& positions);
// A one-tuple figure that must be present (throws naming `what` otherwise).
double RequireFigure(vtkFieldData* fd, const char* name, const std::string& what);
// Vertex-id field data (GetIdArray), e.g. BoundaryLoop; throws naming `what` when absent.
// (Written with AddIdArray, vtkTubeMapCoreBridge.h.)
std::vector<Index> RequireIds(vtkFieldData* fd, const char* name, const std::string& what);

// The target triangulation S2 with field data BoundaryLoop, Corners (target ids of the four
// corners, for phi2), Target.PolygonVertices, the boundary Steiner points (vertex, edge,
// parameter) and its figures; and back (only Mesh, BoundaryLoop and BoundarySteinerPoints are
// read; throws naming the missing array).
vtkSmartPointer<vtkPolyData> FromTargetTriangulation(
  const TargetTriangulation& t, const std::vector<Index>& corners);
TargetTriangulation ToTargetTriangulation(vtkPolyData* target, Index* polygonVertices);

// RicciFlow.* figures of one flow.
void AddRicciFigures(vtkFieldData* fd, const RicciFlowResult& r);
// The two outputs of a Ricci-flow step (surface or target): `out` = the input with point data
// RectangleCoordinates (the flow's UV) and the figures in field data of its own; `rect` = the
// same mesh at the rectangle's positions.
void SetRicciFlowOutputs(
  vtkPolyData* input, const RicciFlowResult& r, vtkPolyData* out, vtkPolyData* rect);
// Map.Valid (1 when there is no defect) and the defect list: Map.Defects (messages),
// Map.DefectKinds, Map.DefectCounts, Map.DefectArcLength (2 components, mm), as the one-step map
// and vtkTubeMapMapDefects write them.
void AddMapDefects(vtkFieldData* fd, const std::vector<MapDefect>& defects);

// RicciFlowOptions with the named sparse solver (tubemapSparseSolver.h; an unknown name throws
// listing the available ones), the tolerance (radians) and the Newton iteration bound.
RicciFlowOptions MakeRicciOptions(const std::string& solver, double tolerance, int maxIterations);
}
}

#endif
