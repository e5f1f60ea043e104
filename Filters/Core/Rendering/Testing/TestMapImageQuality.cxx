// SPDX-License-Identifier: BSD-3-Clause
// Image quality of the CPU ray caster on smooth walls (issue 17.2): a smooth, noise-free bent
// tube shows no brightness steps between neighbouring pixels that show neighbouring wall
// points, and a straight cylinder seen from its axis is uniform. The scenes are analytic (exact
// wall positions, cameras on the axis), so they isolate the renderer: sampling, hit refinement
// and gradient shading. Measured: 0 steps per million (bound 50); largest deviation 0/255 with
// the Sobel normal (2/255 with central differences); normal error 0.59 vs 1.56 degrees rms. The
// same measure on a CT-derived mesh (flying edges and decimation, the pipeline's cameras) is
// Testing/Python/test_render_smooth_wall.py.
#include "tubemapMapRayCaster.h"
#include "tubemapMapTestScene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

using namespace tubemap;

namespace
{
// Adjacent pixel pairs (right and up neighbours) inside the map whose shown wall points lie
// within `near` mm: how many there are and how many differ by more than `step` (of 255) in any
// colour channel.
struct Steps
{
  long Pairs = 0, Large = 0;
  double PerMillion() const { return this->Pairs ? 1e6 * double(this->Large) / double(this->Pairs) : 0.0; }
};

Steps CountSteps(const MapImage& im, double uMin, double uMax, double near = 0.5, int step = 8)
{
  Steps out;
  const int w = im.Geometry.Width, h = im.Geometry.Height;
  auto inside = [&](long p) {
    const double u = im.Geometry.PixelCentre(int(p % w), int(p / w))[0];
    return im.RGBA[4 * p + 3] == 255 && u >= uMin && u <= uMax;
  };
  auto hit = [&](long p) {
    return Vec3(im.HitPoints[3 * p], im.HitPoints[3 * p + 1], im.HitPoints[3 * p + 2]);
  };
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const long p = static_cast<long>(j) * w + i;
      if (!inside(p))
        continue;
      for (const long q : { i + 1 < w ? p + 1 : -1L, j + 1 < h ? p + w : -1L })
      {
        if (q < 0 || !inside(q) || (hit(p) - hit(q)).norm() > near)
          continue;
        ++out.Pairs;
        int d = 0;
        for (int c = 0; c < 3; ++c)
          d = std::max(d, std::abs(int(im.RGBA[4 * p + c]) - int(im.RGBA[4 * q + c])));
        out.Large += d > step;
      }
    }
  }
  return out;
}

// Half a circle of bend radius 45 mm, tube radius 14 mm (the bends of issue 17's S), the scene
// of the step tests.
MapTestSceneOptions BentTubeOptions()
{
  MapTestSceneOptions o;
  o.Radius = 14.0;
  o.BendRadius = 45.0;
  o.Length = M_PI * 45.0;
  o.Jitter = 0.3;
  return o;
}

MapImage RenderAt(const MapTestScene& scene, const MapVolume& volume, int longerSidePixels)
{
  MapRenderOptions r;
  r.LongerSidePixels = longerSidePixels;
  return RenderMap(scene.Map, &volume, r, 2);
}
}

TEST(MapImageQuality, SmoothBentTubeHasNoBrightnessSteps)
{
  const MapTestSceneOptions o = BentTubeOptions();
  const MapTestScene scene = MakeMapTestScene(o);
  const MapVolume volume = scene.Volume();
  const MapImage im = RenderAt(scene, volume, 1024);
  // Away from the scene's ends (10 mm), where the rays leave the volume's box.
  const Steps s = CountSteps(im, 10.0, o.Length - 10.0);
  std::printf("bent tube: %ld pairs, %ld steps > 8/255 (%.1f per million)\n", s.Pairs, s.Large,
    s.PerMillion());
  EXPECT_GT(s.Pairs, 100000);
  EXPECT_LE(s.PerMillion(), 50.0);
}

