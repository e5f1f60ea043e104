// SPDX-License-Identifier: BSD-3-Clause
// The exact polygon self-intersection test and the boundary placement (eq. 4 + local shrink).
#include "SurfaceTestUtils.h"
#include "tubemapBoundaryPlacement.h"
#include "tubemapPolygonSimplicity.h"
#include "tubemapPredicates2D.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

using namespace tubemap;
using namespace tubemap::surface_test;

namespace
{
__extension__ typedef __int128 Int128; // exact reference determinants (GCC, Clang)

// A loop like SliceSurface's: side 0 forward, the end hole, side 1 backward, the start hole.
BoundaryLoopInput SyntheticLoop(
  std::mt19937_64& rng, Index m, Index pathCount, int startHole = 2, int endHole = 2)
{
  std::vector<double> t(static_cast<std::size_t>(pathCount), 0.0);
  for (Index i = 1; i < pathCount; ++i)
  {
    t[i] = t[i - 1] + 0.05 + Uniform(rng);
  }
  for (Index i = 0; i < pathCount; ++i)
  {
    t[i] *= static_cast<double>(m - 1) / t.back();
  }
  t.back() = static_cast<double>(m - 1);
  BoundaryLoopInput in;
  Index id = 0;
  auto add = [&](double p, int side, char onPath) {
    in.VertexIds.push_back(id++);
    in.Parameter.push_back(p);
    in.Side.push_back(side);
    in.OnPath.push_back(onPath);
  };
  for (Index i = 0; i < pathCount; ++i)
  {
    add(t[i], 0, 1);
  }
  for (int k = 0; k < endHole; ++k)
  {
    add(static_cast<double>(m - 1), 0, 0);
  }
  for (Index i = pathCount; i-- > 0;)
  {
    add(t[i], 1, 1);
  }
  for (int k = 0; k < startHole; ++k)
  {
    add(0.0, 0, 0);
  }
  return in;
}

// m skeleton points 2 apart along x, radius 5 + growth j at point j, and a synthetic loop of
// pathCount cut-path vertices around it (holes of 2 and 3 vertices), seeded.
BoundaryLoopInput StraightSkeleton(Index m, double growth, unsigned seed, Index pathCount,
  Polyline2* skel, std::vector<double>* radius)
{
  for (Index j = 0; j < m; ++j)
  {
    skel->emplace_back(2.0 * static_cast<double>(j), 0.0);
    radius->push_back(5.0 + growth * static_cast<double>(j));
  }
  std::mt19937_64 rng(seed);
  return SyntheticLoop(rng, m, pathCount, 2, 3);
}

Polyline2 Polygon(std::initializer_list<std::pair<double, double>> pts)
{
  Polyline2 p;
  for (const auto& q : pts)
  {
    p.emplace_back(q.first, q.second);
  }
  return p;
}
}

