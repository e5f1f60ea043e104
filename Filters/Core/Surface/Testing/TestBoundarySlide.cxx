// SPDX-License-Identifier: BSD-3-Clause
// The boundary matched to the surface's conformal coordinate (tubemapBoundarySlide.h): the
// slide's bound, the order along each side, fixed ends and holes, the exact match when
// unbounded, the drift left common to both sides, the width factor, bad input.
#include "SurfaceTestUtils.h"
#include "tubemapBoundarySlide.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace tubemap;
using namespace tubemap::surface_test;

namespace
{
// A random slide problem: m skeleton points with uneven spacing and radius, a loop of n path
// vertices per side (strictly increasing parameters, side 0 forward, side 1 backward, 3 hole
// vertices at each end) and conformal coordinates: s2 a random monotone function of t, s1 a
// monotone warp of it by up to `drift` (< 1) x 0.15 of the strip (the drift).
struct Problem
{
  BoundaryLoopInput Loop;
  std::vector<double> S1, S2, Arc, Radius;
};

Problem RandomProblem(std::mt19937_64& rng, Index m, Index n, double drift)
{
  Problem p;
  p.Arc.assign(static_cast<std::size_t>(m), 0.0);
  p.Radius.resize(static_cast<std::size_t>(m));
  for (Index j = 0; j < m; ++j)
  {
    p.Arc[j] = j > 0 ? p.Arc[j - 1] + 0.5 + Uniform(rng) : 0.0;
    p.Radius[j] = 5.0 + 20.0 * Uniform(rng);
  }
  std::vector<double> t(static_cast<std::size_t>(n), 0.0);
  for (Index i = 1; i < n; ++i)
  {
    t[i] = t[i - 1] + 0.1 + Uniform(rng);
  }
  for (double& x : t)
  {
    x *= static_cast<double>(m - 1) / t.back();
  }
  t.back() = static_cast<double>(m - 1);
  const double tEnd = static_cast<double>(m - 1);
  // Per side its own warps (the two sides of D1 and of D2 differ).
  for (int side = 0; side < 2; ++side)
  {
    std::mt19937_64 w(rng());
    std::vector<double> s2(t.size()), s1(t.size());
    const double a2 = 0.8 * (Uniform(w) - 0.5), a1 = drift * (2.0 * Uniform(w) - 1.0);
    for (std::size_t i = 0; i < t.size(); ++i)
    {
      const double x = t[i] / tEnd;
      s2[i] = x + a2 * std::sin(3.14159265358979323846 * x) / 3.2;
      s1[i] = s2[i] + a1 * std::sin(2.0 * 3.14159265358979323846 * s2[i]) / 6.4;
    }
    for (Index q = 0; q < n; ++q)
    {
      const std::size_t i = static_cast<std::size_t>(side == 0 ? q : n - 1 - q);
      p.Loop.VertexIds.push_back(static_cast<Index>(p.Loop.VertexIds.size()));
      p.Loop.Parameter.push_back(t[i]);
      p.Loop.Side.push_back(side);
      p.Loop.OnPath.push_back(1);
      p.S1.push_back(s1[i]);
      p.S2.push_back(s2[i]);
    }
    for (int h = 0; h < 3; ++h) // the hole at this side's end
    {
      p.Loop.VertexIds.push_back(static_cast<Index>(p.Loop.VertexIds.size()));
      p.Loop.Parameter.push_back(side == 0 ? tEnd : 0.0);
      p.Loop.Side.push_back(0);
      p.Loop.OnPath.push_back(0);
      p.S1.push_back(side == 0 ? 1.0 : 0.0);
      p.S2.push_back(side == 0 ? 1.0 : 0.0);
    }
  }
  return p;
}

double ArcAt(const std::vector<double>& arc, double t)
{
  const Index k = std::min<Index>(static_cast<Index>(t), static_cast<Index>(arc.size()) - 2);
  const double a = t - static_cast<double>(k);
  return (1.0 - a) * arc[k] + a * arc[k + 1];
}

double RadiusAt(const std::vector<double>& r, double t)
{
  return ArcAt(r, t); // the same linear interpolation
}
}

TEST(BoundarySlide, ZeroBoundKeepsTheParametersBitForBit)
{
  std::mt19937_64 rng(3);
  const Problem p = RandomProblem(rng, 200, 60, 0.9);
  BoundarySlideOptions o; // MaxSlideRadii 0
  const BoundarySlide s = SlideBoundaryParameters(p.Loop, p.S1, p.S2, p.Arc, p.Radius, o);
  ASSERT_EQ(s.Parameter.size(), p.Loop.Parameter.size());
  for (std::size_t i = 0; i < s.Parameter.size(); ++i)
  {
    EXPECT_EQ(s.Parameter[i], p.Loop.Parameter[i]) << i;
  }
  EXPECT_EQ(s.MaxSlide, 0.0);
  EXPECT_EQ(s.BoundedVertices, 0);
  EXPECT_GT(s.MeanDriftBefore, 0.0); // there was a drift to take up
}

