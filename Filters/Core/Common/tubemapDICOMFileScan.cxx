// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapDICOMFileScan.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <utility>

namespace tubemap
{
std::string TrimDICOMValue(std::string s)
{
  // With the NUL that pads UIDs (a plain " \t\r\n\0" literal would stop before it).
  static const std::string blank(" \t\r\n\0", 5);
  const auto b = s.find_first_not_of(blank);
  const auto e = s.find_last_not_of(blank);
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

namespace
{
// Walks a DICOM file's elements itself, checking that every length stays inside the file (why:
// tubemapDICOMFileScan.h).
class DICOMWalker
{
public:
  explicit DICOMWalker(std::vector<unsigned char> bytes)
    : Data(std::move(bytes))
  {
  }

  DICOMFileScan Scan()
  {
    DICOMFileScan out;
    const size_t n = this->Data.size();
    if (n < 132 || std::memcmp(this->Data.data() + 128, "DICM", 4) != 0)
    {
      return out;
    }
    out.IsDICOM = true;
    size_t at = 132;
    std::string syntax;
    // File meta information: group 0002, always explicit VR little endian.
    while (at + 4 <= n && this->U16(at, false) == 0x0002)
    {
      Element e;
      if (!this->Header(at, true, false, e))
      {
        out.Problem = this->Cut(at, "file meta information");
        return out;
      }
      if (e.Length == Undefined || e.Value + e.Length > n)
      {
        out.Problem = this->Cut(at, "file meta information");
        return out;
      }
      if (e.Element == 0x0010)
      {
        syntax = TrimDICOMValue(this->String(e));
      }
      at = e.Value + e.Length;
    }
    out.TransferSyntax = syntax;
    if (syntax == "1.2.840.10008.1.2.1.99")
    {
      return out; // deflated: the rest is a zlib stream; decoding checks it
    }
    this->Explicit = syntax != "1.2.840.10008.1.2";
    this->Big = syntax == "1.2.840.10008.1.2.2";
    long long rows = 0, columns = 0, bits = 0, samples = 1, frames = 1;
    while (at < n)
    {
      const size_t start = at;
      Element e;
      if (!this->Header(at, this->Explicit, this->Big, e))
      {
        out.Problem = this->Cut(start, "an element header");
        return out;
      }
      if (e.Group == 0x7fe0 && e.Element == 0x0010)
      {
        if (e.Length == Undefined)
        {
          out.PixelProblem = this->Fragments(e.Value, out.Problem);
        }
        else
        {
          const std::uintmax_t expected =
            static_cast<std::uintmax_t>((rows * columns * frames * samples * bits + 7) / 8);
          const std::uintmax_t present = n - e.Value;
          std::ostringstream why;
          if (rows <= 0 || columns <= 0 || bits <= 0)
          {
            why << "has no usable Rows, Columns or BitsAllocated (0028,0010/0011/0100)";
          }
          else if (e.Length < expected)
          {
            why << "has a pixel data element of " << e.Length << " bytes; its header (" << rows
                << " x " << columns << " x " << samples << " x " << bits << " bits";
            if (frames > 1)
            {
              why << " x " << frames << " frames";
            }
            why << ") needs " << expected;
          }
          else if (present < expected)
          {
            why << "is truncated: its pixel data needs " << expected << " bytes, the file holds "
                << present;
            out.Problem = why.str();
          }
          out.PixelProblem = why.str();
        }
        out.HasPixelData = out.PixelProblem.empty();
        out.Rows = rows;
        out.Columns = columns;
        return out;
      }
      if (e.Length == Undefined)
      {
        // A sequence (or UN) of undefined length: items up to the sequence delimiter.
        size_t end = 0;
        if (!this->SkipSequence(e.Value, 0, end))
        {
          out.Problem = this->Cut(start, "a sequence");
          return out;
        }
        at = end;
        continue;
      }
      if (e.Value + e.Length > n)
      {
        std::ostringstream what;
        what << "element (" << Hex(e.Group) << "," << Hex(e.Element) << ")";
        out.Problem = this->Cut(start, what.str());
        return out;
      }
      if (e.Group == 0x0028 && e.Length == 2)
      {
        const long long v = this->U16(e.Value, this->Big);
        rows = e.Element == 0x0010 ? v : rows;
        columns = e.Element == 0x0011 ? v : columns;
        bits = e.Element == 0x0100 ? v : bits;
        samples = e.Element == 0x0002 ? v : samples;
      }
      else if (e.Group == 0x0028 && e.Element == 0x0008)
      {
        frames = std::max(1LL, std::atoll(this->String(e).c_str()));
      }
      else if (std::string* text = this->Wanted(e, out))
      {
        *text = TrimDICOMValue(this->String(e));
      }
      else if (e.Group == 0x0020 && e.Element == 0x0032)
      {
        std::istringstream in(this->String(e));
        std::string item;
        int k = 0;
        while (k < 3 && std::getline(in, item, '\\'))
        {
          char* endp = nullptr;
          out.Position[k] = std::strtod(item.c_str(), &endp);
          k += endp != item.c_str() ? 1 : 0;
        }
        out.HasPosition = k == 3 && std::isfinite(out.Position[0]) &&
          std::isfinite(out.Position[1]) && std::isfinite(out.Position[2]);
      }
      at = e.Value + e.Length;
    }
    out.PixelProblem = "has no pixel data element (7FE0,0010) (a file cut before it?)";
    return out;
  }

private:
  static constexpr std::uint32_t Undefined = 0xffffffffu;
  struct Element
  {
    std::uint32_t Group = 0, Element = 0, Length = 0;
    size_t Value = 0; // offset of the value
  };

  // The DICOMFileScan string that element `e` fills, or null.
  static std::string* Wanted(const Element& e, DICOMFileScan& out)
  {
    const std::uint32_t tag = (e.Group << 16) | e.Element;
    switch (tag)
    {
      case 0x0020000e: return &out.SeriesUID;
      case 0x00100020: return &out.PatientID;
      case 0x0020000d: return &out.StudyUID;
      case 0x00200052: return &out.FrameUID;
      case 0x00181120: return &out.GantryTilt;
      default: return nullptr;
    }
  }

  static std::string Hex(std::uint32_t v)
  {
    std::ostringstream s;
    s << std::uppercase << std::hex << std::setw(4) << std::setfill('0') << v;
    return s.str();
  }

  std::string Cut(size_t at, const std::string& where) const
  {
    std::ostringstream s;
    s << "is truncated or corrupt: " << where << " at byte " << at << " runs past the end of the "
      << this->Data.size() << "-byte file";
    return s.str();
  }

  std::uint32_t U16(size_t at, bool big) const
  {
    const unsigned char* b = this->Data.data() + at;
    return big ? (std::uint32_t(b[0]) << 8) | b[1] : (std::uint32_t(b[1]) << 8) | b[0];
  }
  std::uint32_t U32(size_t at, bool big) const
  {
    const unsigned char* b = this->Data.data() + at;
    return big ? (std::uint32_t(b[0]) << 24) | (std::uint32_t(b[1]) << 16) |
        (std::uint32_t(b[2]) << 8) | b[3]
               : (std::uint32_t(b[3]) << 24) | (std::uint32_t(b[2]) << 16) |
        (std::uint32_t(b[1]) << 8) | b[0];
  }
  std::string String(const Element& e) const
  {
    return std::string(reinterpret_cast<const char*>(this->Data.data()) + e.Value, e.Length);
  }

  // Reads an element header at `at` (tag, VR when explicit, length); false when it does not fit.
  bool Header(size_t& at, bool explicitVR, bool big, Element& e) const
  {
    const size_t n = this->Data.size();
    if (at + 8 > n)
    {
      return false;
    }
    e.Group = this->U16(at, big);
    e.Element = this->U16(at + 2, big);
    // Item and delimiter tags have no VR in any transfer syntax.
    if (!explicitVR || e.Group == 0xfffe)
    {
      e.Length = this->U32(at + 4, big);
      e.Value = at + 8;
      at = e.Value;
      return true;
    }
    const char vr[2] = { static_cast<char>(this->Data[at + 4]), static_cast<char>(this->Data[at + 5]) };
    static const char* const longVRs[] = { "OB", "OD", "OF", "OL", "OV", "OW", "SQ", "SV", "UC",
      "UN", "UR", "UT", "UV" };
    bool longForm = false;
    for (const char* l : longVRs)
    {
      longForm = longForm || (vr[0] == l[0] && vr[1] == l[1]);
    }
    if (longForm)
    {
      if (at + 12 > n)
      {
        return false;
      }
      e.Length = this->U32(at + 8, big);
      e.Value = at + 12;
    }
    else
    {
      e.Length = this->U16(at + 6, big);
      e.Value = at + 8;
    }
    at = e.Value;
    return true;
  }

  // Skips the items of a sequence of undefined length starting at `at`; `end` is just past its
  // delimiter. Nested data sets are walked with the same rules (depth at most 32).
  bool SkipSequence(size_t at, int depth, size_t& end) const
  {
    const size_t n = this->Data.size();
    if (depth > 32)
    {
      return false;
    }
    while (true)
    {
      Element item;
      if (!this->Header(at, false, this->Big, item))
      {
        return false;
      }
      if (item.Group == 0xfffe && item.Element == 0xe0dd)
      {
        end = item.Value;
        return true;
      }
      if (item.Group != 0xfffe || item.Element != 0xe000)
      {
        return false;
      }
      if (item.Length != Undefined)
      {
        if (item.Value + item.Length > n)
        {
          return false;
        }
        at = item.Value + item.Length;
        continue;
      }
      // An item of undefined length: elements up to the item delimiter (FFFE,E00D).
      while (true)
      {
        Element e;
        if (!this->Header(at, this->Explicit, this->Big, e))
        {
          return false;
        }
        if (e.Group == 0xfffe && e.Element == 0xe00d)
        {
          break;
        }
        if (e.Length == Undefined)
        {
          size_t inner = 0;
          if (!this->SkipSequence(e.Value, depth + 1, inner))
          {
            return false;
          }
          at = inner;
          continue;
        }
        if (e.Value + e.Length > n)
        {
          return false;
        }
        at = e.Value + e.Length;
      }
    }
  }

  // Walks encapsulated pixel data: fragment items (FFFE,E000), each inside the file, closed by
  // the sequence delimiter (FFFE,E0DD). Returns the problem, or empty; sets `structural` when
  // the file is cut.
  std::string Fragments(size_t at, std::string& structural) const
  {
    const size_t n = this->Data.size();
    int fragments = 0;
    std::ostringstream why;
    while (true)
    {
      Element item;
      if (!this->Header(at, false, this->Big, item))
      {
        why << "is truncated: its compressed pixel data stops after " << fragments
            << " fragment(s), before the sequence delimiter";
        structural = why.str();
        return structural;
      }
      if (item.Group == 0xfffe && item.Element == 0xe0dd)
      {
        break;
      }
      if (item.Group != 0xfffe || item.Element != 0xe000 || item.Length == Undefined)
      {
        why << "has corrupt compressed pixel data (item (" << Hex(item.Group) << ","
            << Hex(item.Element) << ") after " << fragments << " fragment(s))";
        structural = why.str();
        return structural;
      }
      if (item.Value + item.Length > n)
      {
        why << "is truncated: compressed fragment " << fragments << " needs " << item.Length
            << " bytes, the file holds " << (n - item.Value);
        structural = why.str();
        return structural;
      }
      at = item.Value + item.Length;
      ++fragments;
    }
    if (fragments < 2)
    {
      return "has no compressed frame in its pixel data (only the offset table)";
    }
    return std::string();
  }

  std::vector<unsigned char> Data;
  bool Explicit = true;
  bool Big = false;
};
}

DICOMFileScan ScanDICOMBytes(std::vector<unsigned char> bytes)
{
  return DICOMWalker(std::move(bytes)).Scan();
}

DICOMFileScan ScanDICOMFile(const std::string& file)
{
  std::ifstream in(file, std::ios::binary);
  if (!in)
  {
    DICOMFileScan out;
    return out;
  }
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  std::vector<unsigned char> bytes(static_cast<size_t>(std::max<std::streamoff>(0, size)));
  if (!bytes.empty() && !in.read(reinterpret_cast<char*>(bytes.data()), size))
  {
    DICOMFileScan out;
    out.Problem = "cannot be read";
    return out;
  }
  return ScanDICOMBytes(std::move(bytes));
}
}
