// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapImagingBridge.h"

#include "tubemapArrayNames.h"
#include "tubemapColonSegments.h"
#include "tubemapHugePages.h"
#include "vtkTubeMapCoreBridge.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkMatrix3x3.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <cctype>
#include <vtkSMPTools.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <sstream>

namespace tubemap
{
namespace imagingbridge
{
ImagingGrid GridOf(vtkImageData* image)
{
  if (!image || image->GetNumberOfPoints() == 0)
  {
    throw Error("input volume is empty (no voxels)");
  }
  ImagingGrid grid;
  int dims[3];
  image->GetDimensions(dims);
  double origin[3], spacing[3];
  // The origin of vtkImageData is the position of index (0, 0, 0); the extent may start
  // elsewhere, so take the position of the first voxel of the extent.
  int extent[6];
  image->GetExtent(extent);
  image->TransformIndexToPhysicalPoint(extent[0], extent[2], extent[4], origin);
  image->GetSpacing(spacing);
  for (int a = 0; a < 3; ++a)
  {
    grid.Dimensions[static_cast<size_t>(a)] = dims[a];
    grid.Origin[a] = origin[a];
    grid.Spacing[a] = spacing[a];
    for (int c = 0; c < 3; ++c)
    {
      grid.Direction(a, c) = image->GetDirectionMatrix()->GetElement(a, c);
    }
  }
  // A negative spacing flips an axis: fold it into the direction matrix.
  for (int a = 0; a < 3; ++a)
  {
    if (grid.Spacing[a] < 0.0)
    {
      grid.Spacing[a] = -grid.Spacing[a];
      grid.Direction.col(a) = -grid.Direction.col(a);
    }
  }
  grid.Validate();
  return grid;
}

vtkDataArray* ScalarsOf(vtkImageData* image, const char* what)
{
  vtkPointData* pd = image ? image->GetPointData() : nullptr;
  vtkDataArray* a = pd ? pd->GetScalars() : nullptr;
  if (!a && pd && pd->GetNumberOfArrays() == 1)
  {
    a = pd->GetArray(0);
  }
  if (!a)
  {
    throw Error(std::string(what) + " has no point scalars");
  }
  if (a->GetNumberOfComponents() != 1)
  {
    std::ostringstream msg;
    msg << what << " scalars '" << (a->GetName() ? a->GetName() : "") << "' have "
        << a->GetNumberOfComponents() << " components; one is expected";
    throw Error(msg.str());
  }
  if (a->GetNumberOfTuples() != image->GetNumberOfPoints())
  {
    std::ostringstream msg;
    msg << what << " has " << a->GetNumberOfTuples() << " scalars for "
        << image->GetNumberOfPoints() << " voxels";
    throw Error(msg.str());
  }
  return a;
}

std::vector<std::uint8_t> BinaryMaskOf(vtkImageData* image)
{
  GridOf(image);
  vtkDataArray* a = ScalarsOf(image, "mask");
  const vtkIdType n = a->GetNumberOfTuples();
  std::vector<std::uint8_t> mask = tubemap::LargeVector(static_cast<size_t>(n), std::uint8_t(0));
  // The first nonzero value is "foreground"; any other nonzero value means this is not a mask.
  double on = 0.0;
  auto* bytes = vtkUnsignedCharArray::SafeDownCast(a);
  if (bytes)
  {
    // The segmentation's output: searched on the bytes (the voxels before a colon's first one
    // are tens of millions of virtual GetComponent calls).
    const unsigned char* in = bytes->GetPointer(0);
    const unsigned char* first = std::find_if(in, in + n, [](unsigned char c) { return c != 0; });
    on = first != in + n ? static_cast<double>(*first) : 0.0;
  }
  else
  {
    for (vtkIdType v = 0; v < n; ++v)
    {
      const double x = a->GetComponent(v, 0);
      if (x != 0.0)
      {
        on = x;
        break;
      }
    }
  }
  std::atomic<bool> other{ false };
  std::atomic<bool> nan{ false };
  if (bytes)
  {
    const unsigned char* in = bytes->GetPointer(0);
    const unsigned char onByte = static_cast<unsigned char>(on);
    vtkSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
      bool bad = false;
      for (vtkIdType v = b; v < e; ++v)
      {
        mask[static_cast<size_t>(v)] = in[v] ? 1 : 0;
        bad = bad || (in[v] != 0 && in[v] != onByte);
      }
      if (bad)
      {
        other = true;
      }
    });
  }
  else
  {
    vtkSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
      bool bad = false, isNan = false;
      for (vtkIdType v = b; v < e; ++v)
      {
        const double x = a->GetComponent(v, 0);
        mask[static_cast<size_t>(v)] = x != 0.0 ? 1 : 0;
        isNan = isNan || std::isnan(x);
        bad = bad || (x != 0.0 && x != on);
      }
      if (bad)
      {
        other = true;
      }
      if (isNan)
      {
        nan = true;
      }
    });
  }
  if (nan)
  {
    throw Error("mask scalars contain NaN; a mask holds 0 (background) and one foreground value");
  }
  if (other)
  {
    std::ostringstream msg;
    msg << "mask scalars hold more than one nonzero value (" << on
        << " and others): this is not a binary mask (0 = background); a CT goes through "
           "vtkTubeMapLumenSegmentation first, a label map needs a threshold";
    throw Error(msg.str());
  }
  return mask;
}

