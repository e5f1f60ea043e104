// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapMapComposition.h"

#include "vtkTubeMapPrintProperties.h"

#include "vtkTubeMapConformalBridge.h"
#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapSurfaceBridge.h"

#include "tubemapArrayNames.h"
#include "tubemapSurfaceToTarget.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

vtkTubeMapDefineAlgorithmMacro(vtkTubeMapMapComposition, RepairFolds, FailOnFolds);

void vtkTubeMapMapComposition::Execute(vtkInformationVector** inputs, vtkPolyData* const* outputs)
{
  using namespace tubemap;
  using namespace tubemap::vtkbridge;
  namespace names = ArrayNames;
  vtkPolyData* out = outputs[0];
  vtkPolyData* surface = vtkPolyData::GetData(inputs[0]);
  vtkPolyData* target = RequirePolyData(
    inputs, 1, "deformed target", "connect output port 0 of vtkTubeMapHarmonicRectangleMap");
  const std::string surfaceWhat = "port 0: the output of vtkTubeMapSurfaceRicciFlow";
  const std::string targetWhat = "port 1: the output of vtkTubeMapHarmonicRectangleMap";
  const TriMesh s1 = ToTriMesh(surface);
  const Index n1 = static_cast<Index>(s1.Points.size());
  const Polyline2 d1 =
    GetPlanarArray(surface->GetPointData(), names::RectangleCoordinates, n1, surfaceWhat);
  const std::vector<Index> loop = RequireIds(surface->GetFieldData(), BoundaryLoopName, surfaceWhat);
  const int sign1 = static_cast<int>(
    RequireFigure(surface->GetFieldData(), names::RicciOrientationSign, surfaceWhat));
  const TriMesh s2 = ToTriMesh(target);
  const Index n2 = static_cast<Index>(s2.Points.size());
  const Polyline2 deformed =
    GetPlanarArray(target->GetPointData(), names::DeformedRectangleCoordinates, n2, targetWhat);
  const int sign2 = static_cast<int>(
    RequireFigure(target->GetFieldData(), names::RicciOrientationSign, targetWhat));
  const Index n = static_cast<Index>(
    RequireFigure(target->GetFieldData(), names::TargetPolygonVertices, targetWhat));
  if (n != static_cast<Index>(loop.size()) || n > n2)
  {
    throw Error("the surface's boundary loop has " + std::to_string(loop.size()) +
      " vertices but the target was triangulated from a polygon of " + std::to_string(n) +
      "; they must correspond one to one (connect outputs of the same pipeline)");
  }
  // Target points 0 .. n-1 are the polygon's, copied exactly (tubemapTargetTriangulation.h).
  Polyline2 polygon(static_cast<size_t>(n));
  for (Index k = 0; k < n; ++k)
  {
    polygon[static_cast<size_t>(k)] = s2.Points[static_cast<size_t>(k)].head<2>();
  }
  this->UpdateProgress(0.1);
  if (this->GetAbortExecute())
  {
    throw Aborted();
  }
  SurfaceToTargetOptions options;
  options.RepairFolds = this->RepairFolds;
  options.ThrowOnFolds = this->FailOnFolds;
  const SurfaceComposition c =
    ComposeSurfaceMap(s1, loop, polygon, d1, s2, deformed, sign1 * sign2, options);

  out->ShallowCopy(WithPlanarPoints(surface, c.Positions));
  vtkFieldData* fd = OwnFieldData(out, surface);
  AddVectorArray(out->GetPointData(), names::Position3D, s1.Points);
  vtkNew<vtkDoubleArray> distortion, logArea;
  distortion->SetName(names::ConformalDistortion);
  logArea->SetName(names::LogAreaRatio);
  for (size_t t = 0; t < c.Quality.Distortion.size(); ++t)
  {
    distortion->InsertNextValue(c.Quality.Distortion[t]);
    logArea->InsertNextValue(c.Quality.LogAreaRatio[t]);
  }
  out->GetCellData()->AddArray(distortion);
  out->GetCellData()->AddArray(logArea);
  const std::pair<const char*, double> figures[] = {
    { names::CompositionFoldedBeforeRepair, static_cast<double>(c.FoldedTrianglesBeforeRepair) },
    { names::CompositionFoldedTriangles, static_cast<double>(c.FoldedTriangles) },
    { names::CompositionRepairedVertices, static_cast<double>(c.RepairedVertices) },
    { names::CompositionPointsOutside, static_cast<double>(c.PointsOutside) },
    { names::CompositionOrientationSign, static_cast<double>(c.OrientationSign) },
    { names::CompositionFlippedTriangles, static_cast<double>(c.Quality.FlippedTriangles) },
    { names::CompositionDistortionMean, c.Quality.MeanDistortion },
    { names::CompositionDistortionMax, c.Quality.MaxDistortion },
  };
  for (const auto& f : figures)
  {
    AddFigure(out->GetFieldData(), f.first, f.second);
  }
  if (c.FoldedTriangles > 0)
  {
    vtkWarningMacro(<< c.FoldedTriangles << " surface triangle(s) remain folded in the map ("
                    << names::CompositionFoldedTriangles << ")");
  }
}
