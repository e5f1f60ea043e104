// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapColonSegments.h"
#include "vtkTubeMapParallelGather.h"

#include "vtkTubeMapCoreBridge.h"
#include "vtkTubeMapImagingBridge.h"
#include "vtkTubeMapPrintProperties.h"

#include "tubemapArrayNames.h"
#include "tubemapColonSegments.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>

#include <algorithm>
#include <cctype>
#include <cmath>

vtkTubeMapDefineAlgorithmMacro(vtkTubeMapColonSegments, LabelValue, AirThreshold, LabelMargin,
  MinSegmentVolume, MaxArcJump, MinGap, MinLabelPieceVolume);

vtkTubeMapColonSegments::vtkTubeMapColonSegments()
{
  this->SetNumberOfInputPorts(2);
  const tubemap::ColonSegmentsOptions o;
  this->AirThreshold = o.AirThreshold;
  this->LabelMargin = o.LabelMargin;
  this->MinSegmentVolume = o.MinSegmentVolume;
  this->MaxArcJump = o.MaxArcJump;
  this->MinGap = o.MinGap;
  this->MinLabelPieceVolume = o.MinLabelPieceVolume;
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

namespace
{
vtkSmartPointer<vtkDoubleArray> Values(const char* name, int components)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  return a;
}
}

int vtkTubeMapColonSegments::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  namespace ib = tubemap::imagingbridge;
  namespace names = tubemap::ArrayNames;
  using tubemap::vtkbridge::AddFigure;
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  return tubemap::vtkbridge::RunGlobalRequest(
    this, inputVector, outputVector, { output }, [&](vtkInformationVector** inputs) {
    vtkImageData* ct = vtkImageData::GetData(inputs[0]);
    vtkImageData* labelImage = vtkImageData::GetData(inputs[1]);
    tubemap::vtkbridge::EnsureThreadedBackend();
    if (!ct)
    {
      throw tubemap::Error("no input CT");
    }
    if (!labelImage)
    {
      throw tubemap::Error("no colon label (input port 1)");
    }
    ib::RequireCTModality(ct, "the colon segments");
    const tubemap::ImagingGrid grid = ib::GridOf(ct);
    vtkDataArray* hu = ib::ScalarsOf(ct, "input CT");
    const std::vector<std::uint8_t> colon =
      ib::LabelMaskOn(labelImage, this->LabelValue, grid, "colon label");
    tubemap::ColonSegmentsOptions o;
    o.AirThreshold = this->AirThreshold;
    o.LabelMargin = this->LabelMargin;
    o.MinSegmentVolume = this->MinSegmentVolume;
    o.MaxArcJump = this->MaxArcJump;
    o.MinGap = this->MinGap;
    o.MinLabelPieceVolume = this->MinLabelPieceVolume;
    tubemap::ColonSegments r;
    const tubemap::ProgressCallback progress = tubemap::vtkbridge::MakeProgress(this);
    ib::WithHounsfieldValues(hu, [&](const auto* values) {
      r = tubemap::FindColonSegments(values, colon.data(), grid, o, progress);
    });

    output->ShallowCopy(tubemap::vtkbridge::FromPolyline(r.Centerline.Points));
    tubemap::vtkbridge::AddScalarArray(output->GetPointData(), names::Radius, r.Centerline.Radius);
    tubemap::vtkbridge::AddScalarArray(output->GetPointData(), names::ArcLength, r.Centerline.ArcLength);
    vtkNew<vtkIntArray> id;
    id->SetName(names::ColonSegmentId);
    id->SetNumberOfTuples(static_cast<vtkIdType>(r.Centerline.Points.size()));
    for (std::size_t i = 0; i < r.Centerline.Points.size(); ++i)
    {
      int which = -1;
      for (std::size_t s = 0; s < r.Segments.size() && which < 0; ++s)
      {
        if (r.Centerline.ArcLength[i] >= r.Segments[s].StartArc &&
          r.Centerline.ArcLength[i] <= r.Segments[s].EndArc)
        {
          which = static_cast<int>(s);
        }
      }
      id->SetValue(static_cast<vtkIdType>(i), which);
    }
    output->GetPointData()->AddArray(id);
    output->GetPointData()->SetActiveScalars(names::Radius);
    output->GetFieldData()->ShallowCopy(ct->GetFieldData());
    vtkFieldData* fd = output->GetFieldData();
    auto start = Values(names::ColonSegmentsStartArc, 1), end = Values(names::ColonSegmentsEndArc, 1),
         volume = Values(names::ColonSegmentsVolume, 1), seed = Values(names::ColonSegmentsSeedPoint, 3);
    for (const tubemap::ColonSegment& s : r.Segments)
    {
      start->InsertNextValue(s.StartArc);
      end->InsertNextValue(s.EndArc);
      volume->InsertNextValue(s.Volume);
      seed->InsertNextTuple3(s.SeedPoint.x(), s.SeedPoint.y(), s.SeedPoint.z());
    }
    auto gapStart = Values(names::ColonGapsStartArc, 1), gapEnd = Values(names::ColonGapsEndArc, 1);
    for (const tubemap::ColonGap& g : r.Gaps)
    {
      gapStart->InsertNextValue(g.StartArc);
      gapEnd->InsertNextValue(g.EndArc);
    }
    auto bridgeStart = Values(names::ColonBridgesStartArc, 1), bridgeEnd = Values(names::ColonBridgesEndArc, 1);
    for (const auto& b : r.Bridges)
    {
      bridgeStart->InsertNextValue(b.first);
      bridgeEnd->InsertNextValue(b.second);
    }
    for (vtkDoubleArray* a : { start.Get(), end.Get(), volume.Get(), seed.Get(), gapStart.Get(),
           gapEnd.Get(), bridgeStart.Get(), bridgeEnd.Get() })
    {
      fd->AddArray(a);
    }
    AddFigure(fd, names::ColonSegmentsColonLength, r.ColonLength());
    AddFigure(fd, names::ColonSegmentsAirLengthFraction, r.AirLengthFraction());
    AddFigure(fd, names::ColonSegmentsLongest, static_cast<double>(r.LongestSegment()));
    AddFigure(fd, names::ColonSegmentsSmallComponents, static_cast<double>(r.SmallComponents));
    AddFigure(fd, names::ColonSegmentsLabelVoxels, static_cast<double>(r.LabelVoxels));
    AddFigure(fd, names::ColonSegmentsLabelPieces, static_cast<double>(r.LabelPieces));
  });
}
