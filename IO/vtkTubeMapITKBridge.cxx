// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapITKBridge.h"

#include <vtkAlgorithm.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMatrix3x3.h>
#include <vtkPointData.h>
#include <vtkStreamingDemandDrivenPipeline.h>

#include <algorithm>

namespace tubemap
{
namespace itkbridge
{
void ToVTK(HUImage* image, vtkImageData* output, const char* scalarName)
{
  const auto region = image->GetLargestPossibleRegion();
  const auto size = region.GetSize();
  output->SetDimensions(static_cast<int>(size[0]), static_cast<int>(size[1]),
    static_cast<int>(size[2]));
  output->SetSpacing(image->GetSpacing()[0], image->GetSpacing()[1], image->GetSpacing()[2]);
  output->SetOrigin(image->GetOrigin()[0], image->GetOrigin()[1], image->GetOrigin()[2]);
  vtkNew<vtkMatrix3x3> direction;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      direction->SetElement(r, c, image->GetDirection()[r][c]);
    }
  }
  output->SetDirectionMatrix(direction);
  const vtkIdType n = static_cast<vtkIdType>(size[0] * size[1] * size[2]);
  vtkNew<vtkFloatArray> scalars;
  scalars->SetName(scalarName);
  auto* container = image->GetPixelContainer();
  if (container && container->GetContainerManageMemory() && container->Size() == static_cast<size_t>(n))
  {
    // The buffer is handed over, not copied: a copy of a 582-slice CT was 320 MB more at the
    // peak and a large part of the reading time. ITK allocates it with new[] (its
    // ImportImageContainer); VTK now frees it with delete[].
    container->SetContainerManageMemory(false);
    scalars->SetArray(image->GetBufferPointer(), n, 0, vtkAbstractArray::VTK_DATA_ARRAY_USER_DEFINED);
    scalars->SetArrayFreeFunction([](void* p) { delete[] static_cast<HUImage::PixelType*>(p); });
  }
  else
  {
    scalars->SetNumberOfTuples(n);
    std::copy(image->GetBufferPointer(), image->GetBufferPointer() + n, scalars->GetPointer(0));
  }
  output->GetPointData()->SetScalars(scalars);
}
void SetImageInformation(vtkInformationVector* outputVector, vtkImageData* image)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), image->GetExtent(), 6);
  outInfo->Set(vtkDataObject::SPACING(), image->GetSpacing(), 3);
  outInfo->Set(vtkDataObject::ORIGIN(), image->GetOrigin(), 3);
  outInfo->Set(vtkDataObject::DIRECTION(), image->GetDirectionMatrix()->GetData(), 9);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 1);
}

int RequestCachedInformation(vtkAlgorithm* reader, vtkMTimeType& readTime, vtkImageData* cache,
  vtkInformationVector* outputVector, const std::function<bool()>& read)
{
  if (readTime < reader->GetMTime() || cache->GetNumberOfPoints() == 0)
  {
    if (!read())
    {
      return 0;
    }
    readTime = reader->GetMTime();
  }
  SetImageInformation(outputVector, cache);
  return 1;
}
}
}
