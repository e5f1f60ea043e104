// SPDX-License-Identifier: BSD-3-Clause
// Untangling degenerate skeletons (fuzzer findings of issue 9, Testing/Fuzz/README.md):
// repeated consecutive points (zero-length segments), exact retraces and collinear overlaps.
// Each must end with one point per input point, zero self-intersections, and no segment
// collapsed to a point (never a silently tangled or collapsed result).
#include "tubemapSelfIntersections.h"
#include "tubemapUntangle.h"

#include "SkeletonTestUtils.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace tubemap;

namespace
{
// The properties every degenerate case must have; returns the shortest output segment.
double ExpectUntangled(const Skeleton2& in, const Skeleton2& out, const UntangleReport& rep,
  const std::string& name)
{
  EXPECT_EQ(out.Points.size(), in.Points.size()) << name;
  EXPECT_EQ(out.OriginalIndex, in.OriginalIndex) << name;
  EXPECT_EQ(out.Radius, in.Radius) << name;
  EXPECT_EQ(out.ArcLength.size(), in.Points.size()) << name;
  for (const Vec2& p : out.Points)
  {
    EXPECT_TRUE(p.allFinite()) << name;
  }
  EXPECT_EQ(rep.FinalIntersections, 0) << name;
  EXPECT_EQ(CountSelfIntersections(out.Points), 0) << name;
  EXPECT_EQ(skeltest::BruteForceCount(out.Points), 0) << name;
  double shortest = INFINITY;
  for (std::size_t k = 0; k + 1 < out.Points.size(); ++k)
  {
    shortest = std::min(shortest, (out.Points[k + 1] - out.Points[k]).norm());
  }
  EXPECT_GT(shortest, 0.0) << name << ": a segment collapsed to a point";
  EXPECT_NEAR(rep.LengthAfter, PolylineLength(out.Points), 1e-9 * rep.LengthAfter) << name;
  return shortest;
}

// Distance from q to the polyline p.
double DistanceToPolyline(const Polyline2& p, const Vec2& q)
{
  double best = INFINITY;
  for (std::size_t k = 0; k + 1 < p.size(); ++k)
  {
    const Vec2 d = p[k + 1] - p[k];
    const double l2 = d.squaredNorm();
    const double t = l2 > 0.0 ? std::clamp((q - p[k]).dot(d) / l2, 0.0, 1.0) : 0.0;
    best = std::min(best, (p[k] + t * d - q).norm());
  }
  return best;
}
}

TEST(SkeletonUntangleDegenerate, FuzzRetraceWithRepeatedPoints)
{
  // Fuzzer finding 1: all points used to collapse to (0, 0), 3 mm -> 0, 3 intersections left.
  const Skeleton2 in = MakeSkeleton2({ Vec2(0, 0), Vec2(1.5, 0), Vec2(0, 0), Vec2(0, 0), Vec2(0, 0) });
  EXPECT_GT(CountSelfIntersections(in.Points), 0);
  UntangleReport rep;
  const Skeleton2 out = Untangle(in, {}, &rep);
  ExpectUntangled(in, out, rep, "retrace");
  EXPECT_EQ(rep.MergedPoints, 2);
  // The merged fold-back (0,0) (1.5,0) (0,0) is opened without losing length.
  EXPECT_NEAR(rep.LengthAfter, 3.0, 1e-9);
  std::printf("retrace: %lld -> 0 intersections, %lld corrections, unbend %.1f, length %.12g\n",
    static_cast<long long>(rep.InitialIntersections), static_cast<long long>(rep.Iterations),
    rep.UnbendFactor, rep.LengthAfter);
}