TEST(SurfacePolygon, KnownCases)
{
  EXPECT_TRUE(IsSimplePolygon(Polygon({ { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } })));
  const SelfIntersections bowtie =
    FindPolygonSelfIntersections(Polygon({ { 0, 0 }, { 1, 1 }, { 1, 0 }, { 0, 1 } }));
  EXPECT_EQ(bowtie.Count, 1);
  ASSERT_EQ(bowtie.Pairs.size(), 1u);
  EXPECT_EQ(bowtie.Pairs[0], std::make_pair(Index(0), Index(2)));
  // Figure eight touching at one vertex.
  EXPECT_FALSE(IsSimplePolygon(
    Polygon({ { 0, 0 }, { 2, 0 }, { 1, 1 }, { 2, 2 }, { 0, 2 }, { 1, 1 } })));
  // A vertex touching a non-adjacent edge.
  EXPECT_FALSE(IsSimplePolygon(Polygon({ { 0, 0 }, { 4, 0 }, { 4, 4 }, { 2, 0 }, { 0, 4 } })));
  // Collinear overlap of non-adjacent edges.
  EXPECT_FALSE(IsSimplePolygon(
    Polygon({ { 0, 0 }, { 3, 0 }, { 3, 1 }, { 2, 1 }, { 2, 0 }, { 1, 0 }, { 1, -1 }, { 0, -1 } })));
  // A spike folding back onto its neighbour.
  const SelfIntersections spike =
    FindPolygonSelfIntersections(Polygon({ { 0, 0 }, { 2, 0 }, { 1, 0 }, { 1, 1 } }));
  EXPECT_FALSE(spike.Simple());
  // Zero-length edge.
  const SelfIntersections zero =
    FindPolygonSelfIntersections(Polygon({ { 0, 0 }, { 1, 0 }, { 1, 0 }, { 0, 1 } }));
  EXPECT_EQ(zero.DegenerateSegments, 1);
  EXPECT_FALSE(zero.Simple());
  // Not a polygon / non-finite.
  EXPECT_FALSE(IsSimplePolygon(Polygon({ { 0, 0 }, { 1, 0 } })));
  EXPECT_FALSE(IsSimplePolygon(Polygon({ { 0, 0 }, { 1, 0 }, { std::nan(""), 1 } })));
  // Open polyline: the closing edge does not exist.
  const Polyline2 c = Polygon({ { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } });
  EXPECT_EQ(FindPolygonSelfIntersections(c, false).Count, 0);
  EXPECT_EQ(FindPolygonSelfIntersections(Polygon({ { 0, 0 }, { 1, 1 }, { 1, 0 }, { 0, 1 } }), false).Count, 1);
  EXPECT_EQ(FindPolygonSelfIntersections(Polygon({ { 0, 0 }, { 2, 0 }, { 2, 1 }, { 1, -1 } }), false).Count, 1);
  // Orientation.
  EXPECT_GT(PolygonSignedArea2(Polygon({ { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } })), 0.0);
}

TEST(SurfacePolygon, OrientationIsExact)
{
  // Integer coordinates below 2^53 are exact doubles; 128-bit integers give the exact determinant.
  std::mt19937_64 rng(7);
  int nearZero = 0;
  for (int trial = 0; trial < 20000; ++trial)
  {
    // a, b = a + 1024 d, c = a + 3 d + e with e in {-1, 0, 1}^2: exactly collinear for e = 0,
    // otherwise off the line by far less than the floating-point error of the determinant.
    auto big = [&]() { return static_cast<long long>(rng() >> 13) - (1LL << 50); };
    auto mid = [&]() { return static_cast<long long>(rng() >> 25) - (1LL << 38); };
    const long long ax = big(), ay = big(), dx = mid(), dy = mid();
    const long long bx = ax + 1024 * dx, by = ay + 1024 * dy;
    const long long cx = ax + 3 * dx + static_cast<long long>(rng() % 3) - 1;
    const long long cy = ay + 3 * dy + static_cast<long long>(rng() % 3) - 1;
    const Int128 det = static_cast<Int128>(bx - ax) * (cy - ay) -
      static_cast<Int128>(by - ay) * (cx - ax);
    const int expected = det > 0 ? 1 : (det < 0 ? -1 : 0);
    nearZero += expected == 0 ? 1 : 0;
    const int got = Orient2DSign(Vec2(double(ax), double(ay)),
      Vec2(double(bx), double(by)), Vec2(double(cx), double(cy)));
    ASSERT_EQ(got, expected) << trial;
  }
  EXPECT_GT(nearZero, 0) << "some exactly collinear cases were tested";
}

TEST(SurfacePolygon, GridMatchesBruteForce)
{
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 300; ++trial)
  {
    const int n = 3 + static_cast<int>(rng() % 120);
    Polyline2 p;
    const bool star = trial % 2 == 0;
    for (int i = 0; i < n; ++i)
    {
      if (star)
      {
        const double a = 2.0 * M_PI * (i + 0.5 * Uniform(rng)) / n;
        const double r = 1.0 + 2.0 * Uniform(rng);
        p.emplace_back(r * std::cos(a), r * std::sin(a));
      }
      else
      {
        // Lattice points: many touching and collinear configurations.
        p.emplace_back(double(rng() % 8), double(rng() % 8));
      }
    }
    const SelfIntersections x = FindPolygonSelfIntersections(p);
    EXPECT_EQ(x.Count + x.DegenerateSegments, BruteForcePolygonIntersections(p)) << trial;
    if (star)
    {
      EXPECT_TRUE(x.Simple()) << "a star-shaped polygon in angular order is simple";
    }
  }
}

