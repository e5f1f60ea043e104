// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapPredicates2D.h"

#include "SkeletonTestUtils.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tubemap;

// Exact sign of a 2x2 determinant of small integers scaled by a power of two (exact doubles).
static int ExactSign(long long ax, long long ay, long long bx, long long by, long long cx, long long cy)
{
  const __int128 d = static_cast<__int128>(bx - ax) * (cy - ay) - static_cast<__int128>(by - ay) * (cx - ax);
  return (d > 0) - (d < 0);
}

TEST(SkeletonPredicates, OrientationSignMatchesIntegerArithmetic)
{
  skeltest::Random rng(7);
  // Large integer coordinates (up to 2^40) make products exceed 2^53: the filter fails often
  // and the exact path must decide. Near-collinear triples are forced by construction.
  int exactCases = 0;
  for (int i = 0; i < 200000; ++i)
  {
    const long long R = 1LL << 40;
    long long ax = static_cast<long long>(rng.Uniform() * R), ay = static_cast<long long>(rng.Uniform() * R);
    long long dx = static_cast<long long>(rng.Uniform() * 1000) - 500, dy = static_cast<long long>(rng.Uniform() * 1000) - 500;
    long long k1 = static_cast<long long>(rng.Uniform() * 1000000), k2 = static_cast<long long>(rng.Uniform() * 1000000);
    long long bx = ax + k1 * dx, by = ay + k1 * dy;
    long long cx = ax + k2 * dx + rng.Int(-1, 1), cy = ay + k2 * dy + rng.Int(-1, 1);
    const Vec2 a(static_cast<double>(ax), static_cast<double>(ay));
    const Vec2 b(static_cast<double>(bx), static_cast<double>(by));
    const Vec2 c(static_cast<double>(cx), static_cast<double>(cy));
    const int s = ExactSign(ax, ay, bx, by, cx, cy);
    if (s == 0)
    {
      ++exactCases;
    }
    ASSERT_EQ(Orient2DSign(a, b, c), s) << "case " << i;
  }
  EXPECT_GT(exactCases, 1000); // many exactly collinear triples were tested
}

TEST(SkeletonPredicates, OrientationOfShewchukNearDegenerateGrid)
{
  // Points on the line y = x perturbed by single ulps: the naive formula gives wrong signs here
  // (Kettner et al., "Classroom examples of robustness problems"). Compare with the exact
  // answer from long double-free reasoning: c = (0.5 + i ulp, 0.5 + j ulp) vs line (12,12)-(24,24)
  // is left of the line iff j > i.
  const Vec2 b(12.0, 12.0), c(24.0, 24.0);
  const double ulp = std::nextafter(0.5, 1.0) - 0.5;
  for (int i = 0; i < 64; ++i)
  {
    for (int j = 0; j < 64; ++j)
    {
      const Vec2 a(0.5 + i * ulp, 0.5 + j * ulp);
      const int expected = (j > i) - (j < i);
      ASSERT_EQ(Orient2DSign(b, c, a), expected) << i << " " << j;
    }
  }
}

TEST(SkeletonPredicates, SegmentIntersectionCases)
{
  const Vec2 o(0, 0), x(2, 0), y(0, 2), xy(2, 2);
  EXPECT_TRUE(SegmentsIntersect(o, xy, x, y));                      // proper crossing
  EXPECT_TRUE(SegmentsIntersect(o, x, Vec2(1, 0), Vec2(1, 5)));     // T-touch
  EXPECT_TRUE(SegmentsIntersect(o, x, Vec2(1, 0), Vec2(3, 0)));     // collinear overlap
  EXPECT_TRUE(SegmentsIntersect(o, x, x, Vec2(3, 0)));              // share an end point
  EXPECT_FALSE(SegmentsIntersect(o, x, Vec2(2.5, 0), Vec2(3, 0)));  // collinear, apart
  EXPECT_FALSE(SegmentsIntersect(o, x, Vec2(0, 1), Vec2(2, 1)));    // parallel
  EXPECT_TRUE(SegmentsIntersect(o, x, Vec2(1, 0), Vec2(1, 0)));     // point on segment
  EXPECT_FALSE(SegmentsIntersect(o, x, Vec2(1, 1e-300), Vec2(1, 1e-300))); // point just above
  EXPECT_TRUE(AdjacentSegmentsOverlap(o, x, Vec2(1, 0)));           // folds back
  EXPECT_FALSE(AdjacentSegmentsOverlap(o, x, Vec2(3, 0)));          // goes on straight
  EXPECT_FALSE(AdjacentSegmentsOverlap(o, x, Vec2(2, 1)));          // turns
  const SegmentMeeting m = SegmentIntersectionPoint(o, xy, x, y);
  EXPECT_NEAR(m.Point.x(), 1.0, 1e-15);
  EXPECT_NEAR(m.Point.y(), 1.0, 1e-15);
  EXPECT_NEAR(m.ParamA, 0.5, 1e-15);
  EXPECT_NEAR(m.ParamB, 0.5, 1e-15);
  const Vec2 r = ReflectThroughLine(Vec2(1, 3), o, x);
  EXPECT_NEAR((r - Vec2(1, -3)).norm(), 0.0, 1e-15);
}
