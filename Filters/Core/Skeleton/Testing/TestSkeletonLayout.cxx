// SPDX-License-Identifier: BSD-3-Clause
// The whole chain on the real colon midline (GCA-Models EdinGCA_3D_00090), supine view.
#include "tubemapMidlineJSON.h"
#include "tubemapSkeletonLayout.h"

#include "SkeletonTestUtils.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

using namespace tubemap;

namespace
{
bool Exists(const std::string& path)
{
  return static_cast<bool>(std::ifstream(path));
}

// The bound on the Procrustes distance between the final skeleton and the projection; the
// measured figure is printed (see the report).
constexpr double ProcrustesBound = 0.15;
}

TEST(SkeletonLayout, RealColonMidlineSupine)
{
  const std::string path = skeltest::DataFile("gca-colon/large_intestine_path.json");
  if (!Exists(path))
  {
    GTEST_SKIP() << "real data not found: " << path;
  }
  const Midline m = ReadMidlineJSON(path);
  ASSERT_EQ(m.Points.size(), 1375u);
  for (double r : { 0.0, 8.0 })
  {
    SkeletonLayoutOptions o;
    std::vector<double> radius;
    if (r > 0.0)
    {
      radius.assign(m.Points.size(), r);
    }
    const SkeletonLayoutResult res = ComputeSkeletonLayout(m.Points, radius, o);
    EXPECT_EQ(res.IntersectionsAfter, 0);
    EXPECT_EQ(res.Untangling.FinalIntersections, 0);
    EXPECT_EQ(res.Untangling.UnbendFactor, 1.0);
    EXPECT_NEAR(res.Length2D, res.Length3D, 1e-9 * res.Length3D);
    EXPECT_NEAR(res.Length3D, 1391.5, 1.0); // the README's length, less resampling corners
    // Without radius only smoothing shortens the chain (0.3 %). With r = 8 mm the spacing's
    // separation to 1.15 (r_i + r_j) smooths bends and compresses stretches (4.5 % measured);
    // the restoration scales it back exactly (see tubemapSpacing.h, "Cost of the choice").
    EXPECT_LT(std::abs(res.LengthChangeBeforeRestore), r > 0.0 ? 0.06 : 0.02);
    if (r > 0.0)
    {
      // Sections apart by the spacing's goal (less what the final smoothing takes back).
      EXPECT_GE(MinPointSeparation(res.Final, 0.0, o.Spacing.NeighbourArcFactor), 1.1);
    }
    const double d = skeltest::ProcrustesDistance(res.Final.Points, res.Projected.Points);
    const double dl = skeltest::ProcrustesDistance(res.Lengthened.Points, res.Projected.Points);
    EXPECT_LT(d, ProcrustesBound);
    std::printf("colon, supine, radius %.0f mm: %zu points, length 3D %.2f mm, projected %.2f mm, "
                "intersections projected %lld / lengthened %lld / final %lld, %lld iterations "
                "(%lld abutments, %lld loops, %lld crossings), %lld fallbacks, length change "
                "before restore %+.3f %%, clearance %.3f, violations %lld, Procrustes "
                "final-vs-projection %.4f (lengthened-vs-projection %.4f), %.3f s\n",
      r, res.Final.Points.size(), res.Length3D, res.LengthProjected,
      static_cast<long long>(res.IntersectionsProjected),
      static_cast<long long>(res.IntersectionsBefore),
      static_cast<long long>(res.IntersectionsAfter), static_cast<long long>(res.Iterations),
      static_cast<long long>(res.Untangling.Abutments), static_cast<long long>(res.Untangling.Loops),
      static_cast<long long>(res.Untangling.Crossings), static_cast<long long>(res.Fallbacks),
      100.0 * res.LengthChangeBeforeRestore, res.MinClearance,
      static_cast<long long>(res.RadiusSegmentViolations), d, dl, res.Seconds);
    // Every stage carries arc length and the original index.
    for (const Skeleton2* s : { &res.Projected, &res.Lengthened, &res.Untangled, &res.Smoothed,
           &res.Spaced, &res.Final })
    {
      ASSERT_EQ(s->ArcLength.size(), s->Points.size());
      ASSERT_EQ(s->OriginalIndex.size(), s->Points.size());
      EXPECT_EQ(s->OriginalIndex.front(), 0.0);
      EXPECT_EQ(s->OriginalIndex.back(), 1374.0);
    }
    if (r > 0.0)
    {
      EXPECT_TRUE(res.SpacingApplied);
      EXPECT_EQ(res.Final.Radius.size(), res.Final.Points.size());
    }
  }
}

