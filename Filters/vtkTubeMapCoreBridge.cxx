// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapCoreBridge.h"

#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
#include <vtkDataObject.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPointSet.h>
#include <vtkPolyData.h>
#include <vtkPolygon.h>
#include <vtkTriangleStrip.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace tubemap
{
namespace vtkbridge
{
Polyline3 ToPolyline3(vtkPolyData* input, std::vector<Index>* pointIds)
{
  if (!input || input->GetNumberOfPoints() == 0)
  {
    throw Error("the centerline input has no points");
  }
  vtkCellArray* lines = input->GetLines();
  if (!lines || lines->GetNumberOfCells() == 0)
  {
    throw Error("the centerline input has no line cell (expected one polyline)");
  }
  if (lines->GetNumberOfCells() > 1)
  {
    std::ostringstream msg;
    msg << "the centerline input has " << lines->GetNumberOfCells()
        << " polylines; exactly one is expected (append them into one first)";
    throw Error(msg.str());
  }
  vtkNew<vtkIdList> ids;
  lines->InitTraversal();
  lines->GetNextCell(ids);
  Polyline3 out;
  out.reserve(static_cast<size_t>(ids->GetNumberOfIds()));
  if (pointIds)
  {
    pointIds->clear();
  }
  for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
  {
    double p[3];
    input->GetPoint(ids->GetId(i), p);
    out.emplace_back(p[0], p[1], p[2]);
    if (pointIds)
    {
      pointIds->push_back(ids->GetId(i));
    }
  }
  return out;
}

namespace
{
template <typename PointVector>
vtkSmartPointer<vtkPolyData> PolylineFrom(const PointVector& pts)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(pts.size()));
  for (size_t i = 0; i < pts.size(); ++i)
  {
    double p[3] = { pts[i][0], pts[i][1], 0.0 };
    if constexpr (PointVector::value_type::RowsAtCompileTime == 3)
    {
      p[2] = pts[i][2];
    }
    points->SetPoint(static_cast<vtkIdType>(i), p);
  }
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(static_cast<vtkIdType>(pts.size()));
  for (size_t i = 0; i < pts.size(); ++i)
  {
    lines->InsertCellPoint(static_cast<vtkIdType>(i));
  }
  out->SetPoints(points);
  out->SetLines(lines);
  return out;
}
}

vtkSmartPointer<vtkPolyData> FromPolyline(const Polyline3& points)
{
  return PolylineFrom(points);
}

vtkSmartPointer<vtkPolyData> FromPolyline(const Polyline2& points)
{
  return PolylineFrom(points);
}

Polyline3 PointsOf(vtkPointSet* data)
{
  Polyline3 points(data ? static_cast<size_t>(data->GetNumberOfPoints()) : 0);
  for (size_t i = 0; i < points.size(); ++i)
  {
    data->GetPoint(static_cast<vtkIdType>(i), points[i].data());
  }
  return points;
}

