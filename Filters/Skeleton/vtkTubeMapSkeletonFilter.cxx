// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapSkeletonFilter.h"
#include "vtkTubeMapParallelGather.h"

#include "vtkTubeMapCoreBridge.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkPolyData.h>

vtkTubeMapSkeletonFilter::vtkTubeMapSkeletonFilter() = default;

int vtkTubeMapSkeletonFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  // The method is global: under ParaView's MPI server rank 0 computes on the gathered pieces
  // and the other ranks return empty outputs (vtkTubeMapParallelGather.h).
  return tubemap::vtkbridge::RunGlobalRequest(
    this, inputVector, outputVector, { output }, [&](vtkInformationVector** inputs) {
    vtkPolyData* input = vtkPolyData::GetData(inputs[0]);
    this->Execute(input, output, inputs);
  });
}

void vtkTubeMapSkeletonFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
