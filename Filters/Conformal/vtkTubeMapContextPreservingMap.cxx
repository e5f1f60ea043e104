// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapContextPreservingMap.h"

#include "vtkTubeMapConformalBridge.h"
#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapSkeletonBridge.h"
#include "vtkTubeMapPrintProperties.h"

#include "tubemapArrayNames.h"
#include "tubemapContextPreservingMap.h"

#include <utility>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkSMPTools.h>
#include <vtkStringArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <string>

vtkTubeMapDefineAlgorithmMacro(vtkTubeMapContextPreservingMap, ViewMode, Repair, TargetMinAngle,
  RibbonWidthFactor, BoundarySlide, Solver);

namespace
{
using namespace tubemap;

// A mesh with the sliced surface's connectivity at the given 2D positions and the shared point
// data of every map output.
vtkSmartPointer<vtkPolyData> MapMesh(const ContextPreservingMapResult& r, const Polyline2& pos)
{
  namespace names = ArrayNames;
  const SlicedSurface& s = r.Boundary.Sliced;
  TriMesh m;
  m.Triangles = s.Mesh.Triangles;
  m.Points.reserve(pos.size());
  for (const Vec2& p : pos)
  {
    m.Points.emplace_back(p.x(), p.y(), 0.0);
  }
  auto out = vtkbridge::FromTriMesh(m);
  vtkPointData* pd = out->GetPointData();
  vtkbridge::AddVectorArray(pd, names::Position3D, s.Mesh.Points);
  vtkbridge::AddVectorArray(pd, names::CameraPosition, r.Camera);
  vtkbridge::AddScalarArray(pd, names::SkeletonParameter, r.SkeletonParameter);
  Polyline3 rect;
  for (const Vec2& p : r.Rectangle)
  {
    rect.emplace_back(p.x(), p.y(), 0.0);
  }
  vtkbridge::AddVectorArray(pd, names::RectangleCoordinates, rect);
  vtkNew<vtkIntArray> side, corner;
  side->SetName(names::SideLabel);
  corner->SetName(names::CornerId);
  vtkNew<vtkIdTypeArray> original;
  original->SetName(names::OriginalVertexId);
  for (size_t i = 0; i < pos.size(); ++i)
  {
    side->InsertNextValue(s.SideLabel[i]);
    corner->InsertNextValue(s.CornerId[i]);
    original->InsertNextValue(static_cast<vtkIdType>(s.OriginalVertexId[i]));
  }
  pd->AddArray(side);
  pd->AddArray(corner);
  pd->AddArray(original);
  vtkNew<vtkDoubleArray> distortion, logArea;
  distortion->SetName(names::ConformalDistortion);
  logArea->SetName(names::LogAreaRatio);
  for (size_t t = 0; t < r.Distortion.size(); ++t)
  {
    distortion->InsertNextValue(r.Distortion[t]);
    logArea->InsertNextValue(r.LogAreaRatio[t]);
  }
  out->GetCellData()->AddArray(distortion);
  out->GetCellData()->AddArray(logArea);
  return out;
}
}

