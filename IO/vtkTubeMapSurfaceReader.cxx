// SPDX-License-Identifier: BSD-3-Clause
#include "vtkTubeMapSurfaceReader.h"
#include "vtkTubeMapPrintProperties.h"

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
#include <cstring>
#include <iterator>
#include <utility>
#include <vector>
#include <fstream>
#include <sstream>

vtkTubeMapDefineAlgorithmMacro(vtkTubeMapSurfaceReader, FileName);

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

// vtkPLYReader aborts or crashes the process on a truncated PLY file (an assert in
// vtkPLY::ascii_get_element, a bad free() after a premature end of binary data) and on a header
// without y and z. The file is therefore walked here first: the header parsed, every element's
// data accounted for (binary sizes with list counts, ASCII one line per element), vertex
// coordinates finite and face indices in range.
class PLYCheck
{
public:
  std::string Run(const std::string& fileName)
  {
    std::ifstream in(fileName, std::ios::binary);
    this->Data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    std::string problem = this->Header();
    if (problem.empty())
    {
      problem = this->Format == 0 ? this->ASCII() : this->Binary();
    }
    return problem;
  }

private:
  struct Property
  {
    std::string Name;
    int Type = 0;      // size in bytes of the value (or of a list's items); negative: float
    int CountType = 0; // list: size of the count; 0 = not a list
    bool Float = false;
  };
  struct ElementSpec
  {
    std::string Name;
    unsigned long long Count = 0;
    std::vector<Property> Properties;
  };

  static bool TypeOf(const std::string& t, int& size, bool& isFloat)
  {
    static const std::pair<const char*, int> ints[] = { { "char", 1 }, { "int8", 1 },
      { "uchar", 1 }, { "uint8", 1 }, { "short", 2 }, { "int16", 2 }, { "ushort", 2 },
      { "uint16", 2 }, { "int", 4 }, { "int32", 4 }, { "uint", 4 }, { "uint32", 4 } };
    isFloat = false;
    for (const auto& i : ints)
    {
      if (t == i.first)
      {
        size = i.second;
        return true;
      }
    }
    isFloat = true;
    if (t == "float" || t == "float32")
    {
      size = 4;
      return true;
    }
    if (t == "double" || t == "float64")
    {
      size = 8;
      return true;
    }
    return false;
  }

  std::string Header()
  {
    size_t at = 0;
    auto line = [&](std::string& out) {
      if (at >= this->Data.size())
      {
        return false;
      }
      const size_t nl = this->Data.find('\n', at);
      const size_t end = nl == std::string::npos ? this->Data.size() : nl;
      out = this->Data.substr(at, end - at);
      if (!out.empty() && out.back() == '\r')
      {
        out.pop_back();
      }
      at = end + 1;
      return true;
    };
    std::string l;
    if (!line(l) || l != "ply")
    {
      return "the file does not start with 'ply'";
    }
    bool ended = false, formatSeen = false;
    int lines = 0;
    while (line(l))
    {
      if (++lines > 10000)
      {
        break;
      }
      std::istringstream words(l);
      std::string key;
      words >> key;
      if (key == "end_header")
      {
        ended = true;
        break;
      }
      if (key == "format")
      {
        std::string f;
        words >> f;
        this->Format = f == "ascii" ? 0 : f == "binary_little_endian" ? 1 : f == "binary_big_endian" ? 2 : -1;
        if (this->Format < 0)
        {
          return "unknown PLY format '" + f + "'";
        }
        formatSeen = true;
      }
      else if (key == "element")
      {
        ElementSpec e;
        std::string count;
        words >> e.Name >> count;
        char* end = nullptr;
        e.Count = std::strtoull(count.c_str(), &end, 10);
        if (e.Name.empty() || count.empty() || *end != '\0' || e.Count > (1ULL << 36))
        {
          return "bad header line '" + l + "'";
        }
        this->Elements.push_back(e);
      }
      else if (key == "property")
      {
        if (this->Elements.empty())
        {
          return "a property before any element";
        }
        Property p;
        std::string t;
        words >> t;
        if (t == "list")
        {
          std::string ct, it;
          words >> ct >> it >> p.Name;
          bool countFloat = false;
          if (!TypeOf(ct, p.CountType, countFloat) || countFloat || !TypeOf(it, p.Type, p.Float))
          {
            return "bad header line '" + l + "'";
          }
        }
        else
        {
          words >> p.Name;
          if (!TypeOf(t, p.Type, p.Float))
          {
            return "bad header line '" + l + "'";
          }
        }
        if (p.Name.empty())
        {
          return "bad header line '" + l + "'";
        }
        this->Elements.back().Properties.push_back(p);
      }
      else if (key != "comment" && key != "obj_info" && !key.empty())
      {
        return "unknown header line '" + l.substr(0, 60) + "'";
      }
    }
    if (!ended)
    {
      return "the header has no end_header";
    }
    if (!formatSeen)
    {
      return "the header has no format line";
    }
    this->Body = at;
    for (const ElementSpec& e : this->Elements)
    {
      if (e.Name == "vertex")
      {
        this->Vertices = e.Count;
        int found = 0;
        for (const Property& p : e.Properties)
        {
          found += (p.CountType == 0 && (p.Name == "x" || p.Name == "y" || p.Name == "z")) ? 1 : 0;
        }
        if (found != 3)
        {
          return "the vertex element lacks an x, y or z property";
        }
        return std::string();
      }
    }
    return "the file has no vertex element";
  }

