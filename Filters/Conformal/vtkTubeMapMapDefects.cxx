// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapMapDefects.h"

#include "vtkTubeMapConformalBridge.h"
#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapSurfaceBridge.h"

#include "tubemapArrayNames.h"
#include "tubemapMapDefects.h"
#include "tubemapPolygonSimplicity.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkTubeMapMapDefects);

void vtkTubeMapMapDefects::Execute(vtkInformationVector** inputs, vtkPolyData* const* outputs)
{
  using namespace tubemap;
  using namespace tubemap::vtkbridge;
  namespace names = ArrayNames;
  vtkPolyData* out = outputs[0];
  vtkPolyData* map = vtkPolyData::GetData(inputs[0]);
  vtkPolyData* skeleton = vtkPolyData::GetData(inputs[1]);
  vtkPolyData* boundary = vtkPolyData::GetData(inputs[2]);
  vtkPolyData* deformed = vtkPolyData::GetData(inputs[3]);
  if (!skeleton || !boundary || !deformed)
  {
    throw Error("connect the 2D skeleton (port 1), the boundary polygon (port 2) and the "
                "deformed target (port 3)");
  }
  const std::string what = "vtkTubeMapMapCameras' port 0";
  TriMesh surface = ToTriMesh(map);
  const Index n = static_cast<Index>(surface.Points.size());
  Polyline2 positions;
  positions.reserve(surface.Points.size());
  for (const Vec3& p : surface.Points)
  {
    positions.emplace_back(p.x(), p.y());
  }
  vtkDataArray* p3 = map->GetPointData()->GetArray(names::Position3D);
  if (!p3 || p3->GetNumberOfComponents() != 3 || p3->GetNumberOfTuples() != n)
  {
    throw Error(std::string("the map has no ") + names::Position3D + " array; connect " + what);
  }
  for (Index i = 0; i < n; ++i)
  {
    surface.Points[static_cast<size_t>(i)] =
      Vec3(p3->GetComponent(i, 0), p3->GetComponent(i, 1), p3->GetComponent(i, 2));
  }
  const std::vector<double> s = GetScalarArray(map->GetPointData(), names::SkeletonParameter, n);
  // The polygon's points are in loop order (vtkTubeMapBoundaryPlacement writes them so).
  Polyline2 polygon2;
  for (vtkIdType i = 0; i < boundary->GetNumberOfPoints(); ++i)
  {
    double p[3];
    boundary->GetPoint(i, p);
    polygon2.emplace_back(p[0], p[1]);
  }
  if (polygon2.size() < 3 || boundary->GetNumberOfPolys() != 1)
  {
    throw Error("port 2 is not a boundary polygon; connect vtkTubeMapBoundaryPlacement's port 1");
  }
  MapDefectInput di;
  di.Surface = &surface;
  di.Map = &positions;
  di.SkeletonParameter = s.empty() ? nullptr : &s;
  di.SkeletonSelfIntersections = static_cast<Index>(RequireFigure(skeleton->GetFieldData(),
    "Layout.IntersectionsAfter", "vtkTubeMapSkeletonLayout's port 0"));
  di.BoundarySelfIntersections = FindPolygonSelfIntersections(polygon2).Count;
  di.RectangleFolds = static_cast<Index>(
    RequireFigure(map->GetFieldData(), names::RicciFoldedTriangles, what));
  di.TargetFolds = static_cast<Index>(RequireFigure(
    deformed->GetFieldData(), names::HarmonicFolds, "vtkTubeMapHarmonicRectangleMap's port 0"));
  const std::vector<MapDefect> defects = FindMapDefects(di);
  out->ShallowCopy(map);
  vtkFieldData* fd = OwnFieldData(out, map);
  AddMapDefects(fd, defects);
  if (!defects.empty())
  {
    vtkWarningMacro(<< "the map is defective: " << DescribeMapDefects(defects) << " (field data "
                    << names::MapValid << " = 0)");
  }
}
