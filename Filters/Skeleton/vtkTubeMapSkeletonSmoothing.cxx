// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapSkeletonSmoothing.h"

#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapSkeletonBridge.h"
#include "vtkTubeMapPrintProperties.h"

#include "tubemapSmooth.h"

#include <vtkFieldData.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkTubeMapDefineAlgorithmMacro(vtkTubeMapSkeletonSmoothing, Iterations, Factor, Method);

void vtkTubeMapSkeletonSmoothing::Execute(vtkPolyData* input, vtkPolyData* output, vtkInformationVector**)
{
  using namespace tubemap::vtkbridge;
  tubemap::SmoothOptions options;
  options.Iterations = this->Iterations;
  options.Factor = this->Factor;
  options.Method =
    this->Method == Laplacian ? tubemap::SmoothMethod::Laplacian : tubemap::SmoothMethod::Taubin;
  tubemap::SmoothReport r;
  const tubemap::Skeleton2 out = tubemap::Smooth(ToSkeleton2(input), options, &r, MakeProgress(this));
  output->ShallowCopy(FromSkeleton(out));
  PassFieldData(input, output);
  vtkFieldData* fd = output->GetFieldData();
  AddFigure(fd, "Smoothing.MovesApplied", static_cast<double>(r.MovesApplied));
  AddFigure(fd, "Smoothing.MovesRejected", static_cast<double>(r.MovesRejected));
  AddFigure(fd, "Smoothing.LengthBefore", r.LengthBefore);
  AddFigure(fd, "Smoothing.LengthAfter", r.LengthAfter);
}