  double Value(size_t at, const Property& p, int size, bool isFloat, bool isSigned) const
  {
    unsigned char b[8];
    for (int k = 0; k < size; ++k)
    {
      b[k] = static_cast<unsigned char>(this->Data[at + (this->Format == 2 ? size - 1 - k : k)]);
    }
    (void)p;
    if (isFloat)
    {
      if (size == 4)
      {
        float f;
        std::memcpy(&f, b, 4);
        return f;
      }
      double d;
      std::memcpy(&d, b, 8);
      return d;
    }
    std::uint64_t u = 0;
    for (int k = size - 1; k >= 0; --k)
    {
      u = (u << 8) | b[k];
    }
    if (isSigned && size < 8 && (u >> (8 * size - 1)) != 0)
    {
      return static_cast<double>(static_cast<std::int64_t>(u) - (std::int64_t(1) << (8 * size)));
    }
    return static_cast<double>(u);
  }

  std::string Check(const ElementSpec& e, const Property& p, unsigned long long i, double v, bool item) const
  {
    std::ostringstream s;
    if (e.Name == "vertex" && (p.Name == "x" || p.Name == "y" || p.Name == "z") && !std::isfinite(v))
    {
      s << "vertex " << i << " has a non-finite " << p.Name;
      return s.str();
    }
    if (e.Name == "face" && item && (v < 0 || v >= static_cast<double>(this->Vertices)))
    {
      s << "face " << i << " refers to vertex " << v << " of " << this->Vertices;
      return s.str();
    }
    return std::string();
  }

  std::string Binary() const
  {
    size_t at = this->Body;
    const size_t n = this->Data.size();
    for (const ElementSpec& e : this->Elements)
    {
      for (unsigned long long i = 0; i < e.Count; ++i)
      {
        for (const Property& p : e.Properties)
        {
          std::ostringstream cut;
          cut << "truncated: element '" << e.Name << "' " << i << " of " << e.Count
              << " runs past the end of the " << n << "-byte file";
          if (p.CountType == 0)
          {
            if (at + static_cast<size_t>(p.Type) > n)
            {
              return cut.str();
            }
            const std::string bad = this->Check(e, p, i, this->Value(at, p, p.Type, p.Float, true), false);
            if (!bad.empty())
            {
              return bad;
            }
            at += static_cast<size_t>(p.Type);
            continue;
          }
          if (at + static_cast<size_t>(p.CountType) > n)
          {
            return cut.str();
          }
          const double count = this->Value(at, p, p.CountType, false, false);
          at += static_cast<size_t>(p.CountType);
          if (at + static_cast<size_t>(count) * static_cast<size_t>(p.Type) > n)
          {
            return cut.str();
          }
          for (size_t k = 0; k < static_cast<size_t>(count); ++k)
          {
            const std::string bad = this->Check(e, p, i, this->Value(at, p, p.Type, p.Float, true), true);
            if (!bad.empty())
            {
              return bad;
            }
            at += static_cast<size_t>(p.Type);
          }
        }
      }
    }
    return std::string();
  }

  std::string ASCII() const
  {
    size_t at = this->Body;
    const size_t n = this->Data.size();
    size_t lineNumber = 0;
    for (const ElementSpec& e : this->Elements)
    {
      for (unsigned long long i = 0; i < e.Count; ++i)
      {
        // One element per line (vtkPLY's ASCII reader asserts otherwise); blank lines skipped.
        std::string line;
        while (line.find_first_not_of(" \t\r") == std::string::npos)
        {
          if (at >= n)
          {
            std::ostringstream s;
            s << "truncated: the data stop before element '" << e.Name << "' " << i << " of "
              << e.Count;
            return s.str();
          }
          const size_t nl = this->Data.find('\n', at);
          const size_t end = nl == std::string::npos ? n : nl;
          line = this->Data.substr(at, end - at);
          at = end + 1;
          ++lineNumber;
        }
        std::istringstream words(line);
        std::ostringstream shortLine;
        shortLine << "data line " << lineNumber << " (element '" << e.Name << "' " << i
                  << ") has fewer values than its properties, or a non-number";
        for (const Property& p : e.Properties)
        {
          std::string w;
          double count = 1;
          if (p.CountType != 0)
          {
            if (!(words >> w))
            {
              return shortLine.str();
            }
            char* end = nullptr;
            count = std::strtod(w.c_str(), &end);
            if (*end != '\0' || !(count >= 0) || count > 1e6)
            {
              return shortLine.str();
            }
          }
          for (int k = 0; k < static_cast<int>(count); ++k)
          {
            if (!(words >> w))
            {
              return shortLine.str();
            }
            char* end = nullptr;
            const double v = std::strtod(w.c_str(), &end);
            if (*end != '\0')
            {
              return shortLine.str();
            }
            const std::string bad = this->Check(e, p, i, v, p.CountType != 0);
            if (!bad.empty())
            {
              return bad;
            }
          }
        }
      }
    }
    return std::string();
  }

