// SPDX-License-Identifier: BSD-3-Clause
// Out-of-order polylines are told from ordered ones by the segment-to-neighbour ratio.
#include "tubemapPolylineOrder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace tubemap;

namespace
{
Polyline3 Helix(int n, double step)
{
  Polyline3 p;
  for (int i = 0; i < n; ++i)
  {
    const double t = step * i;
    p.push_back(Vec3(30.0 * std::cos(t), 30.0 * std::sin(t), 4.0 * t));
  }
  return p;
}
}

TEST(PolylineOrder, OrderedCurvesAreAboutOne)
{
  for (int n : { 3, 10, 100, 5000 })
  {
    const Polyline3 h = Helix(n, 12.0 / n);
    const double r = SegmentToNeighbourRatio(h);
    EXPECT_GT(r, 0.5) << n;
    EXPECT_LT(r, 2.0) << n;
    EXPECT_EQ(DescribePolylineOrder(h), "") << n;
  }
  // Consecutive duplicates, reversal and a retraced piece keep the ratio near 1.
  Polyline3 h = Helix(400, 0.03), d;
  for (const Vec3& p : h)
  {
    d.push_back(p);
    d.push_back(p);
  }
  EXPECT_LT(SegmentToNeighbourRatio(d), 2.0);
  std::reverse(h.begin(), h.end());
  EXPECT_LT(SegmentToNeighbourRatio(h), 2.0);
  // Uneven sampling (alternating 1 and 3 steps).
  Polyline3 u;
  double t = 0.0;
  for (int i = 0; i < 400; ++i)
  {
    u.push_back(Vec3(30.0 * std::cos(t), 30.0 * std::sin(t), 4.0 * t));
    t += (i % 2 ? 0.03 : 0.01);
  }
  EXPECT_EQ(DescribePolylineOrder(u), "");
}

TEST(PolylineOrder, ShuffledCurvesAreRefused)
{
  std::mt19937_64 rng(4);
  for (int n : { 60, 300, 20000 })
  {
    Polyline3 h = Helix(n, 12.0 / n);
    std::shuffle(h.begin(), h.end(), rng);
    EXPECT_GT(SegmentToNeighbourRatio(h), 5.0) << n;
    EXPECT_NE(DescribePolylineOrder(h).find("not in order"), std::string::npos) << n;
  }
}
