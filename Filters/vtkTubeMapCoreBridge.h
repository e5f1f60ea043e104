// SPDX-License-Identifier: BSD-3-Clause
// Conversions between VTK data objects and the geometry core's plain types, and a bridge
// from the core's progress callback to vtkAlgorithm progress and abort.
//
// Private to TubeMap's modules (not wrapped, not installed): it includes Eigen through the
// core's headers, which the VTK wrappers must never see.
#ifndef vtkTubeMapCoreBridge_h
#define vtkTubeMapCoreBridge_h

#include "tubemapError.h"
#include "tubemapTypes.h"

#include <vtkSmartPointer.h>

#include <functional>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataArray;
class vtkDataObject;
class vtkFieldData;
class vtkInformation;
class vtkPointData;
class vtkPointSet;
class vtkPolyData;

namespace tubemap
{
namespace vtkbridge
{
// The points of the single polyline in `input`, in order. Throws tubemap::Error naming the
// problem when the input has no points, no line cell, or more than one polyline.
Polyline3 ToPolyline3(vtkPolyData* input, std::vector<Index>* pointIds = nullptr);

// Every point of `data` in id order, whatever its cells (none: an empty Polyline3).
Polyline3 PointsOf(vtkPointSet* data);

// A vtkPolyData holding one polyline through `points` (2D points get z = 0).
vtkSmartPointer<vtkPolyData> FromPolyline(const Polyline3& points);
vtkSmartPointer<vtkPolyData> FromPolyline(const Polyline2& points);

// The triangles of `input`: its triangles as they are, every other polygon triangulated (ear
// cutting, so non-convex ones too) and every triangle strip decomposed; the number of cells
// so triangulated is stored in *triangulatedCells when given. Throws tubemap::Error when there
// are no polygons or strips, or a polygon has fewer than 3 points or cannot be triangulated.
TriMesh ToTriMesh(vtkPolyData* input, Index* triangulatedCells = nullptr);
// A vtkPolyData with the mesh's points and triangles.
vtkSmartPointer<vtkPolyData> FromTriMesh(const TriMesh& mesh);

// A one-component VTK array of type ArrayT (vtkDoubleArray, vtkIdTypeArray, vtkIntArray, ...)
// named `name` holding `values` in order, each converted to the array's value type.
template <class ArrayT, class Container>
vtkSmartPointer<ArrayT> MakeArray(const char* name, const Container& values)
{
  auto array = vtkSmartPointer<ArrayT>::New();
  array->SetName(name);
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  vtkIdType i = 0;
  for (const auto& v : values)
  {
    array->SetValue(i++, static_cast<typename ArrayT::ValueType>(v));
  }
  return array;
}

// Per-point scalar array by name, or empty when absent. Throws when present with the wrong
// number of tuples or components.
std::vector<double> GetScalarArray(vtkPointData* pd, const char* name, Index expectedTuples);
// Adds (or replaces) a one- or three-component double array.
void AddScalarArray(vtkPointData* pd, const char* name, const std::vector<double>& values);
void AddVectorArray(vtkPointData* pd, const char* name, const Polyline3& values);

// Ids (vertex or face indices) as a one-component vtkIdTypeArray `name` of field data, added
// or replaced; GetIdArray reads them back into `ids` and returns false when there is no such
// array (the caller names what is missing).
void AddIdArray(vtkFieldData* fd, const char* name, const std::vector<Index>& ids);
bool GetIdArray(vtkFieldData* fd, const char* name, std::vector<Index>& ids);

// Adds or replaces a one-tuple field-data value (a figure of a step's report).
void AddFigure(vtkFieldData* fd, const char* name, double value);
// Adds or replaces a one-tuple, three-component field-data value (a point or direction).
void AddFigureVector(vtkFieldData* fd, const char* name, const Vec3& value);
// A figure added by AddFigure, or `fallback` when absent.
double GetFigure(vtkFieldData* fd, const char* name, double fallback = 0.0);

// What FillInputPortInformation sets for an optional input port (the layout filters' view
// plane source, the lumen surface's CT): the required data type and INPUT_IS_OPTIONAL. Returns 1.
int FillOptionalInputPort(vtkInformation* info, const char* dataType = "vtkDataObject");

// ParaView's VTK defaults its SMP backend to Sequential (one thread): switch to STDThread when
// the current backend is Sequential, unless VTK_SMP_BACKEND_IN_USE asks for it explicitly. The
// thread count follows VTK_SMP_MAX_THREADS (vtkSMPTools' own rule). Returns the thread count.
int EnsureThreadedBackend();

// A core progress callback mapped onto [from, to] of `algorithm`'s progress; returns false
// (so the core throws tubemap::Aborted) once the user asked the algorithm to abort.
ProgressCallback MakeProgress(vtkAlgorithm* algorithm, double from = 0.0, double to = 1.0);

// True when an algorithm feeding one of `algorithm`'s inputs has AbortExecute set: the user
// aborted it, its output is empty or partial, and a step downstream should stop quietly (an
// error about its empty input would blame the data for the user's abort).
bool UpstreamAborted(vtkAlgorithm* algorithm);

// The error forwarding of every TubeMap RequestData, written once: runs `body`. When the user
// aborted (tubemap::Aborted) the outputs are emptied and the request still succeeds (1); any
// other exception empties them and is reported as `algorithm`'s VTK error, `prefix` followed by
// its message, in vtkErrorMacro's format (the CLI and the tests read the text after "): "), and
// the request fails (0). Otherwise 1, after UpdateProgress(1.0) when finalProgress.
int RunRequest(vtkAlgorithm* algorithm, const std::vector<vtkDataObject*>& outputs,
  const std::function<void()>& body, bool finalProgress = true, const char* prefix = "");
}
}

#endif
