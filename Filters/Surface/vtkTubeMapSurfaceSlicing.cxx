// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapSurfaceSlicing.h"
#include "vtkTubeMapPrintProperties.h"

#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapSurfaceBridge.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkTubeMapDefineAlgorithmMacro(vtkTubeMapSurfaceSlicing, TargetFarthest);

void vtkTubeMapSurfaceSlicing::Execute(vtkInformationVector** inputs, vtkPolyData* const* outputs)
{
  using namespace tubemap;
  using namespace tubemap::vtkbridge;
  vtkPolyData* output = outputs[0];
  vtkPolyData* mesh = vtkPolyData::GetData(inputs[0]);
  vtkPolyData* centerline = vtkPolyData::GetData(inputs[1]);
  if (!centerline)
  {
    throw Error("no centerline on input port 1");
  }
  SlicingOptions options;
  options.Target = this->TargetFarthest ? SlicingOptions::TargetRule::FarthestFromSource
                                        : SlicingOptions::TargetRule::NearestToLastPoint;
  const SlicedSurface s =
    SliceSurface(ToTriMesh(mesh), ToPolyline3(centerline), options, MakeProgress(this));
  output->ShallowCopy(FromSlicedSurface(s));
}
