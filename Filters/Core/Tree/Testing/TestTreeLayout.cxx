// SPDX-License-Identifier: BSD-3-Clause
// The 2D tree layout: lengths kept, 0 intersections and the clearance by an independent
// brute-force check (TreeTestUtils.h), topology kept, angles reported, the fan fallback.
#include "TreeTestUtils.h"
#include "tubemapError.h"
#include "tubemapProjection.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tubemap
{
namespace
{
constexpr double Deg = 3.14159265358979323846 / 180.0;

CenterlineTree TreeOf(const treetest::RandomTree& r)
{
  std::vector<CenterlinePolyline> in;
  for (const Polyline3& s : r.Segments)
  {
    CenterlinePolyline p;
    p.Points = s;
    in.push_back(p);
  }
  CenterlineTreeOptions o;
  o.Format = CenterlineTreeFormat::Graph;
  return BuildCenterlineTree(in, o);
}

// Checks everything the layout promises; returns the check for further assertions.
treetest::LayoutCheck ExpectGoodLayout(const CenterlineTree& t, const TreeLayout& l,
  double clearance, const std::string& what)
{
  EXPECT_EQ(l.Segments.size(), t.Segments.size()) << what;
  for (std::size_t s = 0; s < t.Segments.size(); ++s)
  {
    EXPECT_EQ(l.Segments[s].Points.size(), t.Segments[s].Points.size()) << what;
    EXPECT_EQ(l.Segments[s].Points.front(), l.Nodes[t.Segments[s].StartNode]) << what;
    EXPECT_EQ(l.Segments[s].Points.back(), l.Nodes[t.Segments[s].EndNode]) << what;
  }
  const treetest::LayoutCheck c = treetest::CheckLayout(t, l);
  EXPECT_EQ(c.Intersections, 0) << what;
  EXPECT_EQ(c.Disconnected, 0) << what;
  EXPECT_LT(c.WorstLengthError, 1e-9) << what;
  if (clearance > 0.0)
  {
    EXPECT_GE(c.MinClearance, clearance) << what;
  }
  return c;
}
}

TEST(TreeLayout, PlanarYKeepsItsShapeAndAngles)
{
  // A Y in the coronal plane (x, z): the supine view sees it undistorted.
  treetest::RandomTree y;
  auto line = [](const Vec3& a, const Vec3& b, int n) {
    Polyline3 p;
    for (int k = 0; k < n; ++k)
      p.push_back(a + (b - a) * (static_cast<double>(k) / (n - 1)));
    return p;
  };
  y.Segments = { line(Vec3(0, 0, 0), Vec3(0, 0, 30), 16),
    line(Vec3(0, 0, 30), Vec3(-15, 0, 50), 11),
    line(Vec3(0, 0, 30), Vec3(15, 0, 50), 2) }; // a single-chord branch too
  const CenterlineTree t = TreeOf(y);
  TreeLayoutReport rep;
  const TreeLayout l = ComputeTreeLayout(t, {}, &rep);
  ExpectGoodLayout(t, l, 0.0, "Y");
  EXPECT_FALSE(rep.Fan);
  EXPECT_EQ(rep.Rotated, 0);
  EXPECT_EQ(rep.LengthenedIntersections, 0);
  ASSERT_EQ(rep.Angles.size(), 2u);
  for (const TreeJunctionAngle& a : rep.Angles)
  {
    EXPECT_NEAR(a.Angle3D, std::atan2(15.0, 20.0), 1e-9);
    EXPECT_NEAR(a.Angle2DBefore, a.Angle3D, 1e-9);
    EXPECT_NEAR(a.Angle2DAfter, a.Angle3D, 1e-9);
  }
  // Projection x' = x, y' = z.
  EXPECT_NEAR((l.Nodes[t.Segments[0].EndNode] - Vec2(0, 30)).norm(), 0.0, 1e-12);
}

TEST(TreeLayout, TrunkSeenEndOn)
{
  // The trunk runs along the supine view direction (y): its projection is one point, so
  // lengthening lays it along +x; the branches follow from its lengthened end.
  treetest::RandomTree t3;
  Polyline3 trunk, a, b;
  for (int k = 0; k <= 10; ++k)
    trunk.push_back(Vec3(0, 2.0 * k, 0));
  for (int k = 0; k <= 10; ++k)
    a.push_back(Vec3(-1.0 * k, 20, 1.0 * k));
  for (int k = 0; k <= 10; ++k)
    b.push_back(Vec3(1.0 * k, 20, 1.0 * k));
  t3.Segments = { trunk, a, b };
  const CenterlineTree t = TreeOf(t3);
  TreeLayoutReport rep;
  const TreeLayout l = ComputeTreeLayout(t, {}, &rep);
  ExpectGoodLayout(t, l, 0.0, "end-on");
  EXPECT_NEAR((l.Nodes[t.Segments[0].EndNode] - Vec2(20, 0)).norm(), 0.0, 1e-12);
  EXPECT_EQ(rep.Angles.size(), 2u);
}

TEST(TreeLayout, CrossingBranchesAreRotatedApart)
{
  // Seen from the front, two branches cross: one goes left then curls right in front of the
  // other (y differs, so in 3D they do not meet).
  treetest::RandomTree t3;
  Polyline3 trunk, a, b;
  for (int k = 0; k <= 10; ++k)
    trunk.push_back(Vec3(0, 0, 2.0 * k));
  for (int k = 0; k <= 20; ++k)
    a.push_back(Vec3(25.0 * std::sin(0.3 * k), -5.0, 20 + 1.5 * k));
  for (int k = 0; k <= 20; ++k)
    b.push_back(Vec3(-1.0 * k, 5.0, 20 + 1.5 * k));
  a[0] = trunk.back();
  b[0] = trunk.back();
  t3.Segments = { trunk, a, b };
  const CenterlineTree t = TreeOf(t3);
  TreeLayoutReport rep;
  const TreeLayout l = ComputeTreeLayout(t, {}, &rep);
  EXPECT_GT(rep.LengthenedIntersections, 0);
  ExpectGoodLayout(t, l, 0.0, "crossing");
  EXPECT_GE(rep.Rotated, 1);
  EXPECT_FALSE(rep.Fan);
  double change = 0.0;
  for (const TreeJunctionAngle& x : rep.Angles)
    change = std::max(change, std::abs(x.Angle2DAfter - x.Angle2DBefore));
  EXPECT_GT(change, 0.0);
  EXPECT_LT(change, 180.0 * Deg);
}

// Lays out `count` seeded random trees of 2 to maxSegments segments (a random view unless
// the options say ForceFan), each checked by ExpectGoodLayout; returns the reports.
std::vector<TreeLayoutReport> RandomLayouts(
  std::uint64_t seed, int count, int maxSegments, TreeLayoutOptions o)
{
  skeltest::Random rng(seed);
  std::vector<TreeLayoutReport> reports;
  for (int i = 0; i < count; ++i)
  {
    const treetest::RandomTree r = treetest::MakeRandomTree(rng, rng.Int(2, maxSegments));
    const CenterlineTree t =
      BuildCenterlineTree(treetest::GraphPolylines(rng, r), treetest::GraphOptions());
    EXPECT_EQ(t.Segments.size(), r.Segments.size());
    o.View = ViewPlaneFromDirection(treetest::RandomUnit(rng));
    TreeLayoutReport rep;
    const TreeLayout l = ComputeTreeLayout(t, o, &rep);
    ExpectGoodLayout(t, l, rep.Fan ? 0.0 : o.Clearance, "tree " + std::to_string(i));
    reports.push_back(rep);
  }
  return reports;
}

// 1000 random trees (the benchmark, tubemapTreeBenchmark, runs another 1000 with figures).
TEST(TreeLayout, RandomTreesUntangled)
{
  int fans = 0;
  for (const TreeLayoutReport& rep : RandomLayouts(25, 1000, 12, {}))
  {
    fans += rep.Fan ? 1 : 0;
  }
  RecordProperty("fans", fans);
  EXPECT_LE(fans, 10);
}

TEST(TreeLayout, RandomTreesWithClearance)
{
  TreeLayoutOptions o;
  o.Clearance = 2.0;
  for (const TreeLayoutReport& rep : RandomLayouts(26, 40, 8, o))
  {
    EXPECT_TRUE(rep.Fan || rep.MinClearance >= o.Clearance);
  }
}

TEST(TreeLayout, FanFallbackIsIntersectionFree)
{
  TreeLayoutOptions o;
  o.ForceFan = true;
  for (const TreeLayoutReport& rep : RandomLayouts(27, 60, 12, o))
  {
    EXPECT_TRUE(rep.Fan);
    EXPECT_GT(rep.MinClearance, 0.0);
  }
}

// Small random inputs on an integer grid (exact collinear overlaps, fold-backs, repeated and
// coincident points, shared prefixes, ends meeting ends), now and then a NaN, random format
// and tolerance: each must give a tubemap::Error or a layout that passes the brute-force
// check. (Found: a segment untangled to a few ulps from itself touched itself once rotated.)
TEST(TreeLayout, RandomSmallInputsGiveAnErrorOrAValidLayout)
{
  skeltest::Random rng(77);
  int laidOut = 0;
  for (int it = 0; it < 5000; ++it)
  {
    std::vector<CenterlinePolyline> in;
    const int m = rng.Int(1, 6);
    const int mode = rng.Int(0, 2); // 0: from one point, 1: from ends, 2: prefixes of line 0
    const bool radius = rng.Uniform() < 0.3;
    for (int i = 0; i < m; ++i)
    {
      CenterlinePolyline p;
      Vec3 start(rng.Int(0, 3), rng.Int(0, 3), 0);
      if (mode == 0)
        start = Vec3::Zero();
      if (mode == 1 && i > 0)
      {
        const Polyline3& q = in[rng.Int(0, i - 1)].Points;
        start = rng.Uniform() < 0.5 ? q.front() : q.back();
      }
      if (mode == 2 && i > 0)
      {
        const int k = rng.Int(1, static_cast<int>(in[0].Points.size()));
        p.Points.assign(in[0].Points.begin(), in[0].Points.begin() + k);
      }
      if (p.Points.empty())
        p.Points.push_back(start);
      const int n = rng.Uniform() < 0.05 ? 1 : rng.Int(2, 8);
      for (int k = 1; k < n; ++k)
      {
        Vec3 step(rng.Int(-1, 1), rng.Int(-1, 1), rng.Int(-1, 1));
        if (rng.Uniform() < 0.3)
          step = Vec3(rng.Normal(), rng.Normal(), rng.Normal());
        p.Points.push_back(p.Points.back() + step);
      }
      if (rng.Uniform() < 0.01)
        p.Points[rng.Int(0, static_cast<int>(p.Points.size()) - 1)].x() = std::nan("");
      if (radius)
        p.Radius.assign(p.Points.size(), 1.0);
      in.push_back(p);
    }
    CenterlineTreeOptions o;
    o.Format = static_cast<CenterlineTreeFormat>(rng.Int(0, 2));
    o.JunctionTolerance = rng.Uniform() < 0.5 ? -1.0 : rng.Uniform(0.0, 2.0);
    TreeLayoutOptions lo;
    lo.Clearance = rng.Uniform() < 0.5 ? 0.0 : rng.Uniform(0.0, 1.0);
    lo.View = ViewPlaneFromDirection(treetest::RandomUnit(rng));
    CenterlineTree t;
    try
    {
      t = BuildCenterlineTree(in, o);
    }
    catch (const Error&)
    {
      continue; // refusals are checked by name in TestCenterlineTree.cxx
    }
    TreeLayoutReport rep;
    const TreeLayout l = ComputeTreeLayout(t, lo, &rep);
    ExpectGoodLayout(t, l, rep.Fan ? 0.0 : lo.Clearance, "input " + std::to_string(it));
    ++laidOut;
  }
  EXPECT_GT(laidOut, 500);
}

TEST(TreeLayout, WorkBudgetEndsInTheFan)
{
  TreeLayoutOptions o;
  o.WorkBudget = 1;
  for (const TreeLayoutReport& rep : RandomLayouts(28, 5, 12, o))
  {
    EXPECT_TRUE(rep.HitWorkBudget);
    EXPECT_TRUE(rep.Fan);
  }
}

TEST(TreeLayout, BadOptions)
{
  treetest::RandomTree y;
  skeltest::Random rng(1);
  y = treetest::MakeRandomTree(rng, 3);
  const CenterlineTree t = TreeOf(y);
  TreeLayoutOptions o;
  o.Clearance = -1.0;
  EXPECT_THROW(ComputeTreeLayout(t, o), Error);
  o = {};
  o.AngleStep = 0.0;
  EXPECT_THROW(ComputeTreeLayout(t, o), Error);
  o = {};
  o.AngleArc = std::nan("");
  EXPECT_THROW(ComputeTreeLayout(t, o), Error);
  CenterlineTree broken = t;
  broken.Segments[1].Points.back() += Vec3(1, 0, 0);
  EXPECT_THROW(ComputeTreeLayout(broken), Error);
}
}
