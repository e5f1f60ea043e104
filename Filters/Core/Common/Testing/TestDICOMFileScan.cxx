// SPDX-License-Identifier: BSD-3-Clause
// The DICOM file walker on files built byte by byte: what it reads from a whole file, and that a
// file cut anywhere, or with corrupt items, is reported and never read past its end.
#include "tubemapDICOMFileScan.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

namespace
{
using Bytes = std::vector<unsigned char>;

void U16(Bytes& b, std::uint32_t v)
{
  b.push_back(static_cast<unsigned char>(v & 0xff));
  b.push_back(static_cast<unsigned char>((v >> 8) & 0xff));
}

void U32(Bytes& b, std::uint32_t v)
{
  U16(b, v & 0xffff);
  U16(b, v >> 16);
}

// Explicit VR little endian element; long-form VRs (OB, OW, SQ, UN, ...) get 32-bit lengths.
void Element(Bytes& b, std::uint32_t group, std::uint32_t element, const char* vr,
  const std::string& value, bool longForm = false)
{
  U16(b, group);
  U16(b, element);
  b.push_back(static_cast<unsigned char>(vr[0]));
  b.push_back(static_cast<unsigned char>(vr[1]));
  if (longForm)
  {
    U16(b, 0);
    U32(b, static_cast<std::uint32_t>(value.size()));
  }
  else
  {
    U16(b, static_cast<std::uint32_t>(value.size()));
  }
  b.insert(b.end(), value.begin(), value.end());
}

std::string US(std::uint32_t v)
{
  return std::string{ static_cast<char>(v & 0xff), static_cast<char>(v >> 8) };
}

// Item, item delimiter or sequence delimiter tag (no VR in any transfer syntax).
void Tag(Bytes& b, std::uint32_t element, std::uint32_t length)
{
  U16(b, 0xfffe);
  U16(b, element);
  U32(b, length);
}

constexpr std::uint32_t Undefined = 0xffffffffu;

// Preamble, file meta information with the transfer syntax, and the header elements of a 2 x 2
// slice of 16-bit pixels (with a sequence of undefined length in front, when asked).
Bytes Header(const std::string& syntax, bool withSequence = false)
{
  Bytes b(128, 0);
  b.insert(b.end(), { 'D', 'I', 'C', 'M' });
  std::string uid = syntax;
  if (uid.size() % 2)
  {
    uid.push_back('\0');
  }
  Element(b, 0x0002, 0x0010, "UI", uid);
  if (withSequence)
  {
    // ReferencedImageSequence: one item of undefined length holding one element.
    U16(b, 0x0008);
    U16(b, 0x1140);
    b.push_back('S');
    b.push_back('Q');
    U16(b, 0);
    U32(b, Undefined);
    Tag(b, 0xe000, Undefined);
    Element(b, 0x0008, 0x1155, "UI", std::string("1.2.9\0", 6));
    Tag(b, 0xe00d, 0);
    Tag(b, 0xe0dd, 0);
  }
  Element(b, 0x0010, 0x0020, "LO", "PAT1");
  Element(b, 0x0020, 0x000e, "UI", std::string("1.2.3\0", 6));
  Element(b, 0x0020, 0x0032, "DS", "1\\-2.5\\30");
  Element(b, 0x0028, 0x0010, "US", US(2));
  Element(b, 0x0028, 0x0011, "US", US(2));
  Element(b, 0x0028, 0x0100, "US", US(16));
  return b;
}

const char* const kExplicit = "1.2.840.10008.1.2.1";
const char* const kJPEG2000 = "1.2.840.10008.1.2.4.90";

Bytes NativeFile(bool withSequence = false)
{
  Bytes b = Header(kExplicit, withSequence);
  Element(b, 0x7fe0, 0x0010, "OW", std::string(8, '\x01'), true);
  return b;
}

// Encapsulated pixel data: the offset table and `fragments` fragments of 4 bytes, delimited.
Bytes EncapsulatedFile(int fragments)
{
  Bytes b = Header(kJPEG2000);
  U16(b, 0x7fe0);
  U16(b, 0x0010);
  b.push_back('O');
  b.push_back('B');
  U16(b, 0);
  U32(b, Undefined);
  Tag(b, 0xe000, 0); // basic offset table, empty
  for (int f = 0; f < fragments; ++f)
  {
    Tag(b, 0xe000, 4);
    b.insert(b.end(), { 1, 2, 3, 4 });
  }
  Tag(b, 0xe0dd, 0);
  return b;
}
}

