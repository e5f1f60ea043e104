// SPDX-License-Identifier: BSD-3-Clause
// Lumen segmentation on the analytic abdomen (ImagingTestScene.h): outside air, lungs, bubbles,
// seeds, tagged fluid, holes, orientation, and the refusals.
#include "tubemapLumenMask.h"

#include "ImagingTestScene.h"
#include "../../Common/Testing/tubemapTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace tubemap;
using testsupport::ErrorMessage;
using testscene::Scene;

namespace
{
ImagingGrid SceneGrid(double spacing = 1.0)
{
  return testscene::AxisGrid(spacing, Vec3(0.0, 0.0, 0.0), Vec3(100.0, 80.0, 66.0));
}

// Dice of the mask against the voxels of the tube whose HU is below -500 (the -500 HU edge).
double TubeDice(const std::vector<std::uint8_t>& mask, const ImagingGrid& g, const Scene& scene,
  const std::vector<float>& hu, bool wholeTube = false)
{
  Index both = 0, a = 0, b = 0;
  for (Index k = 0; k < g.Dimensions[2]; ++k)
    for (Index j = 0; j < g.Dimensions[1]; ++j)
      for (Index i = 0; i < g.Dimensions[0]; ++i)
      {
        const Index v = g.Linear(i, j, k);
        const Vec3 p = g.Point(i, j, k);
        const bool truth = wholeTube ? scene.InTube(p)
                                     : (hu[static_cast<size_t>(v)] < -500.0f &&
                                         scene.AxisDistance(p) < scene.TubeRadius + 2.0);
        const bool got = mask[static_cast<size_t>(v)] != 0;
        both += truth && got;
        a += truth;
        b += got;
      }
  return 2.0 * static_cast<double>(both) / static_cast<double>(a + b);
}

}

TEST(LumenMask, KeepsTheColonDropsOutsideAirLungAndBubble)
{
  Scene scene;
  scene.Noise = 30.0;
  const ImagingGrid g = SceneGrid();
  const std::vector<float> hu = testscene::Sample(g, [&](const Vec3& p) { return scene.HU(p); });
  LumenSegmentationReport r;
  const std::vector<std::uint8_t> mask = SegmentLumen(hu.data(), g, {}, &r);
  EXPECT_GE(TubeDice(mask, g, scene, hu), 0.97) << r.Summary();
  EXPECT_GT(r.OutsideAirVoxels, 0);
  EXPECT_EQ(r.LungComponents, 1) << r.Summary();
  EXPECT_GE(r.CandidateComponents, 2) << "the bubble is a separate candidate";
  EXPECT_EQ(r.HeadFeetAxis, 2);
  EXPECT_FALSE(r.HeadAtIndexZero);
  // The tube is cut by the bottom slice (it reaches z = -1 mm): cut by the feet face, still kept.
  Index bottom = 0;
  for (Index j = 0; j < g.Dimensions[1]; ++j)
    for (Index i = 0; i < g.Dimensions[0]; ++i)
    {
      bottom += mask[static_cast<size_t>(g.Linear(i, j, 0))];
    }
  EXPECT_GT(bottom, 0);
  // Nothing of the lung or the bubble.
  for (Index k = 0; k < g.Dimensions[2]; ++k)
    for (Index j = 0; j < g.Dimensions[1]; ++j)
      for (Index i = 0; i < g.Dimensions[0]; ++i)
      {
        const Vec3 p = g.Point(i, j, k);
        if (mask[static_cast<size_t>(g.Linear(i, j, k))])
        {
          ASSERT_LT(scene.AxisDistance(p), scene.TubeRadius + 1.5) << p.transpose();
        }
      }
  EXPECT_EQ(r.LumenVoxels, std::count(mask.begin(), mask.end(), 1));
  EXPECT_NEAR(r.LumenVolume, static_cast<double>(r.LumenVoxels), 1e-9);
}

TEST(LumenMask, LungRuleKeepsGasAtTheTopSlice)
{
  // Remove the lung and lift the legs so the colon gas itself touches the head face: its mean HU
  // is gas-like (-1000), so it is not taken for a lung.
  Scene scene;
  scene.HasLung = false;
  scene.LegTop = 70.0;
  const ImagingGrid g = SceneGrid();
  const std::vector<float> hu = testscene::Sample(g, [&](const Vec3& p) { return scene.HU(p); });
  LumenSegmentationReport r;
  const std::vector<std::uint8_t> mask = SegmentLumen(hu.data(), g, {}, &r);
  EXPECT_EQ(r.LungComponents, 0);
  EXPECT_GE(TubeDice(mask, g, scene, hu), 0.97) << r.Summary();
}

