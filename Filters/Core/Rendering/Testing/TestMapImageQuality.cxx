// SPDX-License-Identifier: BSD-3-Clause
// Image quality of the CPU ray caster on smooth walls (issue 17.2): a smooth, noise-free bent
// tube shows no brightness steps between neighbouring pixels that show neighbouring wall
// points, and a straight cylinder seen from its axis is uniform. The scenes are analytic (exact
// wall positions, cameras on the axis), so they isolate the renderer: sampling, hit refinement
// and gradient shading. Measured: 0 steps per million (bound 50), largest deviation 2/255. The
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
}

TEST(MapImageQuality, SmoothBentTubeHasNoBrightnessSteps)
{
  // Half a circle of bend radius 45 mm, tube radius 14 mm (the bends of issue 17's S).
  MapTestSceneOptions o;
  o.Radius = 14.0;
  o.BendRadius = 45.0;
  o.Length = M_PI * 45.0;
  o.Jitter = 0.3;
  const MapTestScene scene = MakeMapTestScene(o);
  const MapVolume volume = scene.Volume();
  MapRenderOptions r;
  r.LongerSidePixels = 1024;
  const MapImage im = RenderMap(scene.Map, &volume, r, 2);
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
  MapRenderOptions r;
  r.LongerSidePixels = 800;
  const MapImage im = RenderMap(scene.Map, &volume, r, 2);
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
