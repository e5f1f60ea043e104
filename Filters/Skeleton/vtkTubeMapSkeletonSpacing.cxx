// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapSkeletonSpacing.h"

#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapSkeletonBridge.h"
#include "vtkTubeMapPrintProperties.h"

#include "tubemapSpacing.h"

#include <vtkFieldData.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkTubeMapDefineAlgorithmMacro(vtkTubeMapSkeletonSpacing, RadiusScale, DefaultRadius, MaxPasses);

void vtkTubeMapSkeletonSpacing::Execute(vtkPolyData* input, vtkPolyData* output, vtkInformationVector**)
{
  using namespace tubemap::vtkbridge;
  tubemap::SpacingOptions options;
  options.RadiusScale = this->RadiusScale;
  options.DefaultRadius = this->DefaultRadius;
  options.MaxPasses = this->MaxPasses;
  tubemap::SpacingReport r;
  const tubemap::Skeleton2 out = tubemap::Space(ToSkeleton2(input), options, &r, MakeProgress(this));
  output->ShallowCopy(FromSkeleton(out));
  PassFieldData(input, output);
  vtkFieldData* fd = output->GetFieldData();
  AddFigure(fd, "Spacing.ViolationsBefore", static_cast<double>(r.ViolationsBefore));
  AddFigure(fd, "Spacing.ViolationsAfter", static_cast<double>(r.ViolationsAfter));
  AddFigure(fd, "Spacing.MinClearanceBefore", r.MinClearanceBefore);
  AddFigure(fd, "Spacing.MinClearanceAfter", r.MinClearanceAfter);
}
