// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapLongEdgeRefinement.h"
#include "vtkTubeMapPrintProperties.h"


#include "vtkTubeMapCoreBridge.h"

#include "tubemapLongEdgeRefinement.h"

#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkTubeMapDefineAlgorithmMacro(vtkTubeMapLongEdgeRefinement, MaxEdgeFactor);

void vtkTubeMapLongEdgeRefinement::Execute(
  vtkInformationVector** inputs, vtkPolyData* const* outputs)
{
  using namespace tubemap;
  using namespace tubemap::vtkbridge;
  vtkPolyData* out = outputs[0];
  vtkPolyData* mesh = vtkPolyData::GetData(inputs[0]);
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
