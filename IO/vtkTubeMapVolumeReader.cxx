// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapVolumeReader.h"

#include "vtkTubeMapITKBridge.h"

#include "tubemapConstants.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMatrix3x3.h>
#include <vtkObjectFactory.h>
#include <vtkStreamingDemandDrivenPipeline.h>

#include <itkImageFileReader.h>
#include <itkMetaImageIO.h>
#include <itkNiftiImageIO.h>
#include <itkNrrdImageIO.h>

#include <nifti1_io.h>

#include <vtkFloatArray.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

vtkStandardNewMacro(vtkTubeMapVolumeReader);

namespace
{
bool EndsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

itk::ImageIOBase::Pointer IOFor(const std::string& name)
{
  if (EndsWith(name, ".nii") || EndsWith(name, ".nii.gz"))
  {
    return itk::NiftiImageIO::New().GetPointer();
  }
  if (EndsWith(name, ".nrrd") || EndsWith(name, ".nhdr"))
  {
    return itk::NrrdImageIO::New().GetPointer();
  }
  if (EndsWith(name, ".mha") || EndsWith(name, ".mhd"))
  {
    return itk::MetaImageIO::New().GetPointer();
  }
  return nullptr;
}

bool IsNIfTI(const std::string& name)
{
  return EndsWith(name, ".nii") || EndsWith(name, ".nii.gz");
}

struct NiftiFree
{
  void operator()(nifti_image* nim) const { nifti_image_free(nim); }
};
using NiftiPointer = std::unique_ptr<nifti_image, NiftiFree>;

template <typename T>
void Convert(const void* data, size_t n, float slope, float inter, float* out)
{
  const T* in = static_cast<const T*>(data);
  for (size_t i = 0; i < n; ++i)
  {
    out[i] = static_cast<float>(static_cast<double>(in[i]) * slope + inter);
  }
}

// Voxels of a loaded NIfTI image as float with scl_slope/scl_inter applied (a zero or
// non-finite slope means no scaling, as the standard says); false for a non-scalar datatype.
bool ConvertVoxels(const nifti_image* nim, float* out)
{
  const bool scaled = nim->scl_slope != 0.0f && std::isfinite(nim->scl_slope) &&
    std::isfinite(nim->scl_inter);
  const float slope = scaled ? nim->scl_slope : 1.0f;
  const float inter = scaled ? nim->scl_inter : 0.0f;
  const size_t n = nim->nvox;
  switch (nim->datatype)
  {
    case DT_UINT8: Convert<std::uint8_t>(nim->data, n, slope, inter, out); return true;
    case DT_INT8: Convert<std::int8_t>(nim->data, n, slope, inter, out); return true;
    case DT_INT16: Convert<std::int16_t>(nim->data, n, slope, inter, out); return true;
    case DT_UINT16: Convert<std::uint16_t>(nim->data, n, slope, inter, out); return true;
    case DT_INT32: Convert<std::int32_t>(nim->data, n, slope, inter, out); return true;
    case DT_UINT32: Convert<std::uint32_t>(nim->data, n, slope, inter, out); return true;
    case DT_INT64: Convert<std::int64_t>(nim->data, n, slope, inter, out); return true;
    case DT_UINT64: Convert<std::uint64_t>(nim->data, n, slope, inter, out); return true;
    case DT_FLOAT32: Convert<float>(nim->data, n, slope, inter, out); return true;
    case DT_FLOAT64: Convert<double>(nim->data, n, slope, inter, out); return true;
    default: return false;
  }
}

void AddVector(vtkFieldData* fd, const char* name, double x, double y, double z)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->InsertNextTuple3(x, y, z);
  fd->AddArray(a);
}

// The view plane of a volume without a DICOM header: supine, as the volume's LPS axes give it
// (right = +x, up = +z, looking along -y).
void AddSupineViewPlane(vtkFieldData* fd)
{
  AddVector(fd, "ViewRight", 1, 0, 0);
  AddVector(fd, "ViewUp", 0, 0, 1);
  AddVector(fd, "ViewNormal", 0, -1, 0);
}
}

vtkTubeMapVolumeReader::vtkTubeMapVolumeReader()
{
  this->SetNumberOfInputPorts(0);
}

bool vtkTubeMapVolumeReader::CanReadFile(const char* fileName)
{
  return fileName && IOFor(fileName);
}

