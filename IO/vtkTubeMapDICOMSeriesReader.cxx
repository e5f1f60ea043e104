// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapDICOMSeriesReader.h"

#include "vtkTubeMapITKBridge.h"
#include "vtkTubeMapPrintProperties.h"

#include "tubemapConstants.h"
#include "tubemapDICOMFileScan.h"
#include "tubemapHugePages.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMatrix3x3.h>
#include <vtkObjectFactory.h>
#include <vtkSMPTools.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkStringArray.h>

#include <itkAffineTransform.h>
#include <itkGDCMImageIO.h>
#include <itkGDCMSeriesFileNames.h>
#include <itkImageFileReader.h>
#include <itkImageSeriesReader.h>
#include <itkMetaDataObject.h>
#include <itkResampleImageFilter.h>

#include <gdcmTrace.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <map>
#include <mutex>
#include <thread>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <utility>
#include <vector>

vtkTubeMapDefineAlgorithmMacro(vtkTubeMapDICOMSeriesReader, DirectoryName, SeriesInstanceUID,
  RequireCT, GantryTilt);

using tubemap::ScanDICOMFile;
using FileScan = tubemap::DICOMFileScan;

// Array names are repeated here rather than taken from the core header: this translation unit
// includes ITK and so must not include Eigen (see IO/CMakeLists.txt). The core's
// tubemapArrayNames.h is the reference; TestIO checks that they agree.
namespace
{
constexpr const char* kPatientPosition = "PatientPosition";
constexpr const char* kImageOrientationPatient = "ImageOrientationPatient";
constexpr const char* kModality = "Modality";
constexpr const char* kViewRight = "ViewRight";
constexpr const char* kViewUp = "ViewUp";
constexpr const char* kViewNormal = "ViewNormal";

// "ITK ERROR: GDCMImageIO(0x...): message" -> "message".
std::string CleanITK(const std::string& text)
{
  const auto at = text.find("): ");
  return tubemap::TrimDICOMValue(text.rfind("ITK ERROR", 0) == 0 && at != std::string::npos ? text.substr(at + 3) : text);
}

bool IsDirectory(const std::string& path)
{
  struct stat st;
  return stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

void AddString(vtkFieldData* fd, const char* name, const std::string& value)
{
  vtkNew<vtkStringArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}

void AddVector(vtkFieldData* fd, const char* name, const double v[3])
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->InsertNextTuple(v);
  fd->AddArray(a);
}

// GDCM prints decoder errors straight to std::cerr; the reader reports them itself (one
// vtkErrorMacro naming the file), so they are silenced while it reads and restored after.
class QuietGDCM
{
public:
  QuietGDCM()
    : Warning(gdcm::Trace::GetWarningFlag())
    , Error(gdcm::Trace::GetErrorFlag())
  {
    gdcm::Trace::WarningOff();
    gdcm::Trace::ErrorOff();
  }
  ~QuietGDCM()
  {
    gdcm::Trace::SetWarning(this->Warning);
    gdcm::Trace::SetError(this->Error);
  }
  QuietGDCM(const QuietGDCM&) = delete;
  QuietGDCM& operator=(const QuietGDCM&) = delete;

private:
  bool Warning;
  bool Error;
};

// A readable name for the compressed transfer syntaxes GDCM decodes.
std::string SyntaxName(const std::string& uid)
{
  static const std::pair<const char*, const char*> names[] = {
    { "1.2.840.10008.1.2.4.90", "JPEG 2000 lossless" }, { "1.2.840.10008.1.2.4.91", "JPEG 2000" },
    { "1.2.840.10008.1.2.4.50", "JPEG baseline" }, { "1.2.840.10008.1.2.4.51", "JPEG extended" },
    { "1.2.840.10008.1.2.4.57", "JPEG lossless" }, { "1.2.840.10008.1.2.4.70", "JPEG lossless SV1" },
    { "1.2.840.10008.1.2.4.80", "JPEG-LS lossless" }, { "1.2.840.10008.1.2.4.81", "JPEG-LS" },
    { "1.2.840.10008.1.2.5", "RLE" }, { "1.2.840.10008.1.2", "implicit VR little endian" },
    { "1.2.840.10008.1.2.1", "explicit VR little endian" },
  };
  for (const auto& n : names)
  {
    if (uid == n.first)
    {
      return std::string(n.second) + ", " + uid;
    }
  }
  return uid.empty() ? std::string("unknown transfer syntax") : uid;
}

// Slice positions (ImagePositionPatient) projected on the slice normal (from
// ImageOrientationPatient) must be evenly spaced: the steps within 10 % of their median and no
// two slices at the same place. Returns an empty string when they are, else the problem.
std::string CheckSliceSpacing(std::vector<std::array<double, 3>> positions, const std::string& iop)
{
  double o[6];
  std::istringstream in(iop);
  std::string item;
  int n = 0;
  while (n < 6 && std::getline(in, item, '\\'))
  {
    o[n++] = std::atof(item.c_str());
  }
  if (n != 6 || positions.size() < 3)
  {
    return std::string();
  }
  const double normal[3] = { o[1] * o[5] - o[2] * o[4], o[2] * o[3] - o[0] * o[5],
    o[0] * o[4] - o[1] * o[3] };
  std::vector<double> d;
  for (const auto& p : positions)
  {
    d.push_back(p[0] * normal[0] + p[1] * normal[1] + p[2] * normal[2]);
  }
  std::sort(d.begin(), d.end());
  std::vector<double> steps;
  for (size_t i = 1; i < d.size(); ++i)
  {
    steps.push_back(d[i] - d[i - 1]);
  }
  std::vector<double> sorted = steps;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted[sorted.size() / 2];
  std::ostringstream why;
  if (!(median > 1e-6))
  {
    why << "has several slices at the same position (" << d.size() << " files, median step "
        << median << " mm): two series mixed, or a multi-frame acquisition";
    return why.str();
  }
  for (size_t i = 0; i < steps.size(); ++i)
  {
    if (std::abs(steps[i] - median) > 0.1 * median)
    {
      why << "has unevenly spaced slices: " << steps[i] << " mm between the slices at " << d[i]
          << " and " << d[i + 1] << " mm along the normal, " << median
          << " mm elsewhere (a missing or duplicated slice?)";
      return why.str();
    }
  }
  return std::string();
}

// Reads `count` backslash-separated numbers ("a\\b\\c"); false when fewer or not finite.
bool ParseNumbers(const std::string& text, double* out, int count)
{
  std::istringstream in(text);
  std::string item;
  int n = 0;
  while (n < count && std::getline(in, item, '\\'))
  {
    char* end = nullptr;
    out[n] = std::strtod(item.c_str(), &end);
    if (end == item.c_str() || !std::isfinite(out[n]))
    {
      return false;
    }
    ++n;
  }
  return n == count;
}

// CT gantries tilt up to about 30 degrees; a steeper shear is not a tilt but a broken header.
constexpr double MaxGantryTiltDegrees = 45.0;

// Slices under one SeriesInstanceUID must come from one patient, study and frame of reference
// and have one image size: ITK's series scan splits a series by image size (and reads the
// largest part), and does not look at the patient at all. `files` are the scans of every image
// file in the folder with the series' UID. Returns the problem, naming the tag, or empty.
std::string CheckSeriesIsOne(const std::vector<std::pair<std::string, const FileScan*>>& files)
{
  struct Tag
  {
    const char* Name;
    std::string (*Value)(const FileScan&);
  };
  static const Tag tags[] = {
    { "PatientID (0010,0020)", [](const FileScan& f) { return f.PatientID; } },
    { "StudyInstanceUID (0020,000D)", [](const FileScan& f) { return f.StudyUID; } },
    { "FrameOfReferenceUID (0020,0052)", [](const FileScan& f) { return f.FrameUID; } },
    { "Rows (0028,0010)", [](const FileScan& f) { return std::to_string(f.Rows); } },
    { "Columns (0028,0011)", [](const FileScan& f) { return std::to_string(f.Columns); } },
  };
  for (const Tag& tag : tags)
  {
    std::map<std::string, std::pair<int, std::string>> values; // value -> count, a file
    for (const auto& f : files)
    {
      auto& v = values[tag.Value(*f.second)];
      v.second = v.first++ == 0 ? f.first : v.second;
    }
    if (values.size() > 1)
    {
      std::ostringstream why;
      why << "mixes slices with different " << tag.Name << ": ";
      int shown = 0;
      for (const auto& v : values)
      {
        if (shown++ == 3)
        {
          why << ", ...";
          break;
        }
        why << (shown > 1 ? ", " : "") << "'" << (v.first.empty() ? "(none)" : v.first) << "' in "
            << v.second.first << " file(s) (e.g. " << v.second.second << ")";
      }
      why << "; put each in a folder of its own";
      return why.str();
    }
  }
  return std::string();
}

// How the slices of a series step through space: the step between neighbours along the
// slice normal, and its component in the slice plane, which a CT gantry tilt adds (each slice
// shifted against the previous one, so the voxel grid is sheared).
struct SliceShear
{
  double Normal[3] = { 0, 0, 1 }; // IOP row x column direction
  double Step = 0;                // signed step along Normal, mm
  double Shift[3] = { 0, 0, 0 };  // in-plane shift per slice, mm (zero without a tilt)
  double Degrees = 0;             // atan(|Shift| / |Step|)
  double Drift = 0;               // |Shift| x (slices - 1): the whole in-plane offset, mm
  std::string Problem;            // positions that a shear does not explain
};

// `positions` in the order the slices are stacked (ITK's file order), `o` the six
// ImageOrientationPatient values, `pixel` the smaller pixel spacing.
SliceShear MeasureShear(const std::vector<std::array<double, 3>>& positions, const double o[6],
  double pixel)
{
  SliceShear out;
  const double n[3] = { o[1] * o[5] - o[2] * o[4], o[2] * o[3] - o[0] * o[5],
    o[0] * o[4] - o[1] * o[3] };
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  const size_t count = positions.size();
  if (count < 2 || !(len > 0.5))
  {
    return out;
  }
  double d[3], h[3];
  for (int a = 0; a < 3; ++a)
  {
    out.Normal[a] = n[a] / len;
    d[a] = (positions[count - 1][a] - positions[0][a]) / static_cast<double>(count - 1);
  }
  out.Step = d[0] * out.Normal[0] + d[1] * out.Normal[1] + d[2] * out.Normal[2];
  for (int a = 0; a < 3; ++a)
  {
    h[a] = d[a] - out.Step * out.Normal[a];
  }
  const double shift = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
  out.Degrees = std::atan2(shift, std::abs(out.Step)) * 180.0 / tubemap::Pi;
  out.Drift = shift * static_cast<double>(count - 1);
  // Every slice on the line from the first to the last: a constant tilt shifts each slice in
  // its plane in proportion to its distance along the normal (the slices may be a little
  // unevenly spaced; CheckSliceSpacing bounds that). A quarter pixel of play for rounding.
  const double total = out.Step * static_cast<double>(count - 1);
  for (size_t k = 0; k < count; ++k)
  {
    double e[3];
    for (int a = 0; a < 3; ++a)
    {
      e[a] = positions[k][a] - positions[0][a];
    }
    const double along = e[0] * out.Normal[0] + e[1] * out.Normal[1] + e[2] * out.Normal[2];
    const double f = std::abs(total) > 0 ? along / total * static_cast<double>(count - 1) : 0.0;
    for (int a = 0; a < 3; ++a)
    {
      e[a] -= along * out.Normal[a] + f * h[a];
    }
    const double off = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
    if (off > 0.25 * pixel)
    {
      std::ostringstream why;
      why << "has slices that are not stacked in a straight line: slice " << k << " of " << count
          << " is " << off << " mm off the line from the first to the last slice, in the slice "
          << "plane (a varying gantry tilt, or two series mixed?)";
      out.Problem = why.str();
      return out;
    }
  }
  std::copy(h, h + 3, out.Shift);
  return out;
}

// Resamples a stack of sheared slices (a gantry tilt) onto the orthogonal grid of its slice
// axes: the row and column directions of ImageOrientationPatient and their normal, with the
// pixel spacing and the true slice spacing along the normal. Slice k lies in output slice k
// (the planes coincide), shifted in-plane by k times `shear.Shift`; the grid grows in-plane
// to hold every shifted slice whole, and what no slice covers is the series' lowest value
// (outside the scanned field, like the corners of a CT slice). Linear interpolation.
tubemap::itkbridge::HUImage::Pointer Deshear(tubemap::itkbridge::HUImage* stack,
  const SliceShear& shear, const std::array<double, 3>& first)
{
  using Image = tubemap::itkbridge::HUImage;
  using Transform = itk::AffineTransform<double, 3>;
  const Image::SizeType size = stack->GetLargestPossibleRegion().GetSize();
  Image::SpacingType spacing = stack->GetSpacing();
  Image::DirectionType direction = stack->GetDirection();
  const double sign = shear.Step < 0 ? -1.0 : 1.0;
  const double dz = std::abs(shear.Step);
  double r[3], c[3], m[3];
  for (int a = 0; a < 3; ++a)
  {
    r[a] = direction[a][0];
    c[a] = direction[a][1];
    m[a] = sign * shear.Normal[a];
    direction[a][2] = m[a];
  }
  // The stack as it would be without the shift: slice k at first + k * dz * m.
  Image::PointType p0;
  for (int a = 0; a < 3; ++a)
  {
    p0[a] = first[a];
  }
  spacing[2] = dz;
  stack->SetOrigin(p0);
  stack->SetSpacing(spacing);
  stack->SetDirection(direction);

  auto dot = [](const double* x, const double* y) {
    return x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
  };
  const double last = static_cast<double>(size[2] - 1);
  const double hu = dot(shear.Shift, r) * last, hv = dot(shear.Shift, c) * last;
  const double umin = std::min(0.0, hu), vmin = std::min(0.0, hv);
  Image::SizeType outSize = size;
  outSize[0] += static_cast<Image::SizeValueType>(std::ceil(std::abs(hu) / spacing[0] - 1e-6));
  outSize[1] += static_cast<Image::SizeValueType>(std::ceil(std::abs(hv) / spacing[1] - 1e-6));
  Image::PointType origin;
  for (int a = 0; a < 3; ++a)
  {
    origin[a] = p0[a] + umin * r[a] + vmin * c[a];
  }
  // A true position X lies in slice k = (X - first).m / dz; the stack holds it at X minus k
  // shifts: X - Shift (m.X - m.first) / dz, an affine map.
  Transform::MatrixType matrix;
  Transform::OutputVectorType offset;
  const double mp0 = dot(m, first.data());
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      matrix(i, j) = (i == j ? 1.0 : 0.0) - shear.Shift[i] * m[j] / dz;
    }
    offset[i] = shear.Shift[i] * mp0 / dz;
  }
  auto transform = Transform::New();
  transform->SetMatrix(matrix);
  transform->SetOffset(offset);

  const float* voxels = stack->GetBufferPointer();
  const size_t count = static_cast<size_t>(size[0] * size[1] * size[2]);
  const float background = count ? *std::min_element(voxels, voxels + count) : 0.0f;
  auto resample = itk::ResampleImageFilter<Image, Image>::New();
  resample->SetInput(stack);
  resample->SetTransform(transform);
  resample->SetSize(outSize);
  resample->SetOutputOrigin(origin);
  resample->SetOutputSpacing(spacing);
  resample->SetOutputDirection(direction);
  resample->SetDefaultPixelValue(background);
  resample->Update();
  Image::Pointer out = resample->GetOutput();
  out->DisconnectPipeline();
  return out;
}
}

