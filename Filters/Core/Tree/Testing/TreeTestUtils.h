// SPDX-License-Identifier: BSD-3-Clause
// Helpers shared by the tree tests and the benchmark: seeded random 3D trees and a brute-force
// O(n^2) checker of a 2D tree layout that shares no code with tubemapTreeLayout.cxx (only the
// exact predicates of tubemapPredicates2D.h).
#ifndef TreeTestUtils_h
#define TreeTestUtils_h

#include "../../Skeleton/Testing/SkeletonTestUtils.h"
#include "tubemapCenterlineTree.h"
#include "tubemapPredicates2D.h"
#include "tubemapTreeLayout.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace tubemap
{
namespace treetest
{
// A generated tree: segments as 3D polylines, parents first, with the parent of each.
struct RandomTree
{
  std::vector<Polyline3> Segments;
  std::vector<int> Parent; // -1 for the root segment
};

inline Vec3 RandomUnit(skeltest::Random& rng)
{
  Vec3 v(rng.Normal(), rng.Normal(), rng.Normal());
  return v / v.norm();
}

// A tortuous random walk of `n` steps of 1-3 mm from `start` with initial direction `dir`
// (persistent: each step adds 0.7 of a random unit vector to the direction).
inline Polyline3 RandomWalk(skeltest::Random& rng, const Vec3& start, Vec3 dir, int n)
{
  Polyline3 p{ start };
  for (int k = 0; k < n; ++k)
  {
    dir = (dir + 0.7 * RandomUnit(rng)).normalized();
    p.push_back(p.back() + rng.Uniform(1.0, 3.0) * dir);
  }
  return p;
}

// `segments` segments (>= 1): a root walk; then, until there are enough, either a leaf gets
// two children (a bifurcation) or, when one more is needed or at random, an existing junction
// gets one more child. Children leave 20-80 degrees from their parent's end direction.
inline RandomTree MakeRandomTree(skeltest::Random& rng, int segments, int minPoints = 10,
  int maxPoints = 50)
{
  RandomTree t;
  t.Segments.push_back(
    RandomWalk(rng, Vec3::Zero(), RandomUnit(rng), rng.Int(minPoints, maxPoints)));
  t.Parent.push_back(-1);
  std::vector<int> junctions; // segments whose end has children
  auto addChild = [&](int parent) {
    const Polyline3& p = t.Segments[parent];
    const Vec3 d = (p.back() - p[p.size() - 2]).normalized();
    Vec3 axis = d.cross(RandomUnit(rng));
    axis.normalize();
    const double angle = rng.Uniform(20.0, 80.0) * 3.14159265358979323846 / 180.0;
    const Vec3 dir = Eigen::AngleAxisd(angle, axis) * d;
    t.Segments.push_back(RandomWalk(rng, p.back(), dir, rng.Int(minPoints, maxPoints)));
    t.Parent.push_back(parent);
  };
  while (static_cast<int>(t.Segments.size()) < segments)
  {
    const int need = segments - static_cast<int>(t.Segments.size());
    if (!junctions.empty() && (need == 1 || rng.Uniform() < 0.15))
    {
      addChild(junctions[rng.Int(0, static_cast<int>(junctions.size()) - 1)]);
      continue;
    }
    std::vector<int> leaves;
    for (int s = 0; s < static_cast<int>(t.Segments.size()); ++s)
    {
      if (std::find(t.Parent.begin(), t.Parent.end(), s) == t.Parent.end())
      {
        leaves.push_back(s);
      }
    }
    const int leaf = leaves[rng.Int(0, static_cast<int>(leaves.size()) - 1)];
    addChild(leaf);
    addChild(leaf);
    junctions.push_back(leaf);
  }
  return t;
}

// The graph format, explicitly (a star whose polylines all start at the centre would be read as
// shared prefixes by the automatic choice; see tubemapCenterlineTree.h).
inline CenterlineTreeOptions GraphOptions()
{
  CenterlineTreeOptions o;
  o.Format = CenterlineTreeFormat::Graph;
  return o;
}

// Graph format: every segment one polyline, reversed at random.
inline std::vector<CenterlinePolyline> GraphPolylines(skeltest::Random& rng, const RandomTree& t)
{
  std::vector<CenterlinePolyline> out;
  for (const Polyline3& s : t.Segments)
  {
    CenterlinePolyline p;
    p.Points = s;
    if (rng.Uniform() < 0.5)
    {
      std::reverse(p.Points.begin(), p.Points.end());
    }
    out.push_back(p);
  }
  return out;
}

struct LayoutCheck
{
  long long Intersections = 0; // failing edge pairs (self, shared node, or disjoint segments)
  long long Disconnected = 0;  // child start != parent end (exactly)
  double MinClearance = std::numeric_limits<double>::infinity(); // segments sharing no node
  double WorstLengthError = 0.0; // max |L2D - L3D| / L3D over the segments
};

inline double SegDist(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d)
{
  return std::min(std::min(PointSegmentDistance(a, c, d), PointSegmentDistance(b, c, d)),
    std::min(PointSegmentDistance(c, a, b), PointSegmentDistance(d, a, b)));
}

// Brute force over every pair of edges of the whole layout.
inline LayoutCheck CheckLayout(const CenterlineTree& tree, const TreeLayout& layout)
{
  LayoutCheck c;
  const std::size_t ns = tree.Segments.size();
  struct Edge
  {
    std::size_t Seg, K;
  };
  std::vector<Edge> edges;
  for (std::size_t s = 0; s < ns; ++s)
  {
    const Polyline2& p = layout.Segments[s].Points;
    for (std::size_t k = 0; k + 1 < p.size(); ++k)
    {
      edges.push_back({ s, k });
    }
    const int parent = static_cast<int>(tree.Segments[s].Parent);
    const Vec2 start = parent >= 0 ? layout.Segments[parent].Points.back()
                                   : layout.Segments[tree.Nodes[0].Children[0]].Points.front();
    c.Disconnected += p.front() == start ? 0 : 1;
    double l2 = 0.0, l3 = 0.0;
    for (std::size_t k = 0; k + 1 < p.size(); ++k)
    {
      l2 += (p[k + 1] - p[k]).norm();
      l3 += (tree.Segments[s].Points[k + 1] - tree.Segments[s].Points[k]).norm();
    }
    c.WorstLengthError = std::max(c.WorstLengthError, std::abs(l2 - l3) / l3);
  }
  auto point = [&](const Edge& e, std::size_t i) -> const Vec2& {
    return layout.Segments[e.Seg].Points[e.K + i];
  };
  auto last = [&](const Edge& e) { return e.K + 2 == layout.Segments[e.Seg].Points.size(); };
  for (std::size_t i = 0; i < edges.size(); ++i)
  {
    for (std::size_t j = i + 1; j < edges.size(); ++j)
    {
      const Edge& a = edges[i];
      const Edge& b = edges[j];
      const Vec2 &a0 = point(a, 0), &a1 = point(a, 1), &b0 = point(b, 0), &b1 = point(b, 1);
      if (a.Seg == b.Seg)
      {
        if (b.K == a.K + 1)
        {
          c.Intersections += AdjacentSegmentsOverlap(a0, a1, b1) ? 1 : 0;
        }
        else
        {
          c.Intersections += SegmentsIntersect(a0, a1, b0, b1) ? 1 : 0;
        }
        continue;
      }
      const auto& sa = tree.Segments[a.Seg];
      const auto& sb = tree.Segments[b.Seg];
      // The edges that meet at a shared node, and the node's other ends.
      bool atNode = false;
      Vec2 x, y, node;
      if (sa.StartNode == sb.StartNode && a.K == 0 && b.K == 0)
      {
        atNode = true, node = a0, x = a1, y = b1;
      }
      else if (sa.StartNode == sb.EndNode && a.K == 0 && last(b))
      {
        atNode = true, node = a0, x = a1, y = b0;
      }
      else if (sa.EndNode == sb.StartNode && last(a) && b.K == 0)
      {
        atNode = true, node = a1, x = a0, y = b1;
      }
      if (atNode)
      {
        c.Intersections += AdjacentSegmentsOverlap(x, node, y) ? 1 : 0;
        continue;
      }
      if (SegmentsIntersect(a0, a1, b0, b1))
      {
        ++c.Intersections;
        continue;
      }
      const bool share = sa.StartNode == sb.StartNode || sa.StartNode == sb.EndNode ||
        sa.EndNode == sb.StartNode;
      if (!share)
      {
        c.MinClearance = std::min(c.MinClearance, SegDist(a0, a1, b0, b1));
      }
    }
  }
  return c;
}
}
}

#endif