void vtkTubeMapContextPreservingMap::Execute(
  vtkInformationVector** inputs, vtkPolyData* const* outputs)
{
  using namespace tubemap::vtkbridge;
  vtkPolyData* mesh = vtkPolyData::GetData(inputs[0]);
  vtkPolyData* centerline = vtkPolyData::GetData(inputs[1]);
  if (!centerline)
  {
    throw Error("no centerline on input port 1");
  }
  ContextPreservingMapOptions options;
  options.Repair = this->Repair;
  options.RefineEdgesLongerThan = this->RefineEdgesLongerThan;
  options.TargetMinAngleDegrees = this->TargetMinAngle;
  options.RibbonWidthFactor = this->RibbonWidthFactor;
  options.BoundarySlideRadii = this->BoundarySlide;
  options.Solver = this->Solver;
  // A second thread where VTK has more than one (--threads 1: none).
  options.ConcurrentTarget = vtkSMPTools::GetEstimatedNumberOfThreads() > 1;
  SkeletonLayoutOptions& lo = options.Layout;
  SetLayoutView({ this->ViewMode, this->Right, this->Up, this->ViewDirection, this->UpHint },
    inputs[2]->GetNumberOfInformationObjects() > 0 ? vtkDataObject::GetData(inputs[2], 0)
                                                       : nullptr,
    "input port 2", lo);
  if (inputs[3]->GetNumberOfInformationObjects() > 0)
  {
    vtkPolyData* placed = vtkPolyData::GetData(inputs[3]);
    if (!placed || placed->GetNumberOfPoints() < 2)
    {
      throw Error("the placed skeleton on input port 3 needs a polyline of at least 2 points");
    }
    for (vtkIdType i = 0; i < placed->GetNumberOfPoints(); ++i)
    {
      double p[3];
      placed->GetPoint(i, p);
      lo.Placed.emplace_back(p[0], p[1]);
    }
  }
    const Skeleton3 c = ToSkeleton3(centerline);
  Index triangulated = 0;
  TriMesh triangles = ToTriMesh(mesh, &triangulated);
  const ContextPreservingMapResult r = ComputeContextPreservingMap(
    std::move(triangles), c.Points, c.Radius, options, MakeProgress(this));

  outputs[MapPort]->ShallowCopy(MapMesh(r, r.Map));
  outputs[RectanglePort]->ShallowCopy(MapMesh(r, r.Rectangle));
  outputs[StraightPort]->ShallowCopy(MapMesh(r, r.Straight));
  Skeleton2 skeleton = r.Layout.Final;
  skeleton.Radius = r.Boundary.Boundary.Radius;
  outputs[SkeletonPort]->ShallowCopy(FromSkeleton(skeleton));
  {
    vtkNew<vtkPoints> pts;
    pts->SetDataTypeToDouble();
    vtkNew<vtkCellArray> poly;
    poly->InsertNextCell(static_cast<vtkIdType>(r.Boundary.Boundary.Points.size()));
    for (const Vec2& p : r.Boundary.Boundary.Points)
    {
      poly->InsertCellPoint(pts->InsertNextPoint(p.x(), p.y(), 0.0));
    }
    outputs[BoundaryPort]->SetPoints(pts);
    outputs[BoundaryPort]->SetPolys(poly);
  }
  outputs[TargetPort]->ShallowCopy(FromTriMesh(r.Target));
  {
    vtkNew<vtkPoints> pts;
    pts->SetDataTypeToDouble();
    vtkNew<vtkCellArray> lines;
    vtkNew<vtkIntArray> stage;
    stage->SetName(tubemap::ArrayNames::Stage);
    const Skeleton2* list[] = { &r.Layout.Projected, &r.Layout.Lengthened, &r.Layout.Untangled,
      &r.Layout.Smoothed, &r.Layout.Spaced, &r.Layout.Final };
    for (int k = 0; k < 6; ++k)
    {
      if (list[k]->Points.empty())
      {
        continue;
      }
      lines->InsertNextCell(static_cast<vtkIdType>(list[k]->Points.size()));
      for (const Vec2& p : list[k]->Points)
      {
        lines->InsertCellPoint(pts->InsertNextPoint(p.x(), p.y(), 0.0));
      }
      stage->InsertNextValue(k);
    }
    outputs[StagesPort]->SetPoints(pts);
    outputs[StagesPort]->SetLines(lines);
    outputs[StagesPort]->GetCellData()->AddArray(stage);
  }

  vtkFieldData* fd = outputs[MapPort]->GetFieldData();
  AddViewPlane(fd, r.Layout.Plane);
  double repairFaces = 0, repairArea = 0;
  for (const HandleRepair& h : r.Repair.Handles)
  {
    repairFaces += static_cast<double>(h.FacesAdded);
    repairArea += h.AreaAffected;
  }
  const std::pair<const char*, double> figures[] = {
    { tubemap::ArrayNames::MapModulusSurface, r.ModulusSurface },
    { tubemap::ArrayNames::MapModulusTarget, r.ModulusTarget },
    { tubemap::ArrayNames::MapFlippedTriangles, static_cast<double>(r.FlippedTriangles) },
    { tubemap::ArrayNames::MapDistortionMean, r.DistortionMean },
    { tubemap::ArrayNames::MapDistortionMax, r.DistortionMax },
    { tubemap::ArrayNames::MapMeanAbsBeltrami, r.MeanAbsBeltrami },
    { tubemap::ArrayNames::MapRibbonWidthFactor, this->RibbonWidthFactor },
    { tubemap::ArrayNames::MapBoundarySlide, this->BoundarySlide },
    { tubemap::ArrayNames::MapBoundarySlideMax, r.Slide.MaxSlide },
    { tubemap::ArrayNames::MapBoundarySlideMean, r.Slide.MeanSlide },
    { tubemap::ArrayNames::MapBoundaryWidthFactorMin, r.Slide.MinWidthFactor },
    { tubemap::ArrayNames::MapBoundaryWidthFactorMax, r.Slide.MaxWidthFactor },
    { tubemap::ArrayNames::MapBoundarySlideFallback, static_cast<double>(r.Slide.Fallback) },
    { tubemap::ArrayNames::MapBoundarySelfIntersections, static_cast<double>(r.BoundarySelfIntersections) },
    { tubemap::ArrayNames::MapAspect, r.MapAspect },
    { tubemap::ArrayNames::MapStraightAspect, r.StraightAspect },
    { tubemap::ArrayNames::MapSkeletonLength3D, r.Layout.Length3D },
    { tubemap::ArrayNames::MapSkeletonLength2D, r.Layout.Length2D },
    { tubemap::ArrayNames::MapSkeletonIntersections, static_cast<double>(r.Layout.IntersectionsAfter) },
    { tubemap::ArrayNames::MapInputPoints, static_cast<double>(r.Input.InputPoints) },
    { tubemap::ArrayNames::MapInputTriangles, static_cast<double>(r.Input.InputTriangles) },
    { tubemap::ArrayNames::MapInputGenus, static_cast<double>(r.Input.Genus) },
    { tubemap::ArrayNames::MapRepairHandles, static_cast<double>(r.Repair.Handles.size()) },
    { tubemap::ArrayNames::MapRepairFacesAdded, repairFaces },
    { tubemap::ArrayNames::MapRepairAreaAffected, repairArea },
    { tubemap::ArrayNames::MapRepairNonManifoldEdges, static_cast<double>(r.NonManifold.NonManifoldEdges) },
    { tubemap::ArrayNames::MapRepairNonManifoldVertices, static_cast<double>(r.NonManifold.NonManifoldVertices) },
    { tubemap::ArrayNames::MapRepairFinTriangles, static_cast<double>(r.NonManifold.FinTrianglesRemoved) },
    { tubemap::ArrayNames::MapRepairVerticesSplit, static_cast<double>(r.NonManifold.VerticesSplit) },
    { tubemap::ArrayNames::MapRefinementEdgesSplit, static_cast<double>(r.Refinement.EdgesSplit) },
    { tubemap::ArrayNames::MapInputCellsTriangulated, static_cast<double>(triangulated) },
    { tubemap::ArrayNames::MapTargetMinAngle, r.TargetMinAngle },
    { tubemap::ArrayNames::MapBoundaryMinShrinkFactor, r.Boundary.Boundary.MinShrinkFactor },
    { tubemap::ArrayNames::MapBoundaryMeanShrinkFactor, r.Boundary.Boundary.MeanShrinkFactor },
    { tubemap::ArrayNames::MapUnitScale, r.UnitScale },
    { tubemap::ArrayNames::MapCenterlineInsideFraction, r.Fit.InsideFraction },
    { tubemap::ArrayNames::MapCenterlineCoverage, r.Fit.Coverage },
    { tubemap::ArrayNames::MapCenterlineTypicalRadius, r.Fit.TypicalRadius },
    { tubemap::ArrayNames::MapCenterlineTrimmedStart, r.Fit.TrimStart },
    { tubemap::ArrayNames::MapCenterlineTrimmedEnd, r.Fit.TrimEnd },
    { tubemap::ArrayNames::MapCenterlineRetracedStart, r.Fit.RetracedStart },
    { tubemap::ArrayNames::MapCenterlineRetracedEnd, r.Fit.RetracedEnd },
    { tubemap::ArrayNames::MapCenterlineSmoothingPasses, static_cast<double>(r.Smoothing.Passes) },
    { tubemap::ArrayNames::MapCenterlineLengthBeforeSmoothing, r.Smoothing.LengthBefore },
  };
  for (const auto& f : figures)
  {
    AddFigure(fd, f.first, f.second);
  }
  vtkNew<vtkStringArray> solverName;
  solverName->SetName(tubemap::ArrayNames::MapSolver);
  solverName->InsertNextValue(r.Solver);
  fd->AddArray(solverName);
  AddMapDefects(fd, r.Defects);
  if (!r.Valid)
  {
    // The map is still produced (a reader may want to see it), but never silently.
    vtkWarningMacro(<< "the map is defective: " << DescribeMapDefects(r.Defects)
                    << " (field data " << tubemap::ArrayNames::MapValid << " = 0)");
  }
  for (const auto& s : r.StageSeconds)
  {
    AddFigure(fd, (std::string(tubemap::ArrayNames::StagePrefix) + s.first).c_str(), s.second);
  }
  for (const auto& s : r.StageMiB)
  {
    AddFigure(fd, (std::string(tubemap::ArrayNames::StageStartMiBPrefix) + s.first).c_str(),
      s.second.StartMiB);
    AddFigure(fd, (std::string(tubemap::ArrayNames::StagePeakMiBPrefix) + s.first).c_str(),
      s.second.PeakMiB);
  }
}

