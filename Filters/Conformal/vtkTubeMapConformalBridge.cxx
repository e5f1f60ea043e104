// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapConformalBridge.h"

#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapSurfaceBridge.h"

#include "tubemapArrayNames.h"
#include "tubemapError.h"
#include "tubemapSparseSolver.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

namespace tubemap
{
namespace vtkbridge
{
Polyline2 GetPlanarArray(vtkPointData* pd, const char* name, Index n, const std::string& what)
{
  vtkDataArray* a = pd ? pd->GetArray(name) : nullptr;
  if (!a || a->GetNumberOfTuples() != n || a->GetNumberOfComponents() < 2)
  {
    throw Error(std::string("the input has no point array '") + name + "' with " +
      std::to_string(n) + " tuples (" + what + ")");
  }
  Polyline2 out(static_cast<size_t>(n));
  for (Index i = 0; i < n; ++i)
  {
    out[static_cast<size_t>(i)] = Vec2(a->GetComponent(i, 0), a->GetComponent(i, 1));
  }
  return out;
}

void AddPlanarArray(vtkPointData* pd, const char* name, const Polyline2& values)
{
  Polyline3 p;
  p.reserve(values.size());
  for (const Vec2& v : values)
  {
    p.emplace_back(v.x(), v.y(), 0.0);
  }
  AddVectorArray(pd, name, p);
}

vtkSmartPointer<vtkPolyData> WithPlanarPoints(vtkPolyData* mesh, const Polyline2& positions)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(mesh);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(positions.size()));
  for (size_t i = 0; i < positions.size(); ++i)
  {
    points->SetPoint(static_cast<vtkIdType>(i), positions[i].x(), positions[i].y(), 0.0);
  }
  out->SetPoints(points);
  return out;
}

double RequireFigure(vtkFieldData* fd, const char* name, const std::string& what)
{
  vtkDataArray* a = fd ? fd->GetArray(name) : nullptr;
  if (!a || a->GetNumberOfTuples() < 1)
  {
    throw Error(std::string("the input has no field data '") + name + "' (" + what + ")");
  }
  return a->GetComponent(0, 0);
}

std::vector<Index> RequireIds(vtkFieldData* fd, const char* name, const std::string& what)
{
  std::vector<Index> ids;
  if (!GetIdArray(fd, name, ids))
  {
    throw Error(std::string("the input has no field data '") + name + "' (" + what + ")");
  }
  return ids;
}

vtkSmartPointer<vtkPolyData> FromTargetTriangulation(
  const TargetTriangulation& t, const std::vector<Index>& corners)
{
  namespace names = ArrayNames;
  auto out = FromTriMesh(t.Mesh);
  vtkFieldData* fd = out->GetFieldData();
  AddIdArray(fd, BoundaryLoopName, t.BoundaryLoop);
  AddIdArray(fd, CornersName, corners);
  std::vector<Index> vertex, edge;
  vtkNew<vtkDoubleArray> parameter;
  parameter->SetName(names::TargetSteinerParameter);
  for (const TargetTriangulation::BoundarySteiner& b : t.BoundarySteinerPoints)
  {
    vertex.push_back(b.Vertex);
    edge.push_back(b.Edge);
    parameter->InsertNextValue(b.Parameter);
  }
  AddIdArray(fd, names::TargetSteinerVertex, vertex);
  AddIdArray(fd, names::TargetSteinerEdge, edge);
  fd->AddArray(parameter);
  AddFigure(fd, names::TargetPolygonVertices, static_cast<double>(t.BoundaryVertexCount));
  AddFigure(fd, names::TargetMinAngle, t.MinAngleDegrees);
  AddFigure(fd, names::TargetSteinerPoints, static_cast<double>(t.SteinerPoints));
  AddFigure(fd, names::TargetBadTriangles, static_cast<double>(t.BadTriangles));
  AddFigure(fd, names::TargetSeconds, t.Seconds);
  return out;
}