TEST(LumenMask, HeadFaceFollowsTheDirectionMatrix)
{
  // Feet-first slices: k runs towards the feet, so the head face is k = 0.
  Scene scene;
  ImagingGrid g = SceneGrid();
  g.Direction = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  g.Origin = Vec3(0.0, 80.0, 66.0);
  const std::vector<float> hu = testscene::Sample(g, [&](const Vec3& p) { return scene.HU(p); });
  LumenSegmentationReport r;
  const std::vector<std::uint8_t> mask = SegmentLumen(hu.data(), g, {}, &r);
  EXPECT_TRUE(r.HeadAtIndexZero);
  EXPECT_EQ(r.LungComponents, 1);
  EXPECT_GE(TubeDice(mask, g, scene, hu), 0.97);
}

TEST(LumenMask, SeedPicksItsComponent)
{
  Scene scene;
  const ImagingGrid g = SceneGrid();
  const std::vector<float> hu = testscene::Sample(g, [&](const Vec3& p) { return scene.HU(p); });
  LumenSegmentationOptions o;
  o.UseSeedPoint = true;
  o.SeedPoint = scene.BubbleCenter + Vec3(0.3, -0.2, 0.4);
  LumenSegmentationReport r;
  std::vector<std::uint8_t> mask = SegmentLumen(hu.data(), g, o, &r);
  EXPECT_TRUE(r.SeedUsed);
  const double ball = 4.0 / 3.0 * M_PI * std::pow(scene.BubbleRadius, 3);
  EXPECT_GT(r.LumenVoxels, 0.6 * ball);
  EXPECT_LT(r.LumenVoxels, 2.5 * ball);
  // A seed in the tissue next to the bubble snaps to it; one far from any lumen is refused.
  o.SeedPoint = scene.BubbleCenter + Vec3(0.0, 0.0, scene.BubbleRadius + 4.0);
  mask = SegmentLumen(hu.data(), g, o, &r);
  EXPECT_LT(r.LumenVoxels, 2.5 * ball);
  o.SeedPoint = Vec3(50.0, 60.0, 10.0);
  EXPECT_NE(ErrorMessage([&] { SegmentLumen(hu.data(), g, o); }).find("seed point"), std::string::npos);
}

TEST(LumenMask, RefusesATinyLargestComponent)
{
  // Only the gas bubble (0.11 mL) inside the body: no colon. A seed keeps it anyway.
  Scene scene;
  scene.TubeRadius = 0.0;
  scene.HasLung = false;
  const ImagingGrid g = SceneGrid();
  const std::vector<float> hu = testscene::Sample(g, [&](const Vec3& p) { return scene.HU(p); });
  EXPECT_NE(ErrorMessage([&] { SegmentLumen(hu.data(), g); }).find("less than MinLumenVolume"),
    std::string::npos);
  LumenSegmentationOptions o;
  o.MinLumenVolume = 50.0;
  LumenSegmentationReport r;
  SegmentLumen(hu.data(), g, o, &r);
  EXPECT_GT(r.LumenVoxels, 50);
  o = LumenSegmentationOptions();
  o.UseSeedPoint = true;
  o.SeedPoint = scene.BubbleCenter;
  SegmentLumen(hu.data(), g, o, &r);
  EXPECT_TRUE(r.SeedUsed);
}

TEST(LumenMask, TaggedFluidCountsAsLumen)
{
  Scene scene;
  scene.Fluid = true;
  scene.HasBubble = false;
  const ImagingGrid g = SceneGrid(0.8);
  const std::vector<float> hu = testscene::Sample(g, [&](const Vec3& p) { return scene.HU(p); });
  LumenSegmentationReport plain, cleansed;
  const std::vector<std::uint8_t> a = SegmentLumen(hu.data(), g, {}, &plain);
  LumenSegmentationOptions o;
  o.TaggedFluid = true;
  const std::vector<std::uint8_t> b = SegmentLumen(hu.data(), g, o, &cleansed);
  const double dicePlain = TubeDice(a, g, scene, hu, true);
  const double diceCleansed = TubeDice(b, g, scene, hu, true);
  EXPECT_LT(dicePlain, 0.75) << "without cleansing only the air half is found";
  // The fluid's edge against the wall is found at its 200 HU crossing, a little inside the wall.
  EXPECT_GE(diceCleansed, 0.93) << cleansed.Summary();
  EXPECT_GT(cleansed.FluidVoxels, 0);
  EXPECT_EQ(plain.FluidVoxels, 0);
}