namespace
{
// The pixels of a series, as itk::ImageSeriesReader reads them, with the slices decoded on
// several threads (issue 21: the series reader decodes one file after the other, and a
// 632-slice CT spent most of its reading time there and in first-touch page faults). The
// geometry (size, origin, spacing, direction) is the series reader's own
// (UpdateOutputInformation reads only headers); each slice is read by an ImageFileReader, the
// reader the series reader itself runs per file, so the voxels are the same bits; slice i goes
// to z index i. The volume is allocated once, advised onto huge pages before it is written. The
// first failure (an undecodable slice, a slice of another size) is rethrown after all threads
// stop.
tubemap::itkbridge::HUImage::Pointer ReadSlices(const std::vector<std::string>& files)
{
  using Image = tubemap::itkbridge::HUImage;
  auto geometry = itk::ImageSeriesReader<Image>::New();
  geometry->SetImageIO(itk::GDCMImageIO::New());
  geometry->SetFileNames(files);
  geometry->UpdateOutputInformation();
  Image::Pointer volume = Image::New();
  volume->CopyInformation(geometry->GetOutput());
  const Image::RegionType region = geometry->GetOutput()->GetLargestPossibleRegion();
  volume->SetRegions(region);
  volume->Allocate();
  const Image::SizeType size = region.GetSize();
  const size_t sliceVoxels = size[0] * size[1];
  if (size[2] != files.size())
  {
    itkGenericExceptionMacro("the series has " << files.size() << " files but " << size[2] << " slices");
  }
  tubemap::AdviseHugePages(volume->GetBufferPointer(), sliceVoxels * size[2] * sizeof(Image::PixelType));
  const int threads = std::max(1, std::min<int>(vtkSMPTools::GetEstimatedNumberOfThreads(),
                                    static_cast<int>(files.size())));
  std::atomic<size_t> next{ 0 };
  std::exception_ptr failure;
  std::mutex failureMutex;
  auto work = [&]() {
    // One reader per thread: its output buffer is reused from slice to slice.
    itk::ImageFileReader<Image>::Pointer one;
    for (size_t i = next++; i < files.size(); i = next++)
    {
      try
      {
        if (!one)
        {
          one = itk::ImageFileReader<Image>::New();
          one->SetImageIO(itk::GDCMImageIO::New());
        }
        one->SetFileName(files[i]);
        one->Update();
        const Image::SizeType s = one->GetOutput()->GetLargestPossibleRegion().GetSize();
        if (s[0] != size[0] || s[1] != size[1] || s[2] != 1)
        {
          itkGenericExceptionMacro("slice '" << files[i] << "' is " << s[0] << " x " << s[1] << " x "
                                            << s[2] << " voxels, not " << size[0] << " x " << size[1]);
        }
        std::copy(one->GetOutput()->GetBufferPointer(),
          one->GetOutput()->GetBufferPointer() + sliceVoxels,
          volume->GetBufferPointer() + i * sliceVoxels);
      }
      catch (...)
      {
        std::lock_guard<std::mutex> lock(failureMutex);
        if (!failure)
        {
          failure = std::current_exception();
        }
        next = files.size(); // the others stop at their next slice
      }
    }
  };
  // All on worker threads, the calling thread waiting: the per-slice buffers of ITK and GDCM
  // then come from the threads' own malloc arenas, which keep them from slice to slice, where
  // the main arena gave them back and faulted them in again (632 slices: 232k minor faults and
  // 3.3-4.0 s of CPU on one thread in the calling thread, 83-88k and 1.7-2.0 s on two workers).
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
  {
    pool.emplace_back(work);
  }
  for (std::thread& th : pool)
  {
    th.join();
  }
  if (failure)
  {
    std::rethrow_exception(failure);
  }
  return volume;
}

}

