// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapGlobalFilter.h"
#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapParallelGather.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkPolyData.h>

#include <vector>

vtkTubeMapGlobalFilter::vtkTubeMapGlobalFilter(
  int numberOfInputPorts, int numberOfOutputPorts, bool finalProgress)
  : FinalProgress(finalProgress)
{
  this->SetNumberOfInputPorts(numberOfInputPorts);
  this->SetNumberOfOutputPorts(numberOfOutputPorts);
}

void vtkTubeMapGlobalFilter::SetOptionalInputPort(int port, const char* dataType)
{
  this->OptionalInputPorts.emplace_back(port, dataType);
}

int vtkTubeMapGlobalFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  for (const auto& p : this->OptionalInputPorts)
  {
    if (p.first == port)
    {
      return tubemap::vtkbridge::FillOptionalInputPort(info, p.second.c_str());
    }
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

int vtkTubeMapGlobalFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  std::vector<vtkPolyData*> outputs;
  for (int i = 0; i < this->GetNumberOfOutputPorts(); ++i)
  {
    outputs.push_back(vtkPolyData::GetData(outputVector, i));
  }
  return tubemap::vtkbridge::RunGlobalRequest(this, inputVector, outputVector,
    std::vector<vtkDataObject*>(outputs.begin(), outputs.end()),
    [&](vtkInformationVector** inputs) { this->Execute(inputs, outputs.data()); },
    this->FinalProgress);
}

void vtkTubeMapGlobalFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