TEST(BoundarySlide, BoundOrderEndsAndHolesOnRandomProblems)
{
  std::mt19937_64 rng(21);
  Index bounded = 0;
  double before = 0.0, after = 0.0; // the drift's size may grow locally (the rate is what drops)
  for (int trial = 0; trial < 200; ++trial)
  {
    const Index m = 20 + static_cast<Index>(300 * Uniform(rng));
    const Index n = 5 + static_cast<Index>(150 * Uniform(rng));
    Problem p = RandomProblem(rng, m, n, 0.95 * Uniform(rng));
    if (trial % 3 == 2)
    {
      // Sides that do not share their parameters (each slides on its own).
      for (std::size_t i = 0; i < p.Loop.Parameter.size(); ++i)
      {
        double& t = p.Loop.Parameter[i];
        if (p.Loop.OnPath[i] && p.Loop.Side[i] == 1 && t > 0.0 && t < static_cast<double>(m - 1))
        {
          t = std::min(t * (1.0 + 1e-6), static_cast<double>(m - 1) * (1.0 - 1e-9));
        }
      }
    }
    BoundarySlideOptions o;
    o.MaxSlideRadii = 2.0 * Uniform(rng);
    o.Keep = trial % 2 ? 0.1 : 0.02;
    const BoundarySlide s = SlideBoundaryParameters(p.Loop, p.S1, p.S2, p.Arc, p.Radius, o);
    bounded += s.BoundedVertices;
    double maxSlide = 0.0;
    for (std::size_t i = 0; i < s.Parameter.size(); ++i)
    {
      const double t0 = p.Loop.Parameter[i], t1 = s.Parameter[i];
      ASSERT_GE(t1, 0.0);
      ASSERT_LE(t1, static_cast<double>(m - 1));
      if (!p.Loop.OnPath[i])
      {
        ASSERT_EQ(t1, t0) << "hole vertex " << i << " moved, trial " << trial;
        continue;
      }
      const double slide = std::abs(ArcAt(p.Arc, t1) - ArcAt(p.Arc, t0));
      ASSERT_LE(slide, o.MaxSlideRadii * RadiusAt(p.Radius, t0) + 1e-9)
        << "vertex " << i << ", trial " << trial;
      maxSlide = std::max(maxSlide, slide);
      if (t0 == 0.0 || t0 == static_cast<double>(m - 1))
      {
        ASSERT_EQ(t1, t0) << "an end of the path moved, trial " << trial;
      }
    }
    EXPECT_NEAR(s.MaxSlide, maxSlide, 1e-9);
    before += s.MeanDriftBefore;
    after += s.MeanDriftAfter;
    // Strictly increasing along side 0 (loop order) and decreasing along side 1.
    for (std::size_t i = 1; i < s.Parameter.size(); ++i)
    {
      if (p.Loop.OnPath[i] && p.Loop.OnPath[i - 1] && p.Loop.Side[i] == p.Loop.Side[i - 1])
      {
        if (p.Loop.Side[i] == 0)
        {
          ASSERT_GT(s.Parameter[i], s.Parameter[i - 1]) << "order, vertex " << i << ", trial " << trial;
        }
        else
        {
          ASSERT_LT(s.Parameter[i], s.Parameter[i - 1]) << "order, vertex " << i << ", trial " << trial;
        }
      }
    }
  }
  EXPECT_GT(bounded, 0); // the bound was active somewhere (else it was not tested)
  EXPECT_LT(after, 0.5 * before);
}

