// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapDICOMSeriesWriter.h"
#include "vtkTubeMapPrintProperties.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkMatrix3x3.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>

#include <gdcmImage.h>
#include <gdcmImageWriter.h>
#include <gdcmMediaStorage.h>
#include <gdcmTransferSyntax.h>
#include <gdcmVR.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iomanip>
#include <sstream>
#include <sys/stat.h>
#include <vector>

vtkTubeMapDefineAlgorithmMacro(vtkTubeMapDICOMSeriesWriter, DirectoryName, PatientPosition,
  SeriesDescription, UIDSeed);

namespace
{
// A DICOM UID under the 2.25 arc (ITU-T X.667: a UUID written as a decimal integer), built
// from a hash so that the same seed gives the same UIDs.
std::string MakeUID(unsigned int seed, const std::string& what, int index)
{
  std::uint64_t h = 1469598103934665603ULL ^ (static_cast<std::uint64_t>(seed) * 0x9E3779B97F4A7C15ULL);
  auto mix = [&h](std::uint64_t v) {
    h ^= v + 0x9E3779B97F4A7C15ULL + (h << 6) + (h >> 2);
    h *= 1099511628211ULL;
  };
  for (char c : what)
  {
    mix(static_cast<unsigned char>(c));
  }
  mix(static_cast<std::uint64_t>(index + 1));
  std::uint64_t h2 = h * 0xBF58476D1CE4E5B9ULL ^ (h >> 31);
  std::ostringstream s;
  s << "2.25." << (h % 9000000000000000000ULL + 1000000000000000000ULL) << (h2 % 1000000000ULL);
  return s.str();
}

std::string DS(double v)
{
  std::ostringstream s;
  s << std::setprecision(10) << v;
  std::string out = s.str();
  return out.size() > 16 ? out.substr(0, 16) : out;
}

bool MakeDirectory(const std::string& path)
{
  struct stat st;
  if (stat(path.c_str(), &st) == 0)
  {
    return S_ISDIR(st.st_mode);
  }
  return mkdir(path.c_str(), 0755) == 0 || errno == EEXIST;
}

// Sets a string-valued element, padded to even length as DICOM requires (UIDs with NUL,
// everything else with a space).
void SetString(gdcm::DataSet& ds, std::uint16_t group, std::uint16_t element, gdcm::VR vr,
  std::string value)
{
  if (value.size() % 2)
  {
    value.push_back(vr == gdcm::VR::UI ? '\0' : ' ');
  }
  gdcm::DataElement de(gdcm::Tag(group, element));
  de.SetVR(vr);
  de.SetByteValue(value.data(), static_cast<std::uint32_t>(value.size()));
  ds.Replace(de);
}
}

vtkTubeMapDICOMSeriesWriter::vtkTubeMapDICOMSeriesWriter() = default;

int vtkTubeMapDICOMSeriesWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