TargetTriangulation ToTargetTriangulation(vtkPolyData* target, Index* polygonVertices)
{
  namespace names = ArrayNames;
  const std::string what = "the output of vtkTubeMapTargetTriangulation";
  TargetTriangulation t;
  t.Mesh = ToTriMesh(target);
  vtkFieldData* fd = target->GetFieldData();
  t.BoundaryLoop = RequireIds(fd, BoundaryLoopName, what);
  const std::vector<Index> vertex = RequireIds(fd, names::TargetSteinerVertex, what);
  const std::vector<Index> edge = RequireIds(fd, names::TargetSteinerEdge, what);
  vtkDataArray* parameter = fd->GetArray(names::TargetSteinerParameter);
  if (!parameter || edge.size() != vertex.size() ||
    parameter->GetNumberOfTuples() != static_cast<vtkIdType>(vertex.size()))
  {
    throw Error("the target's boundary Steiner point arrays are missing or differ in size (" +
      what + ")");
  }
  for (size_t i = 0; i < vertex.size(); ++i)
  {
    t.BoundarySteinerPoints.push_back(
      { vertex[i], edge[i], parameter->GetComponent(static_cast<vtkIdType>(i), 0) });
  }
  const double n = RequireFigure(fd, names::TargetPolygonVertices, what);
  t.BoundaryVertexCount = static_cast<Index>(n);
  if (!(n >= 3) || t.BoundaryVertexCount > static_cast<Index>(t.Mesh.Points.size()))
  {
    throw Error("the target's " + std::string(names::TargetPolygonVertices) + " (" +
      std::to_string(n) + ") is not a vertex count of its mesh");
  }
  if (polygonVertices)
  {
    *polygonVertices = t.BoundaryVertexCount;
  }
  return t;
}

void AddRicciFigures(vtkFieldData* fd, const RicciFlowResult& r)
{
  namespace names = ArrayNames;
  AddFigure(fd, names::RicciWidth, r.Width);
  AddFigure(fd, names::RicciHeight, r.Height);
  AddFigure(fd, names::RicciModulus, r.Modulus);
  AddFigure(fd, names::RicciIterations, r.Iterations);
  AddFigure(fd, names::RicciResidual, r.CurvatureResidual);
  AddFigure(fd, names::RicciOrientationSign, r.OrientationSign);
  AddFigure(fd, names::RicciFoldedTriangles, static_cast<double>(r.FoldedTriangles));
  AddFigure(fd, names::RicciFoldedBeforeRepair, static_cast<double>(r.FoldedTrianglesBeforeRepair));
  AddFigure(fd, names::RicciSeconds, r.Seconds);
}

RicciFlowOptions MakeRicciOptions(const std::string& solver, double tolerance, int maxIterations)
{
  RicciFlowOptions o;
  o.Solver = SymmetricSolverFactory(solver);
  o.Tolerance = tolerance;
  o.MaxIterations = maxIterations;
  return o;
}
void SetRicciFlowOutputs(
  vtkPolyData* input, const RicciFlowResult& r, vtkPolyData* out, vtkPolyData* rect)
{
  out->ShallowCopy(input);
  OwnFieldData(out, input);
  AddPlanarArray(out->GetPointData(), ArrayNames::RectangleCoordinates, r.UV);
  AddRicciFigures(out->GetFieldData(), r);
  rect->ShallowCopy(WithPlanarPoints(out, r.UV));
}

void AddMapDefects(vtkFieldData* fd, const std::vector<MapDefect>& defects)
{
  AddFigure(fd, ArrayNames::MapValid, defects.empty() ? 1.0 : 0.0);
  vtkNew<vtkStringArray> messages, kinds;
  messages->SetName(ArrayNames::MapDefects);
  kinds->SetName(ArrayNames::MapDefectKinds);
  vtkNew<vtkDoubleArray> counts, range;
  counts->SetName(ArrayNames::MapDefectCounts);
  range->SetName(ArrayNames::MapDefectArcLength);
  range->SetNumberOfComponents(2);
  for (const MapDefect& d : defects)
  {
    messages->InsertNextValue(d.Message);
    kinds->InsertNextValue(d.Kind);
    counts->InsertNextValue(static_cast<double>(d.Count));
    range->InsertNextTuple2(d.ArcFrom, d.ArcTo);
  }
  for (vtkAbstractArray* a : { static_cast<vtkAbstractArray*>(messages.Get()),
         static_cast<vtkAbstractArray*>(kinds.Get()), static_cast<vtkAbstractArray*>(counts.Get()),
         static_cast<vtkAbstractArray*>(range.Get()) })
  {
    fd->RemoveArray(a->GetName());
    fd->AddArray(a);
  }
}
}
}
