// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapParallelGather.h"

#include "vtkTubeMapCoreBridge.h"

#include <vtkAlgorithm.h>
#include <vtkDataObject.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkStreamingDemandDrivenPipeline.h>

#if VTK_MODULE_ENABLE_VTK_ParallelCore
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataSetAttributes.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkImageAppend.h>
#include <vtkImageData.h>
#include <vtkMultiProcessController.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <array>
#include <map>
#include <utility>
#endif

namespace tubemap
{
namespace vtkbridge
{
#if VTK_MODULE_ENABLE_VTK_ParallelCore
namespace
{
// The pieces without ghost cells (a ghost cell is some other piece's cell).
vtkSmartPointer<vtkPolyData> WithoutGhosts(vtkPolyData* piece)
{
  vtkSmartPointer<vtkPolyData> p = vtkSmartPointer<vtkPolyData>::New();
  if (piece->HasAnyGhostCells())
  {
    p->DeepCopy(piece);
    p->RemoveGhostCells();
  }
  else
  {
    p->ShallowCopy(piece);
  }
  return p;
}

// Merges polydata pieces into one: points shared by pieces (each piece holds its own copy of
// the points on its boundary) become one point. With point GlobalIds on every piece, points are
// matched by id and ordered by it, and cells (with cell GlobalIds) ordered by theirs: that is the
// serial input's order when the ids were numbered there (ParaView's RedistributeDataSet numbers
// cells so; GenerateGlobalIds numbers both). Otherwise points are matched by their exact
// coordinates, in order of first appearance (piece 0's first), and cells keep the pieces' order.
vtkSmartPointer<vtkPolyData> MergePolyData(const std::vector<vtkSmartPointer<vtkPolyData>>& pieces)
{
  const int n = static_cast<int>(pieces.size());
  bool pointIds = true, cellIds = true;
  for (const auto& p : pieces)
  {
    pointIds = pointIds && p->GetPointData()->GetGlobalIds() != nullptr;
    cellIds = cellIds && p->GetCellData()->GetGlobalIds() != nullptr;
  }
  // Point key -> (piece, local id) of its first copy; the key order is the output order.
  std::vector<std::vector<vtkIdType>> newId(n);
  std::vector<std::pair<int, vtkIdType>> source;
  if (pointIds)
  {
    std::map<vtkIdType, std::pair<int, vtkIdType>> first;
    for (int k = 0; k < n; ++k)
    {
      vtkDataArray* g = pieces[k]->GetPointData()->GetGlobalIds();
      for (vtkIdType i = 0; i < pieces[k]->GetNumberOfPoints(); ++i)
      {
        first.emplace(static_cast<vtkIdType>(g->GetTuple1(i)), std::make_pair(k, i));
      }
    }
    std::map<vtkIdType, vtkIdType> rank;
    for (const auto& f : first)
    {
      rank.emplace(f.first, static_cast<vtkIdType>(source.size()));
      source.push_back(f.second);
    }
    for (int k = 0; k < n; ++k)
    {
      vtkDataArray* g = pieces[k]->GetPointData()->GetGlobalIds();
      newId[k].resize(static_cast<size_t>(pieces[k]->GetNumberOfPoints()));
      for (vtkIdType i = 0; i < pieces[k]->GetNumberOfPoints(); ++i)
      {
        newId[k][i] = rank[static_cast<vtkIdType>(g->GetTuple1(i))];
      }
    }
  }
  else
  {
    std::map<std::array<double, 3>, vtkIdType> seen;
    for (int k = 0; k < n; ++k)
    {
      newId[k].resize(static_cast<size_t>(pieces[k]->GetNumberOfPoints()));
      for (vtkIdType i = 0; i < pieces[k]->GetNumberOfPoints(); ++i)
      {
        std::array<double, 3> x;
        pieces[k]->GetPoint(i, x.data());
        auto it = seen.emplace(x, static_cast<vtkIdType>(source.size()));
        if (it.second)
        {
          source.emplace_back(k, i);
        }
        newId[k][i] = it.first->second;
      }
    }
  }

  vtkSmartPointer<vtkPolyData> out = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataType(pieces[0]->GetPoints()->GetDataType());
  points->SetNumberOfPoints(static_cast<vtkIdType>(source.size()));
  vtkDataSetAttributes::FieldList pointFields(n), cellFields(n);
  for (int k = 0; k < n; ++k)
  {
    if (k == 0)
    {
      pointFields.InitializeFieldList(pieces[k]->GetPointData());
      cellFields.InitializeFieldList(pieces[k]->GetCellData());
    }
    else
    {
      pointFields.IntersectFieldList(pieces[k]->GetPointData());
      cellFields.IntersectFieldList(pieces[k]->GetCellData());
    }
  }
  vtkPointData* opd = out->GetPointData();
  opd->CopyAllocate(pointFields, static_cast<vtkIdType>(source.size()));
  for (size_t j = 0; j < source.size(); ++j)
  {
    const int k = source[j].first;
    const vtkIdType i = source[j].second;
    points->SetPoint(static_cast<vtkIdType>(j), pieces[k]->GetPoint(i));
    opd->CopyData(pointFields, pieces[k]->GetPointData(), k, i, static_cast<vtkIdType>(j));
  }
  out->SetPoints(points);

  // Cells, kind by kind in vtkPolyData's cell id order (verts, lines, polys, strips).
  struct CellRef
  {
    vtkIdType Key;
    int Piece;
    vtkIdType Cell;
  };
  vtkCellData* ocd = out->GetCellData();
  vtkIdType total = 0;
  for (const auto& p : pieces)
  {
    total += p->GetNumberOfCells();
  }
  ocd->CopyAllocate(cellFields, total);
  vtkIdType outCell = 0;
  vtkNew<vtkIdList> ids;
  for (int kind = 0; kind < 4; ++kind)
  {
    std::vector<CellRef> refs;
    vtkIdType order = 0;
    for (int k = 0; k < n; ++k)
    {
      vtkPolyData* p = pieces[k];
      vtkCellArray* arrays[4] = { p->GetVerts(), p->GetLines(), p->GetPolys(), p->GetStrips() };
      vtkIdType offset = 0;
      for (int t = 0; t < kind; ++t)
      {
        offset += arrays[t] ? arrays[t]->GetNumberOfCells() : 0;
      }
      const vtkIdType count = arrays[kind] ? arrays[kind]->GetNumberOfCells() : 0;
      vtkDataArray* g = cellIds ? p->GetCellData()->GetGlobalIds() : nullptr;
      for (vtkIdType c = 0; c < count; ++c)
      {
        refs.push_back({ g ? static_cast<vtkIdType>(g->GetTuple1(offset + c)) : order, k, offset + c });
        ++order;
      }
    }
    if (refs.empty())
    {
      continue;
    }
    std::stable_sort(refs.begin(), refs.end(),
      [](const CellRef& a, const CellRef& b) { return a.Key < b.Key; });
    vtkNew<vtkCellArray> cells;
    for (size_t r = 0; r < refs.size(); ++r)
    {
      if (cellIds && r > 0 && refs[r].Key == refs[r - 1].Key)
      {
        continue; // the same cell held by two pieces
      }
      const CellRef& ref = refs[r];
      pieces[ref.Piece]->GetCellPoints(ref.Cell, ids);
      cells->InsertNextCell(ids->GetNumberOfIds());
      for (vtkIdType q = 0; q < ids->GetNumberOfIds(); ++q)
      {
        cells->InsertCellPoint(newId[ref.Piece][ids->GetId(q)]);
      }
      ocd->CopyData(cellFields, pieces[ref.Piece]->GetCellData(), ref.Piece, ref.Cell, outCell++);
    }
    switch (kind)
    {
      case 0:
        out->SetVerts(cells);
        break;
      case 1:
        out->SetLines(cells);
        break;
      case 2:
        out->SetPolys(cells);
        break;
      default:
        out->SetStrips(cells);
        break;
    }
  }
  ocd->Squeeze();
  out->GetFieldData()->ShallowCopy(pieces[0]->GetFieldData());
  return out;
}

vtkSmartPointer<vtkDataObject> MergePieces(
  std::vector<vtkSmartPointer<vtkDataObject>>& received, vtkDataObject* local)
{
  std::vector<vtkSmartPointer<vtkPolyData>> polys;
  std::vector<vtkImageData*> images;
  for (auto& d : received)
  {
    if (auto* p = vtkPolyData::SafeDownCast(d))
    {
      if (p->GetNumberOfPoints() > 0)
      {
        polys.push_back(WithoutGhosts(p));
      }
    }
    else if (auto* im = vtkImageData::SafeDownCast(d))
    {
      if (im->GetNumberOfPoints() > 0)
      {
        images.push_back(im);
      }
    }
  }
  if (vtkPolyData::SafeDownCast(local))
  {
    if (polys.empty())
    {
      return local;
    }
    // One rank holds the whole mesh (a reader that does not split its data): passed on as it is.
    return polys.size() == 1 ? vtkSmartPointer<vtkDataObject>(polys[0])
                             : vtkSmartPointer<vtkDataObject>(MergePolyData(polys));
  }
  if (vtkImageData::SafeDownCast(local))
  {
    if (images.empty())
    {
      return local;
    }
    if (images.size() == 1)
    {
      return images[0];
    }
    vtkNew<vtkImageAppend> append;
    append->PreserveExtentsOn();
    for (vtkImageData* im : images)
    {
      append->AddInputData(im);
    }
    append->Update();
    return append->GetOutputDataObject(0);
  }
  // Any other kind of data (a camera as a table, say): rank 0's own.
  return local;
}

// Whether rank 0's piece of an image input is already the whole image (image inputs whose filter
// asks for the whole extent): then nothing needs to travel.
bool WholeImageOnRankZero(vtkMultiProcessController* c, vtkInformation* info, vtkDataObject* d)
{
  int whole = 0;
  auto* im = vtkImageData::SafeDownCast(d);
  if (c->GetLocalProcessId() == 0 && im && im->GetNumberOfPoints() > 0 &&
    info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    int w[6];
    info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), w);
    const int* e = im->GetExtent();
    whole = std::equal(w, w + 6, e) ? 1 : 0;
  }
  c->Broadcast(&whole, 1, 0);
  return whole != 0;
}
}
#endif

