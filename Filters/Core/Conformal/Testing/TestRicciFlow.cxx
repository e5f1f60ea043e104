// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapConformalTestMeshes.h"
#include "../../Common/Testing/tubemapTestSupport.h"
#include "tubemapFoldRepair.h"
#include "tubemapIntrinsicTriangulation.h"
#include "tubemapQuadrilateralModulus.h"
#include "tubemapRicciFlow.h"
#include "tubemapConstants.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

using namespace tubemap;
using testsupport::ErrorMessage;


TEST(ConformalRicciFlow, LobachevskyIdentities)
{
  // L(pi/2) = 0, L(pi/6) = (3/2) L(pi/3) ... use L(pi/4) = G/2 (Catalan's constant).
  EXPECT_NEAR(IntrinsicTriangulation::Lobachevsky(Pi / 2), 0.0, 1e-14);
  EXPECT_NEAR(IntrinsicTriangulation::Lobachevsky(Pi / 4), 0.9159655941772190 / 2, 1e-14);
  EXPECT_NEAR(IntrinsicTriangulation::Lobachevsky(-Pi / 4), -0.9159655941772190 / 2, 1e-14);
  EXPECT_NEAR(IntrinsicTriangulation::Lobachevsky(Pi + 0.3),
    IntrinsicTriangulation::Lobachevsky(0.3), 1e-14);
}

TEST(ConformalRicciFlow, CylinderModulusIsPerimeterOverLength)
{
  const int n = 24;
  const double r = 2.0, L = 30.0;
  const conformal_test::SlicedDisk d = conformal_test::CutCylinder(n, 60, r, L);
  const RicciFlowResult res = RicciFlowToRectangle(d.Mesh, d.Loop, d.Corners);
  const double P = 2 * n * r * std::sin(Pi / n);
  EXPECT_NEAR(res.Modulus, P / L, 1e-6);
  EXPECT_LE(res.CurvatureResidual, 1e-9);
  EXPECT_EQ(res.FoldedTriangles, 0);
  EXPECT_NEAR(res.Width * res.Height, P * L, 1e-6 * P * L);
}

TEST(ConformalRicciFlow, FrustumModulusConverges)
{
  const double r1 = 1.0, r2 = 3.0, h = 4.0;
  const double s = std::sqrt(h * h + (r2 - r1) * (r2 - r1));
  const double exact = 2 * Pi * (r2 - r1) / (s * std::log(r2 / r1));
  double err[2];
  const int around[2] = { 48, 96 };
  for (int level = 0; level < 2; ++level)
  {
    const conformal_test::SlicedDisk d = conformal_test::CutFrustum(around[level], around[level], r1, r2, h);
    const RicciFlowResult res = RicciFlowToRectangle(d.Mesh, d.Loop, d.Corners);
    err[level] = std::abs(res.Modulus - exact);
    EXPECT_EQ(res.FoldedTriangles, 0);
    std::printf("frustum level %d: modulus %.9f exact %.9f error %.3g iterations %d flips %lld\n",
      level, res.Modulus, exact, err[level], res.Iterations,
      static_cast<long long>(res.IntrinsicFlips));
  }
  EXPECT_LT(err[1], 1e-3);
  EXPECT_LT(err[1], err[0]);
}

namespace
{
// A cut cylinder bent and bulged smoothly: no holes, analytic-free but smooth.
conformal_test::SlicedDisk CurvedOpenTube(int around)
{
  conformal_test::SlicedDisk d = conformal_test::CutCylinder(around, 2 * around, 1.0, 4 * Pi);
  for (Vec3& p : d.Mesh.Points)
  {
    const double z = p.z();
    const double r = 1 + 0.3 * std::sin(z) + 0.2 * std::cos(2 * std::atan2(p.y(), p.x()) + z);
    p = Vec3(p.x() * r + 0.8 * std::sin(0.5 * z), p.y() * r, z);
  }
  return d;
}
}