std::string FieldString(vtkFieldData* fd, const char* name)
{
  vtkAbstractArray* a = fd ? fd->GetAbstractArray(name) : nullptr;
  if (!a || a->GetNumberOfValues() == 0)
  {
    return std::string();
  }
  return a->GetVariantValue(0).ToString();
}

void AddFieldString(vtkFieldData* fd, const char* name, const std::string& value)
{
  vtkNew<vtkStringArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->RemoveArray(name);
  fd->AddArray(a);
}

void RequireCTModality(vtkImageData* image, const char* who)
{
  std::string modality = FieldString(image->GetFieldData(), "Modality");
  modality.erase(std::remove_if(modality.begin(), modality.end(),
                   [](unsigned char c) { return std::isspace(c) != 0; }),
    modality.end());
  if (!modality.empty() && modality != "CT")
  {
    throw Error("input modality is '" + modality + "'; " + who +
      " needs a CT in Hounsfield units (Modality CT)");
  }
}

std::vector<std::uint8_t> LabelMaskOn(vtkImageData* label, int value, const ImagingGrid& grid,
  const char* what)
{
  vtkDataArray* values = ScalarsOf(label, what);
  const vtkIdType n = values->GetNumberOfTuples();
  std::vector<std::uint8_t> own(static_cast<std::size_t>(n), 0);
  const bool anyNonzero = value < 0;
  const double want = value;
  vtkSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType v = b; v < e; ++v)
    {
      const double x = values->GetComponent(v, 0);
      own[static_cast<std::size_t>(v)] = (anyNonzero ? x != 0.0 : x == want) ? 1 : 0;
    }
  });
  return ResampleMaskNearest(own.data(), GridOf(label), grid);
}

void RequestWholeExtent(vtkInformationVector* port)
{
  vtkInformation* inInfo = port->GetInformationObject(0);
  if (inInfo && inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
      inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  }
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

CTInput ReadCTInput(vtkInformationVector* port, const char* who)
{
  CTInput in;
  in.Image = vtkImageData::GetData(port);
  if (!in.Image)
  {
    throw Error("no input CT");
  }
  RequireCTModality(in.Image, who);
  in.Grid = GridOf(in.Image);
  in.HU = ScalarsOf(in.Image, "input CT");
  return in;
}

void WriteColonSegments(const ColonSegments& r, vtkImageData* ct, vtkPolyData* output)
{
  namespace names = tubemap::ArrayNames;
  using tubemap::vtkbridge::AddFigure;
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
  AddFigure(fd, names::ColonSegmentsLeftOutComponents, static_cast<double>(r.LeftOutComponents));
  AddFigure(fd, names::ColonSegmentsLeftOutVolume, r.LeftOutVolume);
}
}
}
