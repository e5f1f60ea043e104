// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapSkeletonUntangling.h"

#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapSkeletonBridge.h"
#include "vtkTubeMapPrintProperties.h"

#include "tubemapUntangle.h"

#include <vtkFieldData.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkTubeMapDefineAlgorithmMacro(vtkTubeMapSkeletonUntangling, MaxIterations, Fallback);

void vtkTubeMapSkeletonUntangling::Execute(vtkPolyData* input, vtkPolyData* output, vtkInformationVector**)
{
  using namespace tubemap::vtkbridge;
  tubemap::UntangleOptions options;
  options.MaxIterations = this->MaxIterations;
  options.Fallback = this->Fallback;
  tubemap::UntangleReport r;
  const tubemap::Skeleton2 out =
    tubemap::Untangle(ToSkeleton2(input), options, &r, MakeProgress(this));
  output->ShallowCopy(FromSkeleton(out));
  PassFieldData(input, output);
  vtkFieldData* fd = output->GetFieldData();
  AddFigure(fd, "Untangling.InitialIntersections", static_cast<double>(r.InitialIntersections));
  AddFigure(fd, "Untangling.FinalIntersections", static_cast<double>(r.FinalIntersections));
  AddFigure(fd, "Untangling.Iterations", static_cast<double>(r.Iterations));
  AddFigure(fd, "Untangling.Abutments", static_cast<double>(r.Abutments));
  AddFigure(fd, "Untangling.Loops", static_cast<double>(r.Loops));
  AddFigure(fd, "Untangling.Crossings", static_cast<double>(r.Crossings));
  AddFigure(fd, "Untangling.FallbackCorrections", static_cast<double>(r.FallbackCorrections));
  AddFigure(fd, "Untangling.LengthBefore", r.LengthBefore);
  AddFigure(fd, "Untangling.LengthAfter", r.LengthAfter);
}