TEST(MapImageQuality, StraightCylinderSeenFromItsAxisIsUniform)
{
  MapTestSceneOptions o;
  o.Radius = 14.0;
  o.Length = 120.0;
  o.Jitter = 0.3;
  const MapTestScene scene = MakeMapTestScene(o);
  const MapVolume volume = scene.Volume();
  const MapImage im = RenderAt(scene, volume, 800);
  // Away from the ends (20 mm): every pixel within 2/255 of the median colour.
  std::vector<int> reds;
  std::vector<long> kept;
  for (long p = 0; p < long(im.TriangleIds.size()); ++p)
  {
    if (im.TriangleIds[p] < 0)
      continue;
    const double z = im.HitPoints[3 * p + 2];
    if (z < 20.0 || z > o.Length - 20.0)
      continue;
    kept.push_back(p);
  }
  ASSERT_GT(kept.size(), 10000u);
  int worst = 0;
  for (int c = 0; c < 3; ++c)
  {
    std::vector<int> v;
    for (long p : kept)
      v.push_back(im.RGBA[4 * p + c]);
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    const int median = v[v.size() / 2];
    for (long p : kept)
      worst = std::max(worst, std::abs(int(im.RGBA[4 * p + c]) - median));
  }
  std::printf("straight cylinder: %zu pixels, largest deviation %d/255\n", kept.size(), worst);
  EXPECT_LE(worst, 2);
}

TEST(MapImageQuality, SupersamplingAveragesRaysAndKeepsTheImageGeometry)
{
  // Supersampling 3 on the bent tube: the same image geometry; pixels wholly inside the map
  // are the mean of 9 rays of the same wall, so they stay within a few levels of the single-ray
  // image (exactly the same on a uniform wall) and the step count does not grow; the map's
  // outline gets partial coverage (anti-aliasing); HitPoint is the centre ray's, i.e. the
  // single-ray image's own (sub-pixel centre 1,1 of 3 x 3 is the pixel centre).
  const MapTestSceneOptions o = BentTubeOptions();
  const MapTestScene scene = MakeMapTestScene(o);
  const MapVolume volume = scene.Volume();
  const MapImage one = RenderAt(scene, volume, 400);
  MapRenderOptions r;
  r.LongerSidePixels = 400;
  r.Supersampling = 3;
  const MapImage three = RenderMap(scene.Map, &volume, r, 2);
  ASSERT_EQ(three.Geometry.Width, one.Geometry.Width);
  ASSERT_EQ(three.Geometry.Height, one.Geometry.Height);
  EXPECT_EQ(three.Geometry.Origin, one.Geometry.Origin);
  EXPECT_EQ(three.Geometry.Spacing, one.Geometry.Spacing);
  long partial = 0, full = 0, sameHit = 0, bothHit = 0;
  int worst = 0;
  for (long p = 0; p < long(one.TriangleIds.size()); ++p)
  {
    const int a = three.RGBA[4 * p + 3];
    partial += (a > 0 && a < 255) ? 1 : 0;
    if (a == 255 && one.RGBA[4 * p + 3] == 255)
    {
      ++full;
      for (int c = 0; c < 3; ++c)
      {
        worst = std::max(worst, std::abs(int(three.RGBA[4 * p + c]) - int(one.RGBA[4 * p + c])));
      }
    }
    const Vec3 h1(one.HitPoints[3 * p], one.HitPoints[3 * p + 1], one.HitPoints[3 * p + 2]);
    const Vec3 h3(three.HitPoints[3 * p], three.HitPoints[3 * p + 1], three.HitPoints[3 * p + 2]);
    if (h1.allFinite() && h3.allFinite() && one.TriangleIds[p] == three.TriangleIds[p])
    {
      ++bothHit;
      sameHit += (h1 - h3).norm() < 1e-3 ? 1 : 0;
    }
  }
  std::printf("supersampling 3: %ld full pixels, largest colour change %d/255, %ld outline pixels "
              "with partial coverage, %ld of %ld hit points as the single ray's\n",
    full, worst, partial, sameHit, bothHit);
  EXPECT_GT(full, 20000);
  EXPECT_LE(worst, 12);
  EXPECT_GT(partial, 200);
  EXPECT_GT(bothHit, full / 2);
  EXPECT_GE(sameHit, bothHit * 99 / 100);
  const Steps s1 = CountSteps(one, 10.0, o.Length - 10.0);
  const Steps s3 = CountSteps(three, 10.0, o.Length - 10.0);
  EXPECT_LE(s3.Large, s1.Large);
  r.Supersampling = 5;
  EXPECT_THROW(RenderMap(scene.Map, &volume, r, 2), Error);
}

