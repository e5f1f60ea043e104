// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapSkeletalCorrespondence.h"
#include "vtkTubeMapPrintProperties.h"

#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapSurfaceBridge.h"

#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkTubeMapDefineAlgorithmMacro(vtkTubeMapSkeletalCorrespondence, SmoothingIterations,
  SmoothingSegments);

void vtkTubeMapSkeletalCorrespondence::Execute(
  vtkInformationVector** inputs, vtkPolyData* const* outputs)
{
  using namespace tubemap;
  using namespace tubemap::vtkbridge;
  vtkPolyData* out = outputs[0];
  vtkPolyData* disk = vtkPolyData::GetData(inputs[0]);
  vtkPolyData* centerline = RequireCenterline3D(inputs);
  const SlicedSurface sliced = ToSlicedSurface(disk);
  const Polyline3 c3 = ToPolyline3(centerline);
  ReportProgress(MakeProgress(this), 0.1);
  CorrespondenceOptions co;
  co.SmoothingIterations = this->SmoothingIterations;
  co.SmoothingSkeletonSegments = this->SmoothingSegments;
  const SkeletalCorrespondence corr = ComputeSkeletalCorrespondence(sliced, c3, co);
  out->ShallowCopy(disk);
  vtkFieldData* fd = OwnFieldData(out, disk);
  AddCorrespondence(out, corr, static_cast<Index>(c3.size()));
}
