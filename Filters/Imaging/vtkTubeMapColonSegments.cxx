// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapColonSegments.h"
#include "vtkTubeMapParallelGather.h"

#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapImagingBridge.h"
#include "vtkTubeMapPrintProperties.h"

#include "tubemapColonSegments.h"

#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cctype>
#include <cmath>

// The properties that are tubemap options of the same name (vtkTubeMapPrintProperties.h).
#define vtkTubeMapColonSegmentsOptions(X) X(AirThreshold) X(LabelMargin) X(MinSegmentVolume) \
  X(MaxArcJump) X(MinGap) X(MinLabelPieceVolume)

vtkTubeMapDefineAlgorithmMacro(vtkTubeMapColonSegments, LabelValue, AirThreshold, LabelMargin,
  MinSegmentVolume, MaxArcJump, MinGap, MinLabelPieceVolume);

vtkTubeMapColonSegments::vtkTubeMapColonSegments()
{
  this->SetNumberOfInputPorts(2);
  const tubemap::ColonSegmentsOptions o;
  vtkTubeMapColonSegmentsOptions(vtkTubeMapOptionFromCore)
}

int vtkTubeMapColonSegments::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkTubeMapColonSegments::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  tubemap::imagingbridge::RequestWholeExtent(inputVector[0]);
  tubemap::imagingbridge::RequestWholeExtent(inputVector[1]);
  return 1;
}

int vtkTubeMapColonSegments::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  namespace ib = tubemap::imagingbridge;
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  return tubemap::vtkbridge::RunGlobalRequest(
    this, inputVector, outputVector, { output }, [&](vtkInformationVector** inputs) {
    vtkImageData* labelImage = vtkImageData::GetData(inputs[1]);
    tubemap::vtkbridge::EnsureThreadedBackend();
    const ib::CTInput in = ib::ReadCTInput(inputs[0], "the colon segments");
    if (!labelImage)
    {
      throw tubemap::Error("no colon label (input port 1)");
    }
    const tubemap::ImagingGrid& grid = in.Grid;
    const std::vector<std::uint8_t> colon =
      ib::LabelMaskOn(labelImage, this->LabelValue, grid, "colon label");
    tubemap::ColonSegmentsOptions o;
    vtkTubeMapColonSegmentsOptions(vtkTubeMapOptionToCore)
    tubemap::ColonSegments r;
    const tubemap::ProgressCallback progress = tubemap::vtkbridge::MakeProgress(this);
    ib::WithHounsfieldValues(in.HU, [&](const auto* values) {
      r = tubemap::FindColonSegments(values, colon.data(), grid, o, progress);
    });

    ib::WriteColonSegments(r, in.Image, output);
  });
}
