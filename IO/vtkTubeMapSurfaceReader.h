// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapSurfaceReader
 * @brief Reads a surface mesh or a centerline by file extension: .vtp (VTK XML), .vtk (legacy
 * polydata), .stl, .obj, .ply.
 *
 * Output: vtkPolyData as stored (no cleaning: validation is vtkTubeMapMeshValidation's job).
 * Failure modes (vtkErrorMacro, empty output): no file name, a missing file, an unknown
 * extension, a file the underlying VTK reader cannot parse, a legacy file that is not polydata,
 * a file with no points.
 */
#ifndef vtkTubeMapSurfaceReader_h
#define vtkTubeMapSurfaceReader_h

#include "tubemapIOModule.h"

#include <vtkPolyDataAlgorithm.h>

#include <string>

class TUBEMAPIO_EXPORT vtkTubeMapSurfaceReader : public vtkPolyDataAlgorithm
{
public:
  static vtkTubeMapSurfaceReader* New();
  vtkTypeMacro(vtkTubeMapSurfaceReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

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