  std::string Data;
  size_t Body = 0;
  int Format = 0; // 0 ascii, 1 binary little endian, 2 binary big endian
  std::vector<ElementSpec> Elements;
  unsigned long long Vertices = 0;
};

// Records that a reader fired an ErrorEvent (some VTK readers do not set an error code), and
// the last message, on one line, to say why the file could not be parsed (VTK's first message
// is often about the range information, its last one about the data).
class ErrorFlag : public vtkCommand
{
public:
  static ErrorFlag* New() { return new ErrorFlag; }
  void Execute(vtkObject*, unsigned long, void* callData) override
  {
    this->Seen = true;
    if (callData)
    {
      std::string m(static_cast<const char*>(callData));
      std::replace(m.begin(), m.end(), '\n', ' ');
      // "ERROR: In file, line N / vtkXMLPolyDataReader (0x...): text": keep the text.
      const auto cut = m.find("): ");
      this->Message = cut == std::string::npos ? m : m.substr(cut + 3);
      while (!this->Message.empty() && std::isspace(static_cast<unsigned char>(this->Message.back())))
      {
        this->Message.pop_back();
      }
    }
  }
  bool Seen = false;
  std::string Message;
};

// The first point with a NaN or infinite coordinate, described; empty when all are finite.
std::string NonFinitePoint(vtkPolyData* data)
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
  return std::string();
}

// A VTK file reader of `fileName` (not run yet).
template <class Reader>
vtkSmartPointer<vtkAlgorithm> NewFileReader(const std::string& fileName)
{
  auto reader = vtkSmartPointer<Reader>::New();
  reader->SetFileName(fileName.c_str());
  return reader;
}

// What the file readers do not check, and what would make later stages read out of bounds or
// compute with NaN: every coordinate finite, every cell's point ids in range, at least one
// polygon or line (a point cloud is neither a surface nor a centerline).
std::string CheckPolyData(vtkPolyData* data)
{
  const vtkIdType n = data->GetNumberOfPoints();
  const std::string nonFinite = NonFinitePoint(data);
  if (!nonFinite.empty())
  {
    return nonFinite;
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
  std::string problem; // what the format's own check found in the file (empty: nothing)
  if (ext == "vtp")
  {
    reader = NewFileReader<vtkXMLPolyDataReader>(this->FileName);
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
    problem = CheckBinarySTL(this->FileName);
    reader = NewFileReader<vtkSTLReader>(this->FileName);
  }
  else if (ext == "obj")
  {
    problem = CheckOBJVertices(this->FileName);
    reader = NewFileReader<vtkOBJReader>(this->FileName);
  }
  else if (ext == "ply")
  {
    problem = PLYCheck().Run(this->FileName);
    reader = NewFileReader<vtkPLYReader>(this->FileName);
  }
  else
  {
    vtkErrorMacro("surface file '" << this->FileName << "' has an unknown extension '" << ext
                                   << "' (expected vtp, vtk, stl, obj or ply)");
    return 0;
  }
  if (!problem.empty())
  {
    vtkErrorMacro("surface file '" << this->FileName << "' is malformed: " << problem);
    return 0;
  }
  // The VTK readers report parse errors through the output window and an error code; a
  // failure event from the pipeline is caught here too.
  vtkNew<ErrorFlag> failed;
  reader->AddObserver(vtkCommand::ErrorEvent, failed);
  reader->Update();
  vtkPolyData* data = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  // An infinite coordinate makes VTK's XML reader report an error (it cannot parse the
  // "Infinity" in the array's range information) although it reads the points: whatever
  // points were read are checked first, so that such a file is named for its non-finite point,
  // as a NaN one is, and not as unparsable.
  if (data && data->GetNumberOfPoints() > 0)
  {
    const std::string nonFinite = NonFinitePoint(data);
    if (!nonFinite.empty())
    {
      vtkErrorMacro("surface file '" << this->FileName << "' is malformed: " << nonFinite);
      return 0;
    }
  }
  if (failed->Seen || reader->GetErrorCode() != 0 || !data || data->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("surface file '" << this->FileName << "' could not be parsed as "
                                   << FormatName(ext) << " or has no points"
                                   << (failed->Message.empty() ? "" : " (VTK: ")
                                   << failed->Message
                                   << (failed->Message.empty() ? "" : ")"));
    return 0;
  }
  problem = CheckPolyData(data);
  if (!problem.empty())
  {
    vtkErrorMacro("surface file '" << this->FileName << "' is malformed: " << problem);
    return 0;
  }
  output->ShallowCopy(data);
  return 1;
}
