// SPDX-License-Identifier: BSD-3-Clause
// Tests of the constrained Delaunay triangulator (paper section 5.1).
#include "TriangulationChecks.h"
#include "TriangulationTestPolygons.h"
#include "tubemapConstrainedDelaunay.h"
#include "tubemapRobustPredicates.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <string>

using namespace tubemap;
using namespace tubemap::tricheck;
namespace tp = tubemap::testpoly;

namespace
{
TriangulationResult Triangulate(const Polyline2& p, bool refine, double angle = 20.0, double maxArea = 0.0)
{
  TriangulationOptions o;
  o.Refine = refine;
  o.MinAngleDegrees = angle;
  o.MaxArea = maxArea;
  return TriangulatePolygon(p, o);
}

void CheckBoth(const Polyline2& p, bool quality, double bound = 20.0)
{
  for (int rev = 0; rev < 2; ++rev)
  {
    const Polyline2 q = rev ? tp::Reversed(p) : p;
    SCOPED_TRACE(rev ? "reversed" : "as built");
    {
      SCOPED_TRACE("CDT");
      const TriangulationResult r = Triangulate(q, false);
      EXPECT_EQ(r.SteinerPoints, 0);
      EXPECT_EQ(static_cast<Index>(r.Triangles.size()), static_cast<Index>(q.size()) - 2);
      CheckTriangulation(q, r);
    }
    {
      SCOPED_TRACE("refined");
      const TriangulationResult r = Triangulate(q, true, bound);
      CheckOptions co;
      co.CheckQuality = quality;
      co.Bound = bound;
      CheckTriangulation(q, r, co);
    }
  }
}

std::string ErrorOf(const Polyline2& p)
{
  try
  {
    TriangulatePolygon(p);
  }
  catch (const Error& e)
  {
    return e.what();
  }
  return "";
}
}

TEST(TriangulationPredicates, OrientExactNearCollinear)
{
  // Points on a line y = x perturbed in the last bits: the sign must follow exact arithmetic.
  const Vec2 a(0.5, 0.5), c(12.0, 12.0);
  for (int k = -4; k <= 4; ++k)
  {
    const Vec2 b(0.5 + k * std::numeric_limits<double>::epsilon(), 0.5);
    // b = (0.5 + k eps, 0.5): left of a -> c for k > 0 ... the exact sign is -(k) * (c.y - a.y).
    const double o = predicates::Orient2D(a, c, b);
    if (k == 0)
    {
      EXPECT_EQ(o, 0.0);
    }
    else
    {
      EXPECT_EQ(o > 0, k < 0) << k;
    }
  }
  // Far-from-origin collinear points, where the naive determinant rounds.
  const Vec2 p(1e15 + 1, 1e15 + 3), q(1e15 + 2, 1e15 + 5), r(1e15 + 3, 1e15 + 7);
  EXPECT_EQ(predicates::Orient2D(p, q, r), 0.0);
}

TEST(TriangulationPredicates, InCircleExactCocircular)
{
  // Four cocircular points (integer circle x^2 + y^2 = 25) and tiny perturbations.
  const Vec2 a(5, 0), b(0, 5), c(-5, 0), d(3, -4);
  EXPECT_EQ(predicates::InCircle(a, b, c, d), 0.0);
  EXPECT_GT(predicates::InCircle(a, b, c, Vec2(3, std::nextafter(-4.0, 0.0))), 0);
  EXPECT_LT(predicates::InCircle(a, b, c, Vec2(3, std::nextafter(-4.0, -5.0))), 0);
  // Shifted far from the origin (the filter fails; the exact path decides).
  const Vec2 s(1e6 + 0.25, -3e6 + 0.5);
  EXPECT_EQ(predicates::InCircle(a + s, b + s, c + s, d + s), 0.0);
}

TEST(Triangulation, Square)
{
  const Polyline2 p = tp::Square(10.0, 1);
  const TriangulationResult r = Triangulate(p, false);
  EXPECT_EQ(r.Triangles.size(), 2u);
  CheckTriangulation(p, r);
  CheckBoth(tp::Square(10.0, 12), true);
}

TEST(Triangulation, ConvexAndNonConvex)
{
  CheckBoth(tp::RegularPolygon(7, 3.0), true);
  CheckBoth(tp::RegularPolygon(300, 50.0), true);
  CheckBoth(tp::LShape(1), true);
  CheckBoth(tp::LShape(9), true);
}

