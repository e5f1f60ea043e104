// SPDX-License-Identifier: BSD-3-Clause
// Between the reading core (Filters/Core/Reading) and VTK: a fly-through path as
// vtkTubeMapFlyThroughPath writes it, back to the core's camera path (the coverage filter and the
// tubemap CLI read paths this one way).
#ifndef vtkTubeMapReadingBridge_h
#define vtkTubeMapReadingBridge_h

#include "tubemapFiltersModule.h"
#include "tubemapFlyThrough.h"
#include "tubemapWallCoverage.h"

class vtkCellData;
class vtkPoints;
class vtkPolyData;

namespace tubemap
{
namespace vtkbridge
{
// The cameras of `path` (its points, in order, with the point arrays CameraDirection, CameraUp,
// CameraFieldOfView and, when present, ArcLength). Throws tubemap::Error naming a missing or
// malformed array (`what` names the path in the message).
TUBEMAPFILTERS_EXPORT reading::CameraPath ToCameraPath(
  vtkPolyData* path, bool antegrade, const char* what = "camera path");

// The coverage's per-face result as cell data: Visibility (unsigned char, FaceVisibility) and
// UnseenPatchId (int: the index of the face's patch in r.Patches, -1 none).
TUBEMAPFILTERS_EXPORT void AddCoverageArrays(vtkCellData* cells, const reading::CoverageResult& r);

// The unseen patches of `r` as one vertex per patch (largest first) at its wall point, with the
// point arrays named in tubemapArrayNames.h (UnseenPatchArea, MapPosition, the camera's
// CameraPosition, CameraDirection, CameraUp, CameraFieldOfView, ArcLength, ...). `flat`: the
// wall's map positions (point for point), whose face centroid is the patch's MapPosition, as
// coverage.json's map_xy; nullptr (not a map): MapPosition NaN.
TUBEMAPFILTERS_EXPORT void PatchesToPolyData(
  const reading::CoverageResult& r, const TriMesh& wall, vtkPoints* flat, vtkPolyData* out);
}
}

#endif
