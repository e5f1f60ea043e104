// SPDX-License-Identifier: BSD-3-Clause
// The phantom's collapsed segments (issue 24): placement rules (count, lengths, order, gaps,
// clearance from the ends and the polyps), determinism, the closed lumen in the CT model, the
// uncollapsed parts unchanged, bad counts. The split of the CT's air into N + 1 components is
// checked on whole volumes by Testing/Python/test_phantom_collapse.py.
#include "tubemapColonPhantom.h"
#include "tubemapPhantomCollapse.h"

#include <gtest/gtest.h>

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
