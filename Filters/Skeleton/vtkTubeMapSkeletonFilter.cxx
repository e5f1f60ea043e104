// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapSkeletonFilter.h"

#include "vtkTubeMapCoreBridge.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkPolyData.h>

vtkTubeMapSkeletonFilter::vtkTubeMapSkeletonFilter() = default;

int vtkTubeMapSkeletonFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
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