TEST(ConformalRicciFlow, TargetsSatisfyGaussBonnetAndNeedFourCorners)
{
  const conformal_test::SlicedDisk d = conformal_test::CutCylinder(8, 5, 1.0, 3.0);
  std::vector<char> boundary(d.Mesh.Points.size(), 0);
  for (Index v : d.Loop)
  {
    boundary[v] = 1;
  }
  const std::vector<double> k = RectangleTargetCurvatures(boundary, d.Corners);
  double sum = 0;
  for (double x : k)
  {
    sum += x;
  }
  EXPECT_NEAR(sum, 2 * Pi, 1e-15); // Gauss-Bonnet for a disk: 2 pi chi = 2 pi
  for (std::size_t v = 0; v < k.size(); ++v)
  {
    const bool corner = std::find(d.Corners.begin(), d.Corners.end(), static_cast<Index>(v)) != d.Corners.end();
    EXPECT_EQ(k[v], corner ? Pi / 2 : 0.0);
  }
  std::vector<Index> three(d.Corners.begin(), d.Corners.begin() + 3);
  std::vector<Index> five = d.Corners;
  five.push_back(d.Loop[1]);
  EXPECT_NE(ErrorMessage([&] { RectangleTargetCurvatures(boundary, three); }).find("exactly 4"), std::string::npos);
  EXPECT_NE(ErrorMessage([&] { RicciFlowToRectangle(d.Mesh, d.Loop, five); }).find("exactly 4"), std::string::npos);
  std::vector<Index> repeated = { d.Corners[0], d.Corners[0], d.Corners[2], d.Corners[3] };
  EXPECT_NE(ErrorMessage([&] { RicciFlowToRectangle(d.Mesh, d.Loop, repeated); }).find("corner"), std::string::npos);
  std::vector<Index> unordered = { d.Corners[0], d.Corners[2], d.Corners[1], d.Corners[3] };
  EXPECT_NE(ErrorMessage([&] { RicciFlowToRectangle(d.Mesh, d.Loop, unordered); }).find("loop order"), std::string::npos);
  std::vector<Index> interior = d.Corners;
  interior[1] = 2 * 9 + 3; // ring 2 of 0..4: not on the boundary
  EXPECT_NE(ErrorMessage([&] { RicciFlowToRectangle(d.Mesh, d.Loop, interior); }).find("not on the boundary"), std::string::npos);
  std::vector<Index> badLoop = d.Loop;
  std::swap(badLoop[2], badLoop[3]);
  EXPECT_NE(ErrorMessage([&] { RicciFlowToRectangle(d.Mesh, badLoop, d.Corners); }).find("boundary order"), std::string::npos);
  badLoop = d.Loop;
  badLoop.pop_back();
  EXPECT_NE(ErrorMessage([&] { RicciFlowToRectangle(d.Mesh, badLoop, d.Corners); }).find("vertices but"), std::string::npos);
}

TEST(ConformalRicciFlow, ReversedLoopMirrorsTheMap)
{
  conformal_test::SlicedDisk d = CurvedOpenTube(16);
  const RicciFlowResult a = RicciFlowToRectangle(d.Mesh, d.Loop, d.Corners);
  // The same loop walked the other way, starting at the same corner.
  std::vector<Index> loop(d.Loop.rbegin(), d.Loop.rend());
  std::rotate(loop.begin(), loop.end() - 1, loop.end());
  const std::vector<Index> corners = { d.Corners[0], d.Corners[3], d.Corners[2], d.Corners[1] };
  const RicciFlowResult b = RicciFlowToRectangle(d.Mesh, loop, corners);
  EXPECT_EQ(a.OrientationSign, 1);
  EXPECT_EQ(b.OrientationSign, -1);
  EXPECT_NEAR(b.Modulus, 1.0 / a.Modulus, 1e-9 / a.Modulus);
  EXPECT_EQ(b.FoldedTriangles, 0);
}

