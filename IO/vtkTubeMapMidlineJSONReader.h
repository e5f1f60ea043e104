// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkTubeMapMidlineJSONReader
 * @brief Reads a midline in the GCA-Models JSON format as a polyline.
 *
 * Input: FileName, a JSON object `{"n": N, "points": [[x,y,z],...], "tangents": [...],
 * "normals": [...]}` (tangents and normals optional), parsed by the core's strict parser
 * (tubemap::ReadMidlineJSON).
 *
 * Output: vtkPolyData with one polyline through the points in file order; point data
 * "Tangents" and "Normals" (3 components) when the file has them, and ArcLength (mm).
 *
 * Failure modes (vtkErrorMacro, empty output): no file name, a missing file, malformed JSON,
 * wrong types, "n" disagreeing with the point count, NaN or infinite coordinates, fewer than 2
 * points — each named in the message with its position in the file where known.
 *
 * NewCenterlineReader(fileName): the reader a centerline file needs, so that the CLI, the
 * viewer and the examples choose it one way: this class for a midline JSON (a name ending in
 * .json), else vtkTubeMapSurfaceReader (a polyline in any surface format it reads), with the
 * file name set. The caller owns it (New semantics).
 */
#ifndef vtkTubeMapMidlineJSONReader_h
#define vtkTubeMapMidlineJSONReader_h

#include "tubemapIOModule.h"
#include "vtkTubeMapSetGet.h"

#include <vtkPolyDataAlgorithm.h>
#include <vtkWrappingHints.h>

#include <string>

class TUBEMAPIO_EXPORT vtkTubeMapMidlineJSONReader : public vtkPolyDataAlgorithm
{
public:
  vtkTubeMapDeclareAlgorithmMacro(vtkTubeMapMidlineJSONReader, vtkPolyDataAlgorithm);

  vtkTubeMapSetGetStringMacro(FileName);

  VTK_NEWINSTANCE static vtkPolyDataAlgorithm* NewCenterlineReader(const char* fileName);

protected:
  vtkTubeMapMidlineJSONReader();
  ~vtkTubeMapMidlineJSONReader() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkTubeMapMidlineJSONReader(const vtkTubeMapMidlineJSONReader&) = delete;
  void operator=(const vtkTubeMapMidlineJSONReader&) = delete;

  std::string FileName;
};

#endif
