// SPDX-License-Identifier: BSD-3-Clause
// Camera assignment for rendering the map (paper section 5.3): "the nearest boundary vertex is
// found for each inner vertex. The boundary vertex's corresponding skeleton point is then taken
// to be the camera position for that vertex."
//
// Nearest is measured in the flattened map (2D), as the paper says "in relation to the flattened
// mesh": in the map every section of the colon is a ribbon around its own part of the skeleton,
// so the nearest boundary vertex belongs to the same section even where the 3D surface folds
// back close to another loop of bowel. Boundary vertices keep their own parameter; the camera is
// the 3D centerline point at that arc length (linear interpolation between centerline points).
#ifndef tubemapMapCameras_h
#define tubemapMapCameras_h

#include "tubemapTypes.h"

#include <vector>

namespace tubemap
{
struct MapCameras
{
  Polyline3 Camera;                    // per vertex, mm
  std::vector<double> SkeletonParameter; // per vertex, mm along the 3D centerline
  std::vector<Index> NearestBoundary;  // per vertex: the boundary vertex it took its camera from
};

// `mapPositions`: per vertex 2D position in the map; `boundary`: the boundary vertex ids;
// `boundaryParameter`: per vertex arc length (mm) along `centerline` (only the boundary
// vertices' values are read). Throws tubemap::Error for empty or inconsistent input or a
// non-finite parameter on a boundary vertex.
MapCameras AssignMapCameras(const Polyline2& mapPositions, const std::vector<Index>& boundary,
  const std::vector<double>& boundaryParameter, const Polyline3& centerline);

// The point at arc length s (mm, clamped to [0, length]) along a polyline.
Vec3 PointAtArcLength(const Polyline3& line, const std::vector<double>& cumulative, double s);
}

#endif
