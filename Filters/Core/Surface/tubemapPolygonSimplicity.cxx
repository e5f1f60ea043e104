// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapPolygonSimplicity.h"

#include "tubemapSelfIntersections.h"

#include <algorithm>

namespace tubemap
{
SelfIntersections FindPolygonSelfIntersections(
  const Polyline2& points, bool closed, Index maxPairs)
{
  SelfIntersections out;
  const Index n = static_cast<Index>(points.size());
  if (closed && n > 0 && n < 3)
  {
    out.DegenerateSegments = n; // not a polygon
    return out;
  }
  const Index ns = closed ? n : std::max<Index>(0, n - 1);
  bool finite = true;
  for (Index s = 0; s < ns; ++s)
  {
    const Vec2 &a = points[s], &b = points[(s + 1) % n];
    if (!a.allFinite() || !b.allFinite())
    {
      finite = false;
      ++out.DegenerateSegments;
    }
    else if (a == b)
    {
      ++out.DegenerateSegments;
    }
  }
  if (!finite)
  {
    // Intersections of non-finite segments mean nothing; the outline is already not simple.
    return out;
  }
  // One definition of "meet" for the whole core (tubemapSelfIntersections.h).
  if (maxPairs == 0)
  {
    out.Count = CountSelfIntersections(points, closed);
    return out;
  }
  const std::vector<SelfIntersection> all = FindSelfIntersections(points, closed);
  out.Count = static_cast<Index>(all.size());
  const std::size_t keep = maxPairs < 0
    ? all.size()
    : std::min<std::size_t>(all.size(), static_cast<std::size_t>(maxPairs));
  out.Pairs.reserve(keep);
  for (std::size_t k = 0; k < keep; ++k)
  {
    out.Pairs.emplace_back(all[k].SegmentA, all[k].SegmentB);
  }
  return out;
}

bool IsSimplePolygon(const Polyline2& polygon)
{
  return polygon.size() >= 3 && FindPolygonSelfIntersections(polygon, true, 0).Simple();
}

double PolygonSignedArea2(const Polyline2& polygon)
{
  double a = 0.0;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i)
  {
    const Vec2& p = polygon[i];
    const Vec2& q = polygon[(i + 1) % n];
    a += p.x() * q.y() - p.y() * q.x();
  }
  return a;
}
}