TEST(MapImageQuality, SobelNormalsFollowTheWallCloserThanCentralDifferences)
{
  // On the straight tube's CT (0.8 x 0.8 x 1 mm voxels, 0.5 mm edge), the true wall normal at
  // the iso radius is radial. Sobel's normal must be exact on a linear field, and closer to the
  // radial direction than the central difference's, at the voxel-scale ripple that shows as
  // rings under the highlight.
  const std::vector<float> linear = [] {
    std::vector<float> v(5 * 5 * 5);
    for (int k = 0; k < 5; ++k)
      for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 5; ++i)
          v[static_cast<size_t>((k * 5 + j) * 5 + i)] = float(3 * i - 2 * j + 5 * k);
    return v;
  }();
  const rendering::VoxelSampler<float> L(linear.data(), { { 5, 5, 5 } });
  EXPECT_LT((L.SobelIndexGradient(2.3, 1.7, 2.6) - Vec3(3, -2, 5)).norm(), 1e-9);

  MapTestSceneOptions o;
  o.Radius = 14.0;
  o.Length = 60.0;
  const MapTestScene scene = MakeMapTestScene(o);
  const MapVolume volume = scene.Volume();
  const rendering::VoxelSampler<float> S(scene.Voxels.data(), scene.Dimensions);
  const Eigen::Matrix3d MT = volume.IndexFromWorld().transpose();
  // The iso radius: where the radial profile crosses -500 HU (found on the sampled field).
  double worstCentral = 0, worstSobel = 0, sumCentral = 0, sumSobel = 0;
  int n = 0;
  for (double z = 20.0; z <= 40.0; z += 0.37)
  {
    for (double a = 0.0; a < 2 * M_PI; a += 0.05)
    {
      const Vec3 radial(std::cos(a), std::sin(a), 0.0);
      double lo = 10.0, hi = 18.0;
      for (int it = 0; it < 40; ++it)
      {
        const double mid = 0.5 * (lo + hi);
        (volume.Sample(Vec3(0, 0, z) + mid * radial) < -500.0 ? lo : hi) = mid;
      }
      const Vec3 q = volume.WorldToIndex(Vec3(0, 0, z) + lo * radial);
      const Vec3 gc = MT * S.IndexGradient(q[0], q[1], q[2]);
      const Vec3 gs = MT * S.SobelIndexGradient(q[0], q[1], q[2]);
      const double ec = std::acos(std::min(1.0, gc.normalized().dot(radial)));
      const double es = std::acos(std::min(1.0, gs.normalized().dot(radial)));
      worstCentral = std::max(worstCentral, ec);
      worstSobel = std::max(worstSobel, es);
      sumCentral += ec * ec;
      sumSobel += es * es;
      ++n;
    }
  }
  const double rmsCentral = std::sqrt(sumCentral / n), rmsSobel = std::sqrt(sumSobel / n);
  std::printf("normal error, degrees: central rms %.3f max %.3f, Sobel rms %.3f max %.3f\n",
    rmsCentral * 180 / M_PI, worstCentral * 180 / M_PI, rmsSobel * 180 / M_PI,
    worstSobel * 180 / M_PI);
  EXPECT_LT(rmsSobel, 0.7 * rmsCentral);
  EXPECT_LT(worstSobel, worstCentral);
}
