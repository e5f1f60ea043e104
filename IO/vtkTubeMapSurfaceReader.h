// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapSurfaceReader
 * @brief Reads a surface mesh or a centerline by file extension: .vtp (VTK XML), .vtk (legacy
 * polydata), .stl, .obj, .ply.
 *
 * Output: vtkPolyData as stored (no cleaning: validation is vtkTubeMapMeshValidation's job;
 * STL files are read with vtkSTLReader's point merging, so shared vertices are shared again).
 * The reader only refuses what would make later stages read out of bounds or compute with NaN.
 * Failure modes (vtkErrorMacro, empty output): no file name, a missing file, an unknown
 * extension, a file the underlying VTK reader cannot parse ("surface file 'F' could not be
 * parsed as PLY or has no points"), a legacy file that is not polydata, a file with no points,
 * and a malformed file ("surface file 'F' is malformed: ..."): a non-finite coordinate, a cell
 * referring to a point that does not exist, points without any polygon or line.
 */
#ifndef vtkTubeMapSurfaceReader_h
#define vtkTubeMapSurfaceReader_h

#include "tubemapIOModule.h"
#include "vtkTubeMapSetGet.h"

#include <vtkPolyDataAlgorithm.h>

#include <string>

class TUBEMAPIO_EXPORT vtkTubeMapSurfaceReader : public vtkPolyDataAlgorithm
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapSurfaceReader, vtkPolyDataAlgorithm);

  vtkTubeMapSetGetStringMacro(FileName);

  /// True when the extension is one this reader handles.
  static bool CanReadFile(const char* fileName);

protected:
  vtkTubeMapSurfaceReader();
  ~vtkTubeMapSurfaceReader() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkTubeMapSurfaceReader(const vtkTubeMapSurfaceReader&) = delete;
  void operator=(const vtkTubeMapSurfaceReader&) = delete;

  std::string FileName;
};

#endif
