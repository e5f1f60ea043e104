// SPDX-License-Identifier: BSD-3-Clause
// The shared point grid against brute force: nearest (with its tie rule), radius queries, and
// Visit's cells (a superset of the points within reach, in a fixed order), in 3D, flat 3D and 2D.
#include "tubemapPointGrid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

using namespace tubemap;

namespace
{
Polyline3 Cloud(int n, const Vec3& extent, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Polyline3 p(static_cast<std::size_t>(n));
  for (Vec3& q : p)
  {
    q = Vec3(u(rng) * extent.x(), u(rng) * extent.y(), u(rng) * extent.z());
  }
  return p;
}

Index BruteNearest(const Polyline3& p, const Vec3& q)
{
  Index best = -1;
  double bd = std::numeric_limits<double>::infinity();
  for (Index i = 0; i < static_cast<Index>(p.size()); ++i)
  {
    const double d = (p[i] - q).squaredNorm();
    if (d < bd)
    {
      bd = d;
      best = i;
    }
  }
  return best;
}
}

TEST(PointGrid, NearestAndRadiusMatchBruteForce)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-20.0, 120.0);
  for (const Vec3 extent : { Vec3(100, 100, 100), Vec3(100, 100, 0), Vec3(1000, 1, 1) })
  {
    const Polyline3 p = Cloud(3000, extent, 3);
    const PointGrid automatic(p);
    const PointGrid explicitCell(p, 2.5);
    for (int k = 0; k < 500; ++k)
    {
      // Queries inside and outside the box (the ring bound must hold for both).
      const Vec3 q(u(rng) * extent.x() / 100.0, u(rng) * extent.y() / 100.0, u(rng) * extent.z() / 100.0);
      const Index want = BruteNearest(p, q);
      EXPECT_EQ(automatic.Nearest(q), want);
      EXPECT_EQ(explicitCell.Nearest(q), want);
      const double r = 3.0 + 0.01 * k;
      std::vector<Index> got, brute;
      automatic.WithinRadius(q, r, got);
      for (Index i = 0; i < static_cast<Index>(p.size()); ++i)
      {
        if ((p[i] - q).squaredNorm() <= r * r)
        {
          brute.push_back(i);
        }
      }
      std::sort(got.begin(), got.end());
      EXPECT_EQ(got, brute);
    }
  }
}

TEST(PointGrid, NearestStableTakesTheSmallestIndexOfATie)
{
  // A ring of 12 points around the origin: all equidistant, round-off decides the plain nearest.
  Polyline3 ring;
  for (int i = 0; i < 12; ++i)
  {
    const double t = 2.0 * 3.141592653589793 * i / 12.0;
    ring.push_back(Vec3(0.0, 7.0 * std::cos(t), 7.0 * std::sin(t)));
  }
  const PointGrid grid(ring);
  double d = 0.0;
  EXPECT_EQ(grid.NearestStable(Vec3::Zero(), 1e-9, &d), 0);
  EXPECT_NEAR(d, 7.0, 1e-12);
}

TEST(PointGrid, VisitCoversTheReachInAFixedOrder)
{
  const Polyline3 p3 = Cloud(2000, Vec3(200, 80, 0), 11);
  Polyline2 p2;
  for (const Vec3& q : p3)
  {
    p2.push_back(Vec2(q.x(), q.y()));
  }
  const PointGrid g2(p2, 6.0), g3(p3, 6.0);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 300; ++k)
  {
    const Vec2 c(u(rng) * 220.0 - 10.0, u(rng) * 100.0 - 10.0);
    const double reach = 1.0 + 15.0 * u(rng);
    std::vector<Index> a, b;
    g2.Visit(c, reach, [&](Index i) { a.push_back(i); });
    g3.Visit(Vec3(c.x(), c.y(), 0.0), reach, [&](Index i) { b.push_back(i); });
    EXPECT_EQ(a, b); // the 2D grid is the flat 3D one, order included
    std::vector<char> seen(p2.size(), 0);
    for (Index i : a)
    {
      EXPECT_EQ(seen[i], 0) << "point " << i << " visited twice";
      seen[i] = 1;
    }
    for (Index i = 0; i < static_cast<Index>(p2.size()); ++i)
    {
      if ((p2[i] - c).norm() <= reach)
      {
        EXPECT_EQ(seen[i], 1) << "point " << i << " within reach but not visited";
      }
    }
  }
}

TEST(PointGrid, EmptyAndDegenerateSets)
{
  const PointGrid empty{ Polyline3{} };
  EXPECT_EQ(empty.Nearest(Vec3::Zero()), -1);
  int calls = 0;
  empty.Visit(Vec3(0.0, 0.0, 0.0), 10.0, [&](Index) { ++calls; });
  EXPECT_EQ(calls, 0);
  // All points at one place, and a tiny explicit cell on a long extent (the cell is widened to
  // keep the grid small, the answers stay exact).
  const Polyline3 same(50, Vec3(1, 2, 3));
  EXPECT_EQ(PointGrid(same, 1e-9).Nearest(Vec3(5, 5, 5)), 0);
  const Polyline3 wide = Cloud(500, Vec3(1e6, 1e6, 1e6), 2);
  const PointGrid fine(wide, 1e-6);
  const Vec3 q(4e5, 5e5, 6e5);
  EXPECT_EQ(fine.Nearest(q), BruteNearest(wide, q));
}