bool vtkTubeMapVolumeReader::Read()
{
  this->Cache->Initialize();
  this->Geometry.clear();
  if (this->FileName.empty())
  {
    vtkErrorMacro("no volume file name given");
    return false;
  }
  if (!std::ifstream(this->FileName).good())
  {
    vtkErrorMacro("volume file '" << this->FileName << "' does not exist or cannot be read");
    return false;
  }
  if (IsNIfTI(this->FileName))
  {
    if (!this->ReadNIfTI())
    {
      this->Cache->Initialize();
      return false;
    }
    AddSupineViewPlane(this->Cache->GetFieldData());
    return true;
  }
  itk::ImageIOBase::Pointer io = IOFor(this->FileName);
  if (!io)
  {
    vtkErrorMacro("volume file '" << this->FileName
                                  << "' has an unknown extension (expected .nii, .nii.gz, "
                                     ".nrrd, .nhdr, .mha or .mhd)");
    return false;
  }
  try
  {
    io->SetFileName(this->FileName);
    {
      tubemap::itkbridge::SilencedStderr silenced;
      io->ReadImageInformation();
    }
    if (io->GetNumberOfDimensions() != 3)
    {
      vtkErrorMacro("volume file '" << this->FileName << "' has " << io->GetNumberOfDimensions()
                                    << " dimensions; a 3D volume is needed");
      return false;
    }
    using Reader = itk::ImageFileReader<tubemap::itkbridge::HUImage>;
    auto reader = Reader::New();
    reader->SetImageIO(io);
    reader->SetFileName(this->FileName);
    tubemap::itkbridge::SilencedStderr silenced;
    reader->Update();
    tubemap::itkbridge::ToVTK(reader->GetOutput(), this->Cache, "ImageScalars");
  }
  catch (const itk::ExceptionObject& e)
  {
    // "ITK ERROR: NiftiImageIO(0x...): message" -> "message".
    std::string what = e.GetDescription();
    const auto at = what.find("): ");
    if (what.rfind("ITK ERROR", 0) == 0 && at != std::string::npos)
    {
      what = what.substr(at + 3);
    }
    vtkErrorMacro("cannot read volume '" << this->FileName << "': " << what);
    this->Cache->Initialize();
    return false;
  }
  AddSupineViewPlane(this->Cache->GetFieldData());
  return true;
}

