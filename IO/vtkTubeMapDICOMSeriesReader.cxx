// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapDICOMSeriesReader.h"

#include "vtkTubeMapITKBridge.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMatrix3x3.h>
#include <vtkObjectFactory.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkStringArray.h>

#include <itkGDCMImageIO.h>
#include <itkGDCMSeriesFileNames.h>
#include <itkImageSeriesReader.h>
#include <itkMetaDataObject.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <sys/stat.h>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkTubeMapDICOMSeriesReader);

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

std::string Trim(std::string s)
{
  const auto b = s.find_first_not_of(" \t\r\n\0");
  const auto e = s.find_last_not_of(" \t\r\n\0");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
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
  try
  {
    auto names = itk::GDCMSeriesFileNames::New();
    names->SetUseSeriesDetails(true);
    names->SetRecursive(false);
    names->SetDirectory(this->DirectoryName);
    const std::vector<std::string>& uids = names->GetSeriesUIDs();
    for (const std::string& uid : uids)
    {
      this->Impl->Series.emplace_back(uid, static_cast<int>(names->GetFileNames(uid).size()));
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
    const std::vector<std::string> files = names->GetFileNames(uid);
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
    headerIO->ReadImageInformation();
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
      if (!tag(r.Key, value) || Trim(value).empty())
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
    this->Modality = Trim(modality);
    this->PatientPosition = Trim(position);
    if (this->RequireCT && this->Modality != "CT")
    {
      vtkErrorMacro("DICOM series in '" << this->DirectoryName << "' has modality '"
                                        << this->Modality << "', not CT");
      return false;
    }

    auto io = itk::GDCMImageIO::New();
    using Reader = itk::ImageSeriesReader<tubemap::itkbridge::HUImage>;
    auto reader = Reader::New();
    reader->SetImageIO(io);
    reader->SetFileNames(files);
    reader->Update();
    tubemap::itkbridge::ToVTK(reader->GetOutput(), this->Cache, "ImageScalars");

    // The supine view plane: anatomical directions in world (= patient LPS) coordinates.
    const double right[3] = { 1, 0, 0 }, up[3] = { 0, 0, 1 }, normal[3] = { 0, -1, 0 };
    vtkFieldData* fd = this->Cache->GetFieldData();
    AddString(fd, kPatientPosition, this->PatientPosition);
    AddString(fd, kImageOrientationPatient, Trim(iop));
    AddString(fd, kModality, this->Modality);
    std::string seriesUID;
    tag("0020|000e", seriesUID);
    AddString(fd, "SeriesInstanceUID", Trim(seriesUID));
    AddVector(fd, kViewRight, right);
    AddVector(fd, kViewUp, up);
    AddVector(fd, kViewNormal, normal);
    this->ReadUID = uid;
  }
  catch (const itk::ExceptionObject& e)
  {
    vtkErrorMacro("cannot read the DICOM series in '" << this->DirectoryName
                                                      << "': " << e.GetDescription());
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
  if (this->ReadTime < this->GetMTime() || this->Cache->GetNumberOfPoints() == 0)
  {
    if (!this->ReadSeries())
    {
      return 0;
    }
    this->ReadTime = this->GetMTime();
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), this->Cache->GetExtent(), 6);
  outInfo->Set(vtkDataObject::SPACING(), this->Cache->GetSpacing(), 3);
  outInfo->Set(vtkDataObject::ORIGIN(), this->Cache->GetOrigin(), 3);
  outInfo->Set(vtkDataObject::DIRECTION(), this->Cache->GetDirectionMatrix()->GetData(), 9);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 1);
  return 1;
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

void vtkTubeMapDICOMSeriesReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DirectoryName: " << this->DirectoryName << "\n";
  os << indent << "SeriesInstanceUID: " << this->SeriesInstanceUID << "\n";
  os << indent << "RequireCT: " << this->RequireCT << "\n";
}
