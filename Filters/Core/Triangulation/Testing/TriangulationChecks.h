// SPDX-License-Identifier: BSD-3-Clause
// Property checks of a polygon triangulation, shared by the triangulation tests.
#ifndef TriangulationChecks_h
#define TriangulationChecks_h

#include "TriangulationTestPolygons.h"
#include "tubemapConstrainedDelaunay.h"
#include "tubemapRobustPredicates.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>
#include <vector>

namespace tubemap
{
namespace tricheck
{
namespace tp = tubemap::testpoly;

inline long double PolygonArea(const Polyline2& p)
{
  long double a = 0;
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i)
  {
    const Vec2& u = p[i];
    const Vec2& v = p[(i + 1) % n];
    a += (static_cast<long double>(u.x()) - p[0].x()) * (static_cast<long double>(v.y()) - p[0].y()) -
      (static_cast<long double>(v.x()) - p[0].x()) * (static_cast<long double>(u.y()) - p[0].y());
  }
  return a / 2;
}

inline bool InsidePolygon(const Polyline2& p, const Vec2& q)
{
  bool in = false;
  const std::size_t n = p.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++)
  {
    if ((p[i].y() > q.y()) != (p[j].y() > q.y()) &&
      q.x() < (p[j].x() - p[i].x()) * (q.y() - p[i].y()) / (p[j].y() - p[i].y()) + p[i].x())
    {
      in = !in;
    }
  }
  return in;
}

// Interior angle (degrees) of the polygon at each vertex.
inline std::vector<double> InteriorAngles(const Polyline2& p)
{
  const std::size_t n = p.size();
  const double sgn = PolygonArea(p) > 0 ? 1.0 : -1.0;
  std::vector<double> ang(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    const Vec2 u = p[(i + 1) % n] - p[i];
    const Vec2 w = p[(i + n - 1) % n] - p[i];
    double a = std::atan2(sgn * (u.x() * w.y() - u.y() * w.x()), u.dot(w));
    if (a < 0)
    {
      a += 2 * tp::Pi;
    }
    ang[i] = a * 180.0 / tp::Pi;
  }
  return ang;
}

inline double TriangleMinAngle(const Polyline2& P, const Triangle& t)
{
  double best = 180;
  for (int k = 0; k < 3; ++k)
  {
    const Vec2 u = P[t[(k + 1) % 3]] - P[t[k]];
    const Vec2 w = P[t[(k + 2) % 3]] - P[t[k]];
    best = std::min(best,
      std::atan2(std::fabs(u.x() * w.y() - u.y() * w.x()), u.dot(w)) * 180.0 / tp::Pi);
  }
  return best;
}

struct CheckOptions
{
  bool CheckQuality = false;
  double Bound = 20.0;
  double SmallInputAngle = 60.0; // see CheckTriangulation: exemption near sharp input vertices
  double NeckFactor = 0.0;       // > 0: exemption near narrow necks (see CheckTriangulation)
  bool CheckCentroids = true;
};

