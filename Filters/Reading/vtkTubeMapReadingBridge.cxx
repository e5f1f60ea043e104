// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapReadingBridge.h"

#include "tubemapArrayNames.h"
#include "tubemapError.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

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
}
}