TEST(SkeletonLayout, ViewModesAndProgress)
{
  skeltest::Random rng(77);
  const Polyline3 c = skeltest::RandomSmoothCurve(rng, 5, 200.0, 600);
  SkeletonLayoutOptions o;
  int calls = 0;
  double last = -1.0;
  bool monotone = true;
  auto progress = [&](double f) {
    ++calls;
    monotone = monotone && f >= last - 1e-12;
    last = f;
    return true;
  };
  for (ViewMode mode : { ViewMode::Supine, ViewMode::RightUp, ViewMode::Direction, ViewMode::Automatic })
  {
    o.View = mode;
    o.Right = Vec3(0, 1, 0);
    o.Up = Vec3(0, 0, 1);
    o.ViewDirection = Vec3(1, 1, 0);
    o.Auto.Directions = 60;
    calls = 0;
    last = -1.0;
    const SkeletonLayoutResult res = ComputeSkeletonLayout(c, {}, o, progress);
    EXPECT_EQ(res.IntersectionsAfter, 0);
    EXPECT_GT(calls, 2);
    EXPECT_TRUE(monotone);
    EXPECT_EQ(last, 1.0);
    if (mode == ViewMode::RightUp)
    {
      EXPECT_NEAR((res.Plane.Right - Vec3(0, 1, 0)).norm(), 0.0, 1e-15);
    }
    if (mode == ViewMode::Automatic)
    {
      const ViewScore supine = ScoreView(res.Resampled, SupineViewPlane(), o.Auto.DefaultRadius);
      EXPECT_FALSE(supine < res.AutoViewScore);
    }
  }
  // Aborting.
  EXPECT_THROW(ComputeSkeletonLayout(c, {}, o, [](double f) { return f < 0.5; }), Aborted);
}