TEST(SurfaceBoundary, StraightSkeletonFollowsEquationFour)
{
  const Index m = 51;
  Polyline2 skel;
  std::vector<double> radius;
  const BoundaryLoopInput loop = StraightSkeleton(m, 0.1, 3, 30, &skel, &radius);
  const BoundaryPolygon b = PlaceBoundary(skel, radius, loop);
  EXPECT_EQ(b.MinShrinkFactor, 1.0);
  EXPECT_TRUE(IsSimplePolygon(b.Points));
  EXPECT_LT(b.SignedArea, 0.0);
  for (std::size_t i = 0; i < b.Points.size(); ++i)
  {
    if (!loop.OnPath[i])
    {
      continue;
    }
    const double t = loop.Parameter[i];
    const double r = 5.0 + 0.1 * t; // linear radius: interpolation is exact
    // Up to half the grid the polygon is rounded to (issue 9's invariance); the far corner of
    // each end edge moves by up to (hole vertices + 1) / 2 quanta to make that edge exactly
    // straight (holes of 2 and 3 vertices here).
    const double tol = 2.0 * b.GridQuantum + 1e-12;
    EXPECT_NEAR(b.Points[i].x(), 2.0 * t, tol);
    EXPECT_NEAR(b.Points[i].y(), loop.Side[i] == 0 ? r : -r, tol);
  }
  // Hole vertices at equal intervals across the ends: end hole 3 vertices between the end
  // corners (y = +r and -r), start hole 2 vertices.
  const std::size_t n = 30;
  const double rEnd = 5.0 + 0.1 * (m - 1);
  for (int q = 1; q <= 3; ++q)
  {
    EXPECT_NEAR(b.Points[n - 1 + q].x(), 2.0 * (m - 1), 2.0 * b.GridQuantum);
    EXPECT_NEAR(b.Points[n - 1 + q].y(), rEnd - 2.0 * rEnd * q / 4.0, 2.0 * b.GridQuantum);
  }
  for (int q = 1; q <= 2; ++q)
  {
    EXPECT_NEAR(b.Points[2 * n + 2 + q].y(), -5.0 + 10.0 * q / 3.0, 2.0 * b.GridQuantum);
  }
}

TEST(SurfaceBoundary, CircleKeepsTheRadius)
{
  // A half circle of radius 50 with a ribbon of radius 10: side 0 (left, the inside of a
  // counter-clockwise arc) at distance 40 from the centre, side 1 at 60, within the chord error.
  Polyline2 skel;
  const Index m = 158;
  for (Index j = 0; j < m; ++j)
  {
    const double a = M_PI * j / (m - 1);
    skel.emplace_back(50.0 * std::cos(a), 50.0 * std::sin(a));
  }
  const std::vector<double> radius(m, 10.0);
  std::mt19937_64 rng(5);
  const BoundaryLoopInput loop = SyntheticLoop(rng, m, 100);
  const BoundaryPolygon b = PlaceBoundary(skel, radius, loop);
  EXPECT_EQ(b.MinShrinkFactor, 1.0);
  for (std::size_t i = 0; i < b.Points.size(); ++i)
  {
    if (loop.OnPath[i])
    {
      EXPECT_NEAR(b.Points[i].norm(), loop.Side[i] == 0 ? 40.0 : 60.0, 0.05) << i;
    }
  }
}

