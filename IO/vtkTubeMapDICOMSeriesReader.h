// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapDICOMSeriesReader
 * @brief Reads one DICOM image series through ITK/GDCM into patient coordinates.
 *
 * Input: a folder (DirectoryName) holding one or more DICOM series; compressed transfer
 * syntaxes that GDCM decodes (JPEG, JPEG-LS, JPEG 2000, RLE) are read.
 *
 * Output: vtkImageData in DICOM patient coordinates (LPS, mm): origin, spacing and direction
 * matrix as the header gives them. Scalars: float, named "ImageScalars", rescaled by
 * RescaleSlope/RescaleIntercept (Hounsfield units for CT). Field data (string arrays, names
 * from tubemapArrayNames.h): PatientPosition (0018,5100), ImageOrientationPatient (0020,0037),
 * Modality (0008,0060), SeriesInstanceUID; and three double arrays with the supine view plane
 * in world coordinates: ViewRight, ViewUp, ViewNormal (the patient's coronal plane seen from
 * the front, head up, patient's right on the viewer's left; it is anatomical, so it is the
 * same for HFS, HFP, FFS, FFP, HFDL and HFDR).
 *
 * Parameters:
 * - DirectoryName: the folder (required).
 * - SeriesInstanceUID: the series to read; empty (default) picks the series with the most
 *   files. GetNumberOfSeries()/GetSeriesUID(i)/GetSeriesFileCount(i) list them after
 *   UpdateInformation().
 * - RequireCT: refuse a series whose Modality is not CT (default off, so that MR series, e.g.
 *   the orientation test data, can be read for their geometry; `tubemap map` turns it on and
 *   offers --allow-non-ct).
 *
 * Gantry tilt: a CT series acquired with a tilted gantry has sheared slices: each
 * ImagePositionPatient is shifted in the slice plane against the previous one, so the step
 * between slices is not along the normal of ImageOrientationPatient. The step measured from the
 * positions (first to last slice) decides, not GantryDetectorTilt (0018,1120), which some
 * scanners fill for series already resampled. A shift above a twentieth of a pixel over the
 * series is resampled (linear interpolation, ITK) onto the orthogonal grid of the slice axes
 * (row and column direction, their normal): same pixel spacing, the true slice spacing along
 * the normal, slice k in output slice k, the grid widened in-plane to hold every shifted slice
 * whole, the voxels no slice covers set to the series' lowest value. GetGantryTilt() gives the
 * tilt resampled, in degrees (0 when none). Refused: a tilt above 45 degrees (CT gantries tilt
 * up to about 30), slices off the straight line from the first to the last one (not one tilt).
 *
 * One series, one patient: all image files of the folder with the chosen SeriesInstanceUID
 * must agree on PatientID, StudyInstanceUID, FrameOfReferenceUID, Rows and Columns (ITK's scan
 * would split the series by image size and read its largest part), else it is refused, naming
 * the tag, its values and a file of each.
 *
 * Every file of the series is checked before anything is decoded: its pixel data element
 * (7FE0,0010) must be complete. Native (uncompressed) data must hold Rows x Columns x
 * SamplesPerPixel x BitsAllocated / 8 (x NumberOfFrames) bytes, and the file must contain them
 * (GDCM itself reads a file cut inside the pixel data without an error, the missing bytes as
 * zeros); encapsulated (compressed) data must be a sequence of fragment items, each inside the
 * file, closed by the sequence delimiter. A file that passes but does not decode (a corrupt
 * JPEG 2000 codestream) is named by decoding the slices one by one after the series read
 * failed. Limitation: corruption inside a compressed codestream that the decoder accepts
 * (flipped bits in entropy-coded data) is not detectable here. GDCM's own messages on stderr
 * are silenced while reading (the reader reports one error instead).
 *
 * Failure modes (vtkErrorMacro, empty output): missing or empty folder, a folder with no
 * DICOM image, an unknown SeriesInstanceUID, a series without PixelSpacing (0028,0030),
 * ImagePositionPatient (0020,0032) or ImageOrientationPatient (0020,0037), a series of one
 * slice, a truncated file ("DICOM file 'F' is truncated: its pixel data needs N bytes, the file
 * holds M"), a file without pixel data, an undecodable file ("DICOM file 'F' cannot be decoded
 * (transfer syntax T): ..."), a non-CT modality when RequireCT is on ("... has modality 'MR',
 * not CT"), mixed slices ("... mixes slices with different PatientID (0010,0020): ..."), a tilt
 * that cannot be resampled (above).
 */
#ifndef vtkTubeMapDICOMSeriesReader_h
#define vtkTubeMapDICOMSeriesReader_h

#include "tubemapIOModule.h"
#include "vtkTubeMapSetGet.h"

#include <vtkImageAlgorithm.h>
#include <vtkNew.h>

#include <memory>
#include <string>

class vtkImageData;

class TUBEMAPIO_EXPORT vtkTubeMapDICOMSeriesReader : public vtkImageAlgorithm
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapDICOMSeriesReader, vtkImageAlgorithm);

  vtkTubeMapSetGetStringMacro(DirectoryName);
  vtkTubeMapSetGetStringMacro(SeriesInstanceUID);
  vtkTubeMapSetGetBooleanMacro(RequireCT);

  /// The series found in the folder by the last UpdateInformation(), largest first.
  int GetNumberOfSeries();
  const char* GetSeriesUID(int i);
  int GetSeriesFileCount(int i);

  /// Header values of the series read by the last update.
  const char* GetPatientPosition() { return this->PatientPosition.c_str(); }
  const char* GetModality() { return this->Modality.c_str(); }
  /// The gantry tilt (degrees) of the series read, resampled onto an orthogonal grid; 0: none.
  vtkGetMacro(GantryTilt, double);

protected:
  vtkTubeMapDICOMSeriesReader();
  ~vtkTubeMapDICOMSeriesReader() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkTubeMapDICOMSeriesReader(const vtkTubeMapDICOMSeriesReader&) = delete;
  void operator=(const vtkTubeMapDICOMSeriesReader&) = delete;

  bool ReadSeries();

  std::string DirectoryName;
  std::string SeriesInstanceUID;
  bool RequireCT = false;
  std::string PatientPosition;
  std::string Modality;
  double GantryTilt = 0;
  std::string ReadUID;
  vtkMTimeType ReadTime = 0;
  vtkNew<vtkImageData> Cache;
  struct Internals;
  std::unique_ptr<Internals> Impl;
};

#endif
