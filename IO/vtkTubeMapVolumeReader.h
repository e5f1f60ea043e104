// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapVolumeReader
 * @brief Reads a NIfTI (.nii, .nii.gz), NRRD (.nrrd, .nhdr) or MetaImage (.mha, .mhd) volume
 * through ITK into DICOM patient coordinates.
 *
 * Output: vtkImageData with origin, spacing and direction matrix in patient LPS coordinates
 * (ITK converts NIfTI's RAS qform/sform to LPS), float scalars named "ImageScalars", and the
 * supine view plane as field data (ViewRight, ViewUp, ViewNormal; see
 * vtkTubeMapDICOMSeriesReader).
 *
 * Failure modes (vtkErrorMacro): no file name, a missing file, an unknown extension, a file ITK
 * cannot decode, a volume that is not 3D.
 */
#ifndef vtkTubeMapVolumeReader_h
#define vtkTubeMapVolumeReader_h

#include "tubemapIOModule.h"

#include <vtkImageAlgorithm.h>
#include <vtkNew.h>

#include <string>

class vtkImageData;

class TUBEMAPIO_EXPORT vtkTubeMapVolumeReader : public vtkImageAlgorithm
{
public:
  static vtkTubeMapVolumeReader* New();
  vtkTypeMacro(vtkTubeMapVolumeReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

  /// True when the extension is one this reader handles.
  static bool CanReadFile(const char* fileName);

protected:
  vtkTubeMapVolumeReader();
  ~vtkTubeMapVolumeReader() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkTubeMapVolumeReader(const vtkTubeMapVolumeReader&) = delete;
  void operator=(const vtkTubeMapVolumeReader&) = delete;

  bool Read();

  std::string FileName;
  vtkMTimeType ReadTime = 0;
  vtkNew<vtkImageData> Cache;
};

#endif
