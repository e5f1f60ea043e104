// SPDX-License-Identifier: BSD-3-Clause
// The navigation link between the 3D view and the map (what the map is for, paper sections 1
// and 7: "the user is able to identify ... where they are in the map as they navigate"):
//
//   3D -> map  a 3D point (a polyp centre, an endoscope position) is projected onto the original
//              surface (the nearest point on its triangles, or the first hit of a ray); the
//              triangle and barycentric coordinates of that surface point are applied to the
//              triangle's map positions.
//   map -> 3D  a 2D map point is located in the map's triangles; its barycentric coordinates
//              are applied to the triangle's 3D positions (the surface point) and to its cameras
//              (the skeleton point a viewer should look from, section 5.3).
//
// Inputs (the flattened mesh as the one-step filter writes it): per vertex the 2D map position,
// the original 3D position (Position3D, mm) and the camera (CameraPosition, mm); the triangles of
// the sliced mesh. The sliced mesh's seam vertices are duplicated with the same 3D position, so a
// surface point on the cut has two map images; the triangle the search meets first is used.
//
// Acceleration: a uniform grid over the 3D triangles (cell = 2 x the mean edge length, at most
// 8 cells per triangle in all) searched in growing shells with an exact stopping bound, and a
// uniform grid over the 2D map triangles (cell = 2 x the mean map edge length). Building costs
// O(T); a query costs O(triangles near the point). Both grids are immutable after construction,
// so queries may run on several threads at once.
//
// Choices where nothing is prescribed (documented and tested):
// - Ties in 3D (equidistant triangles, e.g. the seam) go to the lowest triangle id.
// - Overlapping map triangles (a flipped region of the map) : the triangle in which the point is
//   "most inside" (largest smallest barycentric coordinate) wins, lowest id on ties.
// - A map point outside every triangle but within MapSnapDistance (default 1 mm) of the map is
//   snapped to the nearest map point (its distance is reported); farther, it is outside the map
//   and the result is invalid (Valid = false, every output NaN, Triangle = -1).
// - A 3D point farther than MaxSurfaceDistance (default: no limit) from the surface, a ray that
//   hits no triangle within MaxSurfaceDistance, a zero ray direction, or a non-finite query point
//   gives an invalid result, never an exception, so one bad point does not stop a path.
#ifndef tubemapMapNavigation_h
#define tubemapMapNavigation_h

#include "tubemapError.h"
#include "tubemapTypes.h"

#include <limits>
#include <memory>
#include <vector>

namespace tubemap
{
// Array names: tubemap::ArrayNames (MapPosition, SurfacePoint, ..., NavigationValid).

struct MapNavigationOptions
{
  // Map points outside the map but at most this far from it (mm) snap to the nearest map point.
  double MapSnapDistance = 1.0;
  // 3D points (or ray hits) farther than this from the input point (mm) are invalid.
  double MaxSurfaceDistance = std::numeric_limits<double>::infinity();
};

struct MapNavigationHit
{
  bool Valid = false;
  Index Triangle = -1;        // triangle of the sliced mesh (= map triangle)
  Vec3 Barycentric = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  Vec2 Map = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());     // map position, mm
  Vec3 Surface = Vec3::Constant(std::numeric_limits<double>::quiet_NaN()); // 3D surface point, mm
  Vec3 Camera = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());  // interpolated camera, mm
  // 3D -> map: distance from the query point to Surface; map -> 3D: distance from the query to
  // the map (0 inside a triangle, up to MapSnapDistance when snapped). NaN when invalid.
  double Distance = std::numeric_limits<double>::quiet_NaN();
};

class MapNavigation
{
public:
  // map[v], surface[v], camera[v]: per vertex of the sliced mesh; triangles index them. Throws
  // tubemap::Error naming the problem: no triangle, arrays of different sizes, a triangle index
  // out of range, a non-finite position or camera, a negative or NaN option.
  MapNavigation(const Polyline2& map, const Polyline3& surface, const Polyline3& camera,
    const std::vector<Triangle>& triangles, const MapNavigationOptions& options = {});
  ~MapNavigation();
  MapNavigation(MapNavigation&&) noexcept;
  MapNavigation& operator=(MapNavigation&&) noexcept;

  // 3D -> map through the nearest point of the surface (exact, Euclidean).
  MapNavigationHit SurfaceToMap(const Vec3& point) const;
  // 3D -> map through the first surface triangle the ray origin + t direction (t > 0) meets.
  MapNavigationHit RayToMap(const Vec3& origin, const Vec3& direction) const;
  // map -> 3D: the triangle containing the map point (see the header for overlaps and snapping).
  MapNavigationHit MapToSurface(const Vec2& point) const;

  // Batch versions (results in input order); progress is reported every 4096 points and
  // tubemap::Aborted thrown when the callback asks to stop. `directions` must match `origins`.
  std::vector<MapNavigationHit> SurfaceToMap(
    const Polyline3& points, const ProgressCallback& progress) const;
  std::vector<MapNavigationHit> RayToMap(const Polyline3& origins, const Polyline3& directions,
    const ProgressCallback& progress) const;
  std::vector<MapNavigationHit> MapToSurface(
    const Polyline2& points, const ProgressCallback& progress) const;

  Index NumberOfTriangles() const;
  const MapNavigationOptions& Options() const;

private:
  struct Impl;
  std::unique_ptr<Impl> P;
};
}

#endif