// Asserts every property of a triangulation of `poly` (see the test list in the header).
inline void CheckTriangulation(const Polyline2& poly, const TriangulationResult& r, const CheckOptions& o = {})
{
  const Index n = static_cast<Index>(poly.size());
  ASSERT_GE(static_cast<Index>(r.Points.size()), n);
  EXPECT_EQ(static_cast<Index>(r.Points.size()) - n, r.SteinerPoints);
  for (Index i = 0; i < n; ++i)
  {
    ASSERT_EQ(r.Points[i], poly[i]) << "input point " << i << " moved";
  }
  const Index V = static_cast<Index>(r.Points.size());
  std::map<std::pair<Index, Index>, int> directed;
  long double area = 0;
  for (const Triangle& t : r.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      ASSERT_GE(t[k], 0);
      ASSERT_LT(t[k], V);
    }
    ASSERT_GT(predicates::Orient2D(r.Points[t[0]], r.Points[t[1]], r.Points[t[2]]), 0)
      << "triangle not counter-clockwise with positive area";
    const Vec2 b = r.Points[t[1]] - r.Points[t[0]], c = r.Points[t[2]] - r.Points[t[0]];
    area += 0.5L * (static_cast<long double>(b.x()) * c.y() - static_cast<long double>(b.y()) * c.x());
    for (int k = 0; k < 3; ++k)
    {
      ASSERT_EQ(++directed[std::make_pair(t[k], t[(k + 1) % 3])], 1) << "directed edge used twice";
    }
  }
  // Edges: polygon edges once (on the interior side), all others twice (both directions).
  const bool ccw = PolygonArea(poly) > 0;
  Index edges = 0, boundary = 0;
  for (const auto& [e, cnt] : directed)
  {
    const bool twin = directed.count({ e.second, e.first }) > 0;
    const Index a = e.first, b = e.second;
    const bool polyEdge = a < n && b < n && (b == (a + 1) % n || a == (b + 1) % n);
    if (polyEdge)
    {
      EXPECT_FALSE(twin) << "polygon edge " << a << "-" << b << " has triangles on both sides";
      EXPECT_EQ(b, ccw ? (a + 1) % n : (a + n - 1) % n) << "polygon edge used outward";
      ++boundary;
      ++edges;
    }
    else
    {
      EXPECT_TRUE(twin) << "interior edge " << a << "-" << b << " has one triangle";
      if (a < b)
      {
        ++edges;
      }
    }
  }
  EXPECT_EQ(boundary, n) << "not every polygon edge is a triangle edge";
  EXPECT_EQ(V - edges + static_cast<Index>(r.Triangles.size()), 1) << "Euler characteristic";
  // Every vertex is used.
  std::vector<char> used(V, 0);
  for (const Triangle& t : r.Triangles)
  {
    used[t[0]] = used[t[1]] = used[t[2]] = 1;
  }
  for (Index v = 0; v < V; ++v)
  {
    ASSERT_TRUE(used[v]) << "vertex " << v << " unused";
  }
  const long double pa = std::fabs(PolygonArea(poly));
  EXPECT_LE(std::fabs(static_cast<double>(area - pa)), 1e-9 * static_cast<double>(pa)) << "area";
  if (o.CheckCentroids)
  {
    for (const Triangle& t : r.Triangles)
    {
      const Vec2 c = (r.Points[t[0]] + r.Points[t[1]] + r.Points[t[2]]) / 3.0;
      ASSERT_TRUE(InsidePolygon(poly, c)) << "triangle centroid outside the polygon";
    }
    for (Index v = n; v < V; ++v)
    {
      ASSERT_TRUE(InsidePolygon(poly, r.Points[v])) << "Steiner point outside";
    }
  }
  // Constrained Delaunay: across every interior edge, the opposite vertex is not strictly
  // inside the circumcircle.
  std::map<std::pair<Index, Index>, Index> opposite;
  for (const Triangle& t : r.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      opposite[{ t[(k + 1) % 3], t[(k + 2) % 3] }] = t[k];
    }
  }
  Index violations = 0;
  for (const Triangle& t : r.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      auto it = opposite.find({ t[(k + 2) % 3], t[(k + 1) % 3] });
      if (it != opposite.end() &&
        predicates::InCircle(r.Points[t[0]], r.Points[t[1]], r.Points[t[2]], r.Points[it->second]) > 0)
      {
        ++violations;
      }
    }
  }
  EXPECT_EQ(violations, 0) << "constrained Delaunay property violated";
  if (o.CheckQuality)
  {
    // Exempt: triangles with a vertex within h / sin(theta / 2) of an input vertex whose
    // interior angle theta is below SmallInputAngle (h: its longer adjacent edge), i.e. where
    // the wedge is narrower than about two boundary spacings and the fixed boundary leaves no
    // room for good triangles.
    const std::vector<double> ang = InteriorAngles(poly);
    std::vector<std::pair<Vec2, double>> sharp;
    for (Index i = 0; i < n; ++i)
    {
      if (ang[i] < o.SmallInputAngle)
      {
        const double h = std::max((poly[(i + 1) % n] - poly[i]).norm(), (poly[(i + n - 1) % n] - poly[i]).norm());
        sharp.emplace_back(poly[i], h / std::sin(ang[i] * tp::Pi / 360.0));
      }
    }
    if (o.NeckFactor > 0)
    {
      // Necks: a boundary vertex closer than NeckFactor * h to a boundary edge at least 3
      // steps away along the boundary; triangles within 2 h of it are exempt.
      for (Index i = 0; i < n; ++i)
      {
        const double h = std::max((poly[(i + 1) % n] - poly[i]).norm(), (poly[(i + n - 1) % n] - poly[i]).norm());
        double gap = std::numeric_limits<double>::infinity();
        for (Index j = 0; j < n; ++j)
        {
          const Index j1 = (j + 1) % n;
          if (std::min((j - i + n) % n, (i - j1 + n) % n) < 3)
          {
            continue;
          }
          const Vec2 e = poly[j1] - poly[j];
          const double t = std::clamp((poly[i] - poly[j]).dot(e) / e.squaredNorm(), 0.0, 1.0);
          gap = std::min(gap, (poly[j] + t * e - poly[i]).norm());
        }
        if (gap < o.NeckFactor * h)
        {
          sharp.emplace_back(poly[i], 2.0 * h);
        }
      }
    }
    double worst = 180;
    Index exempt = 0;
    for (const Triangle& t : r.Triangles)
    {
      bool near = false;
      for (int k = 0; k < 3 && !near; ++k)
      {
        for (const auto& [q, radius] : sharp)
        {
          near = near || (r.Points[t[k]] - q).norm() <= radius;
        }
      }
      if (near)
      {
        ++exempt;
        continue;
      }
      worst = std::min(worst, TriangleMinAngle(r.Points, t));
    }
    EXPECT_GE(worst, o.Bound - 1e-9) << "min angle away from small input angles (" << exempt
                                     << " of " << r.Triangles.size() << " triangles exempt)";
    EXPECT_LE(exempt, static_cast<Index>(r.Triangles.size()) / 2) << "the quality check checks too little";
    if (sharp.empty())
    {
      EXPECT_GE(r.MinAngleDegrees, o.Bound - 1e-9);
    }
  }
}

}
}

#endif
