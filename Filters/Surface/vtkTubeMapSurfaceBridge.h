// SPDX-License-Identifier: BSD-3-Clause
// Private helpers of the surface filters: the sliced disk (tubemap::SlicedSurface) as a
// vtkPolyData with point data (OriginalVertexId, SideLabel, CornerId) and field data (boundary
// loop, cut path, corners), and back. Not wrapped, not installed.
#ifndef vtkTubeMapSurfaceBridge_h
#define vtkTubeMapSurfaceBridge_h

#include "tubemapSurfaceSlicing.h"

#include <vtkSmartPointer.h>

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
// Rebuilds the record from a disk made by FromSlicedSurface; throws tubemap::Error naming the
// missing array when the input is not a sliced disk.
SlicedSurface ToSlicedSurface(vtkPolyData* disk);
}
}

#endif
