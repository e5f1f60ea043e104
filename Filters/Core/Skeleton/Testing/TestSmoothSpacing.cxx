// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapSmooth.h"
#include "tubemapSpacing.h"

#include "SkeletonTestUtils.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace tubemap;

namespace
{
// A hairpin: two straight legs `gap` mm apart joined by a half circle, sampled every 1 mm.
Polyline2 Hairpin(double legLength, double gap)
{
  Polyline2 p;
  for (double x = 0; x <= legLength + 1e-9; x += 1.0)
  {
    p.push_back(Vec2(x, 0));
  }
  const double rho = 0.5 * gap;
  const int k = std::max(2, static_cast<int>(std::ceil(3.14159265358979 * rho)));
  for (int i = 1; i < k; ++i)
  {
    const double a = -0.5 * 3.14159265358979 + 3.14159265358979 * i / k;
    p.push_back(Vec2(legLength + rho * std::cos(a), rho + rho * std::sin(a)));
  }
  for (double x = legLength; x >= -1e-9; x -= 1.0)
  {
    p.push_back(Vec2(x, gap));
  }
  return p;
}
}

TEST(SkeletonSmooth, NeverCreatesIntersectionsAndKeepsEnds)
{
  // Zig-zags squeezed against a straight strand: plain Laplacian smoothing of the zig-zag
  // would pull it across (through) the nearby strand at the sharp turns. Here the moves that
  // would intersect are refused.
  skeltest::Random rng(9);
  for (int trial = 0; trial < 50; ++trial)
  {
    Polyline2 p;
    for (int x = 0; x <= 60; ++x)
    {
      p.push_back(Vec2(x, 0));
    }
    p.push_back(Vec2(60, 0.3));
    for (int x = 59; x >= 0; --x)
    {
      p.push_back(Vec2(x, 0.3 + ((x % 2) ? 0.02 : rng.Uniform(0.05, 1.5))));
    }
    ASSERT_EQ(CountSelfIntersections(p), 0);
    SmoothOptions o;
    o.Iterations = 30;
    SmoothReport rep;
    const Skeleton2 s = Smooth(MakeSkeleton2(p), o, &rep);
    ASSERT_EQ(CountSelfIntersections(s.Points), 0) << "trial " << trial;
    EXPECT_EQ(s.Points.front(), p.front());
    EXPECT_EQ(s.Points.back(), p.back());
    EXPECT_GT(rep.MovesApplied, 0);
    EXPECT_LE(rep.LengthAfter, rep.LengthBefore + 1e-9);
  }
  // Without obstacles it smooths: a noisy line gets much straighter.
  Polyline2 noisy;
  for (int x = 0; x <= 100; ++x)
  {
    noisy.push_back(Vec2(x, (x % 2) ? 0.5 : -0.5));
  }
  const Skeleton2 s = Smooth(MakeSkeleton2(noisy), {});
  double worst = 0.0;
  for (std::size_t i = 10; i + 10 < s.Points.size(); ++i)
  {
    worst = std::max(worst, std::abs(s.Points[i].y()));
  }
  EXPECT_LT(worst, 0.01);
}

