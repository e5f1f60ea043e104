// SPDX-License-Identifier: BSD-3-Clause
// The phantom's collapsed segments (issue 24): placement rules (count, lengths, order, gaps,
// clearance from the ends and the polyps), determinism, the closed lumen in the CT model, the
// uncollapsed parts unchanged, bad counts. The split of the CT's air into N + 1 components is
// checked on whole volumes by Testing/Python/test_phantom_collapse.py.
#include "tubemapColonPhantom.h"
#include "tubemapPhantomCollapse.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace tubemap;

namespace
{
ColonPhantom Collapsed(std::uint64_t seed, int n)
{
  PhantomParameters p;
  p.Seed = seed;
  p.CollapsedSegments = n;
  return ColonPhantom(p);
}
}

TEST(PhantomCollapse, PlacementRules)
{
  using P = PhantomParameters;
  EXPECT_EQ(P::MaximumCollapsedSegments, 5);
  int cases = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed)
  {
    for (int n = 1; n <= P::MaximumCollapsedSegments; n += 2)
    {
      const ColonPhantom ph = Collapsed(seed, n);
      const std::vector<PhantomCollapse>& c = ph.Collapses();
      ASSERT_EQ(static_cast<int>(c.size()), n) << "seed " << seed;
      for (int k = 0; k < n; ++k)
      {
        SCOPED_TRACE("seed " + std::to_string(seed) + " collapse " + std::to_string(k));
        EXPECT_EQ(c[k].Id, k);
        const double length = c[k].EndArc - c[k].StartArc;
        EXPECT_GE(length, P::MinimumCollapseLength);
        EXPECT_LE(length, P::MaximumCollapseLength);
        EXPECT_GE(c[k].StartArc - P::CollapseTaper, P::CollapseEndClearance);
        EXPECT_LE(c[k].EndArc + P::CollapseTaper, ph.Length() - P::CollapseEndClearance);
        if (k > 0)
        {
          EXPECT_GE(c[k].StartArc - c[k - 1].EndArc - 2.0 * P::CollapseTaper, P::CollapseGap);
        }
        for (const Polyp& polyp : ph.Polyps())
        {
          const double gap = std::max(c[k].StartArc - P::CollapseTaper - polyp.ArcLength,
            polyp.ArcLength - c[k].EndArc - P::CollapseTaper);
          EXPECT_GE(gap, polyp.Diameter + P::CollapsePolypClearance) << "polyp " << polyp.Id;
        }
      }
      ++cases;
    }
  }
  EXPECT_EQ(cases, 120);
  // Seeded: the same seed gives the same sites, another seed others.
  const std::vector<PhantomCollapse> a = Collapsed(3, 2).Collapses();
  const std::vector<PhantomCollapse> b = Collapsed(3, 2).Collapses();
  const std::vector<PhantomCollapse> d = Collapsed(4, 2).Collapses();
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0].StartArc, b[0].StartArc);
  EXPECT_EQ(a[1].EndArc, b[1].EndArc);
  EXPECT_NE(a[0].StartArc, d[0].StartArc);
  EXPECT_TRUE(Collapsed(3, 0).Collapses().empty());
}

TEST(PhantomCollapse, LumenClosedOnlyThere)
{
  const ColonPhantom open = Collapsed(5, 0);
  const ColonPhantom ph = Collapsed(5, 3);
  const PhantomParameters& p = ph.Parameters();
  // Same centerline, wall and surface as without collapses.
  ASSERT_EQ(ph.Length(), open.Length());
  EXPECT_EQ(ph.Surface().Points, open.Surface().Points);
  for (const PhantomCollapse& c : ph.Collapses())
  {
    SCOPED_TRACE("collapse " + std::to_string(c.Id));
    for (double s = c.StartArc; s <= c.EndArc; s += 1.0)
    {
      const PhantomFrame f = ph.CenterlineModel().FrameAt(s);
      // Axis and half the radius off it: soft tissue (the wall HU), not air.
      const double r = ph.Wall().Radius(s, 0.0);
      for (const Vec3& x : { f.Origin, Vec3(f.Origin + 0.5 * r * f.Normal) })
      {
        EXPECT_GE(ph.LumenDistance(x), PhantomParameters::CollapseClosure - 1e-9);
        EXPECT_NEAR(ph.SampleHU(x, 1.0), p.WallHU, 1.0);
      }
      // The wall's outer side is unchanged: fat beyond it.
      const Vec3 fat = f.Origin + (ph.Wall().RadiusWithoutPolyps(s, 0.0) + p.WallThickness + 5.0) * f.Normal;
      EXPECT_EQ(ph.SampleHU(fat, 1.0), p.FatHU);
    }
    // Beyond the taper: the lumen as without collapses.
    for (const double s : { c.StartArc - PhantomParameters::CollapseTaper - 1.0,
           c.EndArc + PhantomParameters::CollapseTaper + 1.0 })
    {
      const Vec3 x = ph.CenterlineModel().FrameAt(s).Origin;
      EXPECT_EQ(ph.SampleHU(x, 1.0), open.SampleHU(x, 1.0));
      EXPECT_EQ(ph.SampleHU(x, 1.0), p.AirHU);
    }
  }
  // A voxel grid away from every collapse samples as without collapses.
  const Vec3 mid = ph.CenterlineModel().FrameAt(20.0).Origin;
  VolumeGrid g;
  g.Dimensions = { 24, 24, 24 };
  g.Origin = mid - Vec3::Constant(12.0);
  EXPECT_EQ(ph.SampleVolume(g), open.SampleVolume(g));
}