TEST(ConformalRicciFlow, ModulusAgreesWithHarmonicCapacity)
{
  // Independent check: the cotangent capacity between the short sides (Dirichlet energy of the
  // harmonic u = 0 / 1 with Neumann long sides) equals H / W.
  // (1) A smooth curved open tube: the two discretizations converge to the same value, O(h^2).
  double diff[2];
  for (int level = 0; level < 2; ++level)
  {
    const conformal_test::SlicedDisk d = CurvedOpenTube(32 << level);
    const double ricci = RicciFlowToRectangle(d.Mesh, d.Loop, d.Corners).Modulus;
    const double capacity = HarmonicQuadrilateralModulus(d.Mesh, d.Loop, d.Corners).Modulus;
    diff[level] = std::abs(ricci - capacity);
    std::printf("open curved tube level %d: Ricci %.7f capacity %.7f\n", level, ricci, capacity);
  }
  EXPECT_LT(diff[1], 1e-4);
  EXPECT_LT(diff[1], 0.5 * diff[0]);
  // (2) A curved capped tube sliced like the colon (one-face holes), colon-like proportions: the
  // moduli agree to 1e-3. The holes are resolved by one ring of triangles, where the two
  // discretizations differ most; the Ricci value is the better one (the capacity decreases
  // towards it under subdivision of the same surface).
  const conformal_test::TubeShape shape =
    conformal_test::DeformedTube(120.0, 1.0, 0.1, 0.3, 0.1, 4);
  const TriMesh closed = conformal_test::CappedTube(shape, 16, 305, 4);
  const conformal_test::SlicedDisk d = conformal_test::SliceAlongShortestPath(closed, 0, 1);
  const double ricci = RicciFlowToRectangle(d.Mesh, d.Loop, d.Corners).Modulus;
  const double capacity = HarmonicQuadrilateralModulus(d.Mesh, d.Loop, d.Corners).Modulus;
  std::printf("capped tube: Ricci %.6f capacity %.6f\n", ricci, capacity);
  EXPECT_NEAR(ricci, capacity, 1e-3);
}

namespace
{
// A short bent capped tube of varying radius, shared by the layout and the boundary-split tests.
conformal_test::TubeShape BentTubeShape()
{
  conformal_test::TubeShape shape;
  shape.Length = 10.0;
  shape.Bend = 0.15;
  shape.RadiusVariation = 0.3;
  shape.Seed = 3;
  return shape;
}
}

TEST(ConformalRicciFlow, SlicedCappedTubeLaysOutWithoutFolds)
{
  const conformal_test::TubeShape shape = BentTubeShape();
  for (bool graded : { false, true })
  {
    const TriMesh closed = conformal_test::CappedTube(shape, 24, 120, graded ? 8 : 6, graded);
    const conformal_test::SlicedDisk d = conformal_test::SliceAlongShortestPath(closed, 0, 1);
    const RicciFlowResult r = RicciFlowToRectangle(d.Mesh, d.Loop, d.Corners);
    EXPECT_LE(r.CurvatureResidual, 1e-9);
    EXPECT_EQ(r.FoldedTriangles, 0);
    EXPECT_EQ(r.DegenerateTriangles, 0);
    EXPECT_LT(r.SideResidual, 1e-7);
    // Corners at the rectangle's corners, every UV inside it.
    EXPECT_EQ(r.UV[d.Corners[0]], Vec2(0, 0));
    EXPECT_NEAR((r.UV[d.Corners[2]] - Vec2(r.Width, r.Height)).norm(), 0.0, 1e-12 * r.Width);
    for (const Vec2& p : r.UV)
    {
      EXPECT_GE(p.x(), -1e-9 * r.Width);
      EXPECT_LE(p.x(), r.Width * (1 + 1e-9));
      EXPECT_GE(p.y(), -1e-9 * r.Width);
      EXPECT_LE(p.y(), r.Height + 1e-9 * r.Width);
    }
    // The rectangle has the surface's area.
    double area = 0;
    for (const Triangle& t : d.Mesh.Triangles)
    {
      area += 0.5 * (d.Mesh.Points[t[1]] - d.Mesh.Points[t[0]]).cross(d.Mesh.Points[t[2]] - d.Mesh.Points[t[0]]).norm();
    }
    EXPECT_NEAR(r.Width * r.Height, area, 1e-9 * area);
  }
}

