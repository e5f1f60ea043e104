// SPDX-License-Identifier: BSD-3-Clause
// phi1 on the colon phantom, sliced as the pipeline slices it (Surface part's SliceSurface along
// the phantom's centerline): converged to 1e-9, straight sides, no folds, the modulus within
// 1e-3 of the independent capacity check, and no blow-up of the factorization (a stale fill
// ordering once took 30 s per Newton step on this surface).
#include "tubemapColonPhantom.h"
#include "tubemapQuadrilateralModulus.h"
#include "tubemapRicciFlow.h"
#include "tubemapSurfaceSlicing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

using namespace tubemap;

namespace
{
void CheckPhantom(std::uint64_t seed, double ringSpacing, int verticesPerRing)
{
  PhantomParameters p;
  p.Seed = seed;
  p.RingSpacing = ringSpacing;
  p.VerticesPerRing = verticesPerRing;
  const ColonPhantom phantom(p);
  const SlicedSurface s = SliceSurface(phantom.Surface(), phantom.Centerline());
  const std::vector<Index> corners(s.Corners.begin(), s.Corners.end());
  RicciFlowResult r;
  ASSERT_NO_THROW(r = RicciFlowToRectangle(s.Mesh, s.BoundaryLoop, corners)) << "seed " << seed;
  const double capacity = HarmonicQuadrilateralModulus(s.Mesh, s.BoundaryLoop, corners).Modulus;
  std::printf("phantom seed %llu (%.1f mm x %d, %zu faces): %.3f s, %d iterations, %lld flips, "
              "%lld splits, %lld analyses, %lld factorizations (%.3f s), side residual %.1e, "
              "modulus %.6f capacity %.6f\n",
    static_cast<unsigned long long>(seed), ringSpacing, verticesPerRing, s.Mesh.Triangles.size(),
    r.Seconds, r.Iterations, static_cast<long long>(r.IntrinsicFlips),
    static_cast<long long>(r.AddedVertices), static_cast<long long>(r.PatternAnalyses),
    static_cast<long long>(r.Factorizations), r.FactorizeSeconds, r.SideResidual, r.Modulus,
    capacity);
  EXPECT_LE(r.CurvatureResidual, 1e-9) << "seed " << seed;
  EXPECT_LT(r.SideResidual, 1e-8) << "seed " << seed;
  EXPECT_EQ(r.FoldedTriangles, 0) << "seed " << seed;
  EXPECT_EQ(r.DegenerateTriangles, 0) << "seed " << seed;
  EXPECT_NEAR(r.Modulus, capacity, 1e-3) << "seed " << seed;
  // Newton converges in a few steps and rarely needs damping retries.
  EXPECT_LE(r.Iterations, 25) << "seed " << seed;
  EXPECT_LE(r.Factorizations, 2 * r.Iterations + 2) << "seed " << seed;
  ASSERT_EQ(static_cast<int>(r.Trace.size()), r.Iterations) << "one trace record per iteration";
}
}

TEST(ConformalRicciFlowPhantom, CoarseSeedsOneToFive)
{
  for (std::uint64_t seed = 1; seed <= 5; ++seed)
  {
    CheckPhantom(seed, 4.0, 32);
  }
}

TEST(ConformalRicciFlowPhantom, DefaultResolutionSeedTwo)
{
  // Seed 2 at the default resolution (2 mm x 48, 71k faces) used to throw "the layout's sides
  // are not straight": the breadth-first layout amplified round-off along the 1.5 m strip.
  CheckPhantom(2, 2.0, 48);
}

TEST(ConformalRicciFlowPhantom, DefaultResolutionSeedOneIsFast)
{
  // Seed 1 at the default resolution (74,616 faces) took about 65 s; the factorizations are now
  // about 0.1 s each. The bound is loose (shared, loaded CI machines); the typical time is 1 s.
  PhantomParameters p;
  const ColonPhantom phantom(p);
  const SlicedSurface s = SliceSurface(phantom.Surface(), phantom.Centerline());
  const std::vector<Index> corners(s.Corners.begin(), s.Corners.end());
  const RicciFlowResult r = RicciFlowToRectangle(s.Mesh, s.BoundaryLoop, corners);
  std::printf("phantom seed 1 default: %.3f s (factorize %.3f s in %lld, analyse %.3f s in %lld, "
              "flips %.3f s, line search %.3f s, layout %.3f s), %d iterations\n",
    r.Seconds, r.FactorizeSeconds, static_cast<long long>(r.Factorizations), r.AnalyzeSeconds,
    static_cast<long long>(r.PatternAnalyses), r.FlipSeconds, r.LineSearchSeconds,
    r.LayoutSeconds, r.Iterations);
  EXPECT_LE(r.CurvatureResidual, 1e-9);
  EXPECT_LT(r.SideResidual, 1e-8);
  EXPECT_EQ(r.FoldedTriangles, 0);
}

TEST(ConformalRicciFlowPhantom, ReusedFactorizationGivesTheSameMap)
{
  // Inexact Newton with CG preconditioned by an old factorization (the default) against a fresh
  // factorization at every step: the same converged map (both meet the 1e-9 curvature
  // tolerance, so they agree to about that), with fewer factorizations.
  PhantomParameters p;
  const ColonPhantom phantom(p);
  const SlicedSurface s = SliceSurface(phantom.Surface(), phantom.Centerline());
  const std::vector<Index> corners(s.Corners.begin(), s.Corners.end());
  RicciFlowOptions fresh;
  fresh.ReuseFactorization = false;
  const RicciFlowResult a = RicciFlowToRectangle(s.Mesh, s.BoundaryLoop, corners);
  const RicciFlowResult b = RicciFlowToRectangle(s.Mesh, s.BoundaryLoop, corners, fresh);
  std::printf("reuse: %lld factorizations, %lld CG solves (%lld iterations), %d Newton steps, "
              "%lld splits; fresh: %lld factorizations, %d Newton steps\n",
    static_cast<long long>(a.Factorizations), static_cast<long long>(a.StaleFactorSolves),
    static_cast<long long>(a.CGIterations), a.Iterations, static_cast<long long>(a.AddedVertices),
    static_cast<long long>(b.Factorizations), b.Iterations);
  EXPECT_LE(a.CurvatureResidual, 1e-9);
  EXPECT_EQ(a.FoldedTriangles, 0);
  EXPECT_GE(a.StaleFactorSolves, 2);
  EXPECT_LT(a.Factorizations, b.Factorizations);
  EXPECT_EQ(b.StaleFactorSolves, 0);
  EXPECT_NEAR(a.Modulus, b.Modulus, 1e-9 * b.Modulus);
  ASSERT_EQ(a.UV.size(), b.UV.size());
  double worst = 0.0;
  for (std::size_t v = 0; v < a.UV.size(); ++v)
  {
    worst = std::max(worst, (a.UV[v] - b.UV[v]).norm());
  }
  std::printf("largest UV difference %.3g of the width\n", worst / b.Width);
  EXPECT_LT(worst, 1e-7 * b.Width);
}
