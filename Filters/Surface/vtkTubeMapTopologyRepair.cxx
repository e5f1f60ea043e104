// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapTopologyRepair.h"
#include "vtkTubeMapPrintProperties.h"

#include "vtkTubeMapCoreBridge.h"

#include "tubemapTopologyRepair.h"

#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkTubeMapDefineAlgorithmMacro(vtkTubeMapTopologyRepair, MaxHandles);

void vtkTubeMapTopologyRepair::Execute(vtkInformationVector** inputs, vtkPolyData* const* outputs)
{
  using namespace tubemap;
  using namespace tubemap::vtkbridge;
  vtkPolyData* output = outputs[0];
  vtkPolyData* input = vtkPolyData::GetData(inputs[0]);
  TopologyRepairOptions options;
  options.MaxHandles = this->MaxHandles;
  const TopologyRepair r = RepairTopology(ToTriMesh(input), options, MakeProgress(this));
  if (r.Changed)
  {
    output->ShallowCopy(FromTriMesh(r.Mesh));
    output->GetFieldData()->PassData(input->GetFieldData());
  }
  else
  {
    output->ShallowCopy(input); // never touch a genus-0 input
  }
  double loop = 0.0, area = 0.0;
  Index facesAdded = 0, verticesAdded = 0;
  for (const HandleRepair& h : r.Handles)
  {
    loop += h.LoopLength;
    area += h.AreaAffected;
    facesAdded += h.FacesAdded;
    verticesAdded += h.VerticesAdded;
  }
  vtkFieldData* fd = output->GetFieldData();
  AddFigure(fd, "Repair.GenusBefore", static_cast<double>(r.GenusBefore));
  AddFigure(fd, "Repair.GenusAfter", static_cast<double>(r.GenusAfter));
  AddFigure(fd, "Repair.Handles", static_cast<double>(r.Handles.size()));
  AddFigure(fd, "Repair.LoopLength", loop);
  AddFigure(fd, "Repair.FacesAdded", static_cast<double>(facesAdded));
  AddFigure(fd, "Repair.VerticesAdded", static_cast<double>(verticesAdded));
  AddFigure(fd, "Repair.AreaAffected", area);
  AddFigure(fd, "Repair.Changed", r.Changed ? 1.0 : 0.0);
}