void vtkTubeMapDICOMSeriesWriter::WriteData()
{
  vtkImageData* image = vtkImageData::SafeDownCast(this->GetInput());
  if (!image || image->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("no volume to write");
    return;
  }
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars)
  {
    vtkErrorMacro("the volume has no scalars to write");
    return;
  }
  int dims[3];
  image->GetDimensions(dims);
  if (dims[2] < 2)
  {
    vtkErrorMacro("the volume has " << dims[2] << " slice(s); a DICOM series needs at least 2");
    return;
  }
  if (this->DirectoryName.empty() || !MakeDirectory(this->DirectoryName))
  {
    vtkErrorMacro("cannot create the output folder '" << this->DirectoryName << "'");
    return;
  }
  double spacing[3], origin[3];
  image->GetSpacing(spacing);
  image->GetOrigin(origin);
  vtkMatrix3x3* d = image->GetDirectionMatrix();
  // The columns must be orthonormal and right-handed: DICOM derives the slice normal as
  // row x column, so a left-handed matrix cannot be described.
  double det = d->Determinant();
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      double dot = 0;
      for (int r = 0; r < 3; ++r)
      {
        dot += d->GetElement(r, i) * d->GetElement(r, j);
      }
      if (std::abs(dot - (i == j ? 1.0 : 0.0)) > 1e-6)
      {
        vtkErrorMacro("the volume's direction matrix is not a rotation");
        return;
      }
    }
  }
  if (det < 0)
  {
    vtkErrorMacro("the volume's direction matrix is left-handed; DICOM needs right-handed axes");
    return;
  }

  const std::string studyUID = MakeUID(this->UIDSeed, "study", 0);
  const std::string seriesUID = MakeUID(this->UIDSeed, "series", 0);
  const std::string frameUID = MakeUID(this->UIDSeed, "frame", 0);
  const std::size_t sliceSize = static_cast<std::size_t>(dims[0]) * dims[1];
  std::vector<std::uint16_t> pixels(sliceSize);
  const double iop[6] = { d->GetElement(0, 0), d->GetElement(1, 0), d->GetElement(2, 0),
    d->GetElement(0, 1), d->GetElement(1, 1), d->GetElement(2, 1) };

  for (int k = 0; k < dims[2]; ++k)
  {
    this->UpdateProgress(static_cast<double>(k) / dims[2]);
    for (std::size_t p = 0; p < sliceSize; ++p)
    {
      const double hu = scalars->GetComponent(static_cast<vtkIdType>(k * sliceSize + p), 0);
      const double stored = std::round((std::isfinite(hu) ? hu : -1024.0) + 1024.0);
      pixels[p] = static_cast<std::uint16_t>(std::min(65535.0, std::max(0.0, stored)));
    }
    double ipp[3];
    for (int r = 0; r < 3; ++r)
    {
      ipp[r] = origin[r] + d->GetElement(r, 2) * spacing[2] * k;
    }

    gdcm::ImageWriter writer;
    gdcm::Image& im = writer.GetImage();
    im.SetNumberOfDimensions(2);
    const unsigned int imDims[2] = { static_cast<unsigned int>(dims[0]),
      static_cast<unsigned int>(dims[1]) };
    im.SetDimensions(imDims);
    im.SetPixelFormat(gdcm::PixelFormat::UINT16);
    im.SetPhotometricInterpretation(gdcm::PhotometricInterpretation::MONOCHROME2);
    im.SetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
    im.SetSpacing(0, spacing[0]);
    im.SetSpacing(1, spacing[1]);
    im.SetSpacing(2, spacing[2]);
    // gdcm::Image keeps only NumberOfDimensions origin values from SetOrigin(const double*):
    // set z explicitly, or every slice would claim z = 0.
    im.SetOrigin(ipp);
    im.SetOrigin(2, ipp[2]);
    im.SetDirectionCosines(iop);
    im.SetIntercept(-1024.0);
    im.SetSlope(1.0);
    gdcm::DataElement pixelData(gdcm::Tag(0x7fe0, 0x0010));
    pixelData.SetByteValue(reinterpret_cast<const char*>(pixels.data()),
      static_cast<std::uint32_t>(sliceSize * sizeof(std::uint16_t)));
    im.SetDataElement(pixelData);

    gdcm::File& file = writer.GetFile();
    gdcm::DataSet& ds = file.GetDataSet();
    gdcm::MediaStorage ms(gdcm::MediaStorage::CTImageStorage);
    SetString(ds, 0x0008, 0x0016, gdcm::VR::UI, ms.GetString());
    SetString(ds, 0x0008, 0x0018, gdcm::VR::UI, MakeUID(this->UIDSeed, "instance", k));
    SetString(ds, 0x0008, 0x0060, gdcm::VR::CS, "CT");
    SetString(ds, 0x0008, 0x103e, gdcm::VR::LO, this->SeriesDescription);
    SetString(ds, 0x0010, 0x0010, gdcm::VR::PN, "TubeMap^Phantom");
    SetString(ds, 0x0010, 0x0020, gdcm::VR::LO, "TUBEMAP-" + std::to_string(this->UIDSeed));
    SetString(ds, 0x0018, 0x5100, gdcm::VR::CS, this->PatientPosition);
    SetString(ds, 0x0018, 0x0050, gdcm::VR::DS, DS(spacing[2]));
    SetString(ds, 0x0018, 0x0088, gdcm::VR::DS, DS(spacing[2]));
    SetString(ds, 0x0020, 0x000d, gdcm::VR::UI, studyUID);
    SetString(ds, 0x0020, 0x000e, gdcm::VR::UI, seriesUID);
    SetString(ds, 0x0020, 0x0052, gdcm::VR::UI, frameUID);
    SetString(ds, 0x0020, 0x0011, gdcm::VR::IS, "1");
    SetString(ds, 0x0020, 0x0013, gdcm::VR::IS, std::to_string(k + 1));
    SetString(ds, 0x0028, 0x1054, gdcm::VR::LO, "HU");
    SetString(ds, 0x0028, 0x0004, gdcm::VR::CS, "MONOCHROME2");

    std::ostringstream name;
    name << this->DirectoryName << "/slice_" << std::setw(4) << std::setfill('0') << k << ".dcm";
    const std::string finalName = name.str();
    const std::string tempName = finalName + ".part";
    writer.SetFileName(tempName.c_str());
    if (!writer.Write() || std::rename(tempName.c_str(), finalName.c_str()) != 0)
    {
      std::remove(tempName.c_str());
      vtkErrorMacro("cannot write DICOM slice '" << finalName << "'");
      return;
    }
  }
  this->WrittenSeriesUID = seriesUID;
  this->UpdateProgress(1.0);
}