TEST(SurfaceBoundary, OverlapsShrinkLocally)
{
  // A hairpin: legs 16 apart, radius 12 -> the ribbons need to shrink near the legs and the
  // turn, and nowhere near the far ends of the legs... which are close too; use a long
  // approach so that part of the skeleton is untouched.
  Polyline2 skel;
  for (int j = 0; j <= 150; ++j)
  {
    skel.emplace_back(-100.0 + j, 0.0); // approach, far from everything
  }
  for (int j = 1; j <= 50; ++j)
  {
    skel.emplace_back(50.0 + j, 0.0);
  }
  const double rr = 8.0;
  for (int j = 1; j < 25; ++j)
  {
    const double a = M_PI * j / 25.0;
    skel.emplace_back(100.0 + rr * std::sin(a), rr * (1.0 - std::cos(a)));
  }
  for (int j = 0; j <= 60; ++j)
  {
    skel.emplace_back(100.0 - j, 2.0 * rr);
  }
  const Index m = static_cast<Index>(skel.size());
  const std::vector<double> radius(m, 12.0);
  std::mt19937_64 rng(9);
  const BoundaryLoopInput loop = SyntheticLoop(rng, m, 300);
  const BoundaryPolygon b = PlaceBoundary(skel, radius, loop);
  EXPECT_TRUE(IsSimplePolygon(b.Points));
  EXPECT_EQ(BruteForcePolygonIntersections(b.Points), 0);
  EXPECT_LT(b.MinShrinkFactor, 0.7);
  EXPECT_GT(b.MinShrinkFactor, 0.2);
  EXPECT_GT(b.ShrunkPoints, 0);
  EXPECT_EQ(b.ShrinkFactor[20], 1.0) << "the approach, far from the hairpin, keeps its radius";
  for (Index j = 0; j < m; ++j)
  {
    EXPECT_NEAR(b.Radius[j], 12.0 * b.ShrinkFactor[j], 1e-12);
    EXPECT_GT(b.ShrinkFactor[j], 0.0);
    EXPECT_LE(b.ShrinkFactor[j], 1.0);
  }
  // Without the room limits the verification loop alone still makes it simple.
  BoundaryOptions loopOnly;
  loopOnly.LimitRadius = false;
  const BoundaryPolygon c = PlaceBoundary(skel, radius, loop, loopOnly);
  EXPECT_TRUE(IsSimplePolygon(c.Points));
  EXPECT_GT(c.Passes, 0);
  // With no passes allowed it must fail clearly.
  loopOnly.MaxPasses = 0;
  try
  {
    PlaceBoundary(skel, radius, loop, loopOnly);
    FAIL();
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("still self-intersects"), std::string::npos) << e.what();
  }
}

