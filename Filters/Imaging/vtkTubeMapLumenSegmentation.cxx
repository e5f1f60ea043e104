// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapLumenSegmentation.h"
#include "vtkTubeMapParallelGather.h"

#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapImagingBridge.h"
#include "vtkTubeMapPrintProperties.h"

#include "tubemapArrayNames.h"
#include "tubemapHugePages.h"
#include "tubemapLumenMask.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMatrix3x3.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkSMPTools.h>
#include <vtkShortArray.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cctype>

// The properties that are tubemap options of the same name (vtkTubeMapPrintProperties.h).
#define vtkTubeMapLumenSegmentationOptions(X) X(AirThreshold) X(Connectivity) X(RemoveOutsideAir) \
  X(RemoveLungs) X(LungMeanHU) X(TaggedFluid) X(FluidThreshold) X(FluidBand) X(MinLumenVolume) \
  X(UseSeedPoint) X(SeedSearchRadius) X(GrowthThreshold) X(GrowthIterations) X(FillHoles)

vtkTubeMapDefineAlgorithmMacro(vtkTubeMapLumenSegmentation, AirThreshold, Connectivity,
  RemoveOutsideAir, RemoveLungs, LungMeanHU, TaggedFluid, FluidThreshold, FluidBand, MinLumenVolume,
  UseSeedPoint, SeedPoint, SeedSearchRadius, GrowthThreshold, GrowthIterations, FillHoles,
  RegionMargin);

vtkTubeMapLumenSegmentation::vtkTubeMapLumenSegmentation()
  : RegionMargin(tubemap::DefaultColonLabelMargin)
{
  this->SetNumberOfInputPorts(2);
}

int vtkTubeMapLumenSegmentation::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    return tubemap::vtkbridge::FillOptionalInputPort(info, "vtkImageData");
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkTubeMapLumenSegmentation::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkDataObject::SetPointDataActiveScalarInfo(
    outputVector->GetInformationObject(0), VTK_UNSIGNED_CHAR, 1);
  return 1;
}

int vtkTubeMapLumenSegmentation::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Components are global: always the whole volume.
  tubemap::imagingbridge::RequestWholeExtent(inputVector[0]);
  tubemap::imagingbridge::RequestWholeExtent(inputVector[1]);
  return 1;
}

int vtkTubeMapLumenSegmentation::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  namespace ib = tubemap::imagingbridge;
  using tubemap::vtkbridge::AddFigure;
  vtkImageData* output = vtkImageData::GetData(outputVector);
  // The method is global: under ParaView's MPI server rank 0 computes on the gathered pieces
  // and the other ranks return empty outputs (vtkTubeMapParallelGather.h); image outputs are
  // shared out to the ranks by extent once the request is done.
  return tubemap::vtkbridge::RunGlobalRequest(
    this, inputVector, outputVector, { output }, [&](vtkInformationVector** inputs) {
    vtkImageData* input = vtkImageData::GetData(inputs[0]);
    tubemap::vtkbridge::EnsureThreadedBackend();
    if (!input)
    {
      throw tubemap::Error("no input volume");
    }
    ib::RequireCTModality(input, "lumen segmentation");
    const tubemap::ImagingGrid grid = ib::GridOf(input);
    vtkDataArray* scalars = ib::ScalarsOf(input, "input volume");

    tubemap::LumenSegmentationOptions o;
    vtkTubeMapLumenSegmentationOptions(vtkTubeMapOptionToCore)
    o.SeedPoint = tubemap::Vec3(this->SeedPoint[0], this->SeedPoint[1], this->SeedPoint[2]);
    std::vector<std::uint8_t> region;
    if (vtkImageData* roi = vtkImageData::GetData(inputs[1]))
    {
      region = ib::LabelMaskOn(roi, this->RegionValue, grid, "region");
      o.Region = region.data();
      o.RegionMargin = this->RegionMargin;
    }
    tubemap::LumenSegmentationReport report;
    const tubemap::ProgressCallback progress = tubemap::vtkbridge::MakeProgress(this);
    std::vector<std::uint8_t> mask;
    ib::WithHounsfieldValues(scalars, [&](const auto* hu) {
      mask = tubemap::SegmentLumen(hu, grid, o, &report, progress);
    });

    output->SetExtent(input->GetExtent());
    output->SetOrigin(input->GetOrigin());
    output->SetSpacing(input->GetSpacing());
    output->SetDirectionMatrix(input->GetDirectionMatrix());
    vtkNew<vtkUnsignedCharArray> out;
    out->SetName(tubemap::ArrayNames::LumenMask);
    out->SetNumberOfTuples(static_cast<vtkIdType>(mask.size()));
    tubemap::AdviseHugePages(out->GetPointer(0), mask.size());
    std::copy(mask.begin(), mask.end(), out->GetPointer(0));
    output->GetPointData()->SetScalars(out);
    output->GetFieldData()->ShallowCopy(input->GetFieldData());
    vtkFieldData* fd = output->GetFieldData();
    ib::AddFieldString(fd, "LumenSegmentation.Summary", report.Summary());
    AddFigure(fd, "LumenSegmentation.LumenVoxels", static_cast<double>(report.LumenVoxels));
    AddFigure(fd, "LumenSegmentation.LumenVolume", report.LumenVolume);
    AddFigure(fd, "LumenSegmentation.AirVoxels", static_cast<double>(report.AirVoxels));
    AddFigure(
      fd, "LumenSegmentation.OutsideAirVoxels", static_cast<double>(report.OutsideAirVoxels));
    AddFigure(fd, "LumenSegmentation.LungVoxels", static_cast<double>(report.LungVoxels));
    AddFigure(
      fd, "LumenSegmentation.LungComponents", static_cast<double>(report.LungComponents));
    AddFigure(fd, "LumenSegmentation.FluidVoxels", static_cast<double>(report.FluidVoxels));
    AddFigure(
      fd, "LumenSegmentation.CandidateComponents", static_cast<double>(report.CandidateComponents));
    AddFigure(fd, "LumenSegmentation.KeptComponentVoxels",
      static_cast<double>(report.KeptComponentVoxels));
    AddFigure(fd, "LumenSegmentation.RunnerUpComponentVoxels",
      static_cast<double>(report.RunnerUpComponentVoxels));
    AddFigure(fd, "LumenSegmentation.GrownVoxels", static_cast<double>(report.GrownVoxels));
    AddFigure(fd, "LumenSegmentation.FilledVoxels", static_cast<double>(report.FilledVoxels));
  });
}