bool ParallelInputs::Applies(vtkInformationVector* outputVector)
{
#if VTK_MODULE_ENABLE_VTK_ParallelCore
  vtkMultiProcessController* c = vtkMultiProcessController::GetGlobalController();
  int pieces = 1;
  if (outputVector && outputVector->GetNumberOfInformationObjects() > 0)
  {
    vtkInformation* o = outputVector->GetInformationObject(0);
    if (o->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()))
    {
      pieces = o->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES());
    }
  }
  return c && c->GetNumberOfProcesses() > 1 && pieces > 1;
#else
  (void)outputVector;
  return false;
#endif
}

ParallelInputs::ParallelInputs(
  vtkAlgorithm* algorithm, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // A request starts unaborted (RunRequest says why); here too for the filters that construct
  // ParallelInputs without RunRequest (the map renderers).
  algorithm->SetAbortExecute(0);
  const int ports = algorithm->GetNumberOfInputPorts();
  this->Pointers.assign(inputVector, inputVector + ports);
#if VTK_MODULE_ENABLE_VTK_ParallelCore
  if (!ParallelInputs::Applies(outputVector))
  {
    return;
  }
  vtkMultiProcessController* c = vtkMultiProcessController::GetGlobalController();
  this->DidGather = true;
  this->Outputs = outputVector;
  const int rank = c->GetLocalProcessId();
  for (int port = 0; port < ports; ++port)
  {
    vtkInformationVector* in = inputVector[port];
    vtkSmartPointer<vtkInformationVector> gathered = vtkSmartPointer<vtkInformationVector>::New();
    for (int i = 0; i < in->GetNumberOfInformationObjects(); ++i)
    {
      vtkInformation* info = in->GetInformationObject(i);
      vtkDataObject* local = info->Get(vtkDataObject::DATA_OBJECT());
      vtkSmartPointer<vtkDataObject> merged = local;
      if (!WholeImageOnRankZero(c, info, local))
      {
        vtkSmartPointer<vtkDataObject> send = local;
        if (!send)
        {
          send = vtkSmartPointer<vtkPolyData>::New();
        }
        std::vector<vtkSmartPointer<vtkDataObject>> received;
        c->Gather(send, received, 0);
        if (rank == 0)
        {
          merged = MergePieces(received, local);
        }
      }
      vtkNew<vtkInformation> copy;
      copy->Copy(info);
      copy->Set(vtkDataObject::DATA_OBJECT(), merged);
      gathered->Append(copy);
    }
    this->Vectors.push_back(gathered);
    this->Pointers[port] = gathered;
  }
  if (rank != 0)
  {
    // The result lives on rank 0; the others deliver empty outputs, quietly.
    this->Computes = false;
    for (int i = 0; i < outputVector->GetNumberOfInformationObjects(); ++i)
    {
      if (vtkDataObject* d = outputVector->GetInformationObject(i)->Get(vtkDataObject::DATA_OBJECT()))
      {
        d->Initialize();
      }
    }
  }
#else
  (void)outputVector;
#endif
}