TEST(SkeletonLayout, RotatedOrRescaledCenterlineGivesTheSameLayout)
{
  // Issue 9: the whole chain on a 3D serpentine whose sections need spacing (radius 3 mm, legs
  // 5 mm apart) and whose projection does not cross itself. Rotated with the view plane rotated
  // alike, or scaled by 1000 with the resampling step scaled alike (the only length option the
  // chain uses here), the final 2D skeleton is the same to 1e-9 of its extent.
  Polyline3 c;
  std::vector<double> radius;
  const double kPi = 3.14159265358979323846;
  for (int t = 0; t < 5; ++t)
  {
    const bool right = t % 2 == 0;
    for (double x = 0; x < 60.0 - 1e-9; x += 1.0)
    {
      const double u = right ? x : 60.0 - x;
      c.emplace_back(u, 4.0 * std::sin(0.07 * u + t), 5.0 * t + 0.3 * std::sin(0.05 * u + t));
    }
    const double cx = right ? 60.0 : 0.0;
    for (int i = 0; i < 8; ++i)
    {
      const double a = -0.5 * kPi + kPi * i / 8.0;
      c.emplace_back(cx + (right ? 1 : -1) * 2.5 * std::cos(a), 4.0 * std::sin(0.07 * cx + t),
        5.0 * t + 2.5 + 2.5 * std::sin(a));
    }
  }
  for (std::size_t i = 0; i < c.size(); ++i)
  {
    radius.push_back(3.0 + 0.5 * std::sin(0.03 * static_cast<double>(i)));
  }
  SkeletonLayoutOptions o;
  o.View = ViewMode::RightUp; // x right, z up: the serpentine's plane
  const SkeletonLayoutResult base = ComputeSkeletonLayout(c, radius, o);
  ASSERT_EQ(base.IntersectionsProjected, 0);
  ASSERT_GT(base.Spacing.SeparationPasses, 5) << "the spacing must have work to do";
  Vec2 lo = base.Final.Points[0], hi = lo;
  for (const Vec2& p : base.Final.Points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double extent = (hi - lo).maxCoeff();

  const Eigen::Matrix3d rot =
    Eigen::AngleAxisd(40.0 * kPi / 180.0, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  for (const double s : { 1.0, 1000.0, 0.001 })
  {
    Polyline3 cc = c;
    std::vector<double> rc = radius;
    for (Vec3& p : cc)
    {
      p = s * (rot * p);
    }
    for (double& r : rc)
    {
      r *= s;
    }
    SkeletonLayoutOptions oc = o;
    oc.Right = rot * o.Right;
    oc.Up = rot * o.Up;
    oc.ResampleSpacing = s * o.ResampleSpacing;
    const SkeletonLayoutResult r = ComputeSkeletonLayout(cc, rc, oc);
    ASSERT_EQ(r.Final.Points.size(), base.Final.Points.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < r.Final.Points.size(); ++i)
    {
      worst = std::max(worst, (r.Final.Points[i] / s - base.Final.Points[i]).norm());
    }
    std::printf("layout rotated 40 degrees, x%g: %d / %d separation passes, largest difference "
                "%.3g of the extent\n",
      s, base.Spacing.SeparationPasses, r.Spacing.SeparationPasses, worst / extent);
    EXPECT_LT(worst, 1e-9 * extent) << "scale " << s;
  }
}

// SkeletonLayoutOptions::Placed (issue 24, a colon segment on the whole colon's layout): the
// final skeleton is the placed polyline at the resampled centerline's arc-length fractions,
// point for point with Resampled; a bad polyline is refused.
TEST(SkeletonLayout, PlacedSkeletonReplacesTheLayout)
{
  skeltest::Random rng(5);
  const Polyline3 c = skeltest::RandomSmoothCurve(rng, 4, 150.0, 400);
  SkeletonLayoutOptions o;
  // An arc of a circle, 120 mm long: shorter than the curve, so the points are spaced closer.
  for (int i = 0; i <= 60; ++i)
  {
    const double t = 1.2 * i / 60.0; // radians on a 100 mm circle
    o.Placed.emplace_back(100.0 * std::cos(t), 100.0 * std::sin(t));
  }
  const SkeletonLayoutResult r = ComputeSkeletonLayout(c, {}, o);
  ASSERT_EQ(r.Final.Points.size(), r.Resampled.Points.size());
  EXPECT_NEAR((r.Final.Points.front() - o.Placed.front()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((r.Final.Points.back() - o.Placed.back()).norm(), 0.0, 1e-9);
  EXPECT_NEAR(r.Length2D, 120.0, 0.05); // chords of a circle: a little under its arc
  EXPECT_EQ(r.IntersectionsAfter, 0);
  EXPECT_TRUE(r.Projected.Points.empty()); // the layout's stages were skipped
  const double L3 = r.Resampled.ArcLength.back();
  for (std::size_t j = 0; j < r.Final.Points.size(); j += 37)
  {
    // On the circle, at the angle of the point's arc-length fraction.
    const double t = 1.2 * r.Resampled.ArcLength[j] / L3;
    EXPECT_NEAR((r.Final.Points[j] - Vec2(100.0 * std::cos(t), 100.0 * std::sin(t))).norm(), 0.0, 0.05);
  }
  SkeletonLayoutOptions bad;
  bad.Placed = { Vec2(1, 2) };
  EXPECT_THROW(ComputeSkeletonLayout(c, {}, bad), Error);
  bad.Placed = { Vec2(1, 2), Vec2(1, 2) };
  EXPECT_THROW(ComputeSkeletonLayout(c, {}, bad), Error);
  bad.Placed = { Vec2(0, 0), Vec2(std::nan(""), 2) };
  EXPECT_THROW(ComputeSkeletonLayout(c, {}, bad), Error);
}