TEST(SkeletonUntangleDegenerate, FuzzCollinearOverlaps)
{
  // Fuzzer finding 2 (regressions/untangle/collinear_repeated_points_10_intersections_left):
  // seven points on one line, every other one at the origin; 10 intersections were left.
  const Skeleton2 in = MakeSkeleton2({ Vec2(0, 0), Vec2(0, 2.5), Vec2(0, 0), Vec2(0, 4),
    Vec2(0, 0), Vec2(0, 2.5), Vec2(0, 0) });
  UntangleReport rep;
  const Skeleton2 out = Untangle(in, {}, &rep);
  ExpectUntangled(in, out, rep, "collinear");
  EXPECT_EQ(rep.MergedPoints, 0);
  EXPECT_GT(rep.InitialIntersections, 0);
  std::printf("collinear: %lld -> 0 intersections, %lld corrections, unbend %.1f, length %.6g "
              "of %.6g\n",
    static_cast<long long>(rep.InitialIntersections), static_cast<long long>(rep.Iterations),
    rep.UnbendFactor, rep.LengthAfter, rep.LengthBefore);
  // Every option combination the fuzzer uses with the fallback on.
  for (int flags = 0; flags < 4; ++flags)
  {
    UntangleOptions o;
    o.LengthPreserving = flags & 1;
    o.GuardPaperChoice = flags & 2;
    UntangleReport r;
    const Skeleton2 o2 = Untangle(in, o, &r);
    ExpectUntangled(in, o2, r, "collinear, flags " + std::to_string(flags));
  }
}

TEST(SkeletonUntangleDegenerate, FuzzDenseGridConvergesWellBeforeTheBound)
{
  // Fuzzer input (regressions/untangle/timeout_dense_grid_56_points_6740_corrections, option
  // flags: LengthPreserving off): 56 points on a half-mm grid, repeats, exact touchings and
  // collinear overlaps. The incremental intersection record kept the status of pairs of
  // segments reflected together, which rounding changes on such input; the record drifted
  // from the true count and one zero-displacement move that "lowered" it was applied 6,732
  // times, to the bound of 6,740 corrections and the last resort (UnbendFactor 0.1). Exact
  // record: 58 corrections.
  const Polyline2 grid = { { 1, 2 }, { 1.5, 2.5 }, { 2, -1.5 }, { 2, -1.5 }, { 0, -1 },
    { -1.5, 1 }, { 2, -1.5 }, { 2, 0 }, { -1.5, -2 }, { -1.5, -2 }, { -2.5, 0.5 }, { -2.5, -1 },
    { 2, 0 }, { 2, 0 }, { 1.5, -2.5 }, { 2, 0 }, { -2, -2.5 }, { 2, 0 }, { -0.5, -2 }, { 2, -2 },
    { -0.5, 2.5 }, { -0.5, 2.5 }, { -0.5, -2 }, { 0, -2 }, { 1.5, 2.5 }, { -1, 1.5 }, { -2.5, -1 },
    { -2.5, -1 }, { -1, 1.5 }, { -1, 1.5 }, { 2, 1 }, { 2, 1 }, { 2.5, 2 }, { 2, 1 }, { -1, 1.5 },
    { -2, -1.5 }, { -1.5, -2 }, { 0.5, 2.5 }, { -1, 1.5 }, { -2, -1.5 }, { -0.5, -1 }, { 1, -1 },
    { -1, 2 }, { -1, 2 }, { 0, -0.5 }, { 2, 2 }, { -1, 2 }, { -1, 2 }, { -1.5, -1.5 }, { -1, -2 },
    { -1, 2 }, { 0.5, 0.5 }, { -1.5, 1.5 }, { 2, -2 }, { -1.5, 1.5 }, { 2.5, 0 } };
  const Skeleton2 in = MakeSkeleton2(grid);
  for (const bool lengthPreserving : { false, true })
  {
    UntangleOptions o;
    o.LengthPreserving = lengthPreserving;
    UntangleReport rep;
    const Skeleton2 out = Untangle(in, o, &rep);
    const std::string name = lengthPreserving ? "dense grid, length-preserving" : "dense grid";
    ExpectUntangled(in, out, rep, name);
    EXPECT_EQ(rep.MergedPoints, 9) << name;
    EXPECT_GT(rep.InitialIntersections, 300) << name;
    EXPECT_FALSE(rep.HitIterationBound) << name;
    EXPECT_LT(rep.Iterations, 300) << name;
    if (!lengthPreserving)
    {
      // (With the length-preserving variants the corrections end on a collapsed segment, which
      // the last resort then restores: UnbendFactor 0.8 after 50 corrections.)
      EXPECT_EQ(rep.UnbendFactor, 1.0) << name << ": the last resort was needed";
    }
    std::printf("%s: %lld -> 0 intersections, %lld corrections (bound %lld), %lld point moves, "
                "unbend %.1f, length %.2f -> %.2f\n",
      name.c_str(), static_cast<long long>(rep.InitialIntersections),
      static_cast<long long>(rep.Iterations), static_cast<long long>(rep.IterationBound),
      static_cast<long long>(rep.Work), rep.UnbendFactor, rep.LengthBefore, rep.LengthAfter);
  }
}

