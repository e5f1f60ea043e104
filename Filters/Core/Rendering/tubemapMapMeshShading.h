// SPDX-License-Identifier: BSD-3-Clause
// Per-vertex normals and mean curvature of the original 3D surface behind a flattened map, for
// the renderer's mesh modes (no volume).
//
// The map's triangles index the map points; the 3D surface is the same triangles on Position3D.
// A flattened map is a cut surface: the two sides of the cut are different map points at the
// same 3D position. Both functions therefore weld points whose 3D positions agree within
// `tolerance` (default: 1e-6 of the bounding-box diagonal) before computing, so the seam gets
// the same values as the rest of the surface; the result is per map point.
//
// Failure modes (tubemap::Error): positions of a size other than the number of map points, a
// triangle index out of range, a non-finite position referenced by a triangle.
#ifndef tubemapMapMeshShading_h
#define tubemapMapMeshShading_h

#include "tubemapTypes.h"

#include <vector>

namespace tubemap
{
// For each point, the index of its representative (the smallest index at the same 3D position
// within `tolerance` mm; tolerance < 0 = automatic). Unreferenced points map to themselves.
std::vector<Index> WeldPoints(const Polyline3& positions, const std::vector<Triangle>& triangles,
  double tolerance = -1.0);

// Area-weighted vertex normals of the welded 3D surface (unit length; zero where undefined).
// Their sign follows the triangles' orientation.
Polyline3 MapVertexNormals(const Polyline3& positions, const std::vector<Triangle>& triangles,
  double tolerance = -1.0);

// Signed mean curvature (1/mm) from the cotangent Laplacian of the welded surface:
// H = -0.5 * (Laplace-Beltrami of the position) . c, with c the unit vector from the point towards
// `cameras` (its camera position), so a bump towards the camera is positive and the inside of a
// cylinder of radius R gives -1/(2R). Boundary points of the welded surface (on an edge used by
// one triangle) take the mean of their interior neighbours (0 if none).
std::vector<double> MapMeanCurvature(const Polyline3& positions, const Polyline3& cameras,
  const std::vector<Triangle>& triangles, double tolerance = -1.0);
}

#endif
