// SPDX-License-Identifier: BSD-3-Clause
// A uniform grid over a fixed set of 3D points for exact nearest-neighbour and radius queries.
// Internal helper of the Surface part (namespace tubemap::surface); 2D points use z = 0.
//
// The cell size is chosen so that the grid has about one cell per point inside the points'
// bounding box (at most 2^21 cells per axis). Queries anywhere in space are exact: a query
// outside the box starts at its projection onto the box, and the search stops once the ring of
// cells still to visit cannot hold anything closer than the best point found (projection onto
// a convex box never increases distances, so the ring bound stays valid).
#ifndef tubemapSurfacePointGrid_h
#define tubemapSurfacePointGrid_h

#include "tubemapTypes.h"

#include <vector>

namespace tubemap
{
namespace surface
{
class PointGrid
{
public:
  PointGrid() = default;

  // Bins `points` (finite coordinates expected; the grid keeps a copy). An empty set is allowed:
  // every query then returns -1.
  explicit PointGrid(const Polyline3& points);

  Index Size() const { return static_cast<Index>(this->Points.size()); }

  // Index of the point nearest to q (smallest index on ties), -1 when the set is empty.
  // distance receives the Euclidean distance when not null.
  Index Nearest(const Vec3& q, double* distance = nullptr) const;

  // Like Nearest, but every point within (1 + relativeTolerance) of the nearest distance counts
  // as a tie, and the smallest index wins. Regular meshes have exact ties (a ring of vertices
  // around a centerline point) that round-off alone would decide, so a rotated or rescaled copy
  // of the input could pick another point; with the tolerance the choice depends on the indices
  // only (unless two distances differ by about the tolerance itself).
  Index NearestStable(const Vec3& q, double relativeTolerance = 1e-9,
    double* distance = nullptr) const;

  // Appends to `out` the indices of all points within `radius` of q (unordered).
  void WithinRadius(const Vec3& q, double radius, std::vector<Index>& out) const;

private:
  void CellOf(const Vec3& p, long long& x, long long& y, long long& z) const;

  Polyline3 Points;
  Vec3 Origin = Vec3::Zero();
  double H = 1.0;
  double InvH = 1.0;
  long long NX = 1, NY = 1, NZ = 1;
  std::vector<Index> CellStart; // CSR: points of cell c are Sorted[CellStart[c] .. CellStart[c+1])
  std::vector<Index> Sorted;
};
}
}

#endif