TEST(PhantomCollapse, BadCounts)
{
  for (const int n : { -1, 6, 1000 })
  {
    PhantomParameters p;
    p.CollapsedSegments = n;
    try
    {
      ColonPhantom ph(p);
      FAIL() << n << " collapses accepted";
    }
    catch (const Error& e)
    {
      EXPECT_NE(std::string(e.what()).find("CollapsedSegments = " + std::to_string(n) +
                  " is outside [0, 5]"),
        std::string::npos)
        << e.what();
    }
  }
  // Polyps in every slot: placement fails with a message, never overlapping sites.
  PhantomParameters crowded;
  crowded.CollapsedSegments = 5;
  crowded.PolypDiameters.assign(32, 12.0);
  try
  {
    ColonPhantom ph(crowded);
    for (std::size_t k = 1; k < ph.Collapses().size(); ++k)
    {
      EXPECT_GT(ph.Collapses()[k].StartArc, ph.Collapses()[k - 1].EndArc);
    }
  }
  catch (const Error& e)
  {
    const std::string what = e.what();
    EXPECT_TRUE(what.find("cannot be placed") != std::string::npos ||
      what.find("polyp") != std::string::npos)
      << what;
  }
  // The prone scan does not carry collapses yet: refused, not silently dropped.
  EXPECT_THROW(Collapsed(2, 1).Prone(), Error);
}

TEST(PhantomFluid, PlacementAndContent)
{
  using P = PhantomParameters;
  for (std::uint64_t seed = 1; seed <= 20; ++seed)
  {
    PhantomParameters p;
    p.Seed = seed;
    p.CollapsedSegments = 2;
    p.FluidPools = P::MaximumFluidPools;
    const ColonPhantom ph(p);
    const std::vector<PhantomFluidPool>& pools = ph.FluidPools();
    ASSERT_EQ(static_cast<int>(pools.size()), P::MaximumFluidPools);
    int full = 0;
    for (std::size_t k = 0; k < pools.size(); ++k)
    {
      SCOPED_TRACE("seed " + std::to_string(seed) + " pool " + std::to_string(k));
      const PhantomFluidPool& q = pools[k];
      EXPECT_EQ(q.Id, static_cast<int>(k));
      EXPECT_GE(q.EndArc - q.StartArc, P::MinimumPoolLength);
      EXPECT_LE(q.EndArc - q.StartArc, P::MaximumPoolLength);
      EXPECT_GE(q.StartArc, P::CollapseEndClearance);
      EXPECT_LE(q.EndArc, ph.Length() - P::CollapseEndClearance);
      if (k > 0)
      {
        EXPECT_GE(q.StartArc - pools[k - 1].EndArc, P::PoolClearance);
      }
      for (const PhantomCollapse& c : ph.Collapses())
      {
        EXPECT_TRUE(q.EndArc + P::PoolClearance <= c.StartArc - P::CollapseTaper ||
          c.EndArc + P::CollapseTaper + P::PoolClearance <= q.StartArc);
      }
      full += q.Fill == 1.0 ? 1 : 0;
      if (q.Fill < 1.0)
      {
        EXPECT_GE(q.Fill, 0.3);
        EXPECT_LE(q.Fill, 0.6);
      }
      // The pool's middle: fluid below the level (posterior), air above it unless full.
      const double s = 0.5 * (q.StartArc + q.EndArc);
      const PhantomFrame f = ph.CenterlineModel().FrameAt(s);
      const double R = ph.CenterlineModel().RadiusAt(s);
      const Vec3 g = PhantomGravity();
      const Vec3 down = (g - g.dot(f.Tangent) * f.Tangent).normalized();
      const Vec3 high = f.Origin - 0.45 * R * down;
      // Fluid at the bottom of the lumen: the most on the way down to the wall is at least half
      // FluidHU (a shallow pool over a fold is only a few blurred millimetres deep).
      double deepest = p.AirHU;
      for (double h = 0.0; h < R; h += 0.25)
      {
        deepest = std::max(deepest, ph.SampleHU(f.Origin + h * down, 1.0));
      }
      EXPECT_GE(deepest, 0.5 * p.FluidHU);
      if (q.Fill == 1.0)
      {
        EXPECT_NEAR(ph.SampleHU(f.Origin, 1.0), p.FluidHU, 1.0);
        EXPECT_NEAR(ph.SampleHU(high, 1.0), p.FluidHU, 1.0);
      }
      else
      {
        EXPECT_LT(ph.SampleHU(high, 1.0), -800.0); // air (tubemap's lumen threshold)
      }
      // Outside the pool: air on the axis.
      EXPECT_NEAR(
        ph.SampleHU(ph.CenterlineModel().FrameAt(q.StartArc - 2.0).Origin, 1.0), p.AirHU, 1.0);
    }
    EXPECT_EQ(full, 1);
  }
  PhantomParameters bad;
  bad.FluidPools = 4;
  EXPECT_THROW(ColonPhantom{ bad }, Error);
  bad.FluidPools = 1;
  bad.FluidHU = 100.0;
  EXPECT_THROW(ColonPhantom{ bad }, Error);
}
