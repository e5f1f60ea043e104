// SPDX-License-Identifier: BSD-3-Clause
// Centerline extraction on analytic tubes: accuracy against the true axis, radius, spacing,
// oriented grids, given end points, and the refusals.
#include "tubemapLumenCenterline.h"

#include "ImagingTestScene.h"
#include "../../Common/Testing/tubemapTestSupport.h"

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <numeric>

using namespace tubemap;
using testsupport::ErrorMessage;
using testscene::Scene;

namespace
{
std::vector<std::uint8_t> TubeMask(const ImagingGrid& g, const Scene& scene)
{
  std::vector<std::uint8_t> m(static_cast<size_t>(g.VoxelCount()), 0);
  for (Index k = 0; k < g.Dimensions[2]; ++k)
    for (Index j = 0; j < g.Dimensions[1]; ++j)
      for (Index i = 0; i < g.Dimensions[0]; ++i)
      {
        m[static_cast<size_t>(g.Linear(i, j, k))] = scene.InTube(g.Point(i, j, k)) ? 1 : 0;
      }
  return m;
}

struct Accuracy
{
  double Mean = 0.0, Max = 0.0, RadiusMedianError = 0.0, RadiusMedianSigned = 0.0;
  Index Used = 0;
};

// Distances from the centerline points (leaving out `trim` mm at each end) to the true axis.
Accuracy Measure(const LumenCenterline& c, const Scene& scene, double trim)
{
  Accuracy a;
  std::vector<double> radiusErrors, signedErrors;
  for (size_t i = 0; i < c.Points.size(); ++i)
  {
    if (c.ArcLength[i] < trim || c.ArcLength[i] > c.Length - trim)
    {
      continue;
    }
    const double d = scene.AxisDistance(c.Points[i]);
    a.Mean += d;
    a.Max = std::max(a.Max, d);
    radiusErrors.push_back(std::abs(c.Radius[i] - scene.TubeRadius));
    signedErrors.push_back(c.Radius[i] - scene.TubeRadius);
    ++a.Used;
  }
  a.Mean /= static_cast<double>(std::max<Index>(1, a.Used));
  std::nth_element(radiusErrors.begin(), radiusErrors.begin() + radiusErrors.size() / 2, radiusErrors.end());
  a.RadiusMedianError = radiusErrors[radiusErrors.size() / 2];
  std::nth_element(signedErrors.begin(), signedErrors.begin() + signedErrors.size() / 2, signedErrors.end());
  a.RadiusMedianSigned = signedErrors[signedErrors.size() / 2];
  std::printf("centerline vs axis: mean %.3f mm, max %.3f mm, radius median error %.3f (signed %.3f) mm, %lld points\n",
    a.Mean, a.Max, a.RadiusMedianError, a.RadiusMedianSigned, static_cast<long long>(a.Used));
  return a;
}

void ExpectUniformSpacing(const LumenCenterline& c)
{
  ASSERT_GE(c.Points.size(), 3u);
  const double first = (c.Points[1] - c.Points[0]).norm();
  for (size_t i = 1; i < c.Points.size(); ++i)
  {
    // Equal arc-length steps on the smoothed curve: chords agree to a few micrometres.
    EXPECT_NEAR((c.Points[i] - c.Points[i - 1]).norm(), first, 5e-3 * first);
  }
  EXPECT_NEAR(first, 1.0, 0.5 / static_cast<double>(c.Points.size() - 1) + 1e-3);
}

// The centerline of the scene's tube on g, checked against the tube's axis: mean and largest
// distance and the median radius error (mm) below the bounds, over more than 100 points.
LumenCenterline ExpectFollowsAxis(
  const ImagingGrid& g, const Scene& scene, double mean, double max, double radiusError)
{
  const std::vector<std::uint8_t> mask = TubeMask(g, scene);
  const LumenCenterline c = ExtractLumenCenterline(mask.data(), g);
  const Accuracy a = Measure(c, scene, scene.TubeRadius);
  EXPECT_LT(a.Mean, mean) << c.Summary();
  EXPECT_LT(a.Max, max) << c.Summary();
  EXPECT_LT(a.RadiusMedianError, radiusError);
  EXPECT_GT(a.Used, 100);
  return c;
}

}

