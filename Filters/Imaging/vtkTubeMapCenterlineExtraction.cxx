// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapCenterlineExtraction.h"
#include "vtkTubeMapParallelGather.h"

#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapImagingBridge.h"
#include "vtkTubeMapPrintProperties.h"

#include "tubemapArrayNames.h"
#include "tubemapLumenCenterline.h"

#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStreamingDemandDrivenPipeline.h>

vtkTubeMapDefineAlgorithmMacro(vtkTubeMapCenterlineExtraction, UseGivenEndpoints, StartPoint,
  EndPoint, EndpointSearchRadius, PenaltyExponent, SmoothingSigma, PointSpacing);

vtkTubeMapCenterlineExtraction::vtkTubeMapCenterlineExtraction() = default;

int vtkTubeMapCenterlineExtraction::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkTubeMapCenterlineExtraction::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  tubemap::imagingbridge::RequestWholeExtent(inputVector[0]);
  return 1;
}

int vtkTubeMapCenterlineExtraction::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  namespace ib = tubemap::imagingbridge;
  using tubemap::vtkbridge::AddFigure;
  using tubemap::vtkbridge::AddFigureVector;
  namespace names = tubemap::ArrayNames;
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  // The method is global: under ParaView's MPI server rank 0 computes on the gathered pieces
  // and the other ranks return empty outputs (vtkTubeMapParallelGather.h).
  return tubemap::vtkbridge::RunGlobalRequest(
    this, inputVector, outputVector, { output }, [&](vtkInformationVector** inputs) {
    vtkImageData* input = vtkImageData::GetData(inputs[0]);
    if (!input)
    {
      throw tubemap::Error("no input mask");
    }
    const tubemap::ImagingGrid grid = ib::GridOf(input);
    const std::vector<std::uint8_t> mask = ib::BinaryMaskOf(input);
    tubemap::CenterlineOptions o;
    o.UseGivenEndpoints = this->UseGivenEndpoints;
    o.StartPoint = tubemap::Vec3(this->StartPoint[0], this->StartPoint[1], this->StartPoint[2]);
    o.EndPoint = tubemap::Vec3(this->EndPoint[0], this->EndPoint[1], this->EndPoint[2]);
    o.EndpointSearchRadius = this->EndpointSearchRadius;
    o.PenaltyExponent = this->PenaltyExponent;
    o.SmoothingSigma = this->SmoothingSigma;
    o.PointSpacing = this->PointSpacing;
    const tubemap::LumenCenterline c = tubemap::ExtractLumenCenterline(
      mask.data(), grid, o, tubemap::vtkbridge::MakeProgress(this));
    output->ShallowCopy(tubemap::vtkbridge::FromPolyline(c.Points));
    tubemap::vtkbridge::AddScalarArray(output->GetPointData(), names::Radius, c.Radius);
    tubemap::vtkbridge::AddScalarArray(output->GetPointData(), names::ArcLength, c.ArcLength);
    output->GetPointData()->SetActiveScalars(names::Radius);
    output->GetFieldData()->ShallowCopy(input->GetFieldData());
    vtkFieldData* fd = output->GetFieldData();
    AddFigure(fd, "CenterlineExtraction.Length", c.Length);
    AddFigureVector(fd, "CenterlineExtraction.StartVoxel", c.Start);
    AddFigureVector(fd, "CenterlineExtraction.EndVoxel", c.End);
    AddFigure(fd, "CenterlineExtraction.MaxDistance", c.MaxDistance);
    AddFigure(fd, "CenterlineExtraction.LumenVoxels", static_cast<double>(c.LumenVoxels));
    AddFigure(
      fd, "CenterlineExtraction.ComponentVoxels", static_cast<double>(c.ComponentVoxels));
    ib::AddFieldString(fd, "CenterlineExtraction.Summary", c.Summary());
    ib::AddFieldString(fd, "CenterlineExtraction.Timing", c.Timing);
  });
}