bool vtkTubeMapVolumeReader::ReadNIfTI()
{
  // niftilib directly, not ITK's NiftiImageIO: ITK takes the voxel size from pixdim and only
  // the rotation from the sform, and refuses ("only supports orthonormal direction cosines") an
  // sform whose scaling differs from pixdim. NIfTI readers in the field (nibabel, FSL, 3D
  // Slicer) use the sform as the voxel-to-world map whenever sform_code > 0; so does this one.
  const std::string& name = this->FileName;
  NiftiPointer nim;
  {
    tubemap::itkbridge::SilencedStderr silenced;
    nim.reset(nifti_image_read(name.c_str(), 0));
  }
  if (!nim)
  {
    vtkErrorMacro("cannot read volume '" << name
                                         << "': it is not a readable NIfTI-1 file (its header is "
                                            "damaged, or it is not NIfTI-1)");
    return false;
  }
  int dims = nim->dim[0];
  while (dims > 3 && nim->dim[dims] == 1)
  {
    --dims; // trailing axes of one sample (a 4D file with one volume) do not count
  }
  if (dims != 3 || nim->nx < 1 || nim->ny < 1 || nim->nz < 1)
  {
    vtkErrorMacro("volume file '" << name << "' has " << dims
                                  << " dimensions; a 3D volume is needed");
    return false;
  }
  // The voxel-to-world map by nibabel's rule (get_best_affine): the sform if sform_code > 0,
  // else the qform if qform_code > 0, else pixdim alone (NIfTI's "method 1", as niftilib and
  // ITK read it; nibabel would also centre the volume and flip x).
  mat44 affine = nim->qto_xyz; // niftilib sets diag(pixdim) when qform_code is 0
  std::ostringstream which;
  if (nim->sform_code > 0)
  {
    affine = nim->sto_xyz;
    which << "sform (sform_code " << nim->sform_code << ")";
  }
  else if (nim->qform_code > 0)
  {
    which << "qform (qform_code " << nim->qform_code << ")";
  }
  else
  {
    which << "pixdim (no qform or sform)";
  }
  double axis[3][3], length[3];
  for (int j = 0; j < 3; ++j)
  {
    length[j] = 0;
    for (int i = 0; i < 3; ++i)
    {
      axis[j][i] = affine.m[i][j];
      length[j] += axis[j][i] * axis[j][i];
    }
    length[j] = std::sqrt(length[j]);
    if (!(length[j] > 1e-6) || !std::isfinite(length[j]) || !std::isfinite(affine.m[j][3]))
    {
      vtkErrorMacro("volume file '" << name << "': its " << which.str() << " gives voxel axis "
                                    << "ijk"[j] << " a length of " << length[j]
                                    << " mm; the header's geometry is unusable");
      return false;
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    const int b = (a + 1) % 3;
    const double cosine = (axis[a][0] * axis[b][0] + axis[a][1] * axis[b][1] +
                            axis[a][2] * axis[b][2]) / (length[a] * length[b]);
    // 1e-3 (0.06 degrees) lets through the rounding of a rotation stored as float.
    if (std::abs(cosine) > 1e-3)
    {
      const int lo = std::min(a, b), hi = std::max(a, b);
      vtkErrorMacro("volume file '" << name << "': its " << which.str() << " is sheared: voxel "
                                    << "axes " << "ijk"[lo] << " and " << "ijk"[hi] << " meet at "
                                    << std::acos(std::max(-1.0, std::min(1.0, cosine))) * 180.0 /
                                         tubemap::Pi
                                    << " degrees, not 90; an orthogonal voxel grid is needed "
                                       "(resample the volume first)");
      return false;
    }
  }
  if (!EndsWith(name, ".gz"))
  {
    // Uncompressed: the voxels must be in the file before a buffer of the header's size is
    // allocated (a damaged dim[] can ask for terabytes).
    std::ifstream in(name, std::ios::binary | std::ios::ate);
    const double have = static_cast<double>(in.tellg()) - static_cast<double>(nim->iname_offset);
    const double need = static_cast<double>(nim->nvox) * static_cast<double>(nim->nbyper);
    if (!(have >= need))
    {
      vtkErrorMacro("volume file '" << name << "' is truncated: its header ("
                                    << nim->nx << " x " << nim->ny << " x " << nim->nz << " x "
                                    << nim->nbyper << " bytes) needs "
                                    << static_cast<long long>(need)
                                    << " bytes of voxels, the file holds "
                                    << static_cast<long long>(std::max(0.0, have)));
      return false;
    }
  }
  int loaded = -1;
  {
    tubemap::itkbridge::SilencedStderr silenced;
    loaded = nifti_image_load(nim.get());
  }
  if (loaded != 0 || !nim->data)
  {
    vtkErrorMacro("cannot read volume '" << name << "': its voxel data cannot be read (the file "
                                         << "is shorter than its header says, or damaged)");
    return false;
  }
  vtkNew<vtkFloatArray> scalars;
  scalars->SetName("ImageScalars");
  scalars->SetNumberOfTuples(static_cast<vtkIdType>(nim->nvox));
  if (!ConvertVoxels(nim.get(), scalars->GetPointer(0)))
  {
    vtkErrorMacro("volume file '" << name << "' has voxels of type "
                                  << nifti_datatype_string(nim->datatype)
                                  << "; a scalar (integer or real) image is needed");
    return false;
  }
  // NIfTI's world is RAS; the output is patient LPS (x and y negated), as ITK reads it.
  vtkNew<vtkMatrix3x3> direction;
  double origin[3];
  for (int i = 0; i < 3; ++i)
  {
    const double flip = i < 2 ? -1.0 : 1.0;
    for (int j = 0; j < 3; ++j)
    {
      direction->SetElement(i, j, flip * axis[j][i] / length[j]);
    }
    origin[i] = flip * affine.m[i][3];
  }
  this->Cache->SetDimensions(nim->nx, nim->ny, nim->nz);
  this->Cache->SetSpacing(length);
  this->Cache->SetOrigin(origin);
  this->Cache->SetDirectionMatrix(direction);
  this->Cache->GetPointData()->SetScalars(scalars);
  this->Geometry = which.str();
  return true;
}

int vtkTubeMapVolumeReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  return tubemap::itkbridge::RequestCachedInformation(
    this, this->ReadTime, this->Cache, outputVector, [this] { return this->Read(); });
}

int vtkTubeMapVolumeReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  if (this->Cache->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("no volume was read");
    return 0;
  }
  vtkImageData::GetData(outputVector)->ShallowCopy(this->Cache);
  return 1;
}

void vtkTubeMapVolumeReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "GeometrySource: " << this->Geometry << "\n";
}