TEST(LumenCenterline, FollowsTheAxisOfABentTube)
{
  Scene scene;
  const ImagingGrid g = testscene::AxisGrid(0.8, Vec3(10.0, 20.0, -8.0), Vec3(90.0, 60.0, 62.0));
  const LumenCenterline c = ExpectFollowsAxis(g, scene, 0.4, 1.2, 0.25);
  // Tip to tip: the axis plus the two hemispherical caps.
  EXPECT_NEAR(c.Length, scene.AxisLength() + 2.0 * scene.TubeRadius, 0.03 * scene.AxisLength());
  ExpectUniformSpacing(c);
  // The two ends are the tops of the two legs (in either order).
  const double zTop = scene.LegTop + scene.TubeRadius;
  EXPECT_NEAR(c.Points.front()[2], zTop, 1.5);
  EXPECT_NEAR(c.Points.back()[2], zTop, 1.5);
  EXPECT_GT(std::abs(c.Points.front()[0] - c.Points.back()[0]), 30.0);
  EXPECT_EQ(c.ComponentVoxels, c.LumenVoxels);
}

TEST(LumenCenterline, OrientedAnisotropicGridGivesTheSameWorldCurve)
{
  Scene scene;
  ImagingGrid g;
  g.Direction = (Eigen::AngleAxisd(0.35, Vec3::UnitX()) * Eigen::AngleAxisd(0.5, Vec3::UnitZ()))
                  .toRotationMatrix();
  g.Spacing = Vec3(0.8, 0.9, 1.1);
  const double half = 45.0;
  for (int a = 0; a < 3; ++a)
  {
    g.Dimensions[static_cast<size_t>(a)] = static_cast<Index>(2.0 * half / g.Spacing[a]) + 1;
  }
  const Vec3 centre(50.0, 40.0, 26.0);
  g.Origin = centre - g.Direction * Vec3::Constant(half);
  const LumenCenterline c = ExpectFollowsAxis(g, scene, 0.5, 1.5, 0.5);
  ExpectUniformSpacing(c);
}

TEST(LumenCenterline, GivenEndpoints)
{
  Scene scene;
  const ImagingGrid g = testscene::AxisGrid(1.0, Vec3(10.0, 20.0, -8.0), Vec3(90.0, 60.0, 62.0));
  std::vector<std::uint8_t> mask = TubeMask(g, scene);
  CenterlineOptions o;
  o.UseGivenEndpoints = true;
  o.StartPoint = Vec3(30.0, 40.0, 45.0);                                   // left leg
  o.EndPoint = scene.ArcCenter + Vec3(0.0, 0.0, -scene.ArcRadius);         // bottom of the U
  const LumenCenterline c = ExtractLumenCenterline(mask.data(), g, o);
  EXPECT_LT((c.Points.front() - o.StartPoint).norm(), 1.0);
  EXPECT_LT((c.Points.back() - o.EndPoint).norm(), 1.0);
  EXPECT_NEAR(c.Length, 20.0 + 0.5 * M_PI * scene.ArcRadius, 2.0);
  const Accuracy a = Measure(c, scene, 2.0);
  EXPECT_LT(a.Mean, 0.5);

  // An end point far from the lumen, and end points in two components.
  o.EndPoint = Vec3(50.0, 40.0, 60.0);
  EXPECT_NE(ErrorMessage([&] { ExtractLumenCenterline(mask.data(), g, o); }).find("not within"),
    std::string::npos);
  for (Index k = 0; k < g.Dimensions[2]; ++k)
    for (Index j = 0; j < g.Dimensions[1]; ++j)
      for (Index i = 0; i < g.Dimensions[0]; ++i)
      {
        const Vec3 p = g.Point(i, j, k);
        if (std::abs(p[2] - 10.0) < 1.5)
        {
          mask[static_cast<size_t>(g.Linear(i, j, k))] = 0; // cut the U in two
        }
      }
  o.EndPoint = scene.ArcCenter + Vec3(0.0, 0.0, -scene.ArcRadius);
  EXPECT_NE(ErrorMessage([&] { ExtractLumenCenterline(mask.data(), g, o); }).find("not connected"),
    std::string::npos);
}

