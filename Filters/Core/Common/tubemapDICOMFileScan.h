// SPDX-License-Identifier: BSD-3-Clause
// What the DICOM series reader (IO/vtkTubeMapDICOMSeriesReader) learns about one file before GDCM
// or ITK see it: whether it is DICOM, whether every element length stays inside the file, and the
// few header values its series checks compare. Plain C++ (no VTK, ITK, GDCM or Eigen), so that
// the reader's ITK translation unit can include it and its unit test needs nothing else.
//
// Why not GDCM: GDCM (3.0, as Debian builds it, with assertions on) aborts the whole process
// on a file cut inside its header (an assert in ExplicitDataElement::ReadPreValue), and ITK's
// series scan (GDCMSeriesFileNames) reads every file of the folder with it, so such a file
// must be found before ITK sees the folder. And GDCM reads a native (uncompressed) file cut
// inside its pixel data without an error: the element keeps its declared length (Rows x
// Columns x 2), the missing bytes read as zeros (-1024 HU after the rescale) and ITK passes the
// slice on. The declared length and the image size agree, so comparing them does not see the
// truncation; only the bytes actually in the file do. For encapsulated (compressed) data the
// fragment items are walked to the sequence delimiter: a file cut inside a fragment, or inside
// the delimiter after the last one (which the JPEG 2000 decoder does not notice), is caught.
#ifndef tubemapDICOMFileScan_h
#define tubemapDICOMFileScan_h

#include <string>
#include <vector>

namespace tubemap
{
// What ScanDICOMFile learns about one file without GDCM.
struct DICOMFileScan
{
  bool IsDICOM = false;      // "DICM" at byte 128 (files without the preamble are not judged)
  std::string Problem;       // a structural problem (truncation, corrupt items); empty if none
  bool HasPixelData = false; // a complete pixel data element was found
  std::string PixelProblem;  // why the pixel data is unusable (checked for the series' files)
  bool HasPosition = false;
  double Position[3] = { 0, 0, 0 };
  std::string TransferSyntax; // (0002,0010)
  long long Rows = 0, Columns = 0;
  // Top-level header strings the series checks compare, trimmed: SeriesInstanceUID,
  // PatientID, StudyInstanceUID, FrameOfReferenceUID, GantryDetectorTilt (empty when absent).
  std::string SeriesUID, PatientID, StudyUID, FrameUID, GantryTilt;
};

// Walks the elements of the file's bytes (file meta information, then the data set in its
// transfer syntax, sequences of undefined length item by item, up to the pixel data element).
// Problems are sentences that follow the file's name ("is truncated or corrupt: ...").
DICOMFileScan ScanDICOMBytes(std::vector<unsigned char> bytes);

// The same for a file; one that cannot be opened gives IsDICOM false, one that cannot be read
// the Problem "cannot be read".
DICOMFileScan ScanDICOMFile(const std::string& file);

// A DICOM string value without its padding: blanks and the NUL that pads UIDs, both ends.
std::string TrimDICOMValue(std::string s);
}

#endif
