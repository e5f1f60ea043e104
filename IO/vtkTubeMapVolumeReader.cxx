// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapVolumeReader.h"

#include "vtkTubeMapITKBridge.h"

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

#include <fstream>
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

void AddVector(vtkFieldData* fd, const char* name, double x, double y, double z)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->InsertNextTuple3(x, y, z);
  fd->AddArray(a);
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
  vtkFieldData* fd = this->Cache->GetFieldData();
  AddVector(fd, "ViewRight", 1, 0, 0);
  AddVector(fd, "ViewUp", 0, 0, 1);
  AddVector(fd, "ViewNormal", 0, -1, 0);
  return true;
}

int vtkTubeMapVolumeReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  if (this->ReadTime < this->GetMTime() || this->Cache->GetNumberOfPoints() == 0)
  {
    if (!this->Read())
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
}
