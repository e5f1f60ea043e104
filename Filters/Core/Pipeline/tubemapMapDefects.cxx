// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapMapDefects.h"

#include "tubemapError.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace tubemap
{
namespace
{
std::string Range(double a, double b)
{
  if (a < 0.0)
  {
    return {};
  }
  char buf[128];
  std::snprintf(buf, sizeof buf, " between skeleton arc length %.1f and %.1f mm", a, b);
  return buf;
}

MapDefect Make(const char* kind, Index count, double a, double b, const char* what)
{
  MapDefect d;
  d.Kind = kind;
  d.Count = count;
  d.ArcFrom = a;
  d.ArcTo = b;
  d.Message = std::to_string(count) + " " + what + Range(a, b);
  return d;
}
}

std::vector<MapDefect> FindMapDefects(const MapDefectInput& in)
{
  std::vector<MapDefect> out;
  if (!in.Surface || !in.Map || in.Map->size() != in.Surface->Points.size())
  {
    throw Error("map defects: the map does not match the surface");
  }
  const TriMesh& s = *in.Surface;
  const Polyline2& m = *in.Map;
  const std::vector<double>* arc =
    in.SkeletonParameter && in.SkeletonParameter->size() == m.size() ? in.SkeletonParameter : nullptr;

  // Unmapped vertices.
  Index unmapped = 0;
  double ua = std::numeric_limits<double>::infinity(), ub = -ua;
  std::vector<char> finite(m.size());
  for (size_t v = 0; v < m.size(); ++v)
  {
    finite[v] = std::isfinite(m[v].x()) && std::isfinite(m[v].y());
    if (!finite[v])
    {
      ++unmapped;
      if (arc && std::isfinite((*arc)[v]))
      {
        ua = std::min(ua, (*arc)[v]);
        ub = std::max(ub, (*arc)[v]);
      }
    }
  }
  if (unmapped > 0)
  {
    out.push_back(Make("unmapped_vertices", unmapped, std::isfinite(ua) ? ua : -1, ub,
      "surface vertices without a map position"));
  }

  // Orientation and area of every map triangle.
  std::vector<double> area(s.Triangles.size(), 0.0);
  double total = 0.0, totalAbs = 0.0;
  for (size_t t = 0; t < s.Triangles.size(); ++t)
  {
    const Triangle& tri = s.Triangles[t];
    if (!finite[static_cast<size_t>(tri[0])] || !finite[static_cast<size_t>(tri[1])] ||
      !finite[static_cast<size_t>(tri[2])])
    {
      area[t] = std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    const Vec2& a = m[static_cast<size_t>(tri[0])];
    const Vec2& b = m[static_cast<size_t>(tri[1])];
    const Vec2& c = m[static_cast<size_t>(tri[2])];
    area[t] = 0.5 * ((b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x()));
    total += area[t];
    totalAbs += std::abs(area[t]);
  }
  const double sign = total < 0.0 ? -1.0 : 1.0;
  // 3D areas: "crushed" is relative to each triangle's own area, scaled by the map's overall
  // area ratio.
  std::vector<double> area3(s.Triangles.size(), 0.0);
  double total3 = 0.0;
  for (size_t t = 0; t < s.Triangles.size(); ++t)
  {
    const Triangle& tri = s.Triangles[t];
    const Vec3& a = s.Points[static_cast<size_t>(tri[0])];
    const Vec3& b = s.Points[static_cast<size_t>(tri[1])];
    const Vec3& c = s.Points[static_cast<size_t>(tri[2])];
    area3[t] = 0.5 * (b - a).cross(c - a).norm();
    if (std::isfinite(area[t]) && std::isfinite(area3[t]))
    {
      total3 += area3[t];
    }
  }
  const double ratio = total3 > 0.0 ? totalAbs / total3 : 0.0;
  Index flipped = 0, zero = 0;
  double fa = std::numeric_limits<double>::infinity(), fb = -fa, za = fa, zb = -fa;
  for (size_t t = 0; t < s.Triangles.size(); ++t)
  {
    if (!std::isfinite(area[t]))
    {
      continue;
    }
    const bool isZero = std::abs(area[t]) <= in.ZeroAreaRelative * ratio * area3[t];
    const bool isFlipped = !isZero && area[t] * sign < 0.0;
    if (!isZero && !isFlipped)
    {
      continue;
    }
    (isZero ? zero : flipped) += 1;
    double& lo = isZero ? za : fa;
    double& hi = isZero ? zb : fb;
    if (arc)
    {
      for (Index v : s.Triangles[t])
      {
        const double x = (*arc)[static_cast<size_t>(v)];
        if (std::isfinite(x))
        {
          lo = std::min(lo, x);
          hi = std::max(hi, x);
        }
      }
    }
  }
  if (flipped > 0)
  {
    out.push_back(Make("flipped_triangles", flipped, std::isfinite(fa) ? fa : -1, fb,
      "flipped map triangles (the map folds over itself)"));
  }
  if (zero > 0)
  {
    out.push_back(Make("zero_area_triangles", zero, std::isfinite(za) ? za : -1, zb,
      "zero-area map triangles (wall collapsed to nothing)"));
  }
  // Counts of the 2D construction: no place on the skeleton (-1, -1).
  const struct
  {
    const char* Kind;
    Index Count;
    const char* What;
  } counted[] = {
    { "skeleton_self_intersections", in.SkeletonSelfIntersections,
      "self-intersections of the 2D skeleton" },
    { "boundary_self_intersections", in.BoundarySelfIntersections,
      "self-intersections of the 2D boundary" },
    { "rectangle_folds", in.RectangleFolds,
      "folded triangles left in the surface's Ricci-flow rectangle" },
    { "target_folds", in.TargetFolds, "folded triangles left in the deformed target domain" },
  };
  for (const auto& c : counted)
  {
    if (c.Count > 0)
    {
      out.push_back(Make(c.Kind, c.Count, -1, -1, c.What));
    }
  }
  return out;
}

std::string DescribeMapDefects(const std::vector<MapDefect>& defects)
{
  std::string s;
  for (const MapDefect& d : defects)
  {
    s += (s.empty() ? "" : "; ") + d.Message;
  }
  return s;
}
}