TEST(SkeletonSpacing, PushesAHairpinOpenWithoutIntersections)
{
  // Legs 2 mm apart, radius 3 mm: every leg point's radius segment hits the other leg.
  const Polyline2 p = Hairpin(80.0, 2.0);
  const std::vector<double> radius(p.size(), 3.0);
  const Skeleton2 in = MakeSkeleton2(p, radius);
  ASSERT_EQ(CountSelfIntersections(p), 0);
  SpacingReport rep;
  const Skeleton2 out = Space(in, {}, &rep);
  EXPECT_GT(rep.ViolationsBefore, 100);
  EXPECT_EQ(rep.ViolationsAfter, 0);
  EXPECT_EQ(CountSelfIntersections(out.Points), 0);
  EXPECT_LT(rep.MinClearanceBefore, 0.34);
  EXPECT_GE(rep.MinClearanceAfter, 0.49); // radius segments free: about half of 2r
  EXPECT_EQ(RadiusSegmentViolations(out), 0);
  EXPECT_NEAR(MinClearance(out), rep.MinClearanceAfter, 1e-12);
  // The legs' far ends moved apart to at least one radius (the segment from each point).
  EXPECT_GE((out.Points.front() - out.Points.back()).norm(), 3.0 - 1e-3);
  std::printf("hairpin: %d passes, %lld moves (%lld undone), violations %lld -> %lld, "
              "clearance %.3f -> %.3f, length %.2f -> %.2f mm\n",
    rep.Passes, static_cast<long long>(rep.MovesApplied), static_cast<long long>(rep.MovesUndone),
    static_cast<long long>(rep.ViolationsBefore), static_cast<long long>(rep.ViolationsAfter),
    rep.MinClearanceBefore, rep.MinClearanceAfter, rep.LengthBefore, rep.LengthAfter);
  // With a radius scale of 2 the tubes themselves are separated (clearance about 1).
  SpacingOptions o2;
  o2.RadiusScale = 2.0;
  SpacingReport rep2;
  const Skeleton2 out2 = Space(in, o2, &rep2);
  EXPECT_EQ(rep2.ViolationsAfter, 0);
  EXPECT_GE(rep2.MinClearanceAfter, 0.98);
  EXPECT_EQ(CountSelfIntersections(out2.Points), 0);
}

TEST(SkeletonSpacing, NothingToDoWithoutRadius)
{
  const Polyline2 p = Hairpin(20.0, 2.0);
  SpacingReport rep;
  const Skeleton2 out = Space(MakeSkeleton2(p), {}, &rep);
  EXPECT_EQ(out.Points, p);
  EXPECT_EQ(rep.Passes, 0);
  EXPECT_TRUE(std::isinf(MinClearance(MakeSkeleton2(p))));
  // A bend wider than the radius is not a violation (neighbours along the skeleton).
  const Polyline2 wide = Hairpin(20.0, 8.0);
  EXPECT_EQ(RadiusSegmentViolations(MakeSkeleton2(wide), 1.0, 3.0), 0);
}

TEST(SkeletonSpacing, SeparatesSectionsToTheClearanceAndKeepsSegmentLengths)
{
  // Legs 2 mm apart, radius 3 mm: the tubes overlap by 4 mm. After spacing every
  // non-neighbouring point pair is at least Clearance (r_i + r_j) = 6.9 mm apart (to the
  // tolerance), without an intersection, and the total length stays within 5 %.
  const Polyline2 p = Hairpin(80.0, 2.0);
  const std::vector<double> radius(p.size(), 3.0);
  const Skeleton2 in = MakeSkeleton2(p, radius);
  SpacingOptions o;
  SpacingReport rep;
  const Skeleton2 out = Space(in, o, &rep);
  EXPECT_EQ(CountSelfIntersections(out.Points), 0);
  EXPECT_LT(rep.SeparationBefore, 0.34);
  EXPECT_GT(rep.ClosePairsBefore, 100);
  EXPECT_GE(rep.SeparationAfter, o.Clearance * (1.0 - o.SeparationTolerance) - 1e-12);
  // The report takes neighbours by the input's arc length (what the spacing keeps apart);
  // MinPointSeparation by the output's own, which is shorter where the separation compressed the
  // chain (compressed segments are not pushed back), so it leaves out at most more pairs.
  Index close = -1;
  EXPECT_GE(MinPointSeparation(out, 0.0, o.NeighbourArcFactor,
              o.Clearance * (1.0 - o.SeparationTolerance), &close),
    rep.SeparationAfter - 1e-12);
  EXPECT_EQ(close, 0) << "pairs closer than the goal less the tolerance";
  // The legs bulge apart at the turn: its segments stretch or shrink, the legs keep theirs.
  EXPECT_LT(rep.MaxSegmentStretch, 0.3);
  EXPECT_NEAR(rep.LengthAfter, rep.LengthBefore, 0.05 * rep.LengthBefore);
  std::printf("hairpin separation: %d passes, separation %.3f -> %.3f, close pairs %lld -> %lld, "
              "max segment stretch %.4f, length %.2f -> %.2f mm\n",
    rep.SeparationPasses, rep.SeparationBefore, rep.SeparationAfter,
    static_cast<long long>(rep.ClosePairsBefore), static_cast<long long>(rep.ClosePairsAfter),
    rep.MaxSegmentStretch, rep.LengthBefore, rep.LengthAfter);
  // Clearance 0 skips the separation (the paper's radius-segment rule only).
  SpacingOptions paper;
  paper.Clearance = 0.0;
  SpacingReport rp;
  Space(in, paper, &rp);
  EXPECT_EQ(rp.SeparationPasses, 0);
  EXPECT_EQ(rp.ViolationsAfter, 0);
  // Bad options are refused with a message.
  SpacingOptions bad;
  bad.Clearance = std::nan("");
  EXPECT_THROW(Space(in, bad), Error);
  bad = SpacingOptions();
  bad.SeparationStep = 0.0;
  EXPECT_THROW(Space(in, bad), Error);
}

