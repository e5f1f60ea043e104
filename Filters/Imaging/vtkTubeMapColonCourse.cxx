// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapColonCourse.h"
#include "vtkTubeMapParallelGather.h"

#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapImagingBridge.h"
#include "vtkTubeMapPrintProperties.h"

#include "tubemapColonCourse.h"

#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

// The properties that are tubemap options of the same name (vtkTubeMapPrintProperties.h).
#define vtkTubeMapColonCourseOptions(X) X(AirThreshold) X(MinSegmentVolume) X(MaxBridgeLength) \
  X(AirCost) X(SoftTissueHU) X(BoneThreshold) X(DirectionWeight) X(TipReach) X(MaxArcJump) \
  X(MinGap)

vtkTubeMapDefineAlgorithmMacro(vtkTubeMapColonCourse, AirThreshold, MinSegmentVolume,
  MaxBridgeLength, AirCost, SoftTissueHU, BoneThreshold, DirectionWeight, TipReach, MaxArcJump,
  MinGap);

vtkTubeMapColonCourse::vtkTubeMapColonCourse()
{
  const tubemap::ColonCourseOptions o;
  vtkTubeMapColonCourseOptions(vtkTubeMapOptionFromCore)
}

int vtkTubeMapColonCourse::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkTubeMapColonCourse::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  tubemap::imagingbridge::RequestWholeExtent(inputVector[0]);
  return 1;
}

int vtkTubeMapColonCourse::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  namespace ib = tubemap::imagingbridge;
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  return tubemap::vtkbridge::RunGlobalRequest(
    this, inputVector, outputVector, { output }, [&](vtkInformationVector** inputs) {
    tubemap::vtkbridge::EnsureThreadedBackend();
    const ib::CTInput in = ib::ReadCTInput(inputs[0], "the colon course");
    tubemap::ColonCourseOptions o;
    vtkTubeMapColonCourseOptions(vtkTubeMapOptionToCore)
    tubemap::ColonSegments r;
    const tubemap::ProgressCallback progress = tubemap::vtkbridge::MakeProgress(this);
    ib::WithHounsfieldValues(in.HU, [&](const auto* values) {
      r = tubemap::FindColonCourse(values, in.Grid, o, progress);
    });
    ib::WriteColonSegments(r, in.Image, output);
  });
}
