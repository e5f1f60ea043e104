// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapSurfaceReader.h"

#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCommand.h>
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
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>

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

const char* FormatName(const std::string& ext)
{
  if (ext == "vtp")
  {
    return "VTK XML polydata";
  }
  if (ext == "vtk")
  {
    return "legacy VTK polydata";
  }
  if (ext == "stl")
  {
    return "STL";
  }
  if (ext == "obj")
  {
    return "Wavefront OBJ";
  }
  return "PLY";
}

// vtkSTLReader reads a binary STL cut short without an error (it keeps the triangles that are
// there). A binary STL is 84 + 50 x (the count at byte 80) bytes; a file of another size must
// be ASCII ("solid" first), which vtkSTLReader parses and checks itself.
std::string CheckBinarySTL(const std::string& fileName)
{
  std::ifstream in(fileName, std::ios::binary);
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  unsigned char head[84];
  if (size < 84 || !in.read(reinterpret_cast<char*>(head), 84))
  {
    return size < 5 ? std::string("the file is empty or too short to be STL") : std::string();
  }
  const std::uint64_t count = std::uint64_t(head[80]) | (std::uint64_t(head[81]) << 8) |
    (std::uint64_t(head[82]) << 16) | (std::uint64_t(head[83]) << 24);
  if (static_cast<std::uint64_t>(size) == 84 + 50 * count)
  {
    return std::string();
  }
  std::string start(reinterpret_cast<const char*>(head), 84);
  start.erase(0, start.find_first_not_of(" \t\r\n"));
  if (start.rfind("solid", 0) == 0)
  {
    return std::string(); // ASCII
  }
  std::ostringstream s;
  s << "binary STL header announces " << count << " triangles (" << 84 + 50 * count
    << " bytes), the file has " << size << " bytes (truncated?)";
  return s.str();
}

// vtkOBJReader reads a vertex coordinate it cannot parse ("nan", "1.0x", a missing one) as 0,
// silently moving the vertex. Every "v" line must hold at least three finite numbers.
std::string CheckOBJVertices(const std::string& fileName)
{
  std::ifstream in(fileName);
  std::string line;
  long long number = 0;
  while (std::getline(in, line))
  {
    ++number;
    if (line.size() < 2 || line[0] != 'v' || (line[1] != ' ' && line[1] != '\t'))
    {
      continue;
    }
    const char* p = line.c_str() + 1;
    for (int k = 0; k < 3; ++k)
    {
      char* end = nullptr;
      const double v = std::strtod(p, &end);
      const bool separated = *end == '\0' || *end == ' ' || *end == '\t' || *end == '\r';
      if (end == p || !separated || !std::isfinite(v))
      {
        std::ostringstream s;
        s << "line " << number << " ('" << line.substr(0, 60)
          << "') is a vertex without three finite coordinates";
        return s.str();
      }
      p = end;
    }
  }
  return std::string();
}

// Records that a reader fired an ErrorEvent (some VTK readers do not set an error code).
class ErrorFlag : public vtkCommand
{
public:
  static ErrorFlag* New() { return new ErrorFlag; }
  void Execute(vtkObject*, unsigned long, void*) override { this->Seen = true; }
  bool Seen = false;
};

// What the file readers do not check, and what would make later stages read out of bounds or
// compute with NaN: every coordinate finite, every cell's point ids in range, at least one
// polygon or line (a point cloud is neither a surface nor a centerline).
std::string CheckPolyData(vtkPolyData* data)
{
  const vtkIdType n = data->GetNumberOfPoints();
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    data->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      std::ostringstream s;
      s << "point " << i << " has a non-finite coordinate (" << p[0] << ", " << p[1] << ", "
        << p[2] << ")";
      return s.str();
    }
  }
  if (data->GetNumberOfPolys() + data->GetNumberOfLines() + data->GetNumberOfStrips() == 0)
  {
    std::ostringstream s;
    s << n << " points but no polygon or line";
    return s.str();
  }
  for (vtkCellArray* cells : { data->GetVerts(), data->GetLines(), data->GetPolys(), data->GetStrips() })
  {
    if (!cells)
    {
      continue;
    }
    auto it = vtk::TakeSmartPointer(cells->NewIterator());
    vtkIdType cell = 0;
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++cell)
    {
      vtkIdType size;
      const vtkIdType* ids;
      it->GetCurrentCell(size, ids);
      for (vtkIdType k = 0; k < size; ++k)
      {
        if (ids[k] < 0 || ids[k] >= n)
        {
          std::ostringstream s;
          s << "cell " << cell << " refers to point " << ids[k] << " of " << n;
          return s.str();
        }
      }
    }
  }
  return std::string();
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
    const std::string problem = CheckBinarySTL(this->FileName);
    if (!problem.empty())
    {
      vtkErrorMacro("surface file '" << this->FileName << "' is malformed: " << problem);
      return 0;
    }
    auto r = vtkSmartPointer<vtkSTLReader>::New();
    r->SetFileName(this->FileName.c_str());
    reader = r;
  }
  else if (ext == "obj")
  {
    const std::string problem = CheckOBJVertices(this->FileName);
    if (!problem.empty())
    {
      vtkErrorMacro("surface file '" << this->FileName << "' is malformed: " << problem);
      return 0;
    }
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
  // The VTK readers report parse errors through the output window and an error code; a
  // failure event from the pipeline is caught here too.
  vtkNew<ErrorFlag> failed;
  reader->AddObserver(vtkCommand::ErrorEvent, failed);
  reader->Update();
  vtkPolyData* data = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (failed->Seen || reader->GetErrorCode() != 0 || !data || data->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("surface file '" << this->FileName << "' could not be parsed as "
                                   << FormatName(ext) << " or has no points");
    return 0;
  }
  const std::string problem = CheckPolyData(data);
  if (!problem.empty())
  {
    vtkErrorMacro("surface file '" << this->FileName << "' is malformed: " << problem);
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
