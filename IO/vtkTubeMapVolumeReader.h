// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapVolumeReader
 * @brief Reads a NIfTI (.nii, .nii.gz), NRRD (.nrrd, .nhdr) or MetaImage (.mha, .mhd) volume
 * through ITK into DICOM patient coordinates.
 *
 * Output: vtkImageData with origin, spacing and direction matrix in patient LPS coordinates
 * (NIfTI's RAS world converted: x and y negated), float scalars named "ImageScalars", and the
 * supine view plane as field data (ViewRight, ViewUp, ViewNormal; see
 * vtkTubeMapDICOMSeriesReader).
 *
 * NIfTI geometry (read with niftilib; NRRD and MetaImage with ITK): a NIfTI-1 header can hold
 * three voxel-to-world maps that disagree: the sform (srow_x/y/z), the qform (quaternion,
 * qoffset and pixdim) and pixdim alone. This reader takes the one nibabel's get_best_affine()
 * takes (FSL and 3D Slicer agree): the sform if sform_code > 0, else the qform if
 * qform_code > 0, else pixdim alone (the standard's "method 1": x = pixdim[1] * i, ...; nibabel
 * would also centre the volume and flip x there). The voxel size is the length of each
 * column of that map, so pixdim is not used when the sform is: an identity sform with pixdim
 * 3 x 3 x 6 gives 1 mm voxels (ITK's own NIfTI reader takes the spacing from pixdim and
 * refuses such a file). GetGeometrySource() says which map was used. Refused, in words: a
 * sheared map (voxel axes not at 90 degrees, within 0.06 degrees), an axis of zero length.
 * Scalar datatypes only (8 to 64-bit integers, float, double), scl_slope/scl_inter applied.
 *
 * Failure modes (vtkErrorMacro): no file name, a missing file, an unknown extension, a file
 * that cannot be decoded, a volume that is not 3D, the NIfTI geometry problems above, an
 * uncompressed NIfTI shorter than its header says (checked before the voxels are allocated).
 */
#ifndef vtkTubeMapVolumeReader_h
#define vtkTubeMapVolumeReader_h

#include "tubemapIOModule.h"
#include "vtkTubeMapSetGet.h"

#include <vtkImageAlgorithm.h>
#include <vtkNew.h>

#include <string>

class vtkImageData;

class TUBEMAPIO_EXPORT vtkTubeMapVolumeReader : public vtkImageAlgorithm
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapVolumeReader, vtkImageAlgorithm);

  vtkTubeMapSetGetStringMacro(FileName);

  /// True when the extension is one this reader handles.
  static bool CanReadFile(const char* fileName);

  /// For a NIfTI file, the map its geometry came from, e.g. "sform (sform_code 1)",
  /// "qform (qform_code 1)" or "pixdim (no qform or sform)"; empty for other formats.
  const char* GetGeometrySource() { return this->Geometry.c_str(); }

protected:
  vtkTubeMapVolumeReader();
  ~vtkTubeMapVolumeReader() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkTubeMapVolumeReader(const vtkTubeMapVolumeReader&) = delete;
  void operator=(const vtkTubeMapVolumeReader&) = delete;

  bool Read();
  bool ReadNIfTI();

  std::string FileName;
  std::string Geometry;
  vtkMTimeType ReadTime = 0;
  vtkNew<vtkImageData> Cache;
};

#endif