TEST(Triangulation, Comb)
{
  // Teeth 2 mm wide with 1 mm gaps: corners are 90 or 270 degrees.
  const Polyline2 raw = tp::Comb(20, 2.0, 1.0, 15.0);
  CheckBoth(raw, false); // 15 mm edges across 1-2 mm teeth: no good triangles exist
  CheckBoth(tp::Subdivide(raw, 0.5), true);
  CheckBoth(tp::Subdivide(raw, 0.5), true, 30.0);
}

TEST(Triangulation, Spiral)
{
  // Raw: 5 mm end caps beside 1 mm side edges (CDT only); subdivided caps: quality.
  CheckBoth(tp::Spiral(3.0, 12.0, 5.0, 1.0), false);
  CheckBoth(tp::Subdivide(tp::Spiral(3.0, 12.0, 5.0, 1.0), 2.0), true);
}

TEST(Triangulation, RandomStars)
{
  for (unsigned seed = 1; seed <= 8; ++seed)
  {
    SCOPED_TRACE("seed " + std::to_string(seed));
    // Raw stars with sharp spikes and long edges: CDT properties only.
    CheckBoth(tp::RandomStar(40 + 20 * static_cast<int>(seed), 5.0, 30.0, seed), false);
    // Gentler stars, boundary sampled every <= 1 mm: quality away from sharp vertices.
    CheckBoth(tp::Subdivide(tp::RandomStar(10 + 3 * static_cast<int>(seed), 12.0, 30.0, seed), 1.0), true);
  }
}

TEST(Triangulation, WigglyRibbon)
{
  const Polyline2 p = tp::Ribbon(1400.0, 30.0, 2000, 7u);
  ASSERT_EQ(p.size(), 2000u);
  CheckBoth(p, true);
  CheckBoth(tp::Ribbon(1400.0, 10.0, 2000, 3u), true);
}

TEST(Triangulation, RibbonHigherBound)
{
  CheckBoth(tp::Ribbon(1400.0, 30.0, 2000, 2u), true, 30.0);
}

TEST(Triangulation, KinkedRibbon)
{
  // Spikes of 2, 5 and 15 mm on 1.4 mm spacing: interior angles of about 70, 31 and 11 degrees.
  Polyline2 p = tp::Ribbon(1400.0, 30.0, 2000, 9u);
  tp::PushOutward(p, 300, 5.0);
  tp::PushOutward(p, 700, 15.0);
  tp::PushOutward(p, 1500, 2.0);
  CheckBoth(p, true);
}

TEST(Triangulation, FarFromOriginAndTinyScale)
{
  // Exact predicates decide the near-degenerate cases that a shift or a scale creates.
  Polyline2 far = tp::Ribbon(400.0, 20.0, 600, 4u);
  for (Vec2& q : far)
  {
    q += Vec2(1e6, -2e6);
  }
  CheckBoth(far, true);
  Polyline2 tiny = tp::Subdivide(tp::LShape(1), 1.0);
  for (Vec2& q : tiny)
  {
    q *= 1e-6;
  }
  CheckBoth(tiny, true);
}

TEST(Triangulation, SliverInput)
{
  // A nearly degenerate triangle: one triangle, nothing to refine (its angles are input angles).
  const Polyline2 p{ Vec2(0, 0), Vec2(1, 0), Vec2(0.5, 1e-12) };
  const TriangulationResult r = Triangulate(p, true);
  ASSERT_EQ(r.Triangles.size(), 1u);
  EXPECT_EQ(r.SteinerPoints, 0);
  CheckTriangulation(p, r);
}

TEST(Triangulation, NoRefinementWithoutBounds)
{
  const Polyline2 p = tp::Square(10.0, 5);
  const TriangulationResult r = Triangulate(p, true, 0.0, 0.0);
  EXPECT_EQ(r.SteinerPoints, 0);
  CheckTriangulation(p, r);
}

TEST(Triangulation, MaxArea)
{
  const Polyline2 p = tp::Square(10.0, 10);
  const TriangulationResult r = Triangulate(p, true, 20.0, 0.5);
  CheckOptions co;
  co.CheckQuality = true;
  CheckTriangulation(p, r, co);
  double biggest = 0;
  for (const Triangle& t : r.Triangles)
  {
    const Vec2 b = r.Points[t[1]] - r.Points[t[0]], c = r.Points[t[2]] - r.Points[t[0]];
    biggest = std::max(biggest, 0.5 * (b.x() * c.y() - b.y() * c.x()));
  }
  EXPECT_LE(biggest, 0.5);
}

TEST(Triangulation, MaxSteinerPointsBoundsWork)
{
  const Polyline2 p = tp::Square(10.0, 10);
  TriangulationOptions o;
  o.MaxArea = 0.001;
  o.MaxSteinerPoints = 50;
  const TriangulationResult r = TriangulatePolygon(p, o);
  EXPECT_EQ(r.SteinerPoints, 50);
  CheckTriangulation(p, r);
}

