// SPDX-License-Identifier: BSD-3-Clause
// Private helpers of the surface filters: the sliced disk (tubemap::SlicedSurface) as a
// vtkPolyData with point data (OriginalVertexId, SideLabel, CornerId) and field data (boundary
// loop, cut path, corners), and back. Not wrapped, not installed.
#ifndef vtkTubeMapSurfaceBridge_h
#define vtkTubeMapSurfaceBridge_h

#include "tubemapSkeletalCorrespondenceRecord.h"
#include "tubemapSurfaceSlicing.h"

#include <vtkSmartPointer.h>

#include <string>

class vtkFieldData;
class vtkInformationVector;
class vtkPolyData;

namespace tubemap
{
namespace vtkbridge
{
// Field-data names of the sliced disk's connectivity records (vtkIdTypeArray each).
constexpr const char* BoundaryLoopName = "BoundaryLoop";         // disk ids, loop order
constexpr const char* CutPathName = "CutPath";                   // closed-mesh ids
constexpr const char* CutPathDuplicateName = "CutPathDuplicate"; // disk ids of the duplicates
constexpr const char* CornersName = "Corners";                   // disk ids of corners 0..3
constexpr const char* RemovedFacesName = "RemovedFaces";         // closed-mesh face ids

vtkSmartPointer<vtkPolyData> FromSlicedSurface(const SlicedSurface& sliced);

// The polydata on input port `port` (a step's second input is optional to the pipeline but not
// to the step); throws tubemap::Error "no <what> on input port <port> (<hint>)" when nothing is
// there.
vtkPolyData* RequirePolyData(vtkInformationVector** inputs, int port, const std::string& what,
  const std::string& hint = "");
// The 3D centerline on input port 1 of the steps that take one beside the disk.
vtkPolyData* RequireCenterline3D(vtkInformationVector** inputs);

// Gives `out` (a shallow copy of an input) field data of its own, a deep copy of `from`'s, and
// returns it: a step's figures must not land in the upstream data's field data.
vtkFieldData* OwnFieldData(vtkPolyData* out, vtkPolyData* from);
// Rebuilds the record from a disk made by FromSlicedSurface; throws tubemap::Error naming the
// missing array when the input is not a sliced disk.
SlicedSurface ToSlicedSurface(vtkPolyData* disk);

// Point data of vtkTubeMapSkeletalCorrespondence's disk: the fractional index along the
// resampled 3D skeleton (0 .. m - 1) of section 4.2, NaN inside (with SkeletonParameter, mm).
constexpr const char* SkeletonIndexName = "SkeletonIndex";
// Field-data figure of vtkTubeMapSkeletalCorrespondence: the number of points of the centerline
// the correspondence was computed on (a later step checks it is fed the same centerline).
constexpr const char* CorrespondenceCenterlinePointsName = "Correspondence.CenterlinePoints";
constexpr const char* CorrespondencePickedName = "Correspondence.PickedPathVertices";
constexpr const char* CorrespondenceRejectedName = "Correspondence.RejectedMatches";
constexpr const char* CorrespondenceLengthName = "Correspondence.SkeletonLength"; // mm

// Stores the skeletal correspondence on a disk: point data SkeletonIndex (fractional index) and
// SkeletonParameter (mm), NaN inside; field data Correspondence.CenterlinePoints,
// .PickedPathVertices, .RejectedMatches, .SkeletonLength (mm).
void AddCorrespondence(vtkPolyData* disk, const SkeletalCorrespondence& c, Index centerlinePoints);
// Whether the disk carries a correspondence stored by AddCorrespondence.
bool HasCorrespondence(vtkPolyData* disk);
// The correspondence back (tubemap::SkeletalCorrespondenceFromVertexValues, bit for bit);
// throws tubemap::Error when it was computed for a centerline of another size than
// centerlinePoints or does not fit the disk.
SkeletalCorrespondence ToCorrespondence(
  vtkPolyData* disk, const SlicedSurface& sliced, Index centerlinePoints);
}
}

#endif
