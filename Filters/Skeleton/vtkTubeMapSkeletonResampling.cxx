// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapSkeletonResampling.h"
#include "vtkTubeMapPrintProperties.h"

#include "vtkTubeMapSkeletonBridge.h"

#include "tubemapResample.h"

#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkTubeMapDefineAlgorithmMacro(vtkTubeMapSkeletonResampling, Spacing);

void vtkTubeMapSkeletonResampling::Execute(vtkPolyData* input, vtkPolyData* output, vtkInformationVector**)
{
  using namespace tubemap::vtkbridge;
  const tubemap::Skeleton3 out = tubemap::Resample(ToSkeleton3(input), this->Spacing);
  output->ShallowCopy(FromSkeleton(out));
  PassFieldData(input, output);
}