TEST(LumenCenterline, RefusesBadInput)
{
  const ImagingGrid g = testscene::AxisGrid(1.0, Vec3::Zero(), Vec3(9.0, 9.0, 9.0));
  std::vector<std::uint8_t> mask(static_cast<size_t>(g.VoxelCount()), 0);
  EXPECT_NE(ErrorMessage([&] { ExtractLumenCenterline(mask.data(), g); }).find("no foreground"),
    std::string::npos);
  mask[static_cast<size_t>(g.Linear(4, 4, 4))] = 1;
  EXPECT_NE(ErrorMessage([&] { ExtractLumenCenterline(mask.data(), g); }).find("single"),
    std::string::npos);
  EXPECT_NE(ErrorMessage([&] { ExtractLumenCenterline(nullptr, g); }).find("null"), std::string::npos);
  CenterlineOptions o;
  o.PenaltyExponent = 0.0;
  mask[static_cast<size_t>(g.Linear(5, 4, 4))] = 1;
  EXPECT_NE(ErrorMessage([&] { ExtractLumenCenterline(mask.data(), g, o); }).find("PenaltyExponent"),
    std::string::npos);
  o = CenterlineOptions();
  o.UseGivenEndpoints = true;
  o.StartPoint = Vec3(std::nan(""), 0.0, 0.0);
  EXPECT_NE(ErrorMessage([&] { ExtractLumenCenterline(mask.data(), g, o); }).find("not finite"),
    std::string::npos);
  ImagingGrid empty = g;
  empty.Dimensions[0] = 0;
  EXPECT_NE(ErrorMessage([&] { ExtractLumenCenterline(mask.data(), empty); }).find("empty"),
    std::string::npos);
}

TEST(LumenCenterline, SmoothingKeepsEndsAndLines)
{
  // A straight staircase-free line stays straight; the ends stay where they are.
  Polyline3 line;
  for (int i = 0; i <= 40; ++i)
  {
    line.emplace_back(0.7 * i, 0.3 * i, -0.2 * i);
  }
  const Polyline3 s = SmoothAndResample(line, 2.0, 1.0);
  EXPECT_EQ(s.front(), line.front());
  EXPECT_EQ(s.back(), line.back());
  const Vec3 dir = (line.back() - line.front()).normalized();
  for (const Vec3& p : s)
  {
    EXPECT_LT(((p - line.front()) - (p - line.front()).dot(dir) * dir).norm(), 1e-9);
  }
  const double total = (line.back() - line.front()).norm();
  EXPECT_EQ(s.size(), static_cast<size_t>(std::llround(total)) + 1);
  // A zig-zag is smoothed towards its mean line.
  Polyline3 zig;
  for (int i = 0; i <= 60; ++i)
  {
    zig.emplace_back(i, (i % 2) ? 0.5 : -0.5, 0.0);
  }
  const Polyline3 z = SmoothAndResample(zig, 2.0, 1.0);
  for (size_t i = 3; i + 3 < z.size(); ++i)
  {
    EXPECT_LT(std::abs(z[i][1]), 0.05);
  }
  EXPECT_THROW(SmoothAndResample(Polyline3{ Vec3::Zero() }, 1.0, 1.0), Error);
  EXPECT_THROW(SmoothAndResample(Polyline3{ Vec3::Zero(), Vec3::Zero() }, 1.0, 1.0), Error);
  EXPECT_THROW(SmoothAndResample(line, -1.0, 1.0), Error);
}