TEST(DICOMFileScan, ReadsAWholeFile)
{
  for (bool sequence : { false, true })
  {
    const tubemap::DICOMFileScan s = tubemap::ScanDICOMBytes(NativeFile(sequence));
    EXPECT_TRUE(s.IsDICOM);
    EXPECT_EQ(s.Problem, "");
    EXPECT_EQ(s.PixelProblem, "");
    EXPECT_TRUE(s.HasPixelData);
    EXPECT_EQ(s.TransferSyntax, kExplicit);
    EXPECT_EQ(s.Rows, 2);
    EXPECT_EQ(s.Columns, 2);
    EXPECT_EQ(s.SeriesUID, "1.2.3") << "the NUL padding is trimmed";
    EXPECT_EQ(s.PatientID, "PAT1");
    ASSERT_TRUE(s.HasPosition);
    EXPECT_EQ(s.Position[0], 1.0);
    EXPECT_EQ(s.Position[1], -2.5);
    EXPECT_EQ(s.Position[2], 30.0);
  }
}

TEST(DICOMFileScan, NotDICOMWithoutThePreamble)
{
  Bytes b = NativeFile();
  b[129] = 'X';
  EXPECT_FALSE(tubemap::ScanDICOMBytes(b).IsDICOM);
  EXPECT_FALSE(tubemap::ScanDICOMBytes(Bytes(100, 0)).IsDICOM);
  const tubemap::DICOMFileScan missing = tubemap::ScanDICOMFile("/nonexistent/tubemap/slice.dcm");
  EXPECT_FALSE(missing.IsDICOM);
  EXPECT_EQ(missing.Problem, "");
}

TEST(DICOMFileScan, TruncatedPixelDataIsNamed)
{
  Bytes b = NativeFile();
  b.resize(b.size() - 3);
  const tubemap::DICOMFileScan s = tubemap::ScanDICOMBytes(b);
  EXPECT_FALSE(s.HasPixelData);
  EXPECT_EQ(s.Problem, "is truncated: its pixel data needs 8 bytes, the file holds 5");
  EXPECT_EQ(s.PixelProblem, s.Problem);
}

TEST(DICOMFileScan, EveryCutIsReported)
{
  // A file cut after any byte past the preamble has a problem (structural, or no usable pixel
  // data); none is read as whole.
  for (const Bytes& whole : { NativeFile(false), NativeFile(true), EncapsulatedFile(2) })
  {
    for (std::size_t size = 132; size < whole.size(); ++size)
    {
      const Bytes cut(whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(size));
      const tubemap::DICOMFileScan s = tubemap::ScanDICOMBytes(cut);
      EXPECT_TRUE(s.IsDICOM) << size;
      EXPECT_FALSE(s.HasPixelData) << "cut to " << size << " of " << whole.size() << " bytes";
      EXPECT_TRUE(!s.Problem.empty() || !s.PixelProblem.empty()) << size;
    }
  }
}

TEST(DICOMFileScan, EncapsulatedPixelData)
{
  const tubemap::DICOMFileScan whole = tubemap::ScanDICOMBytes(EncapsulatedFile(2));
  EXPECT_TRUE(whole.HasPixelData);
  EXPECT_EQ(whole.Problem, "");
  EXPECT_EQ(whole.TransferSyntax, kJPEG2000);

  const tubemap::DICOMFileScan none = tubemap::ScanDICOMBytes(EncapsulatedFile(0));
  EXPECT_FALSE(none.HasPixelData);
  EXPECT_EQ(none.Problem, "");
  EXPECT_EQ(none.PixelProblem, "has no compressed frame in its pixel data (only the offset table)");

  Bytes noDelimiter = EncapsulatedFile(1);
  noDelimiter.resize(noDelimiter.size() - 8);
  const tubemap::DICOMFileScan cut = tubemap::ScanDICOMBytes(noDelimiter);
  EXPECT_EQ(cut.Problem,
    "is truncated: its compressed pixel data stops after 2 fragment(s), before the sequence "
    "delimiter");

  Bytes corrupt = EncapsulatedFile(1);
  corrupt[corrupt.size() - 20 + 2] = 0x11; // the fragment tag (20 bytes from the end): (FFFE,E011)
  const tubemap::DICOMFileScan bad = tubemap::ScanDICOMBytes(corrupt);
  EXPECT_NE(bad.Problem.find("has corrupt compressed pixel data (item (FFFE,E011)"), std::string::npos)
    << bad.Problem;
}

TEST(DICOMFileScan, TrimsPadding)
{
  EXPECT_EQ(tubemap::TrimDICOMValue(std::string(" 1.2.840\0", 9)), "1.2.840");
  EXPECT_EQ(tubemap::TrimDICOMValue(std::string("\0\0", 2)), "");
  EXPECT_EQ(tubemap::TrimDICOMValue("HFS "), "HFS");
}
