// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapMapNavigation.h"

#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapPrintProperties.h"

#include "tubemapArrayNames.h"
#include "tubemapMapCorrespondence.h"
#include "tubemapMapNavigation.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkIntArray.h>
#include <vtkCellData.h>
#include <vtkPointData.h>
#include <vtkPointSet.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <limits>
#include <memory>
#include <sstream>

vtkTubeMapDefineAlgorithmMacro(vtkTubeMapMapNavigation, Mode, MapSnapDistance, MaxSurfaceDistance,
  RayDirectionArrayName);

class vtkTubeMapMapNavigation::vtkInternals
{
public:
  std::unique_ptr<tubemap::MapNavigation> Navigation;
  std::vector<tubemap::Triangle> Triangles; // the map's, for MapToMap's corners
  vtkPolyData* Map = nullptr; // identity of the map the search structure was built for
  vtkMTimeType MapTime = 0;
  double Snap = -1, MaxDistance = -1;
};

namespace
{
using namespace tubemap;

Polyline3 GetVectors(vtkPointData* pd, const char* name, vtkIdType n, const char* what)
{
  vtkDataArray* a = pd ? pd->GetArray(name) : nullptr;
  if (!a)
  {
    throw Error(std::string(what) + " has no point array " + name);
  }
  if (a->GetNumberOfComponents() != 3 || a->GetNumberOfTuples() != n)
  {
    std::ostringstream s;
    s << what << "'s " << name << " array has " << a->GetNumberOfComponents() << " components and "
      << a->GetNumberOfTuples() << " tuples; 3 components and " << n << " tuples are needed";
    throw Error(s.str());
  }
  Polyline3 out(static_cast<size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    double v[3];
    a->GetTuple(i, v);
    out[static_cast<size_t>(i)] = Vec3(v[0], v[1], v[2]);
  }
  return out;
}

vtkSmartPointer<vtkDoubleArray> NewArray(const char* name, int components, vtkIdType n)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(n);
  return a;
}
}

vtkTubeMapMapNavigation::vtkTubeMapMapNavigation()
  : vtkTubeMapGlobalFilter(2)
  , Internals(new vtkInternals)
{
}

vtkTubeMapMapNavigation::~vtkTubeMapMapNavigation()
{
  delete this->Internals;
}

int vtkTubeMapMapNavigation::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