TEST(BoundarySlide, UnboundedSlideMatchesTheTargetCoordinate)
{
  // With no effective bound and Keep 0 each vertex lands where T2 gives its surface coordinate:
  // re-evaluating s2 at the new parameter (linear interpolation through the old samples)
  // returns s1.
  std::mt19937_64 rng(5);
  const Problem p = RandomProblem(rng, 150, 80, 0.9);
  BoundarySlideOptions o;
  o.MaxSlideRadii = 1e6;
  o.Keep = 0.0;
  const BoundarySlide s = SlideBoundaryParameters(p.Loop, p.S1, p.S2, p.Arc, p.Radius, o);
  EXPECT_EQ(s.BoundedVertices, 0);
  EXPECT_LT(s.MeanDriftAfter, 1e-9);
  for (int side = 0; side < 2; ++side)
  {
    std::vector<double> ts, ss;
    for (std::size_t i = 0; i < p.Loop.Parameter.size(); ++i)
    {
      if (p.Loop.OnPath[i] && p.Loop.Side[i] == side)
      {
        ts.push_back(p.Loop.Parameter[i]);
        ss.push_back(p.S2[i]);
      }
    }
    if (side == 1)
    {
      std::reverse(ts.begin(), ts.end());
      std::reverse(ss.begin(), ss.end());
    }
    for (std::size_t i = 0; i < p.Loop.Parameter.size(); ++i)
    {
      if (!p.Loop.OnPath[i] || p.Loop.Side[i] != side)
      {
        continue;
      }
      const double t = s.Parameter[i];
      const std::size_t q = static_cast<std::size_t>(
        std::upper_bound(ts.begin(), ts.end(), t) - ts.begin());
      if (q == 0 || q == ts.size())
      {
        continue; // the ends (fixed)
      }
      const double a = (t - ts[q - 1]) / (ts[q] - ts[q - 1]);
      EXPECT_NEAR((1.0 - a) * ss[q - 1] + a * ss[q], p.S1[i], 1e-9) << "side " << side << " vertex " << i;
    }
  }
}

TEST(BoundarySlide, NoDriftNoSlide)
{
  std::mt19937_64 rng(8);
  Problem p = RandomProblem(rng, 120, 50, 0.0);
  p.S1 = p.S2;
  BoundarySlideOptions o;
  o.MaxSlideRadii = 1.0;
  const BoundarySlide s = SlideBoundaryParameters(p.Loop, p.S1, p.S2, p.Arc, p.Radius, o);
  EXPECT_LT(s.MaxSlide, 1e-9);
  EXPECT_LT(s.MeanDriftBefore, 1e-9);
}