TEST(SkeletonUntangleDegenerate, StrandsTouchingToRoundingAreNotAccepted)
{
  // Apart by the exact predicates, but by 1e-14 mm: any later rounding step can make them
  // cross (fuzz finding: the layout's length-restoring scale did, twice). Such a result is
  // not accepted: the last resort opens it.
  const Skeleton2 in = MakeSkeleton2(
    { Vec2(0, 0), Vec2(10, 0), Vec2(10, 1), Vec2(0, 1), Vec2(0, 1e-14), Vec2(-5, 3) });
  ASSERT_EQ(CountSelfIntersections(in.Points), 0);
  UntangleReport rep;
  const Skeleton2 out = Untangle(in, {}, &rep);
  ExpectUntangled(in, out, rep, "touching strands");
  EXPECT_LT(rep.UnbendFactor, 1.0);
  double gap = INFINITY;
  for (std::size_t s = 0; s + 1 < out.Points.size(); ++s)
  {
    for (std::size_t t = s + 2; t + 1 < out.Points.size(); ++t)
    {
      for (const Vec2& q : { out.Points[t], out.Points[t + 1] })
      {
        gap = std::min(gap, DistanceToPolyline({ out.Points[s], out.Points[s + 1] }, q));
      }
      for (const Vec2& q : { out.Points[s], out.Points[s + 1] })
      {
        gap = std::min(gap, DistanceToPolyline({ out.Points[t], out.Points[t + 1] }, q));
      }
    }
  }
  EXPECT_GT(gap, 1e-6) << "non-adjacent segments still touch";
  // A clearly separated curve is left as it is.
  const Skeleton2 apart = MakeSkeleton2(
    { Vec2(0, 0), Vec2(10, 0), Vec2(10, 1), Vec2(0, 1), Vec2(0, 1e-3), Vec2(-5, 3) });
  const Skeleton2 same = Untangle(apart, {}, &rep);
  EXPECT_EQ(rep.UnbendFactor, 1.0);
  EXPECT_EQ(same.Points, apart.Points);
}

TEST(SkeletonUntangleDegenerate, TwoDistinctPointsLeft)
{
  // Merging leaves one segment: nothing to untangle, the repeats are spread along it.
  const Skeleton2 in = MakeSkeleton2({ Vec2(1, 1), Vec2(1, 1), Vec2(3, 1), Vec2(3, 1), Vec2(3, 1) });
  UntangleReport rep;
  const Skeleton2 out = Untangle(in, {}, &rep);
  ExpectUntangled(in, out, rep, "two points");
  EXPECT_EQ(rep.MergedPoints, 3);
  EXPECT_NEAR(rep.LengthAfter, 2.0, 1e-12);
  EXPECT_EQ(out.Points.front(), Vec2(1, 1));
  EXPECT_EQ(out.Points.back(), Vec2(3, 1));
  // Increasing x: (1,1) (1.5,1) (2+1/3,1) (2+2/3,1) (3,1).
  for (std::size_t k = 0; k + 1 < out.Points.size(); ++k)
  {
    EXPECT_LT(out.Points[k].x(), out.Points[k + 1].x());
    EXPECT_EQ(out.Points[k].y(), 1.0);
  }
  // All equal: zero length is refused by the validation.
  EXPECT_THROW(Untangle(MakeSkeleton2(Polyline2(4, Vec2(2, 2)))), Error);
}

