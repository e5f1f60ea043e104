// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapSelfIntersections.h"

#include "tubemapError.h"
#include "tubemapPredicates2D.h"

#include <algorithm>
#include <cmath>

namespace tubemap
{
namespace
{
Index SegmentCountOf(Index n, bool closed)
{
  if (closed)
  {
    return n < 3 ? 0 : n;
  }
  return n < 2 ? 0 : n - 1;
}

void CheckFinite(const Polyline2& points)
{
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    if (!std::isfinite(points[i].x()) || !std::isfinite(points[i].y()))
    {
      throw Error("polyline point " + std::to_string(i) + " has a non-finite coordinate");
    }
  }
}

// Visits every intersecting pair (s, t), s < t; visit returns true to stop.
template <class F>
void ForEachIntersection(const Polyline2& points, bool closed, F&& visit)
{
  CheckFinite(points);
  const Index n = static_cast<Index>(points.size());
  const Index m = SegmentCountOf(n, closed);
  if (m < 2)
  {
    return;
  }
  SegmentGrid grid;
  grid.Build(points, closed);
  for (Index s = 0; s < m; ++s)
  {
    const Vec2& a = points[s];
    const Vec2& b = points[(s + 1) % n];
    const Vec2 lo = a.cwiseMin(b), hi = a.cwiseMax(b);
    const bool stop = grid.Visit(lo, hi, [&](Index t) {
      if (t <= s)
      {
        return false;
      }
      if (PolylineSegmentsIntersect(points, s, t, closed))
      {
        return visit(s, t);
      }
      return false;
    });
    if (stop)
    {
      return;
    }
  }
}
}

bool PolylineSegmentsIntersect(const Polyline2& points, Index s, Index t, bool closed)
{
  const Index n = static_cast<Index>(points.size());
  const Index m = SegmentCountOf(n, closed);
  if (s < 0 || t < 0 || s >= m || t >= m || s == t)
  {
    return false;
  }
  if (s > t)
  {
    std::swap(s, t);
  }
  const Vec2& a = points[s];
  const Vec2& b = points[(s + 1) % n];
  const Vec2& c = points[t];
  const Vec2& d = points[(t + 1) % n];
  if (t == s + 1)
  {
    // Consecutive: they share b == c.
    return AdjacentSegmentsOverlap(a, b, d);
  }
  if (closed && s == 0 && t == m - 1)
  {
    // The closing segment and the first one share point 0.
    return AdjacentSegmentsOverlap(c, a, b);
  }
  return SegmentsIntersect(a, b, c, d);
}

std::vector<SelfIntersection> FindSelfIntersections(const Polyline2& points, bool closed)
{
  std::vector<SelfIntersection> out;
  const Index n = static_cast<Index>(points.size());
  ForEachIntersection(points, closed, [&](Index s, Index t) {
    SelfIntersection x;
    x.SegmentA = s;
    x.SegmentB = t;
    const SegmentMeeting m =
      SegmentIntersectionPoint(points[s], points[(s + 1) % n], points[t], points[(t + 1) % n]);
    x.Point = m.Point;
    x.ParamA = m.ParamA;
    x.ParamB = m.ParamB;
    out.push_back(x);
    return false;
  });
  std::sort(out.begin(), out.end(), [](const SelfIntersection& l, const SelfIntersection& r) {
    return l.SegmentA != r.SegmentA ? l.SegmentA < r.SegmentA : l.SegmentB < r.SegmentB;
  });
  return out;
}

Index CountSelfIntersections(const Polyline2& points, bool closed)
{
  Index count = 0;
  ForEachIntersection(points, closed, [&](Index, Index) {
    ++count;
    return false;
  });
  return count;
}

bool HasSelfIntersections(const Polyline2& points, bool closed)
{
  bool found = false;
  ForEachIntersection(points, closed, [&](Index, Index) {
    found = true;
    return true;
  });
  return found;
}

void SegmentIntersections(
  const Polyline2& points, const SegmentGrid& grid, Index s, std::vector<Index>& hits)
{
  const Index n = static_cast<Index>(points.size());
  if (s < 0 || s + 1 >= n)
  {
    return;
  }
  const Vec2& a = points[s];
  const Vec2& b = points[s + 1];
  grid.Visit(a.cwiseMin(b), a.cwiseMax(b), [&](Index t) {
    if (t != s && PolylineSegmentsIntersect(points, s, t, false))
    {
      hits.push_back(t);
    }
    return false;
  });
}

namespace
{
// Does the (new) segment [a,b], standing for segment `self`, meet any grid segment other than
// those in [skipLo, skipHi]?
bool NewSegmentHits(const Polyline2& points, const SegmentGrid& grid, const Vec2& a,
  const Vec2& b, Index skipLo, Index skipHi)
{
  return grid.Visit(a.cwiseMin(b), a.cwiseMax(b), [&](Index t) {
    if (t >= skipLo && t <= skipHi)
    {
      return false;
    }
    return SegmentsIntersect(a, b, points[t], points[t + 1]);
  });
}
}

bool PointMoveCreatesIntersection(
  const Polyline2& points, const SegmentGrid& grid, Index k, const Vec2& q)
{
  const Index n = static_cast<Index>(points.size());
  if (k < 0 || k >= n)
  {
    throw Error("point index out of range");
  }
  if (!std::isfinite(q.x()) || !std::isfinite(q.y()))
  {
    return true;
  }
  if (k > 0)
  {
    // New segment k-1 = [p(k-1), q]: non-adjacent ones are all but k-2, k-1, k.
    if (NewSegmentHits(points, grid, points[k - 1], q, k - 2, k))
    {
      return true;
    }
    if (k >= 2 && AdjacentSegmentsOverlap(points[k - 2], points[k - 1], q))
    {
      return true;
    }
  }
  if (k + 1 < n)
  {
    if (NewSegmentHits(points, grid, q, points[k + 1], k - 1, k + 1))
    {
      return true;
    }
    if (k + 2 < n && AdjacentSegmentsOverlap(q, points[k + 1], points[k + 2]))
    {
      return true;
    }
  }
  if (k > 0 && k + 1 < n && AdjacentSegmentsOverlap(points[k - 1], q, points[k + 1]))
  {
    return true;
  }
  return false;
}
}