TriMesh ToTriMesh(vtkPolyData* input, Index* triangulatedCells)
{
  TriMesh mesh;
  if (!input || input->GetNumberOfPoints() == 0)
  {
    throw Error("the surface input is empty (no points)");
  }
  mesh.Points = PointsOf(input);
  vtkCellArray* polys = input->GetPolys();
  vtkCellArray* strips = input->GetStrips();
  const vtkIdType polyCount = polys ? polys->GetNumberOfCells() : 0;
  const vtkIdType stripCount = strips ? strips->GetNumberOfCells() : 0;
  if (polyCount + stripCount == 0)
  {
    throw Error("the surface input has no polygons");
  }
  // Quad meshes, n-gon caps and strips are what other tools write: triangulate them (ear
  // cutting handles non-convex polygons) and count them, rather than send the user to
  // vtkTriangleFilter.
  Index triangulated = 0;
  mesh.Triangles.reserve(static_cast<size_t>(polyCount));
  vtkNew<vtkIdList> ids;
  vtkNew<vtkIdList> local;
  vtkNew<vtkPolygon> polygon;
  vtkIdType cell = 0;
  if (polyCount > 0)
  {
    polys->InitTraversal();
  }
  for (; polyCount > 0 && polys->GetNextCell(ids); ++cell)
  {
    const vtkIdType m = ids->GetNumberOfIds();
    if (m < 3)
    {
      std::ostringstream msg;
      msg << "the surface input's polygon " << cell << " has " << m << " points (at least 3 are needed)";
      throw Error(msg.str());
    }
    if (m == 3)
    {
      mesh.Triangles.push_back({ ids->GetId(0), ids->GetId(1), ids->GetId(2) });
      continue;
    }
    polygon->Initialize(static_cast<int>(m), ids->GetPointer(0), input->GetPoints());
    local->Reset();
    if (!polygon->NonDegenerateTriangulate(local) || local->GetNumberOfIds() == 0 ||
      local->GetNumberOfIds() % 3 != 0)
    {
      std::ostringstream msg;
      msg << "the surface input's polygon " << cell << " with " << m
          << " points cannot be triangulated (it is degenerate or self-intersecting)";
      throw Error(msg.str());
    }
    for (vtkIdType k = 0; k < local->GetNumberOfIds(); k += 3)
    {
      mesh.Triangles.push_back({ ids->GetId(local->GetId(k)), ids->GetId(local->GetId(k + 1)),
        ids->GetId(local->GetId(k + 2)) });
    }
    ++triangulated;
  }
  if (stripCount > 0)
  {
    vtkNew<vtkCellArray> fromStrips;
    for (strips->InitTraversal(); strips->GetNextCell(ids);)
    {
      if (ids->GetNumberOfIds() < 3)
      {
        throw Error("the surface input has a triangle strip with fewer than 3 points");
      }
      vtkTriangleStrip::DecomposeStrip(static_cast<int>(ids->GetNumberOfIds()), ids->GetPointer(0), fromStrips);
      ++triangulated;
    }
    vtkIdType m = 0;
    const vtkIdType* t = nullptr;
    for (fromStrips->InitTraversal(); fromStrips->GetNextCell(m, t);)
    {
      mesh.Triangles.push_back({ t[0], t[1], t[2] });
    }
  }
  if (triangulatedCells)
  {
    *triangulatedCells = triangulated;
  }
  return mesh;
}

vtkSmartPointer<vtkPolyData> FromTriMesh(const TriMesh& mesh)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.Points.size()));
  for (size_t i = 0; i < mesh.Points.size(); ++i)
  {
    points->SetPoint(static_cast<vtkIdType>(i), mesh.Points[i].data());
  }
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(static_cast<vtkIdType>(mesh.Triangles.size()),
    static_cast<vtkIdType>(mesh.Triangles.size() * 3));
  for (const Triangle& t : mesh.Triangles)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
  }
  out->SetPoints(points);
  out->SetPolys(polys);
  return out;
}

std::vector<double> GetScalarArray(vtkPointData* pd, const char* name, Index expectedTuples)
{
  std::vector<double> values;
  vtkDataArray* array = pd ? pd->GetArray(name) : nullptr;
  if (!array)
  {
    return values;
  }
  if (array->GetNumberOfComponents() != 1 || array->GetNumberOfTuples() != expectedTuples)
  {
    std::ostringstream msg;
    msg << "point array '" << name << "' has " << array->GetNumberOfTuples() << " tuples of "
        << array->GetNumberOfComponents() << " components; expected " << expectedTuples
        << " scalars";
    throw Error(msg.str());
  }
  values.resize(static_cast<size_t>(expectedTuples));
  for (Index i = 0; i < expectedTuples; ++i)
  {
    values[static_cast<size_t>(i)] = array->GetComponent(i, 0);
  }
  return values;
}

void AddIdArray(vtkFieldData* fd, const char* name, const std::vector<Index>& ids)
{
  fd->RemoveArray(name);
  fd->AddArray(MakeArray<vtkIdTypeArray>(name, ids));
}

