// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapLongEdgeRefinement.h"

#include "vtkTubeMapParallelGather.h"

#include "vtkTubeMapCoreBridge.h"

#include "tubemapLongEdgeRefinement.h"

#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkTubeMapLongEdgeRefinement);

int vtkTubeMapLongEdgeRefinement::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // The method is global: under ParaView's MPI server rank 0 computes on the gathered pieces
  // and the other ranks return empty outputs (vtkTubeMapParallelGather.h).
  tubemap::vtkbridge::ParallelInputs parallel(this, inputVector, outputVector);
  if (!parallel.ComputesHere())
  {
    return 1;
  }
  inputVector = parallel.Inputs();
  using namespace tubemap;
  using namespace tubemap::vtkbridge;
  vtkPolyData* mesh = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* out = vtkPolyData::GetData(outputVector, 0);
  try
  {
    LongEdgeRefinement r;
    if (this->MaxEdgeFactor > 0.0)
    {
      LongEdgeRefinementOptions o;
      o.MaxEdgeFactor = this->MaxEdgeFactor;
      r = RefineLongEdges(ToTriMesh(mesh), o);
    }
    if (r.Changed)
    {
      out->ShallowCopy(FromTriMesh(r.Mesh));
    }
    else
    {
      out->ShallowCopy(mesh);
    }
    vtkNew<vtkFieldData> fd;
    fd->DeepCopy(mesh->GetFieldData());
    out->SetFieldData(fd);
    const std::pair<const char*, double> figures[] = {
      { "Refinement.EdgesSplit", static_cast<double>(r.EdgesSplit) },
      { "Refinement.LongEdgesBefore", static_cast<double>(r.LongEdgesBefore) },
      { "Refinement.MedianEdgeLength", r.MedianEdgeLength },
      { "Refinement.Threshold", r.Threshold },
      { "Refinement.LongestBefore", r.LongestBefore },
      { "Refinement.LongestAfter", r.LongestAfter },
      { "Refinement.Changed", r.Changed ? 1.0 : 0.0 },
    };
    for (const auto& f : figures)
    {
      AddFigure(out->GetFieldData(), f.first, f.second);
    }
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    out->Initialize();
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkTubeMapLongEdgeRefinement::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaxEdgeFactor: " << this->MaxEdgeFactor << "\n";
}