TEST(Triangulation, ProgressAndAbort)
{
  const Polyline2 p = tp::Ribbon(1400.0, 30.0, 1000, 3u);
  double last = -1;
  bool monotone = true;
  TriangulatePolygon(p, {}, [&](double f) {
    monotone = monotone && f >= last && f <= 1.0;
    last = f;
    return true;
  });
  EXPECT_TRUE(monotone);
  EXPECT_EQ(last, 1.0);
  EXPECT_THROW(TriangulatePolygon(p, {}, [](double f) { return f < 0.05; }), Aborted);
}

TEST(TriangulationBadInput, TooFewPoints)
{
  Polyline2 p{ Vec2(0, 0), Vec2(1, 0) };
  EXPECT_NE(ErrorOf(p).find("at least 3"), std::string::npos) << ErrorOf(p);
  EXPECT_NE(ErrorOf(Polyline2{}).find("0 points"), std::string::npos);
}

TEST(TriangulationBadInput, NonFinite)
{
  Polyline2 p = tp::Square(1.0, 2);
  p[3].y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(ErrorOf(p).find("point 3 is not finite"), std::string::npos) << ErrorOf(p);
  p[3].y() = std::numeric_limits<double>::infinity();
  EXPECT_NE(ErrorOf(p).find("not finite"), std::string::npos) << ErrorOf(p);
}

TEST(TriangulationBadInput, DuplicatePoints)
{
  Polyline2 p = tp::Square(1.0, 2);
  p.insert(p.begin() + 2, p[2]);
  EXPECT_NE(ErrorOf(p).find("repeated consecutive points 2 and 3"), std::string::npos) << ErrorOf(p);
  Polyline2 q = tp::Square(1.0, 2);
  q.push_back(q[0]);
  EXPECT_NE(ErrorOf(q).find("do not repeat the first point"), std::string::npos) << ErrorOf(q);
  // A non-consecutive repeat touches itself: not simple.
  Polyline2 t{ Vec2(0, 0), Vec2(2, 0), Vec2(1, 1), Vec2(2, 2), Vec2(0, 2), Vec2(1, 1) };
  EXPECT_NE(ErrorOf(t).find("not simple"), std::string::npos) << ErrorOf(t);
}

TEST(TriangulationBadInput, NotSimple)
{
  const Polyline2 eight{ Vec2(0, 0), Vec2(1, 1), Vec2(2, 0), Vec2(2, 1), Vec2(1, 0), Vec2(0, 1) };
  EXPECT_NE(ErrorOf(eight).find("not simple"), std::string::npos) << ErrorOf(eight);
  const Polyline2 bow{ Vec2(0, 0), Vec2(1, 1), Vec2(1, 0), Vec2(0, 1) };
  EXPECT_NE(ErrorOf(bow).find("edge 0 (points 0-1) and edge 2 (points 2-3) intersect"), std::string::npos)
    << ErrorOf(bow);
  // A spike folding back onto its own edge.
  const Polyline2 fold{ Vec2(0, 0), Vec2(2, 0), Vec2(1, 0), Vec2(1, 1) };
  EXPECT_NE(ErrorOf(fold).find("not simple"), std::string::npos) << ErrorOf(fold);
  // A vertex touching a far edge.
  const Polyline2 touch{ Vec2(0, 0), Vec2(4, 0), Vec2(4, 4), Vec2(2, 0), Vec2(0, 4) };
  EXPECT_NE(ErrorOf(touch).find("not simple"), std::string::npos) << ErrorOf(touch);
  // A self-crossing ribbon (one side pushed through the other).
  Polyline2 r = tp::Ribbon(400.0, 20.0, 600, 5u);
  r[100] = r[r.size() - 100];
  EXPECT_NE(ErrorOf(r).find("not simple"), std::string::npos) << ErrorOf(r);
}

TEST(TriangulationBadInput, ZeroAreaAndOptions)
{
  const Polyline2 line{ Vec2(0, 0), Vec2(1, 0), Vec2(2, 0) };
  EXPECT_NE(ErrorOf(line).find("zero area"), std::string::npos) << ErrorOf(line);
  TriangulationOptions o;
  o.MinAngleDegrees = 50;
  EXPECT_THROW(TriangulatePolygon(tp::Square(1.0, 1), o), Error);
  o.MinAngleDegrees = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(TriangulatePolygon(tp::Square(1.0, 1), o), Error);
  o = {};
  o.MaxArea = -1;
  EXPECT_THROW(TriangulatePolygon(tp::Square(1.0, 1), o), Error);
}