bool GetIdArray(vtkFieldData* fd, const char* name, std::vector<Index>& ids)
{
  vtkDataArray* a = fd ? fd->GetArray(name) : nullptr;
  if (!a)
  {
    return false;
  }
  ids.resize(static_cast<size_t>(a->GetNumberOfTuples()));
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    ids[static_cast<size_t>(i)] = static_cast<Index>(a->GetComponent(i, 0));
  }
  return true;
}

void AddScalarArray(vtkPointData* pd, const char* name, const std::vector<double>& values)
{
  pd->RemoveArray(name);
  pd->AddArray(MakeArray<vtkDoubleArray>(name, values));
}

void AddVectorArray(vtkPointData* pd, const char* name, const Polyline3& values)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  for (size_t i = 0; i < values.size(); ++i)
  {
    array->SetTypedTuple(static_cast<vtkIdType>(i), values[i].data());
  }
  pd->RemoveArray(name);
  pd->AddArray(array);
}

void AddFigure(vtkFieldData* fd, const char* name, double value)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->RemoveArray(name);
  fd->AddArray(a);
}

void AddFigureVector(vtkFieldData* fd, const char* name, const Vec3& value)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->InsertNextTuple(value.data());
  fd->RemoveArray(name);
  fd->AddArray(a);
}

double GetFigure(vtkFieldData* fd, const char* name, double fallback)
{
  vtkDataArray* a = fd ? fd->GetArray(name) : nullptr;
  return a && a->GetNumberOfTuples() > 0 ? a->GetComponent(0, 0) : fallback;
}

int EnsureThreadedBackend()
{
  const char* asked = std::getenv("VTK_SMP_BACKEND_IN_USE");
  if (std::string(vtkSMPTools::GetBackend()) == "Sequential" &&
    !(asked && std::string(asked) == "Sequential"))
  {
    vtkSMPTools::SetBackend("STDThread");
  }
  return vtkSMPTools::GetEstimatedNumberOfThreads();
}

ProgressCallback MakeProgress(vtkAlgorithm* algorithm, double from, double to)
{
  return [algorithm, from, to](double fraction) -> bool {
    if (!algorithm)
    {
      return true;
    }
    algorithm->UpdateProgress(from + (to - from) * std::min(1.0, std::max(0.0, fraction)));
    return algorithm->GetAbortExecute() == 0;
  };
}
bool UpstreamAborted(vtkAlgorithm* algorithm)
{
  for (int port = 0; port < algorithm->GetNumberOfInputPorts(); ++port)
  {
    for (int c = 0; c < algorithm->GetNumberOfInputConnections(port); ++c)
    {
      vtkAlgorithm* upstream = algorithm->GetInputAlgorithm(port, c);
      if (upstream && upstream->GetAbortExecute())
      {
        return true;
      }
    }
  }
  return false;
}

int FillOptionalInputPort(vtkInformation* info, const char* dataType)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), dataType);
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

int RunRequest(vtkAlgorithm* algorithm, const std::vector<vtkDataObject*>& outputs,
  const std::function<void()>& body, bool finalProgress, const char* prefix)
{
  auto clear = [&outputs]() {
    for (vtkDataObject* o : outputs)
    {
      if (o)
      {
        o->Initialize();
      }
    }
  };
  // ParaView's VTK (9.2) leaves AbortExecute set after an aborted run, so the next run, even
  // after Modified(), would abort at its first progress: a request starts unaborted, as VTK's
  // executives used to make it.
  algorithm->SetAbortExecute(0);
  try
  {
    body();
  }
  catch (const Aborted&)
  {
    clear();
    return 1;
  }
  catch (const std::exception& e)
  {
    vtkErrorWithObjectMacro(algorithm, << prefix << e.what());
    clear();
    return 0;
  }
  if (finalProgress)
  {
    algorithm->UpdateProgress(1.0);
  }
  return 1;
}
}
}
