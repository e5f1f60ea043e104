// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapSkeletonLengthening.h"

#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapSkeletonBridge.h"

#include "tubemapArrayNames.h"
#include "tubemapLengthen.h"

#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkTubeMapSkeletonLengthening);

void vtkTubeMapSkeletonLengthening::Execute(vtkPolyData* input, vtkPolyData* output, vtkInformationVector**)
{
  using namespace tubemap::vtkbridge;
  const tubemap::Skeleton3 source = SourceSkeleton3(input);
  tubemap::LengthenReport report;
  const tubemap::Skeleton2 out = tubemap::Lengthen(source, ToSkeleton2(input), &report);
  output->ShallowCopy(FromSkeleton(out));
  AddVectorArray(output->GetPointData(), tubemap::ArrayNames::Position3D, source.Points);
  PassFieldData(input, output);
  AddFigure(output->GetFieldData(), "Lengthening.DegenerateSegments",
    static_cast<double>(report.DegenerateSegments));
}
