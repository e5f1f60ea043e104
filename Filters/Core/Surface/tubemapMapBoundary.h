// SPDX-License-Identifier: BSD-3-Clause
// The whole of paper section 4 in one call: slicing (4.1), skeletal correspondence (4.2),
// radius along the skeleton (4.3) and boundary position (4.4).
//
// Inputs: a closed genus-0 outward-oriented mesh (ValidateMesh, then RepairTopology for real
// segmentations), its 3D centerline (mm, equally spaced, ordered from the end where the cut
// starts) and the 2D skeleton from the skeleton layout (paper section 3): same number of points
// and the same order as the centerline, untangled.
// Outputs: the sliced disk with its per-vertex arrays, the correspondence, the radius, and the
// simple boundary polygon whose vertex i is the disk vertex Boundary.VertexIds[i]
// (= Sliced.BoundaryLoop[i]). See each step's header for conventions and failure modes.
// The skeleton layout's spacing step (3.4) needs the radius before the final 2D skeleton
// exists; run SliceSurface, ComputeSkeletalCorrespondence and ComputeSkeletonRadius first,
// then PlaceBoundary, in that case.
#ifndef tubemapMapBoundary_h
#define tubemapMapBoundary_h

#include "tubemapBoundaryPlacement.h"
#include "tubemapSkeletalCorrespondence.h"
#include "tubemapSkeletonRadius.h"
#include "tubemapSurfaceSlicing.h"

namespace tubemap
{
struct MapBoundaryOptions
{
  SlicingOptions Slicing;
  CorrespondenceOptions Correspondence;
  RadiusOptions Radius;
  BoundaryOptions Boundary;
};

struct MapBoundary
{
  SlicedSurface Sliced;
  SkeletalCorrespondence Correspondence;
  SkeletonRadius Radius;
  BoundaryPolygon Boundary;
};

// The radius of section 4.3 measured on the surface along a centerline's own points (slice,
// correspondence, radius with options' settings), for the skeleton layout's spacing step when
// the centerline has no radius (a midline JSON). One value per centerline point, mm. Throws
// what the three steps throw.
std::vector<double> MeasureCenterlineRadius(const TriMesh& closedMesh, const Polyline3& centerline,
  const MapBoundaryOptions& options = {}, const ProgressCallback& progress = {});

// Throws tubemap::Error when the centerline and the 2D skeleton differ in size, and whatever
// the steps throw.
MapBoundary ComputeMapBoundary(const TriMesh& closedMesh, const Polyline3& centerline,
  const Polyline2& skeleton2D, const MapBoundaryOptions& options = {},
  const ProgressCallback& progress = {});
}

#endif
