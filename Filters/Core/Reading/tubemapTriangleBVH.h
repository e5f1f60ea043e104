// SPDX-License-Identifier: BSD-3-Clause
// A bounding volume hierarchy over a triangle mesh for the reading tools' visibility queries:
// "is the segment from a camera to a wall point blocked?" and "how far is the nearest wall?".
//
// Why a BVH and not the common uniform PointGrid: occlusion needs segment-triangle
// tests along rays of up to 100 mm through a colon whose triangles vary in size by 100 x
// (decimated meshes); a median-split BVH adapts to that and to the long, thin, curved lumen,
// where a uniform grid of the bounding box is mostly empty cells. Figures: README.md.
//
// Construction: split on the longest axis of the centroids' box at the median (nth_element),
// leaves of at most 4 triangles. Queries are const and thread-safe.
#ifndef tubemapTriangleBVH_h
#define tubemapTriangleBVH_h

#include "tubemapTypes.h"

#include <vector>

namespace tubemap
{
namespace reading
{
class TriangleBVH
{
public:
  TriangleBVH() = default;
  // Copies the triangles' corners; throws tubemap::Error for an index out of range or a
  // non-finite point. An empty set is allowed (nothing ever blocks, distances are infinite).
  TriangleBVH(const Polyline3& points, const std::vector<Triangle>& triangles);

  Index Size() const { return static_cast<Index>(this->Order.size()); }

  // True when a triangle other than `skip` (-1: none) crosses the segment a + t (b - a) for
  // t in (tolerance, 1 - tolerance) (tolerance relative to the segment's length): the target
  // point b on triangle `skip` is hidden from a.
  bool SegmentBlocked(const Vec3& a, const Vec3& b, Index skip, double tolerance = 1e-7) const;

  // Distance from q to the nearest point of any triangle (infinity when empty).
  double NearestDistance(const Vec3& q) const;

private:
  struct Node
  {
    float Lo[3], Hi[3];
    int First;  // leaf: first index into Order; inner: index of the left child (right = +1)
    int Count;  // leaf: number of triangles (> 0); inner: 0
  };
  void Build(int self, int first, int count, std::vector<Vec3, Eigen::aligned_allocator<Vec3>>& centroids);

  std::vector<Node> Nodes;
  std::vector<Index> Order;                       // triangle ids, leaves' ranges
  std::vector<double> Corners;                    // 9 per triangle id: a, b - a, c - a
};
}
}

#endif
