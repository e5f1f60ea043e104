// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapSurfaceReader.h"

#include <vtkAlgorithm.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkObjectFactory.h>
#include <vtkPLYReader.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <cctype>
#include <fstream>

vtkStandardNewMacro(vtkTubeMapSurfaceReader);

namespace
{
std::string Extension(const std::string& name)
{
  const auto dot = name.find_last_of('.');
  if (dot == std::string::npos)
  {
    return std::string();
  }
  std::string ext = name.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}
}

vtkTubeMapSurfaceReader::vtkTubeMapSurfaceReader()
{
  this->SetNumberOfInputPorts(0);
}

bool vtkTubeMapSurfaceReader::CanReadFile(const char* fileName)
{
  if (!fileName)
  {
    return false;
  }
  const std::string ext = Extension(fileName);
  return ext == "vtp" || ext == "vtk" || ext == "stl" || ext == "obj" || ext == "ply";
}

int vtkTubeMapSurfaceReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (this->FileName.empty())
  {
    vtkErrorMacro("no surface file name given");
    return 0;
  }
  if (!std::ifstream(this->FileName).good())
  {
    vtkErrorMacro("surface file '" << this->FileName << "' does not exist or cannot be read");
    return 0;
  }
  const std::string ext = Extension(this->FileName);
  vtkSmartPointer<vtkAlgorithm> reader;
  if (ext == "vtp")
  {
    auto r = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    r->SetFileName(this->FileName.c_str());
    reader = r;
  }
  else if (ext == "vtk")
  {
    auto r = vtkSmartPointer<vtkPolyDataReader>::New();
    r->SetFileName(this->FileName.c_str());
    if (!r->IsFilePolyData())
    {
      vtkErrorMacro("legacy VTK file '" << this->FileName << "' does not hold polydata");
      return 0;
    }
    reader = r;
  }
  else if (ext == "stl")
  {
    auto r = vtkSmartPointer<vtkSTLReader>::New();
    r->SetFileName(this->FileName.c_str());
    reader = r;
  }
  else if (ext == "obj")
  {
    auto r = vtkSmartPointer<vtkOBJReader>::New();
    r->SetFileName(this->FileName.c_str());
    reader = r;
  }
  else if (ext == "ply")
  {
    auto r = vtkSmartPointer<vtkPLYReader>::New();
    r->SetFileName(this->FileName.c_str());
    reader = r;
  }
  else
  {
    vtkErrorMacro("surface file '" << this->FileName << "' has an unknown extension '" << ext
                                   << "' (expected vtp, vtk, stl, obj or ply)");
    return 0;
  }
  reader->Update();
  vtkPolyData* data = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (reader->GetErrorCode() != 0 || !data || data->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("surface file '" << this->FileName << "' could not be parsed or has no points");
    return 0;
  }
  output->ShallowCopy(data);
  return 1;
}

void vtkTubeMapSurfaceReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
