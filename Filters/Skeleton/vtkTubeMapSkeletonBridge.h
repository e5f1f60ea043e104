// SPDX-License-Identifier: BSD-3-Clause
// Private helpers of the skeleton filters: skeleton records <-> polylines with point data
// (Radius, ArcLength, OriginalIndex, and for projected skeletons Position3D), and the view
// plane as field data. Not wrapped, not installed (it includes the core's Eigen types).
#ifndef vtkTubeMapSkeletonBridge_h
#define vtkTubeMapSkeletonBridge_h

#include "tubemapPatientOrientation.h"
#include "tubemapSkeletonLayout.h"
#include "tubemapSkeletonTypes.h"

#include <vtkSmartPointer.h>

class vtkDataObject;
class vtkFieldData;
class vtkPolyData;

namespace tubemap
{
namespace vtkbridge
{
// The input polyline as a 3D skeleton: its points, the Radius point array when present, and
// ArcLength/OriginalIndex (taken from the input's arrays when present and valid, else computed
// as for raw points). Throws tubemap::Error naming the problem.
Skeleton3 ToSkeleton3(vtkPolyData* input);
// The input polyline as a 2D skeleton (x, y of its points; z must be 0 to within 1e-9 of the
// size, or the input is refused as not planar).
Skeleton2 ToSkeleton2(vtkPolyData* input);
// The 3D points the projected skeleton came from (its Position3D point array). Throws when
// the array is missing: the input was not made by vtkTubeMapSkeletonProjection.
Skeleton3 SourceSkeleton3(vtkPolyData* projected);

// Polylines with the skeleton's point data.
vtkSmartPointer<vtkPolyData> FromSkeleton(const Skeleton3& skeleton);
vtkSmartPointer<vtkPolyData> FromSkeleton(const Skeleton2& skeleton);

// View plane <-> field data arrays ViewRight, ViewUp, ViewNormal.
void AddViewPlane(vtkFieldData* fd, const ViewPlane& plane);
bool GetViewPlane(vtkFieldData* fd, ViewPlane& plane);
// The view-plane properties shared by vtkTubeMapSkeletonProjection, vtkTubeMapSkeletonLayout and
// vtkTubeMapContextPreservingMap (their ViewModes enums: Supine 0, RightUp 1, Direction 2,
// Automatic 3, FromInput 4) as core layout options. FromInput reads ViewRight/ViewUp from
// planeSource's field data (nullptr: nothing connected) and becomes RightUp; portName names the
// port in the error thrown when the plane is missing.
struct ViewProperties
{
  int Mode = 0;
  const double* Right = nullptr;
  const double* Up = nullptr;
  const double* Direction = nullptr;
  const double* UpHint = nullptr;
};
void SetLayoutView(const ViewProperties& view, vtkDataObject* planeSource, const char* portName,
  SkeletonLayoutOptions& options);
// The plane those options give, except ViewMode::Automatic (which needs the skeleton).
ViewPlane FixedViewPlane(const SkeletonLayoutOptions& options);

// Copies the field data (view plane, reports of earlier steps) from input to output.
void PassFieldData(vtkPolyData* input, vtkPolyData* output);
}
}

#endif
