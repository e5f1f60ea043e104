// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapReadingBridge.h"

#include "tubemapArrayNames.h"
#include "tubemapError.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkDataArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <limits>
#include <string>

namespace tubemap
{
namespace vtkbridge
{
reading::CameraPath ToCameraPath(vtkPolyData* p, bool antegrade, const char* what)
{
  namespace names = ArrayNames;
  reading::CameraPath path;
  path.Antegrade = antegrade;
  if (!p || p->GetNumberOfPoints() == 0)
  {
    return path; // no cameras: the coverage names it
  }
  auto array = [&](const char* name, int components, bool required) -> vtkDataArray* {
    vtkDataArray* a = p->GetPointData()->GetArray(name);
    if (!a && !required)
    {
      return nullptr;
    }
    if (!a || a->GetNumberOfComponents() != components || a->GetNumberOfTuples() != p->GetNumberOfPoints())
    {
      throw Error(std::string("the ") + what + " has no point array " + name + " of " +
        std::to_string(components) + " component" + (components > 1 ? "s" : "") +
        " per point (a vtkTubeMapFlyThroughPath output has one)");
    }
    return a;
  };
  vtkDataArray* dir = array(names::CameraDirection, 3, true);
  vtkDataArray* up = array(names::CameraUp, 3, true);
  vtkDataArray* fov = array(names::CameraFieldOfView, 1, true);
  vtkDataArray* arc = array(names::ArcLength, 1, false);
  for (vtkIdType i = 0; i < p->GetNumberOfPoints(); ++i)
  {
    reading::CameraFrame f;
    p->GetPoint(i, f.Position.data());
    dir->GetTuple(i, f.Direction.data());
    up->GetTuple(i, f.Up.data());
    f.FieldOfViewDegrees = fov->GetComponent(i, 0);
    f.ArcLength = arc ? arc->GetComponent(i, 0) : 0.0;
    path.Frames.push_back(f);
  }
  return path;
}

void AddCoverageArrays(vtkCellData* cells, const reading::CoverageResult& r)
{
  const vtkIdType n = static_cast<vtkIdType>(r.State.size());
  vtkNew<vtkUnsignedCharArray> state;
  state->SetName(ArrayNames::Visibility);
  state->SetNumberOfTuples(n);
  vtkNew<vtkIntArray> patch;
  patch->SetName(ArrayNames::UnseenPatchId);
  patch->SetNumberOfTuples(n);
  patch->FillValue(-1);
  for (vtkIdType f = 0; f < n; ++f)
  {
    state->SetValue(f, r.State[static_cast<size_t>(f)]);
  }
  for (size_t k = 0; k < r.Patches.size(); ++k)
  {
    for (Index f : r.Patches[k].Faces)
    {
      patch->SetValue(static_cast<vtkIdType>(f), static_cast<int>(k));
    }
  }
  cells->AddArray(state);
  cells->AddArray(patch);
}

void PatchesToPolyData(
  const reading::CoverageResult& r, const TriMesh& wall, vtkPoints* flat, vtkPolyData* out)
{
  namespace names = ArrayNames;
  const vtkIdType n = static_cast<vtkIdType>(r.Patches.size());
  auto make = [&](const char* name, int components) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->SetNumberOfComponents(components);
    a->SetNumberOfTuples(n);
    out->GetPointData()->AddArray(a);
    return a.GetPointer();
  };
  vtkDoubleArray* area = make(names::UnseenPatchArea, 1);
  vtkDoubleArray* face = make(names::UnseenPatchFace, 1);
  vtkDoubleArray* faces = make(names::UnseenPatchFaceCount, 1);
  vtkDoubleArray* mapXY = make(names::MapPosition, 3);
  vtkDoubleArray* camera = make(names::CameraPosition, 3);
  vtkDoubleArray* dir = make(names::CameraDirection, 3);
  vtkDoubleArray* up = make(names::CameraUp, 3);
  vtkDoubleArray* fov = make(names::CameraFieldOfView, 1);
  vtkDoubleArray* arc = make(names::ArcLength, 1);
  vtkDoubleArray* sight = make(names::UnseenPatchLineOfSight, 1);
  vtkDoubleArray* ante = make(names::UnseenPatchAntegrade, 1);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> verts;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (vtkIdType k = 0; k < n; ++k)
  {
    const reading::UnseenPatch& p = r.Patches[static_cast<size_t>(k)];
    points->InsertNextPoint(p.Position.data());
    verts->InsertNextCell(1, &k);
    area->SetValue(k, p.Area);
    face->SetValue(k, static_cast<double>(p.Face));
    faces->SetValue(k, static_cast<double>(p.Faces.size()));
    double xy[3] = { nan, nan, nan };
    if (flat && p.Face >= 0 && static_cast<size_t>(p.Face) < wall.Triangles.size())
    {
      xy[0] = xy[1] = xy[2] = 0.0;
      for (Index v : wall.Triangles[static_cast<size_t>(p.Face)])
      {
        double q[3];
        flat->GetPoint(static_cast<vtkIdType>(v), q);
        xy[0] += q[0] / 3.0;
        xy[1] += q[1] / 3.0;
      }
    }
    mapXY->SetTuple(k, xy);
    camera->SetTuple(k, p.Camera.Position.data());
    dir->SetTuple(k, p.Camera.Direction.data());
    up->SetTuple(k, p.Camera.Up.data());
    fov->SetValue(k, p.Camera.FieldOfViewDegrees);
    arc->SetValue(k, p.Camera.ArcLength);
    sight->SetValue(k, p.LineOfSight ? 1.0 : 0.0);
    ante->SetValue(k, p.CameraAntegrade ? 1.0 : 0.0);
  }
  out->SetPoints(points);
  out->SetVerts(verts);
}
}
}
