// SPDX-License-Identifier: BSD-3-Clause
// Point location in a planar triangle mesh with a uniform grid: which triangle contains a point,
// and its barycentric coordinates. Used to evaluate phi2^-1 o h at the D1 position of every
// surface vertex (paper section 5.2).
//
// Triangles may be counter-clockwise or clockwise (barycentric coordinates use each triangle's
// own signed area); degenerate (zero-area) triangles are skipped. A point outside every triangle
// (round-off on the outer boundary) gets the nearest triangle, searched in growing rings of
// cells, with its barycentric coordinates clamped onto that triangle; Locate reports the
// distance moved. The locator keeps references to the points and triangles: they must outlive it.
#ifndef tubemapPlanarTriangleLocator_h
#define tubemapPlanarTriangleLocator_h

#include "tubemapTypes.h"

#include <Eigen/Core>

#include <vector>

namespace tubemap
{
class PlanarTriangleLocator
{
public:
  // points: 2D vertex positions; triangles index them. Throws tubemap::Error on an empty mesh,
  // an index out of range or a non-finite position.
  PlanarTriangleLocator(const Polyline2& points, const std::vector<Triangle>& triangles);

  struct Hit
  {
    Index Triangle = -1;
    Eigen::Vector3d Barycentric = Eigen::Vector3d::Zero(); // >= 0, sums to 1
    double Outside = 0.0; // distance from the query to the triangle (0 when inside)
  };

  // Triangle containing p (within a relative tolerance of 1e-12), else the nearest one.
  Hit Locate(const Vec2& p) const;

private:
  bool Barycentric(Index t, const Vec2& p, Eigen::Vector3d& w) const;
  const Polyline2& Points;
  const std::vector<Triangle>& Triangles;
  Vec2 Lo;
  double Cell = 1.0;
  int Nx = 1, Ny = 1;
  std::vector<Index> Start, Items;
};
}

#endif