void vtkTubeMapMapNavigation::Execute(
  vtkInformationVector** inputs, vtkPolyData* const* outputs)
{
  namespace names = tubemap::ArrayNames;
  vtkPolyData* output = outputs[0];
  this->NumberOfValidPoints = this->NumberOfInvalidPoints = 0;
  vtkPolyData* map = vtkPolyData::GetData(inputs[0]);
  vtkPointSet* points = inputs[1]->GetNumberOfInformationObjects() > 0
    ? vtkPointSet::GetData(inputs[1])
    : nullptr;
  if (!map || map->GetNumberOfPoints() == 0)
  {
    throw Error("navigation: the map input (port 0) is empty");
  }
  if (!points)
  {
    throw Error("navigation: no points on input port 1");
  }
  // The search structure: rebuilt only when the map or the parameters changed.
  vtkInternals& in = *this->Internals;
  this->NumberOfRegisteredPoints = 0;
  // MapToMap: the map's correspondence (`tubemap register`), checked before any work.
  MapCorrespondence correspondence;
  if (this->Mode == MapToMap)
  {
    const vtkIdType nm = map->GetNumberOfPoints();
    vtkPointData* mpd = map->GetPointData();
    if (!mpd->GetArray(names::RegisteredPosition3D) || !mpd->GetArray(names::RegisteredMapPosition) ||
      !mpd->GetArray(names::RegistrationValid))
    {
      throw Error(std::string("navigation: MapToMap needs the map's point arrays ") +
        names::RegisteredPosition3D + ", " + names::RegisteredMapPosition + " and " +
        names::RegistrationValid + " (supine_map.vtp or prone_map.vtp of `tubemap register`)");
    }
    correspondence.Position3D = GetVectors(mpd, names::RegisteredPosition3D, nm, "the map");
    const Polyline3 other = GetVectors(mpd, names::RegisteredMapPosition, nm, "the map");
    vtkDataArray* valid = mpd->GetArray(names::RegistrationValid);
    if (valid->GetNumberOfComponents() != 1 || valid->GetNumberOfTuples() != nm)
    {
      throw Error(std::string("navigation: the map's ") + names::RegistrationValid +
        " array needs 1 component and one tuple per map point");
    }
    for (vtkIdType i = 0; i < nm; ++i)
    {
      correspondence.MapPosition.push_back(other[static_cast<size_t>(i)].head<2>());
      correspondence.Valid.push_back(valid->GetComponent(i, 0) != 0.0 ? 1 : 0);
    }
  }
  const double maxDistance = this->MaxSurfaceDistance > 0
    ? this->MaxSurfaceDistance
    : std::numeric_limits<double>::infinity();
  if (!in.Navigation || in.Map != map || in.MapTime != map->GetMTime() ||
    in.Snap != this->MapSnapDistance || in.MaxDistance != maxDistance)
  {
    in.Navigation.reset();
    const vtkIdType n = map->GetNumberOfPoints();
    const Polyline3 position = GetVectors(map->GetPointData(), names::Position3D, n, "the map");
    const Polyline3 camera = GetVectors(map->GetPointData(), names::CameraPosition, n, "the map");
    const TriMesh mesh = vtkbridge::ToTriMesh(map);
    Polyline2 uv(mesh.Points.size());
    for (size_t i = 0; i < uv.size(); ++i)
    {
      uv[i] = mesh.Points[i].head<2>();
    }
    MapNavigationOptions options;
    options.MapSnapDistance = this->MapSnapDistance;
    options.MaxSurfaceDistance = maxDistance;
    in.Navigation =
      std::make_unique<MapNavigation>(uv, position, camera, mesh.Triangles, options);
    in.Triangles = mesh.Triangles;
    in.Map = map;
    in.MapTime = map->GetMTime();
    in.Snap = this->MapSnapDistance;
    in.MaxDistance = maxDistance;
  }
  const MapNavigation& navigation = *in.Navigation;

  const vtkIdType n = points->GetNumberOfPoints();
  std::vector<MapNavigationHit> hits;
  Polyline3 query(static_cast<size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    query[static_cast<size_t>(i)] = Vec3(p[0], p[1], p[2]);
  }
  const ProgressCallback progress = vtkbridge::MakeProgress(this);
  switch (this->Mode)
  {
    case RayToMap:
    {
      if (!points->GetPointData()->GetArray(this->RayDirectionArrayName.c_str()))
      {
        throw Error("navigation: RayToMap needs the point array " +
          this->RayDirectionArrayName + " (ray directions) on the points input");
      }
      const Polyline3 dirs = GetVectors(points->GetPointData(),
        this->RayDirectionArrayName.c_str(), n, "the points input");
      hits = navigation.RayToMap(query, dirs, progress);
      break;
    }
    case MapToSurface:
    case MapToMap:
    {
      Polyline2 q(query.size());
      for (size_t i = 0; i < q.size(); ++i)
      {
        q[i] = query[i].head<2>();
      }
      hits = navigation.MapToSurface(q, progress);
      break;
    }
    default:
      hits = navigation.SurfaceToMap(query, progress);
  }

  // Output: the input's cells (vertices and lines), or one vertex per point.
  vtkPolyData* inputPoly = vtkPolyData::SafeDownCast(points);
  if (inputPoly)
  {
    output->SetVerts(inputPoly->GetVerts());
    output->SetLines(inputPoly->GetLines());
  }
  if (!inputPoly || (inputPoly->GetNumberOfVerts() == 0 && inputPoly->GetNumberOfLines() == 0))
  {
    vtkNew<vtkCellArray> verts;
    for (vtkIdType i = 0; i < n; ++i)
    {
      verts->InsertNextCell(1, &i);
    }
    output->SetVerts(verts);
  }
  output->GetPointData()->PassData(points->GetPointData());
  vtkNew<vtkPoints> outPoints;
  outPoints->SetDataTypeToDouble();
  outPoints->SetNumberOfPoints(n);
  auto inputPoint = NewArray(names::InputPoint, 3, n);
  auto mapPosition = NewArray(names::MapPosition, 3, n);
  auto surfacePoint = NewArray(names::SurfacePoint, 3, n);
  auto cameraPoint = NewArray(names::CameraPosition, 3, n);
  auto bary = NewArray(names::Barycentric, 3, n);
  const bool toMap = this->Mode == MapToMap;
  const bool onMap = this->Mode == MapToSurface || toMap; // the queries are map points
  auto distance = NewArray(onMap ? names::MapDistance : names::SurfaceDistance, 1, n);
  vtkNew<vtkIdTypeArray> triangle;
  triangle->SetName(names::MapTriangleId);
  triangle->SetNumberOfTuples(n);
  vtkNew<vtkUnsignedCharArray> valid;
  valid->SetName(names::NavigationValid);
  valid->SetNumberOfTuples(n);
  vtkSmartPointer<vtkDoubleArray> otherMap, otherSurface;
  vtkNew<vtkUnsignedCharArray> registered, acrossCut;
  if (toMap)
  {
    otherMap = NewArray(names::RegisteredMapPosition, 3, n);
    otherSurface = NewArray(names::RegisteredPosition3D, 3, n);
    registered->SetName(names::RegistrationValid);
    registered->SetNumberOfTuples(n);
    acrossCut->SetName(names::RegistrationAcrossCut);
    acrossCut->SetNumberOfTuples(n);
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    const MapNavigationHit& h = hits[static_cast<size_t>(i)];
    const Vec3 m(h.Map.x(), h.Map.y(), h.Valid ? 0.0 : h.Map.x());
    const Vec3& q = query[static_cast<size_t>(i)];
    inputPoint->SetTuple3(i, q.x(), q.y(), q.z());
    mapPosition->SetTuple3(i, m.x(), m.y(), m.z());
    surfacePoint->SetTuple3(i, h.Surface.x(), h.Surface.y(), h.Surface.z());
    cameraPoint->SetTuple3(i, h.Camera.x(), h.Camera.y(), h.Camera.z());
    bary->SetTuple3(i, h.Barycentric.x(), h.Barycentric.y(), h.Barycentric.z());
    distance->SetValue(i, h.Distance);
    triangle->SetValue(i, static_cast<vtkIdType>(h.Triangle));
    valid->SetValue(i, h.Valid ? 1 : 0);
    Vec3 o = this->Mode == MapToSurface ? h.Surface : m;
    if (toMap)
    {
      const MapToMapHit r = CarryMapPoint(h, in.Triangles, correspondence);
      const double nan = std::numeric_limits<double>::quiet_NaN();
      o = Vec3(r.OtherMap.x(), r.OtherMap.y(), r.Valid ? 0.0 : nan);
      otherMap->SetTuple3(i, o.x(), o.y(), o.z());
      otherSurface->SetTuple3(i, r.OtherSurface.x(), r.OtherSurface.y(), r.OtherSurface.z());
      registered->SetValue(i, r.Valid ? 1 : 0);
      acrossCut->SetValue(i, r.AcrossCut ? 1 : 0);
      this->NumberOfRegisteredPoints += r.Valid ? 1 : 0;
    }
    outPoints->SetPoint(i, o.x(), o.y(), o.z());
    ++(h.Valid ? this->NumberOfValidPoints : this->NumberOfInvalidPoints);
  }
  output->SetPoints(outPoints);
  vtkPointData* pd = output->GetPointData();
  // A whole-colon map (`tubemap map --whole-colon`) says which colon segment each triangle
  // shows: each point gets its triangle's (-1 when invalid).
  vtkDataArray* segment = map->GetCellData()->GetArray(names::ColonSegmentId);
  if (segment && segment->GetNumberOfTuples() == map->GetNumberOfCells())
  {
    vtkNew<vtkIntArray> pointSegment;
    pointSegment->SetName(names::ColonSegmentId);
    pointSegment->SetNumberOfValues(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      const Index t = hits[static_cast<size_t>(i)].Triangle;
      pointSegment->SetValue(i, t < 0 ? -1 : static_cast<int>(segment->GetComponent(t, 0)));
    }
    pd->AddArray(pointSegment);
  }
  pd->AddArray(inputPoint);
  pd->AddArray(mapPosition);
  pd->AddArray(surfacePoint);
  pd->AddArray(cameraPoint);
  pd->AddArray(bary);
  pd->AddArray(distance);
  pd->AddArray(triangle);
  pd->AddArray(valid);
  if (toMap)
  {
    pd->AddArray(otherMap);
    pd->AddArray(otherSurface);
    pd->AddArray(registered);
    pd->AddArray(acrossCut);
    vtkbridge::AddFigure(output->GetFieldData(), "Navigation.RegisteredPoints",
      static_cast<double>(this->NumberOfRegisteredPoints));
  }
  vtkbridge::AddFigure(output->GetFieldData(), "Navigation.ValidPoints",
    static_cast<double>(this->NumberOfValidPoints));
  vtkbridge::AddFigure(output->GetFieldData(), "Navigation.InvalidPoints",
    static_cast<double>(this->NumberOfInvalidPoints));
  if (this->NumberOfInvalidPoints > 0)
  {
    vtkWarningMacro(<< this->NumberOfInvalidPoints << " of " << n
                    << " points could not be mapped ("
                    << (onMap ? "outside the map"
                                                   : "no surface point within reach")
                    << "); they are flagged NavigationValid = 0 with NaN values");
  }
  if (toMap && this->NumberOfRegisteredPoints < this->NumberOfValidPoints)
  {
    vtkWarningMacro(<< (this->NumberOfValidPoints - this->NumberOfRegisteredPoints) << " of " << n
                    << " points have no registered counterpart (a corner of their triangle has "
                    << names::RegistrationValid << " = 0); they are flagged "
                    << names::RegistrationValid << " = 0 with NaN values");
  }
}