ParallelInputs::~ParallelInputs()
{
#if VTK_MODULE_ENABLE_VTK_ParallelCore
  if (!this->DidGather)
  {
    return;
  }
  vtkMultiProcessController* c = vtkMultiProcessController::GetGlobalController();
  const int rank = c->GetLocalProcessId();
  // Output ports hold the same kinds of data on every rank, so every rank takes part in the same
  // broadcasts.
  for (int port = 0; port < this->Outputs->GetNumberOfInformationObjects(); ++port)
  {
    vtkInformation* info = this->Outputs->GetInformationObject(port);
    vtkImageData* out = vtkImageData::SafeDownCast(info->Get(vtkDataObject::DATA_OBJECT()));
    if (!out)
    {
      continue;
    }
    vtkNew<vtkImageData> whole;
    if (rank == 0)
    {
      whole->ShallowCopy(out);
    }
    c->Broadcast(whole, 0);
    if (rank != 0)
    {
      out->ShallowCopy(whole);
    }
    if (out->GetNumberOfPoints() > 0 && info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()))
    {
      out->Crop(info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()));
    }
  }
#endif
}

int RunGlobalRequest(vtkAlgorithm* algorithm, vtkInformationVector** inputVector,
  vtkInformationVector* outputVector, const std::vector<vtkDataObject*>& outputs,
  const std::function<void(vtkInformationVector** inputs)>& body, bool finalProgress,
  const char* prefix)
{
  ParallelInputs parallel(algorithm, inputVector, outputVector);
  if (!parallel.ComputesHere())
  {
    return 1;
  }
  vtkInformationVector** inputs = parallel.Inputs();
  return RunRequest(algorithm, outputs, [&]() { body(inputs); }, finalProgress, prefix);
}
}
}