TEST(LumenMask, FillsEnclosedPockets)
{
  Scene scene;
  scene.HasBubble = false;
  const Vec3 blob = scene.ArcCenter + Vec3(0.0, 0.0, -scene.ArcRadius); // bottom of the U
  const ImagingGrid g = SceneGrid();
  const std::vector<float> hu = testscene::Sample(g, [&](const Vec3& p) {
    return (p - blob).norm() < 2.0 ? 40.0 : scene.HU(p); // a lump of stool inside the lumen
  });
  LumenSegmentationReport filled, open;
  const std::vector<std::uint8_t> a = SegmentLumen(hu.data(), g, {}, &filled);
  LumenSegmentationOptions o;
  o.FillHoles = false;
  const std::vector<std::uint8_t> b = SegmentLumen(hu.data(), g, o, &open);
  EXPECT_GT(filled.FilledVoxels, 10);
  EXPECT_EQ(open.FilledVoxels, 0);
  const Index centre = g.Linear(50, 40, 5);
  EXPECT_EQ(a[static_cast<size_t>(centre)], 1);
  EXPECT_EQ(b[static_cast<size_t>(centre)], 0);
}

TEST(LumenMask, RefusesBadInput)
{
  Scene scene;
  const ImagingGrid g = SceneGrid(2.0);
  std::vector<float> hu = testscene::Sample(g, [&](const Vec3& p) { return scene.HU(p); });

  // No voxel below -800 HU (e.g. raw unsigned values, or a phantom of tissue only).
  std::vector<float> tissue(hu.size(), 40.0f);
  EXPECT_NE(ErrorMessage([&] { SegmentLumen(tissue.data(), g); }).find("no lumen air"), std::string::npos);
  // All air outside the body.
  std::vector<float> outside = testscene::Sample(g, [&](const Vec3& p) {
    const double bx = (p[0] - 50.0) / 46.0, by = (p[1] - 40.0) / 36.0;
    return bx * bx + by * by < 1.0 ? 40.0 : -1000.0;
  });
  EXPECT_NE(ErrorMessage([&] { SegmentLumen(outside.data(), g); }).find("no air inside the body"),
    std::string::npos);
  // Non-finite voxels.
  std::vector<float> nan = hu;
  nan[7] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_NE(ErrorMessage([&] { SegmentLumen(nan.data(), g); }).find("non-finite"), std::string::npos);
  // Empty grid, null buffer, bad options.
  ImagingGrid empty = g;
  empty.Dimensions[2] = 0;
  EXPECT_NE(ErrorMessage([&] { SegmentLumen(hu.data(), empty); }).find("empty"), std::string::npos);
  EXPECT_NE(ErrorMessage([&] { SegmentLumen(static_cast<const float*>(nullptr), g); }).find("null"),
    std::string::npos);
  LumenSegmentationOptions o;
  o.Connectivity = 4;
  EXPECT_NE(ErrorMessage([&] { SegmentLumen(hu.data(), g, o); }).find("connectivity"), std::string::npos);
  o = LumenSegmentationOptions();
  o.AirThreshold = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(ErrorMessage([&] { SegmentLumen(hu.data(), g, o); }).find("not finite"), std::string::npos);
  o = LumenSegmentationOptions();
  o.GrowthThreshold = -900.0;
  EXPECT_NE(ErrorMessage([&] { SegmentLumen(hu.data(), g, o); }).find("GrowthThreshold"), std::string::npos);
  ImagingGrid singular = g;
  singular.Direction.col(2) = singular.Direction.col(0);
  EXPECT_NE(ErrorMessage([&] { SegmentLumen(hu.data(), singular); }).find("singular"), std::string::npos);
}

TEST(LumenMask, Int16AndDoubleGiveTheSameMask)
{
  Scene scene;
  const ImagingGrid g = SceneGrid(1.5);
  const std::vector<float> hu = testscene::Sample(g, [&](const Vec3& p) { return std::round(scene.HU(p)); });
  std::vector<std::int16_t> s(hu.begin(), hu.end());
  std::vector<double> d(hu.begin(), hu.end());
  const auto a = SegmentLumen(hu.data(), g);
  EXPECT_EQ(SegmentLumen(s.data(), g), a);
  EXPECT_EQ(SegmentLumen(d.data(), g), a);
  LumenSegmentationOptions one;
  one.Threads = 1;
  EXPECT_EQ(SegmentLumen(hu.data(), g, one), a) << "thread count changes nothing";
}