TEST(SkeletonUntangleDegenerate, RepeatsOnAnUntangledCurveOnlySpreadThePoints)
{
  // Without intersections after merging, the output is the input curve: every distinct point
  // in place (the first of each run), the repeats on the curve, the length kept to 1e-12.
  skeltest::Random rng(7);
  for (int c = 0; c < 50; ++c)
  {
    Polyline2 curve;
    std::vector<bool> first;
    const int n = rng.Int(3, 40);
    for (int i = 0; i < n; ++i)
    {
      const double t = 0.1 * i;
      const Vec2 p((1.0 + t) * std::cos(t), (1.0 + t) * std::sin(t)); // a spiral arc
      const int repeats = rng.Uniform() < 0.3 ? rng.Int(1, 3) : 0;
      for (int r = 0; r <= repeats; ++r)
      {
        curve.push_back(p);
        first.push_back(r == 0);
      }
    }
    const Skeleton2 in = MakeSkeleton2(curve, std::vector<double>(curve.size(), 2.0));
    UntangleReport rep;
    const Skeleton2 out = Untangle(in, {}, &rep);
    const std::string name = "spiral " + std::to_string(c);
    ExpectUntangled(in, out, rep, name);
    EXPECT_EQ(rep.Iterations, 0) << name;
    EXPECT_NEAR(rep.LengthAfter, PolylineLength(curve), 1e-12 * rep.LengthAfter) << name;
    Index merged = 0;
    std::size_t lastRun = curve.size() - 1;
    while (!first[lastRun])
    {
      --lastRun;
    }
    for (std::size_t i = 0; i < curve.size(); ++i)
    {
      if ((first[i] && i < lastRun) || i + 1 == curve.size())
      {
        EXPECT_EQ(out.Points[i], curve[i]) << name << " point " << i;
      }
      merged += first[i] ? 0 : 1;
      EXPECT_LT(DistanceToPolyline(curve, out.Points[i]), 1e-12) << name << " point " << i;
    }
    EXPECT_EQ(rep.MergedPoints, merged) << name;
  }
}

TEST(SkeletonUntangleDegenerate, RandomCurvesWithRepeatsAndRetracedRuns)
{
  // Coarse-grid random walks (like the fuzzer's: many overlaps), with repeated points and
  // retraced runs (a piece of the path walked back exactly) inserted at random.
  skeltest::Random rng(20261214);
  Index merged = 0, retraced = 0, unbent = 0;
  for (int c = 0; c < 300; ++c)
  {
    Polyline2 p;
    const int n = rng.Int(3, 40);
    Vec2 q(0, 0);
    p.push_back(q);
    while (static_cast<int>(p.size()) < n)
    {
      const double u = rng.Uniform();
      if (u < 0.15)
      {
        for (int r = rng.Int(1, 3); r > 0; --r)
        {
          p.push_back(p.back()); // repeated point
        }
      }
      else if (u < 0.3 && p.size() >= 2)
      {
        // Retrace the last 1..6 points back exactly, then go on from there.
        const int len = std::min(static_cast<int>(p.size()) - 1, rng.Int(1, 6));
        const std::size_t end = p.size() - 1;
        for (int k = 1; k <= len; ++k)
        {
          p.push_back(p[end - k]);
        }
        ++retraced;
      }
      else
      {
        p.push_back(p.back() + 0.5 * Vec2(rng.Int(-4, 4), rng.Int(-4, 4)));
      }
    }
    if (PolylineLength(p) == 0.0)
    {
      p.push_back(p.back() + Vec2(1, 0));
    }
    const Skeleton2 in = MakeSkeleton2(p);
    for (int flags = 0; flags < 2; ++flags)
    {
      UntangleOptions o;
      o.GuardPaperChoice = flags == 0;
      UntangleReport rep;
      const Skeleton2 out = Untangle(in, o, &rep);
      ExpectUntangled(in, out, rep, "walk " + std::to_string(c) + " flags " + std::to_string(flags));
      merged += rep.MergedPoints;
      unbent += rep.UnbendFactor < 1.0 ? 1 : 0;
    }
  }
  std::printf("300 walks x 2 option sets: %lld repeated points merged, %lld retraced runs, "
              "%lld last resorts\n",
    static_cast<long long>(merged), static_cast<long long>(retraced),
    static_cast<long long>(unbent));
  EXPECT_GT(merged, 100);
  EXPECT_GT(retraced, 100);
}
