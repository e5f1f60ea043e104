// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapRicciFlowFilter.h"
#include "vtkTubeMapParallelGather.h"
#include "vtkTubeMapPrintProperties.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkPolyData.h>

vtkTubeMapRicciFlowFilter::vtkTubeMapRicciFlowFilter()
{
  this->SetNumberOfOutputPorts(2);
}

int vtkTubeMapRicciFlowFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* out = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* rect = vtkPolyData::GetData(outputVector, 1);
  // The method is global: under ParaView's MPI server rank 0 computes on the gathered pieces
  // and the other ranks return empty outputs (vtkTubeMapParallelGather.h).
  return tubemap::vtkbridge::RunGlobalRequest(this, inputVector, outputVector, { out, rect },
    [&](vtkInformationVector** inputs) { this->Flow(vtkPolyData::GetData(inputs[0]), out, rect); });
}

vtkTubeMapDefinePrintSelfMacro(vtkTubeMapRicciFlowFilter, Solver, Tolerance, MaxIterations);
