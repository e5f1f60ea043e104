// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapConformalTestMeshes.h"
#include "tubemapFoldRepair.h"
#include "tubemapIntrinsicTriangulation.h"
#include "tubemapRicciFlow.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tubemap;

namespace
{
constexpr double Pi = 3.14159265358979323846;
}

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