struct vtkTubeMapDICOMSeriesReader::Internals
{
  std::vector<std::pair<std::string, int>> Series; // uid, file count (largest first)
  std::string ScannedDirectory;
};

vtkTubeMapDICOMSeriesReader::vtkTubeMapDICOMSeriesReader()
  : Impl(new Internals)
{
  this->SetNumberOfInputPorts(0);
}

vtkTubeMapDICOMSeriesReader::~vtkTubeMapDICOMSeriesReader() = default;

int vtkTubeMapDICOMSeriesReader::GetNumberOfSeries()
{
  return static_cast<int>(this->Impl->Series.size());
}

const char* vtkTubeMapDICOMSeriesReader::GetSeriesUID(int i)
{
  if (i < 0 || i >= this->GetNumberOfSeries())
  {
    return nullptr;
  }
  return this->Impl->Series[static_cast<size_t>(i)].first.c_str();
}

int vtkTubeMapDICOMSeriesReader::GetSeriesFileCount(int i)
{
  if (i < 0 || i >= this->GetNumberOfSeries())
  {
    return 0;
  }
  return this->Impl->Series[static_cast<size_t>(i)].second;
}

bool vtkTubeMapDICOMSeriesReader::ReadSeries()
{
  this->Cache->Initialize();
  this->Impl->Series.clear();
  this->GantryTilt = 0;
  if (this->DirectoryName.empty())
  {
    vtkErrorMacro("no DICOM folder given (DirectoryName is empty)");
    return false;
  }
  if (!IsDirectory(this->DirectoryName))
  {
    vtkErrorMacro("DICOM folder '" << this->DirectoryName << "' does not exist");
    return false;
  }
  QuietGDCM quiet;
  // Every DICOM file of the folder walked before ITK's series scan sees it (that scan reads
  // each file with GDCM, which aborts the process on a file cut inside its header).
  std::map<std::string, FileScan> scans;
  {
    std::vector<std::filesystem::path> entries;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(this->DirectoryName, ec))
    {
      std::error_code fe;
      if (entry.is_regular_file(fe))
      {
        entries.push_back(entry.path());
      }
    }
    std::sort(entries.begin(), entries.end());
    for (size_t i = 0; i < entries.size(); ++i)
    {
      FileScan scan = ScanDICOMFile(entries[i].string());
      if (scan.IsDICOM && !scan.Problem.empty())
      {
        vtkErrorMacro("DICOM file '" << entries[i].string() << "' " << scan.Problem);
        return false;
      }
      if (scan.IsDICOM)
      {
        scans.emplace(entries[i].filename().string(), scan);
      }
      if (i % 16 == 0)
      {
        this->UpdateProgress(0.2 * static_cast<double>(i) / static_cast<double>(entries.size()));
      }
    }
  }
  try
  {
    auto names = itk::GDCMSeriesFileNames::New();
    names->SetUseSeriesDetails(true);
    names->SetRecursive(false);
    std::map<std::string, std::vector<std::string>> seriesFiles;
    {
      // The series scan reads image headers through GDCM, which may print decoder messages.
      tubemap::itkbridge::SilencedStderr silenced;
      names->SetDirectory(this->DirectoryName);
      const std::vector<std::string>& uids = names->GetSeriesUIDs();
      for (const std::string& uid : uids)
      {
        seriesFiles[uid] = names->GetFileNames(uid);
        this->Impl->Series.emplace_back(uid, static_cast<int>(seriesFiles[uid].size()));
      }
    }
    std::stable_sort(this->Impl->Series.begin(), this->Impl->Series.end(),
      [](const auto& a, const auto& b) { return a.second > b.second; });
    if (this->Impl->Series.empty())
    {
      vtkErrorMacro("no DICOM image series found in '" << this->DirectoryName << "'");
      return false;
    }
    std::string uid = this->Impl->Series.front().first;
    if (!this->SeriesInstanceUID.empty())
    {
      // GDCMSeriesFileNames appends series details to the UID; accept the plain UID too.
      auto it = std::find_if(this->Impl->Series.begin(), this->Impl->Series.end(),
        [&](const auto& s) { return s.first.rfind(this->SeriesInstanceUID, 0) == 0; });
      if (it == this->Impl->Series.end())
      {
        vtkErrorMacro("series '" << this->SeriesInstanceUID << "' is not in '"
                                 << this->DirectoryName << "' ("
                                 << this->Impl->Series.size() << " series found)");
        return false;
      }
      uid = it->first;
    }
    const std::vector<std::string> files = seriesFiles[uid];
    if (!files.empty())
    {
      // Every image file of the folder with this SeriesInstanceUID, whichever part of it ITK
      // chose: one patient, study, frame of reference and image size, or refused.
      auto it = scans.find(std::filesystem::path(files.front()).filename().string());
      const std::string plain =
        it != scans.end() ? it->second.SeriesUID : ScanDICOMFile(files.front()).SeriesUID;
      std::vector<std::pair<std::string, const FileScan*>> members;
      for (const auto& scan : scans)
      {
        if (scan.second.HasPixelData && scan.second.SeriesUID == plain)
        {
          members.emplace_back(scan.first, &scan.second);
        }
      }
      const std::string mixed = CheckSeriesIsOne(members);
      if (!mixed.empty())
      {
        vtkErrorMacro("DICOM series '" << plain << "' in '" << this->DirectoryName << "' "
                                       << mixed);
        return false;
      }
    }
    if (files.size() < 2)
    {
      vtkErrorMacro("series in '" << this->DirectoryName << "' has " << files.size()
                                  << " slice; a volume needs at least 2");
      return false;
    }

    // Check the geometry tags ourselves: GDCM silently defaults a missing spacing to 1 mm and
    // a missing orientation to identity, which would give a silently wrong map.
    auto headerIO = itk::GDCMImageIO::New();
    headerIO->SetFileName(files.front());
    {
      tubemap::itkbridge::SilencedStderr silenced;
      headerIO->ReadImageInformation();
    }
    const itk::MetaDataDictionary& dict = headerIO->GetMetaDataDictionary();
    auto tag = [&dict](const char* key, std::string& value) {
      return itk::ExposeMetaData<std::string>(dict, key, value);
    };
    std::string value;
    struct Required
    {
      const char* Key;
      const char* Name;
    };
    for (const Required& r : { Required{ "0028|0030", "PixelSpacing (0028,0030)" },
           Required{ "0020|0032", "ImagePositionPatient (0020,0032)" },
           Required{ "0020|0037", "ImageOrientationPatient (0020,0037)" } })
    {
      if (!tag(r.Key, value) || tubemap::TrimDICOMValue(value).empty())
      {
        vtkErrorMacro("DICOM series in '" << this->DirectoryName << "' has no " << r.Name
                                          << "; its geometry is unknown");
        return false;
      }
    }
    std::string modality, position, iop;
    tag("0008|0060", modality);
    tag("0018|5100", position);
    tag("0020|0037", iop);
    this->Modality = tubemap::TrimDICOMValue(modality);
    this->PatientPosition = tubemap::TrimDICOMValue(position);
    if (this->RequireCT && this->Modality != "CT")
    {
      vtkErrorMacro("DICOM series in '" << this->DirectoryName << "' has modality '"
                                        << this->Modality << "', not CT (RequireCT is on)");
      return false;
    }

    // Every slice's pixel data whole before anything is decoded (DICOMWalker): a series with
    // one short slice is refused, naming the file, instead of read with a band of -1024 HU.
    std::vector<std::array<double, 3>> positions;
    std::string gantryTilt;
    for (size_t i = 0; i < files.size(); ++i)
    {
      const std::string name = std::filesystem::path(files[i]).filename().string();
      auto it = scans.find(name);
      const FileScan scan = it != scans.end() ? it->second : ScanDICOMFile(files[i]);
      const std::string why = !scan.Problem.empty() ? scan.Problem : scan.PixelProblem;
      if (!why.empty())
      {
        vtkErrorMacro("DICOM file '" << files[i] << "' " << why);
        return false;
      }
      if (scan.HasPosition)
      {
        positions.push_back({ scan.Position[0], scan.Position[1], scan.Position[2] });
      }
      gantryTilt = gantryTilt.empty() ? scan.GantryTilt : gantryTilt;
    }
    // A missing slice (a file lost in copying, or one too damaged to be listed in the series)
    // would give a volume whose slices are silently misplaced past it: ITK takes the spacing
    // from the first two. Slice positions along the normal must be evenly spaced.
    const std::string gap = CheckSliceSpacing(positions, tubemap::TrimDICOMValue(iop));
    if (!gap.empty())
    {
      vtkErrorMacro("DICOM series in '" << this->DirectoryName << "' " << gap);
      return false;
    }
    // A gantry tilt: each slice shifted in its plane against the previous one. ITK stacks the
    // slices as if orthogonal (the shift dropped, the distance between slices taken as their
    // spacing), so the series is resampled onto the orthogonal grid of its slice axes below.
    SliceShear shear;
    double orientation[6];
    double pixel = 0;
    if (positions.size() == files.size() && ParseNumbers(tubemap::TrimDICOMValue(iop), orientation, 6) &&
      tag("0028|0030", value))
    {
      double ps[2];
      pixel = ParseNumbers(tubemap::TrimDICOMValue(value), ps, 2) ? std::min(std::abs(ps[0]), std::abs(ps[1])) : 0;
      shear = MeasureShear(positions, orientation, pixel > 0 ? pixel : 1.0);
    }
    if (!shear.Problem.empty())
    {
      vtkErrorMacro("DICOM series in '" << this->DirectoryName << "' " << shear.Problem);
      return false;
    }
    // A twentieth of a pixel over the whole series is below what resampling would correct.
    const bool tilted = pixel > 0 && shear.Drift > 0.05 * pixel;
    const std::string tiltTag = gantryTilt.empty()
      ? std::string(" (GantryDetectorTilt (0018,1120) not set)")
      : " (GantryDetectorTilt (0018,1120) " + gantryTilt + ")";
    if (tilted && shear.Degrees > MaxGantryTiltDegrees)
    {
      const double shift =
        std::sqrt(shear.Shift[0] * shear.Shift[0] + shear.Shift[1] * shear.Shift[1] +
          shear.Shift[2] * shear.Shift[2]);
      vtkErrorMacro("DICOM series in '"
        << this->DirectoryName << "' has sheared slices: each is shifted " << shift
        << " mm in its plane against the previous one, a tilt of " << shear.Degrees << " degrees"
        << tiltTag << "; more than the " << MaxGantryTiltDegrees
        << " degrees a CT gantry tilts, so it is not resampled");
      return false;
    }
    this->GantryTilt = tilted ? shear.Degrees : 0.0;

    tubemap::itkbridge::HUImage::Pointer image;
    try
    {
      tubemap::itkbridge::SilencedStderr silenced;
      image = ReadSlices(files);
    }
    catch (const itk::ExceptionObject& e)
    {
      // The series reader does not say which slice failed to decode: find it, one file at a
      // time (only on this error path, so a good series is decoded once).
      for (const std::string& f : files)
      {
        auto it = scans.find(std::filesystem::path(f).filename().string());
        const std::string syntax = it != scans.end() ? it->second.TransferSyntax : std::string();
        try
        {
          auto one = itk::ImageFileReader<tubemap::itkbridge::HUImage>::New();
          one->SetImageIO(itk::GDCMImageIO::New());
          one->SetFileName(f);
          tubemap::itkbridge::SilencedStderr silenced;
          one->Update();
        }
        catch (const itk::ExceptionObject& fe)
        {
          vtkErrorMacro("DICOM file '" << f << "' cannot be decoded (" << SyntaxName(syntax)
                                       << "): " << CleanITK(fe.GetDescription()));
          this->Cache->Initialize();
          return false;
        }
      }
      vtkErrorMacro("cannot read the DICOM series in '" << this->DirectoryName
                                                        << "': " << CleanITK(e.GetDescription()));
      this->Cache->Initialize();
      return false;
    }
    this->UpdateProgress(0.9);
    if (tilted)
    {
      image = Deshear(image, shear, positions.front());
    }
    tubemap::itkbridge::ToVTK(image, this->Cache, "ImageScalars");

    // The supine view plane: anatomical directions in world (= patient LPS) coordinates.
    const double right[3] = { 1, 0, 0 }, up[3] = { 0, 0, 1 }, normal[3] = { 0, -1, 0 };
    vtkFieldData* fd = this->Cache->GetFieldData();
    AddString(fd, kPatientPosition, this->PatientPosition);
    AddString(fd, kImageOrientationPatient, tubemap::TrimDICOMValue(iop));
    AddString(fd, kModality, this->Modality);
    std::string seriesUID;
    tag("0020|000e", seriesUID);
    AddString(fd, "SeriesInstanceUID", tubemap::TrimDICOMValue(seriesUID));
    AddVector(fd, kViewRight, right);
    AddVector(fd, kViewUp, up);
    AddVector(fd, kViewNormal, normal);
    this->ReadUID = uid;
  }
  catch (const itk::ExceptionObject& e)
  {
    vtkErrorMacro("cannot read the DICOM series in '" << this->DirectoryName
                                                      << "': " << CleanITK(e.GetDescription()));
    this->Cache->Initialize();
    return false;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("cannot read the DICOM series in '" << this->DirectoryName << "': " << e.what());
    this->Cache->Initialize();
    return false;
  }
  return true;
}

int vtkTubeMapDICOMSeriesReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  return tubemap::itkbridge::RequestCachedInformation(
    this, this->ReadTime, this->Cache, outputVector, [this] { return this->ReadSeries(); });
}

int vtkTubeMapDICOMSeriesReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector);
  if (this->Cache->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("no DICOM volume was read");
    return 0;
  }
  output->ShallowCopy(this->Cache);
  return 1;
}