TEST(ConformalRicciFlow, BoundarySplitsKeepProgressMonotoneAndReuseMatchesFresh)
{
  // A sliced capped tube whose one-face holes make boundary triangles nearly degenerate, so the
  // flow splits boundary edges: the curvature error jumps back up after each split round, the
  // reported progress must not; and the stale-factor steps after a split (CG preconditioned by a
  // factor of the smaller, pre-split matrix) must give the map a fresh factorization gives.
  const conformal_test::TubeShape shape = BentTubeShape();
  const TriMesh closed = conformal_test::CappedTube(shape, 24, 120, 6, false);
  const conformal_test::SlicedDisk d = conformal_test::SliceAlongShortestPath(closed, 0, 1);
  std::vector<double> seen;
  const RicciFlowResult a = RicciFlowToRectangle(d.Mesh, d.Loop, d.Corners, {}, [&](double f) {
    seen.push_back(f);
    return true;
  });
  RicciFlowOptions fresh;
  fresh.ReuseFactorization = false;
  const RicciFlowResult b = RicciFlowToRectangle(d.Mesh, d.Loop, d.Corners, fresh);
  std::printf("splits %lld in %d rounds; reuse: %lld factorizations, %lld CG solves; fresh: %lld "
              "factorizations\n",
    static_cast<long long>(a.AddedVertices), a.SplitRounds,
    static_cast<long long>(a.Factorizations), static_cast<long long>(a.StaleFactorSolves),
    static_cast<long long>(b.Factorizations));
  EXPECT_GT(a.AddedVertices, 0);
  EXPECT_GT(a.StaleFactorSolves, 0);
  for (std::size_t i = 1; i < seen.size(); ++i)
  {
    EXPECT_GE(seen[i], seen[i - 1]) << "progress went back at report " << i;
  }
  EXPECT_LE(a.CurvatureResidual, 1e-9);
  EXPECT_EQ(a.FoldedTriangles, 0);
  ASSERT_EQ(a.UV.size(), b.UV.size());
  double worst = 0.0;
  for (std::size_t v = 0; v < a.UV.size(); ++v)
  {
    worst = std::max(worst, (a.UV[v] - b.UV[v]).norm());
  }
  EXPECT_LT(worst, 1e-7 * b.Width);
}

TEST(ConformalRicciFlow, ProgressAndAbort)
{
  const conformal_test::SlicedDisk d = CurvedOpenTube(16);
  std::vector<double> seen;
  RicciFlowToRectangle(d.Mesh, d.Loop, d.Corners, {}, [&](double f) {
    seen.push_back(f);
    return true;
  });
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.back(), 1.0);
  for (std::size_t i = 1; i < seen.size(); ++i)
  {
    EXPECT_GE(seen[i], seen[i - 1]);
  }
  EXPECT_THROW(RicciFlowToRectangle(d.Mesh, d.Loop, d.Corners, {}, [](double) { return false; }),
    Aborted);
}

TEST(ConformalRicciFlow, NonConvergenceIsReported)
{
  const conformal_test::SlicedDisk d = CurvedOpenTube(16);
  RicciFlowOptions o;
  o.MaxIterations = 1;
  const std::string msg = ErrorMessage([&] { RicciFlowToRectangle(d.Mesh, d.Loop, d.Corners, o); });
  EXPECT_NE(msg.find("did not converge"), std::string::npos) << msg;
  EXPECT_NE(msg.find("after 1 iterations"), std::string::npos) << msg;
}

TEST(ConformalRicciFlow, ThreadCountDoesNotChangeTheResult)
{
  // Above the parallel threshold (20k triangles), 1 and 4 threads give the same map.
  const conformal_test::SlicedDisk d = CurvedOpenTube(72);
  ASSERT_GT(d.Mesh.Triangles.size(), 20000u);
  RicciFlowOptions one, four;
  one.Threads = 1;
  four.Threads = 4;
  const RicciFlowResult a = RicciFlowToRectangle(d.Mesh, d.Loop, d.Corners, one);
  const RicciFlowResult b = RicciFlowToRectangle(d.Mesh, d.Loop, d.Corners, four);
  EXPECT_NEAR(a.Modulus, b.Modulus, 1e-12);
  double err = 0;
  for (std::size_t v = 0; v < a.UV.size(); ++v)
  {
    err = std::max(err, (a.UV[v] - b.UV[v]).norm());
  }
  EXPECT_LT(err, 1e-9 * a.Width);
}
