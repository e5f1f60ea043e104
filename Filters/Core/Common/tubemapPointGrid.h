// SPDX-License-Identifier: BSD-3-Clause
// A uniform grid over a fixed set of 3D points for exact nearest-neighbour and radius queries,
// shared by the surface part (nearest wall vertex, skeleton point, boundary vertex), the reading
// part and the skeleton spacing (close point pairs of the 2D skeleton: 2D points use z = 0).
//
// By default the cell size is chosen so that the grid has about one cell per point inside the points'
// bounding box (at most 2^21 cells per axis). Queries anywhere in space are exact: a query
// outside the box starts at its projection onto the box, and the search stops once the ring of
// cells still to visit cannot hold anything closer than the best point found (projection onto
// a convex box never increases distances, so the ring bound stays valid).
#ifndef tubemapPointGrid_h
#define tubemapPointGrid_h

#include "tubemapTypes.h"

#include <utility>
#include <vector>

namespace tubemap
{
class PointGrid
{
public:
  PointGrid() = default;

  // Bins `points` (finite coordinates expected; the grid keeps a copy). An empty set is allowed:
  // every query then returns -1.
  explicit PointGrid(const Polyline3& points);

  // Bins `points` in cells of about `cell` (the caller's search reach, so that a Visit touches
  // few cells): the cell is widened to keep at most 2048 cells along the longest axis.
  PointGrid(const Polyline3& points, double cell);

  // The same for 2D points (z = 0).
  PointGrid(const Polyline2& points, double cell);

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

  // Calls f(i) for every point binned in the cells that meet the box q +- reach (a superset of
  // the points within reach: the caller tests distances), cell by cell in z, y, x order and by
  // increasing index inside a cell, so the visiting order depends on the grid only.
  template <class F>
  void Visit(const Vec3& q, double reach, F&& f) const
  {
    if (this->Points.empty() || !(reach >= 0.0))
    {
      return;
    }
    long long x0, y0, z0, x1, y1, z1;
    this->CellOf(q - Vec3::Constant(reach), x0, y0, z0);
    this->CellOf(q + Vec3::Constant(reach), x1, y1, z1);
    for (long long z = z0; z <= z1; ++z)
    {
      for (long long y = y0; y <= y1; ++y)
      {
        for (long long x = x0; x <= x1; ++x)
        {
          const long long c = (z * this->NY + y) * this->NX + x;
          for (Index k = this->CellStart[c]; k < this->CellStart[c + 1]; ++k)
          {
            f(this->Sorted[k]);
          }
        }
      }
    }
  }
  template <class F>
  void Visit(const Vec2& q, double reach, F&& f) const
  {
    this->Visit(Vec3(q.x(), q.y(), 0.0), reach, std::forward<F>(f));
  }

private:
  // Bins this->Points in cells of size h (set Origin first).
  void Bin(double h);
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

#endif