namespace
{
// A serpentine: `turns` hairpins of legs `gap` mm apart, sampled about every 1 mm, the legs
// slightly bent so that no two sections are parallel copies of each other.
Polyline2 Serpentine(int turns, double leg, double gap)
{
  Polyline2 p;
  const double kPi = 3.14159265358979323846;
  for (int t = 0; t < turns; ++t)
  {
    const double y0 = t * gap;
    const bool right = t % 2 == 0;
    for (double x = 0; x < leg - 1e-9; x += 1.0)
    {
      const double u = right ? x : leg - x;
      p.push_back(Vec2(u, y0 + 0.3 * std::sin(0.05 * u + t)));
    }
    const double rho = 0.5 * gap;
    const Vec2 c(right ? leg : 0.0, y0 + rho + 0.3 * std::sin(0.05 * (right ? leg : 0.0) + t));
    const int k = std::max(2, static_cast<int>(std::ceil(kPi * rho)));
    for (int i = 0; i < k; ++i)
    {
      const double a = -0.5 * kPi + kPi * i / k;
      p.push_back(Vec2(c.x() + (right ? 1 : -1) * rho * std::cos(a), c.y() + rho * std::sin(a)));
    }
  }
  return p;
}

double Extent(const Polyline2& p)
{
  Vec2 lo = p[0], hi = p[0];
  for (const Vec2& q : p)
  {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  return (hi - lo).maxCoeff();
}
}

TEST(SkeletonSpacing, RotatedOrRescaledInputIsSpacedAlike)
{
  // Issue 9: the spacing of a rotated or rescaled skeleton (radii alike) is the rotated or
  // rescaled spacing, to round-off. The separation is a relaxation of hundreds of thousands of
  // point moves: before the fix an on/off bending rule and the length sweep pushing compressed
  // segments apart (buckling) amplified the round-off of the rotation to ~1e-3 of the extent.
  const double kPi = 3.14159265358979323846;
  for (const Polyline2& p : { Hairpin(80.0, 2.0), Serpentine(5, 60.0, 5.0) })
  {
    ASSERT_EQ(CountSelfIntersections(p), 0);
    std::vector<double> radius(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
    {
      radius[i] = 3.0 + 0.5 * std::sin(0.03 * static_cast<double>(i));
    }
    SpacingReport rep;
    const Skeleton2 base = Space(MakeSkeleton2(p, radius), {}, &rep);
    ASSERT_GT(rep.SeparationPasses, 5) << "the relaxation must have work to do";
    ASSERT_GT(rep.ClosePairsBefore, 50);
    const double extent = Extent(base.Points);
    const double angle = 40.0 * kPi / 180.0;
    const Eigen::Matrix2d rot = Eigen::Rotation2Dd(angle).toRotationMatrix();
    struct Copy
    {
      const char* Name;
      Eigen::Matrix2d A; // the copy is A p + t
      Vec2 T;
    };
    const Copy copies[] = { { "rotated 40 degrees", rot, Vec2(0, 0) },
      { "x1000", 1000.0 * Eigen::Matrix2d::Identity(), Vec2(0, 0) },
      { "x0.001", 0.001 * Eigen::Matrix2d::Identity(), Vec2(0, 0) },
      { "rotated, x1000 and moved", 1000.0 * rot, Vec2(3.0e5, -1.2e5) } };
    for (const Copy& c : copies)
    {
      const double s = std::sqrt(std::abs(c.A.determinant()));
      Polyline2 q(p.size());
      std::vector<double> rq(p.size());
      for (std::size_t i = 0; i < p.size(); ++i)
      {
        q[i] = c.A * p[i] + c.T;
        rq[i] = s * radius[i];
      }
      SpacingReport rc;
      const Skeleton2 out = Space(MakeSkeleton2(q, rq), {}, &rc);
      ASSERT_EQ(out.Points.size(), base.Points.size());
      const Eigen::Matrix2d inv = c.A.inverse();
      double worst = 0.0;
      for (std::size_t i = 0; i < p.size(); ++i)
      {
        worst = std::max(worst, (inv * (out.Points[i] - c.T) - base.Points[i]).norm());
      }
      std::printf("spacing %zu points, %s: %d / %d passes, largest difference %.3g of the extent\n",
        p.size(), c.Name, rep.SeparationPasses, rc.SeparationPasses, worst / extent);
      EXPECT_EQ(rc.SeparationPasses, rep.SeparationPasses) << c.Name;
      EXPECT_LT(worst, 1e-11 * extent) << c.Name;
    }
  }
}

// Issue 21: with RibbonWidthFactor k the sections are kept Clearance k (r_i + r_j) apart (the
// boundary ribbon's half-width is k r), the output's Radius stays the input's, k = 1 is the
// default bit for bit, and a factor outside [1, pi] is refused.
TEST(SkeletonSpacing, RibbonWidthFactorMakesRoomForTheWiderRibbon)
{
  const Polyline2 p = Hairpin(120.0, 8.0);
  const std::vector<double> radius(p.size(), 3.0);
  const Skeleton2 in = MakeSkeleton2(p, radius);
  SpacingOptions paper, one;
  one.RibbonWidthFactor = 1.0;
  const Skeleton2 a = Space(in, paper), b = Space(in, one);
  EXPECT_EQ(a.Points, b.Points) << "k = 1 is the default";
  SpacingOptions wide;
  wide.RibbonWidthFactor = M_PI;
  SpacingReport rep;
  const Skeleton2 w = Space(in, wide, &rep);
  EXPECT_EQ(CountSelfIntersections(w.Points), 0);
  EXPECT_EQ(w.Radius, radius) << "the output keeps the input's radius";
  // In units of k (r_i + r_j): the goal reached, to the tolerance ...
  EXPECT_GE(rep.SeparationAfter, wide.Clearance * (1.0 - wide.SeparationTolerance) - 1e-12);
  // ... so in plain radii the legs are pi times as far apart as the default's goal.
  const std::vector<double> wideRadius(p.size(), M_PI * 3.0);
  const double sepPlain = MinPointSeparation(MakeSkeleton2(w.Points, wideRadius), 0.0,
    wide.NeighbourArcFactor, 1.0);
  EXPECT_GE(sepPlain, wide.Clearance * (1.0 - wide.SeparationTolerance) - 1e-9);
  EXPECT_LT(MinPointSeparation(MakeSkeleton2(a.Points, wideRadius), 0.0, wide.NeighbourArcFactor,
              1.0), 1.0) << "the default's spacing leaves no room for ribbons of pi r";
  std::printf("hairpin, k = pi: %d passes, separation (units of k (r_i + r_j)) %.3f -> %.3f\n",
    rep.SeparationPasses, rep.SeparationBefore, rep.SeparationAfter);
  for (const double bad : { 0.5, 3.2, std::nan("") })
  {
    SpacingOptions o;
    o.RibbonWidthFactor = bad;
    EXPECT_THROW(Space(in, o), Error) << bad;
  }
}
