// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapTargetTriangulation.h"

#include "vtkTubeMapPrintProperties.h"

#include "vtkTubeMapConformalBridge.h"
#include "vtkTubeMapCoreBridge.h"

#include "tubemapArrayNames.h"
#include "tubemapSurfaceToTarget.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

vtkTubeMapDefineAlgorithmMacro(vtkTubeMapTargetTriangulation, MinAngle, EdgeFactor, SplitBoundary);

void vtkTubeMapTargetTriangulation::Execute(
  vtkInformationVector** inputs, vtkPolyData* const* outputs)
{
  using namespace tubemap;
  using namespace tubemap::vtkbridge;
  vtkPolyData* out = outputs[0];
  vtkPolyData* polygon = vtkPolyData::GetData(inputs[0]);
  vtkCellArray* polys = polygon->GetPolys();
  vtkNew<vtkIdList> ids;
  if (polys && polys->GetNumberOfCells() == 1)
  {
    polys->GetCellAtId(0, ids);
  }
  if (ids->GetNumberOfIds() < 3)
  {
    throw Error("the input is not a boundary polygon (one polygon cell of at least 3 points; "
                "connect output port 1 of vtkTubeMapBoundaryPlacement)");
  }
  const vtkIdType n = ids->GetNumberOfIds();
  vtkDataArray* vertexId = polygon->GetPointData()->GetArray("VertexId");
  vtkDataArray* cornerId = polygon->GetPointData()->GetArray(ArrayNames::CornerId);
  if (!vertexId || !cornerId || vertexId->GetNumberOfTuples() != polygon->GetNumberOfPoints() ||
    cornerId->GetNumberOfTuples() != polygon->GetNumberOfPoints())
  {
    throw Error("the boundary polygon has no VertexId and CornerId point data (connect "
                "output port 1 of vtkTubeMapBoundaryPlacement)");
  }
  Polyline2 points(static_cast<size_t>(n));
  std::vector<Index> loop(static_cast<size_t>(n));
  std::vector<Index> corners(4, -1);
  for (vtkIdType k = 0; k < n; ++k)
  {
    const vtkIdType p = ids->GetId(k);
    double x[3];
    polygon->GetPoint(p, x);
    points[static_cast<size_t>(k)] = Vec2(x[0], x[1]);
    loop[static_cast<size_t>(k)] = static_cast<Index>(vertexId->GetComponent(p, 0));
    const int c = static_cast<int>(cornerId->GetComponent(p, 0));
    if (c >= 0 && c < 4)
    {
      corners[static_cast<size_t>(c)] = loop[static_cast<size_t>(k)];
    }
  }
  SurfaceToTargetOptions options;
  options.Triangulation.MinAngleDegrees = this->MinAngle;
  options.Triangulation.SplitBoundary = this->SplitBoundary;
  options.TargetEdgeFactor = this->EdgeFactor;
  const std::vector<Index> cornerPositions = TargetCornerPositions(loop, corners);
  const TargetTriangulation t = TriangulateTargetDomain(points, options, MakeProgress(this));
  out->ShallowCopy(FromTargetTriangulation(t, cornerPositions));
}