TEST(BoundarySlide, BadInputIsRefusedWithItsReason)
{
  std::mt19937_64 rng(13);
  const Problem good = RandomProblem(rng, 50, 20, 0.9);
  BoundarySlideOptions o;
  o.MaxSlideRadii = 1.0;
  auto refused = [&](Problem p, BoundarySlideOptions opt, const char* phrase) {
    try
    {
      SlideBoundaryParameters(p.Loop, p.S1, p.S2, p.Arc, p.Radius, opt);
    }
    catch (const Error& e)
    {
      EXPECT_NE(std::string(e.what()).find(phrase), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << "not refused: " << phrase;
  };
  Problem p = good;
  p.S1.pop_back();
  refused(p, o, "one value per loop vertex");
  p = good;
  p.Radius.pop_back();
  refused(p, o, "at least 2 skeleton points");
  BoundarySlideOptions bad = o;
  bad.MaxSlideRadii = -1.0;
  refused(good, bad, "finite and >= 0");
  bad.MaxSlideRadii = std::numeric_limits<double>::quiet_NaN();
  refused(good, bad, "finite and >= 0");
  bad = o;
  bad.Keep = 1.0;
  refused(good, bad, "Keep must be in [0, 1)");
  p = good;
  p.S2[3] = std::numeric_limits<double>::infinity();
  refused(p, o, "non-finite conformal coordinate");
  p = good;
  p.Loop.Parameter[2] = 1e9;
  refused(p, o, "parameter outside");
  p = good;
  p.Arc[10] = p.Arc[9] - 1.0;
  refused(p, o, "decreases");
  p = good;
  p.Radius[4] = 0.0;
  refused(p, o, "finite and > 0");
  p = good;
  for (std::size_t i = 0; i < p.Loop.OnPath.size(); ++i)
  {
    if (p.Loop.Side[i] == 1)
    {
      p.Loop.OnPath[i] = 0;
    }
  }
  refused(p, o, "side 1 has 0 cut-path vertices");
}


TEST(BoundarySlide, TheDriftLeftIsCommonToBothSides)
{
  // Both sides want a large common slide D (beyond the bound) plus their own +-e (the shear,
  // within it): the slides take the whole shear and as much of D as the bound allows, so the
  // drift left is the same on both sides (a translation along the strip, no shear).
  const Index m = 101, n = 41;
  Problem p;
  p.Arc.resize(m);
  p.Radius.assign(m, 5.0);
  for (Index j = 0; j < m; ++j)
  {
    p.Arc[j] = static_cast<double>(j);
  }
  for (int side = 0; side < 2; ++side)
  {
    for (Index q = 0; q < n; ++q)
    {
      const Index k = side == 0 ? q : n - 1 - q;
      const double t = 2.5 * static_cast<double>(k);
      p.Loop.VertexIds.push_back(static_cast<Index>(p.Loop.VertexIds.size()));
      p.Loop.Parameter.push_back(t);
      p.Loop.Side.push_back(side);
      p.Loop.OnPath.push_back(1);
      // s2 = t / 100; s1 the coordinate of t + (20 +- 4) sin(pi t / 100) (monotone).
      const double bump = std::sin(3.14159265358979323846 * t / 100.0);
      p.S2.push_back(t / 100.0);
      p.S1.push_back((t + bump * (20.0 + (side == 0 ? 4.0 : -4.0))) / 100.0);
    }
  }
  BoundarySlideOptions o;
  o.MaxSlideRadii = 1.0; // 5 mm: the common 20 mm is not allowed, the +-4 mm shear is
  o.Keep = 0.0;
  const BoundarySlide s = SlideBoundaryParameters(p.Loop, p.S1, p.S2, p.Arc, p.Radius, o);
  EXPECT_GT(s.BoundedVertices, 0);
  for (Index q = 1; q + 1 < n; ++q)
  {
    const double t = 2.5 * static_cast<double>(q);
    const double bump = std::sin(3.14159265358979323846 * t / 100.0);
    const double left0 = t + bump * 24.0 - s.Parameter[q];               // side 0, vertex q
    const double left1 = t + bump * 16.0 - s.Parameter[2 * n - 1 - q];   // side 1, the same t
    EXPECT_NEAR(left0, left1, 1e-9) << "t = " << t;
    EXPECT_LE(std::abs(s.Parameter[q] - t), 5.0 + 1e-9);
  }
}

TEST(ConformalWidth, FactorFollowsTheRateRatioWithinItsCap)
{
  // s1 advances twice as fast as s2 over the middle third (the surface is conformally longer
  // there than the ribbon): the ribbon is narrowed there (factor ~1/2 deep inside), widened
  // elsewhere to compensate the normalisation, within [1/2, 2]; s1 = s2 gives 1 everywhere.
  const Index m = 601;
  std::vector<double> arc(m), radius(m, 5.0);
  for (Index j = 0; j < m; ++j)
  {
    arc[j] = static_cast<double>(j);
  }
  auto surface = [](double x) { // piecewise linear, rate 2 on [200, 400], 1 elsewhere
    const double u = x < 200.0 ? x : (x < 400.0 ? 200.0 + 2.0 * (x - 200.0) : 600.0 + (x - 400.0));
    return u / 800.0;
  };
  BoundaryLoopInput loop;
  std::vector<double> s1, s2, same;
  for (int side = 0; side < 2; ++side)
  {
    for (Index q = 0; q <= 300; ++q)
    {
      const double t = 2.0 * static_cast<double>(side == 0 ? q : 300 - q);
      loop.VertexIds.push_back(static_cast<Index>(loop.VertexIds.size()));
      loop.Parameter.push_back(t);
      loop.Side.push_back(side);
      loop.OnPath.push_back(1);
      s1.push_back(surface(t));
      s2.push_back(t / 600.0);
    }
  }
  const std::vector<double> one = ConformalWidthFactor(loop, s2, s2, arc, radius);
  for (double f : one)
  {
    EXPECT_NEAR(f, 1.0, 1e-12);
  }
  ConformalWidthOptions o;
  o.WindowRadii = 4.0; // +-20 mm
  const std::vector<double> f = ConformalWidthFactor(loop, s1, s2, arc, radius, o);
  ASSERT_EQ(f.size(), static_cast<std::size_t>(m));
  for (double v : f)
  {
    EXPECT_GE(v, 0.5 - 1e-12);
    EXPECT_LE(v, 2.0 + 1e-12);
  }
  // Rates normalised by the spans: inside 2 / 800 against 1 / 600, outside 1 / 800 against
  // 1 / 600: factors 2/3 and 4/3.
  EXPECT_NEAR(f[300], 2.0 / 3.0, 1e-9);
  EXPECT_NEAR(f[100], 800.0 / 600.0, 1e-9);
  EXPECT_NEAR(f[500], 800.0 / 600.0, 1e-9);
  o.MaxFactor = 1.2;
  for (double v : ConformalWidthFactor(loop, s1, s2, arc, radius, o))
  {
    EXPECT_GE(v, 1.0 / 1.2 - 1e-12);
    EXPECT_LE(v, 1.2 + 1e-12);
  }
  o.MaxFactor = 0.5;
  EXPECT_THROW(ConformalWidthFactor(loop, s1, s2, arc, radius, o), Error);
  o = ConformalWidthOptions();
  o.WindowRadii = 0.0;
  EXPECT_THROW(ConformalWidthFactor(loop, s1, s2, arc, radius, o), Error);
  std::vector<double> flat(s2.size(), 0.5);
  EXPECT_THROW(ConformalWidthFactor(loop, s1, flat, arc, radius), Error);
}
