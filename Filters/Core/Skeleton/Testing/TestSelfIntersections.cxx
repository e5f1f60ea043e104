// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapSelfIntersections.h"

#include "SkeletonTestUtils.h"

#include <gtest/gtest.h>

#include <chrono>

using namespace tubemap;

TEST(SkeletonSelfIntersections, MatchesBruteForceOnRandomWalks)
{
  skeltest::Random rng(11);
  for (int trial = 0; trial < 300; ++trial)
  {
    const int n = rng.Int(2, 120);
    Polyline2 p(n);
    // Integer lattice walks: lots of exact touches, overlaps and collinear cases.
    const bool lattice = trial % 2 == 0;
    Vec2 q(0, 0);
    for (int i = 0; i < n; ++i)
    {
      if (lattice)
      {
        q += Vec2(rng.Int(-2, 2), rng.Int(-2, 2));
      }
      else
      {
        q += Vec2(rng.Normal(), rng.Normal());
      }
      p[i] = q;
    }
    for (bool closed : { false, true })
    {
      const Index expected = skeltest::BruteForceCount(p, closed);
      ASSERT_EQ(CountSelfIntersections(p, closed), expected) << "trial " << trial;
      const auto list = FindSelfIntersections(p, closed);
      ASSERT_EQ(static_cast<Index>(list.size()), expected);
      ASSERT_EQ(HasSelfIntersections(p, closed), expected > 0);
      for (const SelfIntersection& x : list)
      {
        ASSERT_LT(x.SegmentA, x.SegmentB);
        ASSERT_TRUE(PolylineSegmentsIntersect(p, x.SegmentA, x.SegmentB, closed));
      }
    }
  }
}

TEST(SkeletonSelfIntersections, DefinitionOnHandMadeCases)
{
  // A figure-eight: one crossing.
  Polyline2 eight = { Vec2(0, 0), Vec2(2, 2), Vec2(2, 0), Vec2(0, 2) };
  EXPECT_EQ(CountSelfIntersections(eight), 1);
  // Passing exactly through a vertex counts on both of its segments.
  Polyline2 vertex = { Vec2(0, 0), Vec2(2, 0), Vec2(4, 0), Vec2(4, 2), Vec2(2, 2), Vec2(2, -2) };
  EXPECT_EQ(CountSelfIntersections(vertex), 2);
  // A 180-degree fold of consecutive segments.
  Polyline2 fold = { Vec2(0, 0), Vec2(2, 0), Vec2(1, 0) };
  EXPECT_EQ(CountSelfIntersections(fold), 1);
  // A square, open: no intersection; closed: none either; a bow-tie closed: one.
  Polyline2 square = { Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1) };
  EXPECT_EQ(CountSelfIntersections(square), 0);
  EXPECT_EQ(CountSelfIntersections(square, true), 0);
  Polyline2 bow = { Vec2(0, 0), Vec2(1, 1), Vec2(1, 0), Vec2(0, 1) };
  EXPECT_EQ(CountSelfIntersections(bow, true), 1); // the two diagonals cross
  EXPECT_EQ(CountSelfIntersections(Polyline2{}), 0);
  EXPECT_EQ(CountSelfIntersections(Polyline2{ Vec2(1, 1) }), 0);
  Polyline2 bad = { Vec2(0, 0), Vec2(std::nan(""), 0), Vec2(1, 1) };
  EXPECT_THROW(CountSelfIntersections(bad), Error);
}

TEST(SkeletonSelfIntersections, NearLinearOnLongCurves)
{
  // 200k points of a smooth random curve: far too many for a quadratic search in time.
  skeltest::Random rng(3);
  const Index n = 200000;
  Polyline2 p(n);
  double heading = 0.0;
  Vec2 q(0, 0);
  for (Index i = 0; i < n; ++i)
  {
    heading += 0.05 * rng.Normal();
    q += Vec2(std::cos(heading), std::sin(heading));
    p[i] = q;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const Index count = CountSelfIntersections(p);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("200k-point random walk: %lld self-intersections in %.3f s\n",
    static_cast<long long>(count), s);
  EXPECT_GT(count, 0); // the time is printed, not asserted (tubemapSkeletonBenchmark measures it)
}
