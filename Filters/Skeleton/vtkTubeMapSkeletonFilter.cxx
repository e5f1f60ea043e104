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
  // The method is global: under ParaView's MPI server rank 0 computes on the gathered pieces
  // and the other ranks return empty outputs (vtkTubeMapParallelGather.h).
  tubemap::vtkbridge::ParallelInputs parallel(this, inputVector, outputVector);
  if (!parallel.ComputesHere())
  {
    return 1;
  }
  inputVector = parallel.Inputs();
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  return tubemap::vtkbridge::RunRequest(this, { output }, [&]() {
    this->Execute(input, output, inputVector);
  });
}

void vtkTubeMapSkeletonFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
