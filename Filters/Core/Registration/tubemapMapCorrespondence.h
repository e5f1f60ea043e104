// SPDX-License-Identifier: BSD-3-Clause
// The correspondence between the maps of a supine and a prone scan (issue 22: "a correspondence
// array on both maps"; "the navigation filter takes a point on one map to the other map and the
// other 3D wall").
//
// Per vertex (CorrespondMapVertices): a map vertex's 3D position (Position3D) is carried to the
// other scan by the registration (SupineProneRegistration::Predict supine -> prone, its exact
// inverse PredictSupine prone -> supine), then placed on the other map through the nearest point
// of the other map's wall (MapNavigation::SurfaceToMap). The result is that wall point and its
// (u, v); it is invalid when the carried point is farther than MaxWallDistance from the other
// wall (the two scans do not overlap there, e.g. a part one map cut off) or the other map has no
// triangle for it.
//
// Per map point (CarryMapPoint): the point is located on its own map (MapNavigation::MapToSurface:
// triangle and barycentric weights) and the corners' correspondences are interpolated with the
// same weights, valid when all three corners are. One exception: the other map is a cut tube, so
// a triangle whose corners land on both sides of the other map's cut has corner (u, v) a
// circumference apart while their 3D points are close; interpolating would put the point in
// the middle of the other map. Such a triangle (its corners' (u, v) spread more than
// 10 x their 3D spread + 10 mm; a triangle spans a few mm, a circumference 60-200 mm) takes the
// (u, v) of its heaviest corner (off by at most an edge) and says so (AcrossCut).
#ifndef tubemapMapCorrespondence_h
#define tubemapMapCorrespondence_h

#include "tubemapMapNavigation.h"
#include "tubemapSupineProneRegistration.h"
#include "tubemapTypes.h"

#include <limits>
#include <vector>

namespace tubemap
{
enum class RegistrationDirection
{
  SupineToProne,
  ProneToSupine
};

struct MapCorrespondenceOptions
{
  // mm: a carried point farther from the other wall is invalid. The prediction lands on the
  // other wall's binned profile (1 mm x 10 degrees), within a fold's height of its vertices.
  double MaxWallDistance = 5.0;
  int Threads = 0; // 0: the hardware's
};

// One entry per vertex of the map, in its order; NaN where invalid.
struct MapCorrespondence
{
  Polyline3 Position3D;             // the other wall's point, mm
  Polyline2 MapPosition;            // its (u, v) in the other map, mm
  std::vector<double> WallDistance; // the carried point's distance to the other wall, mm
  std::vector<unsigned char> Valid; // 1 valid, 0 not
  double ValidFraction() const;
};

// `vertices`: the map's Position3D. `other`: the navigation of the other scan's map.
MapCorrespondence CorrespondMapVertices(const SupineProneRegistration& registration,
  RegistrationDirection direction, const Polyline3& vertices, const MapNavigation& other,
  const MapCorrespondenceOptions& options = {});

struct MapToMapHit
{
  bool Valid = false;     // the point is on its map and all its triangle's corners are valid
  bool AcrossCut = false; // the triangle straddles the other map's cut (see the header)
  Vec2 OtherMap = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
  Vec3 OtherSurface = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
};

// `own`: the point located on its map (MapNavigation::MapToSurface or SurfaceToMap);
// `triangles`: that map's; `correspondence`: its vertices' (CorrespondMapVertices or the arrays
// read back from a map). Throws tubemap::Error when a triangle indexes past the correspondence.
MapToMapHit CarryMapPoint(const MapNavigationHit& own, const std::vector<Triangle>& triangles,
  const MapCorrespondence& correspondence);
}

#endif