TEST(SurfaceBoundary, BadInput)
{
  Polyline2 skel;
  for (int j = 0; j < 20; ++j)
  {
    skel.emplace_back(j, 0.0);
  }
  std::vector<double> radius(20, 2.0);
  std::mt19937_64 rng(1);
  const BoundaryLoopInput loop = SyntheticLoop(rng, 20, 10);
  auto expectError = [&](const Polyline2& s, const std::vector<double>& r,
                       const BoundaryLoopInput& l, const std::string& part) {
    try
    {
      PlaceBoundary(s, r, l);
      ADD_FAILURE() << "no error (expected \"" << part << "\")";
    }
    catch (const Error& e)
    {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  std::vector<double> bad = radius;
  bad[4] = 0.0;
  expectError(skel, bad, loop, "must be finite and > 0");
  bad[4] = std::nan("");
  expectError(skel, bad, loop, "must be finite and > 0");
  expectError(skel, std::vector<double>(19, 2.0), loop, "radius has 19 values");
  BoundaryLoopInput out = loop;
  out.Parameter[3] = 25.0;
  expectError(skel, radius, out, "outside [0, 19]");
  // Within rounding of the ends (the correspondence interpolates arc lengths) is accepted.
  BoundaryLoopInput rounded = loop;
  rounded.Parameter.front() = -1e-13;
  rounded.Parameter[9] = 19.0 * (1.0 + 1e-12);
  EXPECT_NO_THROW(PlaceBoundary(skel, radius, rounded));
  // A tangled skeleton: the last part crosses the first.
  Polyline2 tangled = skel;
  tangled.emplace_back(10.0, 5.0);
  tangled.emplace_back(5.0, -5.0);
  std::vector<double> r22(22, 2.0);
  std::mt19937_64 rng2(1);
  expectError(tangled, r22, SyntheticLoop(rng2, 22, 10), "untangle it first");
  expectError(Polyline2{ Vec2(0, 0) }, { 1.0 }, loop, "at least 2");
}

TEST(SurfaceRandom, FiveHundredSmoothSkeletonsGiveSimpleBoundaries)
{
  std::mt19937_64 rng(20240611);
  int shrunk = 0;
  double minFactor = 1.0;
  for (int trial = 0; trial < 500; ++trial)
  {
    const std::size_t m = 60 + rng() % 340;
    const double turn = M_PI * (1.0 + 5.0 * Uniform(rng));
    const Polyline2 skel = RandomSmoothCurve(rng, m, 1.0, turn);
    // Random radius profile, up to several times the local room.
    const double r0 = 1.0 + 25.0 * Uniform(rng);
    const double amp = 0.6 * Uniform(rng), freq = 1.0 + 5.0 * Uniform(rng), ph = 6.28 * Uniform(rng);
    std::vector<double> radius(m);
    for (std::size_t j = 0; j < m; ++j)
    {
      radius[j] = r0 * (1.0 + amp * std::sin(2.0 * M_PI * freq * j / m + ph));
    }
    // Cut-path vertices from one per 4 skeleton points to two per point (the real colon: one
    // per 2.3 points at 100k triangles, one per 5 at 20k).
    const Index pathCount = static_cast<Index>(m / 4 + rng() % (2 * m));
    const BoundaryLoopInput loop = SyntheticLoop(rng, static_cast<Index>(m), pathCount,
      1 + static_cast<int>(rng() % 3), 1 + static_cast<int>(rng() % 3));
    BoundaryPolygon b;
    ASSERT_NO_THROW(b = PlaceBoundary(skel, radius, loop)) << "trial " << trial;
    ASSERT_EQ(BruteForcePolygonIntersections(b.Points), 0) << "trial " << trial;
    ASSERT_LT(b.SignedArea, 0.0) << "trial " << trial;
    shrunk += b.MinShrinkFactor < 1.0 ? 1 : 0;
    minFactor = std::min(minFactor, b.MinShrinkFactor);
  }
  EXPECT_GT(shrunk, 50) << "the radius profiles are large enough to need shrinking";
  std::printf("[ figures  ] 500 random skeletons: %d needed shrinking, smallest factor %.3f\n",
    shrunk, minFactor);
}

TEST(SurfaceBoundary, MirrorSidesGivesACounterClockwisePolygon)
{
  Polyline2 skel;
  for (int j = 0; j < 40; ++j)
  {
    skel.emplace_back(j, 0.1 * j * j / 40.0);
  }
  const std::vector<double> radius(40, 3.0);
  std::mt19937_64 rng(2);
  const BoundaryLoopInput loop = SyntheticLoop(rng, 40, 30);
  BoundaryOptions mirrored;
  mirrored.MirrorSides = true;
  const BoundaryPolygon a = PlaceBoundary(skel, radius, loop);
  const BoundaryPolygon b = PlaceBoundary(skel, radius, loop, mirrored);
  EXPECT_LT(a.SignedArea, 0.0);
  EXPECT_GT(b.SignedArea, 0.0);
  // The two differ by the rounding to the grid: at most a quantum times the perimeter.
  double perimeter = 0.0;
  for (std::size_t i = 0; i < a.Points.size(); ++i)
  {
    perimeter += (a.Points[(i + 1) % a.Points.size()] - a.Points[i]).norm();
  }
  EXPECT_NEAR(a.SignedArea, -b.SignedArea, a.GridQuantum * perimeter);
  EXPECT_TRUE(IsSimplePolygon(b.Points));
}

#ifdef TUBEMAP_SURFACE_HAVE_SKELETON_LAYOUT
#include "tubemapSkeletonLayout.h"

// Random smooth 3D curves, whose supine projections tangle, through the skeleton part's chain
// (projection, lengthening, untangling, spacing with the radius), then the boundary. Every
// polygon must be simple and none refused. (Before the spacing's separation stage, 7 of the 500
// were refused: sections or ends closer than about 0.1 mm to another section.)
TEST(SurfaceRandom, ChainSkeletonsOfRandomTangledCurvesGiveSimpleBoundaries)
{
  std::mt19937_64 rng(77);
  int ok = 0, cases = 0, chainFailures = 0, tangledInputs = 0, smoothed = 0, refused = 0;
  int refusedWithViolations = 0;
  double minFactor = 1.0;
  while (cases < 500)
  {
    ASSERT_LT(chainFailures, 100) << "the skeleton chain failed too often";
    // A space curve with smoothly varying curvature and torsion, ~1 mm steps.
    const std::size_t n = 150 + rng() % 250;
    Polyline3 curve;
    Vec3 p(0, 0, 0), t(1, 0, 0), nrm(0, 1, 0);
    const double k0 = 0.02 + 0.1 * Uniform(rng), k1 = 0.1 * Uniform(rng), tau = 0.1 * Uniform(rng);
    const double fk = 1.0 + 6.0 * Uniform(rng), ph = 6.28 * Uniform(rng);
    for (std::size_t i = 0; i < n; ++i)
    {
      curve.push_back(p);
      const double s = static_cast<double>(i) / n;
      const double kappa = k0 + k1 * std::sin(2.0 * M_PI * fk * s + ph);
      const Vec3 b = t.cross(nrm);
      t = (t + kappa * nrm).normalized();
      nrm = (nrm - kappa * t + tau * b);
      nrm = (nrm - nrm.dot(t) * t).normalized();
      p += t;
    }
    std::vector<double> radius(n);
    const double r0 = 1.0 + 12.0 * Uniform(rng), amp = 0.5 * Uniform(rng);
    for (std::size_t i = 0; i < n; ++i)
    {
      radius[i] = r0 * (1.0 + amp * std::sin(0.05 * static_cast<double>(i)));
    }
    SkeletonLayoutOptions lo;
    lo.KeepStages = false;
    SkeletonLayoutResult layout;
    try
    {
      layout = ComputeSkeletonLayout(curve, radius, lo);
    }
    catch (const Error&)
    {
      ++chainFailures;
      continue;
    }
    ++cases;
    tangledInputs += layout.IntersectionsBefore > 0 ? 1 : 0;
    const Polyline2& skel = layout.Final.Points;
    const Index m = static_cast<Index>(skel.size());
    const std::vector<double>& r = layout.Final.Radius;
    ASSERT_EQ(static_cast<Index>(r.size()), m);
    const Index pathCount = static_cast<Index>(m / 4 + rng() % (2 * m));
    const BoundaryLoopInput loop = SyntheticLoop(rng, m, pathCount, 2, 2);
    BoundaryPolygon b;
    try
    {
      b = PlaceBoundary(skel, r, loop);
    }
    catch (const Error& e)
    {
      ++refused;
      refusedWithViolations += layout.RadiusSegmentViolations > 0 ? 1 : 0;
      std::printf("[ refused  ] case %d (%lld radius-segment violations in the chain's "
                  "skeleton): %s\n",
        cases - 1, static_cast<long long>(layout.RadiusSegmentViolations), e.what());
      continue;
    }
    ASSERT_EQ(BruteForcePolygonIntersections(b.Points), 0) << "case " << cases - 1;
    minFactor = std::min(minFactor, b.MinShrinkFactor);
    smoothed += b.SkeletonSmoothingRounds + b.KinkSmoothingSweeps > 0 ? 1 : 0;
    ++ok;
  }
  EXPECT_GT(tangledInputs, 100) << "the random curves exercise the untangling";
  EXPECT_EQ(refused, 0) << "some of the chain's skeletons were refused";
  std::printf("[ figures  ] 500 chain skeletons (%d with tangled projections, %d chain "
              "failures skipped): %d simple, %d refused with an error (%d of them with chain "
              "spacing violations); smallest factor %.3f, %d needed skeleton smoothing\n",
    tangledInputs, chainFailures, ok, refused, refusedWithViolations, minFactor, smoothed);
}
#endif

// Issue 21: the ribbon's half-width k r. A straight skeleton has room for any width: the sides
// lie at +-k r exactly (to the grid), unshrunk; k = 1 is the default's polygon bit for bit; a
// factor outside [1, pi] is refused.
TEST(SurfaceBoundary, RibbonWidthFactorScalesTheHalfWidth)
{
  const Index m = 81;
  Polyline2 skel;
  std::vector<double> radius;
  const BoundaryLoopInput loop = StraightSkeleton(m, 0.05, 21, 40, &skel, &radius);
  const BoundaryPolygon paper = PlaceBoundary(skel, radius, loop);
  BoundaryOptions one;
  one.RibbonWidthFactor = 1.0;
  const BoundaryPolygon same = PlaceBoundary(skel, radius, loop, one);
  ASSERT_EQ(paper.Points.size(), same.Points.size());
  for (std::size_t i = 0; i < paper.Points.size(); ++i)
  {
    EXPECT_EQ(paper.Points[i], same.Points[i]) << "k = 1 is the paper's polygon, vertex " << i;
  }
  // For k > 1 the half-width is averaged along the skeleton (see the header): a constant radius
  // stays what it is.
  const std::vector<double> constant(m, 6.0);
  for (const double k : { 2.0, M_PI })
  {
    BoundaryOptions wide;
    wide.RibbonWidthFactor = k;
    const BoundaryPolygon b = PlaceBoundary(skel, constant, loop, wide);
    EXPECT_EQ(b.MinShrinkFactor, 1.0) << "a straight skeleton needs no shrink, k = " << k;
    EXPECT_TRUE(IsSimplePolygon(b.Points));
    EXPECT_EQ(b.InputRadius, constant) << "InputRadius stays the radius given";
    for (Index j = 0; j < m; ++j)
    {
      EXPECT_NEAR(b.Radius[j], k * 6.0, 1e-12 * k * 6.0);
    }
    for (std::size_t i = 0; i < b.Points.size(); ++i)
    {
      if (loop.OnPath[i])
      {
        const double r = k * 6.0;
        // To the grid, and the end edges' far corners by up to (3 + 1) / 2 quanta more (see
        // StraightSkeletonFollowsEquationFour).
        EXPECT_NEAR(b.Points[i].y(), loop.Side[i] == 0 ? r : -r, 3.0 * b.GridQuantum + 1e-12);
      }
    }
  }
  for (const double bad : { 0.99, 3.1416, 0.0, -1.0, std::nan(""), HUGE_VAL })
  {
    BoundaryOptions o;
    o.RibbonWidthFactor = bad;
    try
    {
      PlaceBoundary(skel, radius, loop, o);
      ADD_FAILURE() << "ribbon width factor " << bad << " accepted";
    }
    catch (const Error& e)
    {
      EXPECT_NE(std::string(e.what()).find("ribbon width factor must be in [1, pi]"), std::string::npos)
        << e.what();
    }
  }
}

// The shrinking still works for a wide ribbon: a hairpin whose legs are 40 apart cannot hold
// ribbons of 3 x 10 on each side; the polygon stays simple, shrunk where the legs face only.
TEST(SurfaceBoundary, WideRibbonShrinksWhereSectionsFace)
{
  Polyline2 skel;
  for (int j = 0; j <= 60; ++j)
  {
    skel.emplace_back(2.0 * j, 0.0);
  }
  for (int j = 1; j < 32; ++j)
  {
    const double a = -M_PI / 2 + M_PI * j / 32.0;
    skel.emplace_back(120.0 + 20.0 * std::cos(a), 20.0 + 20.0 * std::sin(a));
  }
  for (int j = 60; j >= 30; --j)
  {
    skel.emplace_back(2.0 * j, 40.0); // the return leg ends at x = 60, over the first's middle
  }
  const Index m = static_cast<Index>(skel.size());
  const std::vector<double> radius(m, 10.0);
  std::mt19937_64 rng(22);
  const BoundaryLoopInput loop = SyntheticLoop(rng, m, 200);
  BoundaryOptions wide;
  wide.RibbonWidthFactor = 3.0;
  const BoundaryPolygon b = PlaceBoundary(skel, radius, loop, wide);
  EXPECT_TRUE(IsSimplePolygon(b.Points));
  EXPECT_LT(b.MinShrinkFactor, 0.7) << "the legs' ribbons (30 each) cannot both fit in 40";
  EXPECT_GT(b.ShrinkFactor[0], b.MinShrinkFactor + 0.2)
    << "the first leg's start, 72 from the other leg, keeps more of k r: the shrink is local";
  std::printf("wide hairpin, k = 3: min shrink %.3f, at the open end %.3f, mean %.3f\n",
    b.MinShrinkFactor, b.ShrinkFactor[0], b.MeanShrinkFactor);
  for (Index j = 0; j < m; ++j)
  {
    EXPECT_NEAR(b.Radius[j], 30.0 * b.ShrinkFactor[j], 1e-12);
  }
}
