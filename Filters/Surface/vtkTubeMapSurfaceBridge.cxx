// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapSurfaceBridge.h"

#include "vtkTubeMapCoreBridge.h"

#include "tubemapArrayNames.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <string>

namespace tubemap
{
namespace vtkbridge
{
namespace
{
template <typename Container>
void AddIds(vtkFieldData* fd, const char* name, const Container& ids)
{
  AddIdArray(fd, name, std::vector<Index>(ids.begin(), ids.end()));
}

std::vector<Index> GetIds(vtkFieldData* fd, const char* name)
{
  std::vector<Index> ids;
  if (!GetIdArray(fd, name, ids))
  {
    throw Error(std::string("the input is not a sliced disk: field data '") + name +
      "' is missing (run vtkTubeMapSurfaceSlicing first)");
  }
  return ids;
}

template <typename T, typename ArrayT>
void AddPointInts(vtkPointData* pd, const char* name, const std::vector<T>& values)
{
  pd->AddArray(MakeArray<ArrayT>(name, values));
}

template <typename T>
std::vector<T> GetPointInts(vtkPointData* pd, const char* name, Index n)
{
  vtkDataArray* a = pd->GetArray(name);
  if (!a || a->GetNumberOfTuples() != n)
  {
    throw Error(std::string("the input is not a sliced disk: point array '") + name +
      "' is missing or has the wrong size");
  }
  std::vector<T> v(static_cast<size_t>(n));
  for (Index i = 0; i < n; ++i)
  {
    v[static_cast<size_t>(i)] = static_cast<T>(a->GetComponent(i, 0));
  }
  return v;
}
}

vtkSmartPointer<vtkPolyData> FromSlicedSurface(const SlicedSurface& s)
{
  auto out = FromTriMesh(s.Mesh);
  vtkPointData* pd = out->GetPointData();
  AddPointInts<vtkIdType, vtkIdTypeArray>(pd, ArrayNames::OriginalVertexId,
    std::vector<vtkIdType>(s.OriginalVertexId.begin(), s.OriginalVertexId.end()));
  AddPointInts<int, vtkIntArray>(pd, ArrayNames::SideLabel, s.SideLabel);
  AddPointInts<int, vtkIntArray>(pd, ArrayNames::CornerId, s.CornerId);
  vtkFieldData* fd = out->GetFieldData();
  AddIds(fd, BoundaryLoopName, s.BoundaryLoop);
  AddIds(fd, CutPathName, s.CutPath);
  AddIds(fd, CutPathDuplicateName, s.CutPathDuplicate);
  AddIds(fd, CornersName, s.Corners);
  AddIds(fd, RemovedFacesName, s.RemovedFaces);
  AddFigure(fd, "Slicing.ClosedMeshPoints", static_cast<double>(s.ClosedMeshPoints));
  AddFigure(fd, "Slicing.CutLength", s.CutLength);
  AddFigure(fd, "Slicing.EulerCharacteristic", static_cast<double>(s.EulerCharacteristic));
  AddFigure(fd, "Slicing.BoundaryLoops", static_cast<double>(s.BoundaryLoops));
  return out;
}

SlicedSurface ToSlicedSurface(vtkPolyData* disk)
{
  SlicedSurface s;
  s.Mesh = ToTriMesh(disk);
  const Index n = static_cast<Index>(s.Mesh.Points.size());
  vtkPointData* pd = disk->GetPointData();
  s.OriginalVertexId = GetPointInts<Index>(pd, ArrayNames::OriginalVertexId, n);
  s.SideLabel = GetPointInts<int>(pd, ArrayNames::SideLabel, n);
  s.CornerId = GetPointInts<int>(pd, ArrayNames::CornerId, n);
  vtkFieldData* fd = disk->GetFieldData();
  s.BoundaryLoop = GetIds(fd, BoundaryLoopName);
  s.CutPath = GetIds(fd, CutPathName);
  s.CutPathDuplicate = GetIds(fd, CutPathDuplicateName);
  const std::vector<Index> corners = GetIds(fd, CornersName);
  const std::vector<Index> removed = GetIds(fd, RemovedFacesName);
  if (corners.size() != 4 || removed.size() != 2)
  {
    throw Error("the sliced disk's Corners/RemovedFaces field data have the wrong size");
  }
  for (int i = 0; i < 4; ++i)
  {
    s.Corners[static_cast<size_t>(i)] = corners[static_cast<size_t>(i)];
  }
  s.RemovedFaces = { { removed[0], removed[1] } };
  auto figure = [fd](const char* name) {
    vtkDataArray* a = fd->GetArray(name);
    return a && a->GetNumberOfTuples() > 0 ? a->GetComponent(0, 0) : 0.0;
  };
  s.ClosedMeshPoints = static_cast<Index>(figure("Slicing.ClosedMeshPoints"));
  s.CutLength = figure("Slicing.CutLength");
  s.EulerCharacteristic = static_cast<Index>(figure("Slicing.EulerCharacteristic"));
  s.BoundaryLoops = static_cast<Index>(figure("Slicing.BoundaryLoops"));
  for (Index v : s.BoundaryLoop)
  {
    if (v < 0 || v >= n)
    {
      throw Error("the sliced disk's BoundaryLoop refers to a vertex that does not exist");
    }
  }
  return s;
}
vtkPolyData* RequirePolyData(
  vtkInformationVector** inputs, int port, const std::string& what, const std::string& hint)
{
  vtkPolyData* data = vtkPolyData::GetData(inputs[port]);
  if (!data)
  {
    throw Error("no " + what + " on input port " + std::to_string(port) +
      (hint.empty() ? "" : " (" + hint + ")"));
  }
  return data;
}

vtkPolyData* RequireCenterline3D(vtkInformationVector** inputs)
{
  return RequirePolyData(inputs, 1, "3D centerline", "port 1 of vtkTubeMapSkeletonLayout");
}

vtkFieldData* OwnFieldData(vtkPolyData* out, vtkPolyData* from)
{
  vtkNew<vtkFieldData> fd;
  fd->DeepCopy(from->GetFieldData());
  out->SetFieldData(fd);
  return out->GetFieldData();
}

void AddCorrespondence(vtkPolyData* disk, const SkeletalCorrespondence& c, Index centerlinePoints)
{
  AddScalarArray(disk->GetPointData(), SkeletonIndexName, c.VertexParameter);
  AddScalarArray(disk->GetPointData(), ArrayNames::SkeletonParameter, c.VertexArcLength);
  vtkFieldData* fd = disk->GetFieldData();
  AddFigure(fd, CorrespondenceCenterlinePointsName, static_cast<double>(centerlinePoints));
  AddFigure(fd, CorrespondencePickedName, static_cast<double>(c.PickedPathVertices));
  AddFigure(fd, CorrespondenceRejectedName, static_cast<double>(c.RejectedMatches));
  AddFigure(fd, CorrespondenceLengthName, c.SkeletonLength);
}

bool HasCorrespondence(vtkPolyData* disk)
{
  return disk && disk->GetPointData()->GetArray(SkeletonIndexName) &&
    disk->GetFieldData()->GetArray(CorrespondenceCenterlinePointsName);
}

SkeletalCorrespondence ToCorrespondence(
  vtkPolyData* disk, const SlicedSurface& sliced, Index centerlinePoints)
{
  const double given = GetFigure(disk->GetFieldData(), CorrespondenceCenterlinePointsName, -1.0);
  if (given != static_cast<double>(centerlinePoints))
  {
    throw Error("the disk's skeletal correspondence was computed on a centerline of " +
      std::to_string(static_cast<long long>(given)) + " points, but this one has " +
      std::to_string(centerlinePoints) + "; connect the same 3D centerline to both steps");
  }
  const Index n = static_cast<Index>(sliced.Mesh.Points.size());
  std::vector<double> t = GetScalarArray(disk->GetPointData(), SkeletonIndexName, n);
  std::vector<double> s = GetScalarArray(disk->GetPointData(), ArrayNames::SkeletonParameter, n);
  if (s.empty())
  {
    throw Error(std::string("the disk has a ") + SkeletonIndexName + " array but no " +
      ArrayNames::SkeletonParameter + " (not vtkTubeMapSkeletalCorrespondence's output)");
  }
  SkeletalCorrespondence c =
    SkeletalCorrespondenceFromVertexValues(sliced, std::move(t), std::move(s), centerlinePoints);
  c.PickedPathVertices =
    static_cast<Index>(GetFigure(disk->GetFieldData(), CorrespondencePickedName));
  c.RejectedMatches =
    static_cast<Index>(GetFigure(disk->GetFieldData(), CorrespondenceRejectedName));
  c.SkeletonLength = GetFigure(disk->GetFieldData(), CorrespondenceLengthName);
  return c;
}
}
}
