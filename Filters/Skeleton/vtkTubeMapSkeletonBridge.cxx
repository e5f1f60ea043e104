// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapSkeletonBridge.h"

#include "vtkTubeMapCoreBridge.h"

#include "tubemapArrayNames.h"
#include "tubemapError.h"
#include "tubemapProjection.h"

#include <vtkDataArray.h>
#include <vtkDataObject.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <cmath>
#include <string>

namespace tubemap
{
namespace vtkbridge
{
namespace
{
void FillSkeletonArrays(vtkPolyData* input, const std::vector<Index>& ids, std::vector<double>& radius,
  std::vector<double>& arc, std::vector<double>& original)
{
  vtkPointData* pd = input->GetPointData();
  auto fetch = [&](const char* name, std::vector<double>& out) {
    vtkDataArray* a = pd->GetArray(name);
    out.clear();
    if (!a)
    {
      return;
    }
    if (a->GetNumberOfComponents() != 1 || a->GetNumberOfTuples() != input->GetNumberOfPoints())
    {
      throw Error(std::string("centerline array '") + name + "' must have one value per point");
    }
    out.reserve(ids.size());
    for (Index id : ids)
    {
      out.push_back(a->GetComponent(id, 0));
    }
  };
  fetch(ArrayNames::Radius, radius);
  fetch(ArrayNames::ArcLength, arc);
  fetch(ArrayNames::OriginalIndex, original);
}

Skeleton3 MakeFrom(const Polyline3& points, const std::vector<double>& radius)
{
  return MakeSkeleton3(points, radius);
}

Skeleton2 MakeFrom(const Polyline2& points, const std::vector<double>& radius)
{
  return MakeSkeleton2(points, radius);
}

// The skeleton record of `points` (the polyline points `ids` of input) with input's Radius
// and, when complete, OriginalIndex arrays.
template <class S, class P>
S WithSkeletonArrays(vtkPolyData* input, const std::vector<Index>& ids, const P& points)
{
  std::vector<double> radius, arc, original;
  FillSkeletonArrays(input, ids, radius, arc, original);
  S s = MakeFrom(points, radius);
  if (original.size() == points.size())
  {
    s.OriginalIndex = original;
  }
  return s;
}
}

Skeleton3 ToSkeleton3(vtkPolyData* input)
{
  std::vector<Index> ids;
  const Polyline3 points = ToPolyline3(input, &ids);
  return WithSkeletonArrays<Skeleton3>(input, ids, points);
}

Skeleton2 ToSkeleton2(vtkPolyData* input)
{
  std::vector<Index> ids;
  const Polyline3 points = ToPolyline3(input, &ids);
  double size = 0.0;
  for (const Vec3& p : points)
  {
    size = std::max(size, p.head<2>().cwiseAbs().maxCoeff());
  }
  Polyline2 p2;
  p2.reserve(points.size());
  for (const Vec3& p : points)
  {
    if (!(std::abs(p.z()) <= 1e-9 * std::max(1.0, size)))
    {
      throw Error("the skeleton is not planar (z != 0): run vtkTubeMapSkeletonProjection first");
    }
    p2.emplace_back(p.x(), p.y());
  }
  return WithSkeletonArrays<Skeleton2>(input, ids, p2);
}

Skeleton3 SourceSkeleton3(vtkPolyData* projected)
{
  std::vector<Index> ids;
  ToPolyline3(projected, &ids);
  vtkDataArray* a = projected->GetPointData()->GetArray(ArrayNames::Position3D);
  if (!a || a->GetNumberOfComponents() != 3)
  {
    throw Error("the projected skeleton has no 3-component 'Position3D' point array: lengthening "
                "needs the output of vtkTubeMapSkeletonProjection");
  }
  Polyline3 points;
  points.reserve(ids.size());
  for (Index id : ids)
  {
    double p[3];
    a->GetTuple(id, p);
    points.emplace_back(p[0], p[1], p[2]);
  }
  return WithSkeletonArrays<Skeleton3>(projected, ids, points);
}

namespace
{
template <typename S>
vtkSmartPointer<vtkPolyData> FromSkeletonImpl(const S& s)
{
  auto out = FromPolyline(s.Points);
  vtkPointData* pd = out->GetPointData();
  AddScalarArray(pd, ArrayNames::ArcLength, s.ArcLength);
  AddScalarArray(pd, ArrayNames::OriginalIndex, s.OriginalIndex);
  if (!s.Radius.empty())
  {
    AddScalarArray(pd, ArrayNames::Radius, s.Radius);
    pd->SetActiveScalars(ArrayNames::Radius);
  }
  return out;
}
}

vtkSmartPointer<vtkPolyData> FromSkeleton(const Skeleton3& skeleton)
{
  return FromSkeletonImpl(skeleton);
}

vtkSmartPointer<vtkPolyData> FromSkeleton(const Skeleton2& skeleton)
{
  return FromSkeletonImpl(skeleton);
}

void AddViewPlane(vtkFieldData* fd, const ViewPlane& plane)
{
  const std::pair<const char*, Vec3> vectors[] = { { ArrayNames::ViewRight, plane.Right },
    { ArrayNames::ViewUp, plane.Up }, { ArrayNames::ViewNormal, plane.Normal } };
  for (const auto& v : vectors)
  {
    AddFigureVector(fd, v.first, v.second);
  }
}

bool GetViewPlane(vtkFieldData* fd, ViewPlane& plane)
{
  if (!fd)
  {
    return false;
  }
  vtkDataArray* r = fd->GetArray(ArrayNames::ViewRight);
  vtkDataArray* u = fd->GetArray(ArrayNames::ViewUp);
  if (!r || !u || r->GetNumberOfComponents() != 3 || u->GetNumberOfComponents() != 3 ||
    r->GetNumberOfTuples() < 1 || u->GetNumberOfTuples() < 1)
  {
    return false;
  }
  double a[3], b[3];
  r->GetTuple(0, a);
  u->GetTuple(0, b);
  plane.Right = Vec3(a[0], a[1], a[2]);
  plane.Up = Vec3(b[0], b[1], b[2]);
  plane.Normal = plane.Right.cross(plane.Up);
  return true;
}

void PassFieldData(vtkPolyData* input, vtkPolyData* output)
{
  if (input && input->GetFieldData())
  {
    output->GetFieldData()->PassData(input->GetFieldData());
  }
}


void SetLayoutView(const ViewProperties& view, vtkDataObject* planeSource, const char* portName,
  SkeletonLayoutOptions& options)
{
  switch (view.Mode)
  {
    case 1: // RightUp
      options.View = ViewMode::RightUp;
      options.Right = Vec3(view.Right);
      options.Up = Vec3(view.Up);
      break;
    case 2: // Direction
      options.View = ViewMode::Direction;
      options.ViewDirection = Vec3(view.Direction);
      options.UpHint = Vec3(view.UpHint);
      break;
    case 3: // Automatic
      options.View = ViewMode::Automatic;
      options.Auto.UpHint = Vec3(view.UpHint);
      break;
    case 4: // FromInput
    {
      ViewPlane plane;
      if (!planeSource || !GetViewPlane(planeSource->GetFieldData(), plane))
      {
        throw Error(std::string("ViewMode is FromInput but ") + portName +
          " has no ViewRight/ViewUp field data (connect the volume from "
          "vtkTubeMapDICOMSeriesReader or vtkTubeMapVolumeReader)");
      }
      options.View = ViewMode::RightUp;
      options.Right = plane.Right;
      options.Up = plane.Up;
      break;
    }
    default:
      options.View = ViewMode::Supine;
  }
}

ViewPlane FixedViewPlane(const SkeletonLayoutOptions& options)
{
  switch (options.View)
  {
    case ViewMode::RightUp:
      return MakeViewPlane(options.Right, options.Up);
    case ViewMode::Direction:
      return ViewPlaneFromDirection(options.ViewDirection, options.UpHint);
    case ViewMode::Supine:
      return SupineViewPlane();
    default:
      throw Error("the automatic view plane needs the skeleton");
  }
}
}
}
