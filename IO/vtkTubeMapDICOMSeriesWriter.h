// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapDICOMSeriesWriter
 * @brief Writes a volume in patient coordinates as a DICOM CT series, one file per slice, with GDCM.
 *
 * Input: vtkImageData whose origin, spacing and direction matrix place it in DICOM patient
 * coordinates (LPS, mm) and whose first scalar array holds Hounsfield units (any numeric type).
 *
 * Output: DirectoryName/slice_0000.dcm ... one CT Image Storage file per k-slice, explicit VR
 * little endian, 16-bit unsigned pixels with RescaleIntercept -1024 and RescaleSlope 1 (HU are
 * rounded and clamped to [-1024, 64511]). Tags written: PatientName/ID, StudyInstanceUID,
 * SeriesInstanceUID (one per series), FrameOfReferenceUID, SOPInstanceUID, Modality CT,
 * PatientPosition, ImagePositionPatient (per slice), ImageOrientationPatient (the first two
 * columns of the direction matrix), PixelSpacing, SliceThickness, SpacingBetweenSlices,
 * InstanceNumber, RescaleIntercept/Slope/Type, SeriesDescription.
 *
 * Parameters:
 * - DirectoryName: output folder (created if missing).
 * - PatientPosition: (0018,5100), default "HFS".
 * - SeriesDescription: default "TubeMap phantom".
 * - UIDSeed: UIDs are derived from it ("2.25." + a hash), so the same input and seed give the
 *   same files byte for byte (default 1).
 *
 * Every slice is written to a temporary name and renamed when complete, so a failed write never
 * leaves a partial file under a final name. Failure modes (vtkErrorMacro, returns 0): no input,
 * no scalars, a 2D input, a direction matrix that is not a rotation, an unwritable folder.
 */
#ifndef vtkTubeMapDICOMSeriesWriter_h
#define vtkTubeMapDICOMSeriesWriter_h

#include "tubemapIOModule.h"
#include "vtkTubeMapSetGet.h"

#include <vtkWriter.h>

#include <string>

class vtkImageData;

class TUBEMAPIO_EXPORT vtkTubeMapDICOMSeriesWriter : public vtkWriter
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapDICOMSeriesWriter, vtkWriter);

  vtkTubeMapSetGetStringMacro(DirectoryName);
  vtkTubeMapSetGetStringMacro(PatientPosition);
  vtkTubeMapSetGetStringMacro(SeriesDescription);
  vtkTubeMapSetGetMacro(UIDSeed, unsigned int);

  /// The SeriesInstanceUID of the last series written.
  const char* GetSeriesInstanceUID() { return this->WrittenSeriesUID.c_str(); }

protected:
  vtkTubeMapDICOMSeriesWriter();
  ~vtkTubeMapDICOMSeriesWriter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

private:
  vtkTubeMapDICOMSeriesWriter(const vtkTubeMapDICOMSeriesWriter&) = delete;
  void operator=(const vtkTubeMapDICOMSeriesWriter&) = delete;

  std::string DirectoryName;
  std::string PatientPosition = "HFS";
  std::string SeriesDescription = "TubeMap phantom";
  unsigned int UIDSeed = 1;
  std::string WrittenSeriesUID;
};

#endif
