// SPDX-License-Identifier: BSD-3-Clause
// The map ray caster on synthetic unrolled tubes with known answers.
#include "tubemapConstants.h"
#include "tubemapError.h"
#include "tubemapMapRayCaster.h"
#include "tubemapMapTestScene.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

using namespace tubemap;

namespace
{
// Radius at which the noise-free profile crosses `wall` (bisection on the analytic value).
double IsoRadius(const MapTestSceneOptions& o, double wall)
{
  MapTestSceneOptions plain = o;
  plain.Polyps.clear();
  double lo = o.Radius - 5 * o.Sigma, hi = o.Radius + 5 * o.Sigma;
  for (int i = 0; i < 100; ++i)
  {
    const double mid = 0.5 * (lo + hi);
    Vec3 a, t, e1;
    MapTestSceneFrame(plain, 0.5 * o.Length, a, t, e1);
    (MapTestSceneValue(plain, a + mid * e1) < wall ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

bool Inside(const MapImage& im, int i, int j)
{
  return im.RGBA[4 * (static_cast<std::size_t>(j) * im.Geometry.Width + i) + 3] == 255;
}

Vec3 Hit(const MapImage& im, int i, int j)
{
  const float* h = &im.HitPoints[3 * (static_cast<std::size_t>(j) * im.Geometry.Width + i)];
  return Vec3(h[0], h[1], h[2]);
}

int ColourDifference(const MapImage& a, const MapImage& b, std::size_t pixel)
{
  int d = 0;
  for (int c = 0; c < 3; ++c)
  {
    d += std::abs(int(a.RGBA[4 * pixel + c]) - int(b.RGBA[4 * pixel + c]));
  }
  return d;
}

// Pixels whose centre lies inside the unrolled rectangle [0, L] x [0, 2 pi R] by more than
// `margin` pixels, and outside by more than `margin`.
void CheckNoHoles(const MapImage& im, const MapTestSceneOptions& o, double margin = 1e-3)
{
  const MapImageGeometry& g = im.Geometry;
  const double W = o.Length, H = 2 * Pi * o.Radius;
  Index holes = 0, spill = 0, inside = 0;
  for (int j = 0; j < g.Height; ++j)
    for (int i = 0; i < g.Width; ++i)
    {
      const Vec2 c = g.PixelCentre(i, j);
      const double d = std::min({ c[0], W - c[0], c[1], H - c[1] }) / g.Spacing;
      if (d > margin)
      {
        ++inside;
        holes += !Inside(im, i, j);
      }
      else if (d < -margin)
      {
        spill += Inside(im, i, j);
      }
    }
  EXPECT_GT(inside, 0);
  EXPECT_EQ(holes, 0) << g.Spacing << " mm/pixel";
  EXPECT_EQ(spill, 0) << g.Spacing << " mm/pixel";
}

MapRenderOptions Small(int longer = 480)
{
  MapRenderOptions r;
  r.LongerSidePixels = longer;
  return r;
}
}

TEST(MapRayCaster, StraightTubeHitsTheWallWhereThePixelSays)
{
  MapTestSceneOptions o;
  const MapTestScene scene = MakeMapTestScene(o);
  const MapVolume volume = scene.Volume();
  const MapImage im = RenderMap(scene.Map, &volume, Small());
  const double r = IsoRadius(o, -500.0);
  const MapImageGeometry& g = im.Geometry;
  double worst = 0.0;
  Index n = 0;
  for (int j = 0; j < g.Height; ++j)
    for (int i = 0; i < g.Width; ++i)
    {
      if (!Inside(im, i, j))
        continue;
      const Vec2 uv = g.PixelCentre(i, j);
      const double theta = uv[1] / o.Radius;
      const Vec3 expected(r * std::cos(theta), r * std::sin(theta), uv[0]);
      worst = std::max(worst, (Hit(im, i, j) - expected).norm());
      ++n;
    }
  EXPECT_EQ(n, im.Stats.MapPixels);
  EXPECT_EQ(im.Stats.FallbackPixels, 0);
  EXPECT_LT(worst, 0.1) << "mm from the analytic hit";
}

TEST(MapRayCaster, ShadingFacesTheCameraOnAPlainTube)
{
  // Light at the camera on the axis, normal radial: n.l = 1 everywhere, so every pixel has the
  // full Phong colour.
  MapTestSceneOptions o;
  const MapTestScene scene = MakeMapTestScene(o);
  const MapVolume volume = scene.Volume();
  const MapRenderOptions opt = Small();
  const MapImage im = RenderMap(scene.Map, &volume, opt);
  const MapLighting& l = opt.Lighting;
  Index good = 0;
  for (std::size_t p = 0; p < im.TriangleIds.size(); ++p)
  {
    if (im.TriangleIds[p] < 0)
      continue;
    bool ok = true;
    for (int c = 0; c < 3; ++c)
    {
      const double expected =
        std::min(1.0, opt.SurfaceColor[c] * (l.Ambient + l.Diffuse) + l.Specular) * 255.0;
      ok = ok && std::abs(im.RGBA[4 * p + c] - expected) <= 3.0;
    }
    good += ok;
  }
  EXPECT_GE(double(good), 0.99 * double(im.Stats.MapPixels));
}

TEST(MapRayCaster, BentTubeOnARotatedAnisotropicGrid)
{
  MapTestSceneOptions o;
  o.BendRadius = 70.0;
  o.Length = 100.0;
  o.Spacing = Vec3(0.7, 0.9, 0.6);
  o.Direction = (Eigen::AngleAxisd(0.5, Vec3(1, 1, 0).normalized())).toRotationMatrix();
  o.Jitter = 0.3;
  const MapTestScene scene = MakeMapTestScene(o);
  const MapVolume volume = scene.Volume();
  const MapImage im = RenderMap(scene.Map, &volume, Small());
  const double r = IsoRadius(o, -500.0);
  Index off = 0;
  for (std::size_t p = 0; p < im.TriangleIds.size(); ++p)
  {
    if (im.TriangleIds[p] < 0)
      continue;
    const Vec3 h(im.HitPoints[3 * p], im.HitPoints[3 * p + 1], im.HitPoints[3 * p + 2]);
    // Distance of the hit from the arc axis (centre (Rb, 0, 0), in the x-z plane).
    const Vec3 w(h[0] - o.BendRadius, 0.0, h[2]);
    const double radial = std::hypot(w.norm() - o.BendRadius, h[1]);
    off += std::abs(radial - r) > 0.1;
  }
  EXPECT_EQ(im.Stats.FallbackPixels, 0);
  EXPECT_EQ(off, 0) << "pixels whose hit is over 0.1 mm off the iso radius " << r;
}

TEST(MapRayCaster, PolypsAppearWhereTheirCentresMap)
{
  MapTestSceneOptions o;
  o.Polyps = { { 30.0, 1.0, 4.0 }, { 60.0, 3.0, 6.0 }, { 90.0, 5.0, 10.0 } };
  MapTestSceneOptions plain = o;
  plain.Polyps.clear();
  const MapRenderOptions opt = Small(600);

  // 1. Noise-free: the hit moves towards the camera most at the polyp's centre.
  {
    const MapTestScene a = MakeMapTestScene(plain), b = MakeMapTestScene(o);
    const MapVolume va = a.Volume(), vb = b.Volume();
    const MapImage ia = RenderMap(a.Map, &va, opt), ib = RenderMap(b.Map, &vb, opt);
    const MapImageGeometry& g = ia.Geometry;
    for (std::size_t k = 0; k < o.Polyps.size(); ++k)
    {
      const Vec2 c = g.ToPixel(b.PolypMapPositions[k]);
      const double reach = (0.5 * o.Polyps[k].Diameter + 3.0) / g.Spacing;
      double best = -1.0;
      Vec2 at(0, 0);
      for (int j = 0; j < g.Height; ++j)
        for (int i = 0; i < g.Width; ++i)
        {
          if ((Vec2(i, j) - c).norm() > reach || !Inside(ia, i, j))
            continue;
          const double d = (Hit(ia, i, j) - Hit(ib, i, j)).norm();
          if (d > best)
            best = d, at = Vec2(i, j);
        }
      EXPECT_NEAR(best, 0.5 * o.Polyps[k].Diameter, 0.15) << "polyp " << k;
      EXPECT_LE((at - c).norm(), 3.0) << "polyp " << k << " peak at " << at.transpose()
                                      << ", predicted " << c.transpose();
    }
  }

  // 2. With CT-like noise (same noise in both volumes): the colour difference is a blob around
  // each predicted place, and nowhere else above the noise level.
  o.NoiseAmplitude = plain.NoiseAmplitude = 25.0;
  MapTestSceneOptions other = plain;
  other.Seed = 99;
  const MapTestScene a = MakeMapTestScene(plain), b = MakeMapTestScene(o), n = MakeMapTestScene(other);
  const MapVolume va = a.Volume(), vb = b.Volume(), vn = n.Volume();
  const MapImage ia = RenderMap(a.Map, &va, opt), ib = RenderMap(b.Map, &vb, opt),
                 in = RenderMap(n.Map, &vn, opt);
  const MapImageGeometry& g = ia.Geometry;
  int noise = 0;
  for (std::size_t p = 0; p < ia.TriangleIds.size(); ++p)
    if (ia.TriangleIds[p] >= 0)
      noise = std::max(noise, ColourDifference(ia, in, p));
  EXPECT_GT(noise, 0);
  int elsewhere = 0;
  for (int j = 0; j < g.Height; ++j)
    for (int i = 0; i < g.Width; ++i)
    {
      bool near = false;
      for (std::size_t k = 0; k < o.Polyps.size(); ++k)
      {
        const Vec2 c = g.ToPixel(b.PolypMapPositions[k]);
        near = near || (Vec2(i, j) - c).norm() <= (0.5 * o.Polyps[k].Diameter + 3.0) / g.Spacing;
      }
      if (!near)
        elsewhere = std::max(elsewhere, ColourDifference(ia, ib, std::size_t(j) * g.Width + i));
    }
  EXPECT_LE(elsewhere, noise) << "difference away from the polyps vs noise level " << noise;
  for (std::size_t k = 0; k < o.Polyps.size(); ++k)
  {
    // Blob centre: the peak of the difference smoothed at the polyp's scale.
    const Vec2 c = g.ToPixel(b.PolypMapPositions[k]);
    const double rho = 0.5 * o.Polyps[k].Diameter / g.Spacing;
    const int win = static_cast<int>(std::ceil(3.0 * rho));
    const int ci = int(std::lround(c[0])), cj = int(std::lround(c[1]));
    const int size = 2 * win + 1;
    std::vector<double> diff(std::size_t(size) * size, 0.0), tmp(diff.size(), 0.0);
    int peak = 0;
    for (int dj = -win; dj <= win; ++dj)
      for (int di = -win; di <= win; ++di)
      {
        const int i = ci + di, j = cj + dj;
        if (i < 0 || j < 0 || i >= g.Width || j >= g.Height || !Inside(ia, i, j))
          continue;
        const int d = ColourDifference(ia, ib, std::size_t(j) * g.Width + i);
        peak = std::max(peak, d);
        diff[std::size_t(dj + win) * size + (di + win)] = d;
      }
    EXPECT_GT(peak, 2 * noise) << "polyp " << k << " stands out of the noise";
    const double s = rho;
    std::vector<double> kern(std::size_t(size), 0.0);
    for (int t = -win; t <= win; ++t)
      kern[std::size_t(t + win)] = std::exp(-0.5 * t * t / (s * s));
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x)
      {
        double acc = 0;
        for (int t = -win; t <= win; ++t)
          if (x + t >= 0 && x + t < size)
            acc += kern[std::size_t(t + win)] * diff[std::size_t(y) * size + x + t];
        tmp[std::size_t(y) * size + x] = acc;
      }
    double best = -1;
    Vec2 at(0, 0);
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x)
      {
        double acc = 0;
        for (int t = -win; t <= win; ++t)
          if (y + t >= 0 && y + t < size)
            acc += kern[std::size_t(t + win)] * tmp[std::size_t(y + t) * size + x];
        if (acc > best)
          best = acc, at = Vec2(ci + x - win, cj + y - win);
      }
    EXPECT_LE((at - c).norm(), 3.0) << "polyp " << k << " blob at " << at.transpose()
                                    << ", predicted " << c.transpose();
  }
}

TEST(MapRayCaster, NoHolesAtAwkwardScales)
{
  MapTestSceneOptions o;
  o.Jitter = 0.35;
  o.Length = 60.0;
  const MapTestScene scene = MakeMapTestScene(o);
  const MapVolume volume = scene.Volume();
  for (double mm : { 0.1713, 0.4999, 1.37, 3.3 })
  {
    MapRenderOptions opt;
    opt.MmPerPixel = mm;
    opt.MarginPixels = 3;
    const MapImage im = RenderMap(scene.Map, &volume, opt);
    CheckNoHoles(im, o);
  }
  MapRenderOptions opt;
  opt.LongerSidePixels = 777;
  opt.MarginPixels = 0;
  CheckNoHoles(RenderMap(scene.Map, &volume, opt), o);
}

TEST(MapRayCaster, FallbackRendersEveryPixelWithoutACrossing)
{
  MapTestSceneOptions o;
  o.Length = 40.0;
  const MapTestScene scene = MakeMapTestScene(o);
  const MapVolume volume = scene.Volume();
  MapRenderOptions opt = Small(200);
  opt.WallValue = 5000.0; // never crossed
  const MapImage im = RenderMap(scene.Map, &volume, opt);
  EXPECT_GT(im.Stats.MapPixels, 0);
  EXPECT_EQ(im.Stats.FallbackPixels, im.Stats.MapPixels);
  CheckNoHoles(im, o);
  // The fallback shades X with its own gradient: lit, not black.
  for (std::size_t p = 0; p < im.TriangleIds.size(); ++p)
    if (im.TriangleIds[p] >= 0)
      ASSERT_GT(im.RGBA[4 * p], 100);
}

TEST(MapRayCaster, ThreadsAndRowRangesGiveTheSameImage)
{
  MapTestSceneOptions o;
  o.Length = 50.0;
  o.NoiseAmplitude = 30.0;
  const MapTestScene scene = MakeMapTestScene(o);
  const MapVolume volume = scene.Volume();
  const MapRayCaster caster(scene.Map, &volume, Small(300));
  const MapImageGeometry& g = caster.Geometry();
  std::vector<std::uint8_t> one(4 * g.NumberOfPixels()), two(one.size(), 7);
  const MapRenderStats s1 = caster.RenderRows(0, g.Height, one.data());
  const MapRenderStats s2 = caster.Render(two.data(), nullptr, nullptr, 3);
  EXPECT_EQ(one, two);
  EXPECT_EQ(s1.MapPixels, s2.MapPixels);
  // Rows in reverse order, one at a time.
  std::vector<std::uint8_t> three(one.size(), 9);
  for (int r = g.Height - 1; r >= 0; --r)
    caster.RenderRows(r, r + 1, three.data());
  EXPECT_EQ(one, three);
}

TEST(MapRayCaster, EmptySpaceSkippingChangesNothing)
{
  MapTestSceneOptions o;
  o.Length = 60.0;
  o.BendRadius = 50.0;
  o.NoiseAmplitude = 30.0;
  o.Spacing = Vec3(0.6, 0.9, 0.7);
  o.Direction = (Eigen::AngleAxisd(0.7, Vec3(1, 2, 0).normalized())).toRotationMatrix();
  o.Polyps = { { 30.0, 2.0, 8.0 } };
  const MapTestScene scene = MakeMapTestScene(o);
  const MapVolume volume = scene.Volume();
  for (MapRenderMode mode : { MapRenderMode::Isosurface, MapRenderMode::DirectVolume })
  {
    MapRenderOptions on = Small(300);
    on.Mode = mode;
    on.OpacityFunction = MapTransferFunction::Opacity({ { -700.0, 0.0 }, { -300.0, 0.9 } });
    on.ColorFunction = MapTransferFunction::Color({ { -1000.0, 0.2, 0.2, 0.2 }, { 0.0, 0.9, 0.7, 0.6 } });
    MapRenderOptions off = on;
    off.EmptySpaceSkipping = false;
    const MapImage a = RenderMap(scene.Map, &volume, on), b = RenderMap(scene.Map, &volume, off);
    EXPECT_EQ(a.RGBA, b.RGBA);
    ASSERT_EQ(a.HitPoints.size(), b.HitPoints.size());
    Index differ = 0;
    for (std::size_t i = 0; i < a.HitPoints.size(); ++i)
      differ += !(a.HitPoints[i] == b.HitPoints[i] || (std::isnan(a.HitPoints[i]) && std::isnan(b.HitPoints[i])));
    EXPECT_EQ(differ, 0) << "hit point coordinates differ";
    EXPECT_EQ(a.Stats.FallbackPixels, b.Stats.FallbackPixels);
  }
}

TEST(MapRayCaster, Int16VolumeMatchesFloat)
{
  MapTestSceneOptions o;
  o.Length = 50.0;
  const MapTestScene scene = MakeMapTestScene(o);
  std::vector<std::int16_t> shorts(scene.Voxels.size());
  for (std::size_t i = 0; i < shorts.size(); ++i)
    shorts[i] = static_cast<std::int16_t>(std::lround(scene.Voxels[i]));
  const MapVolume vf = scene.Volume();
  const MapVolume vs(scene.Dimensions, scene.Origin, scene.Spacing, scene.Direction, shorts.data(),
    MapVoxelType::Int16);
  const MapImage a = RenderMap(scene.Map, &vf, Small(300)), b = RenderMap(scene.Map, &vs, Small(300));
  Index close = 0;
  for (std::size_t p = 0; p < a.TriangleIds.size(); ++p)
    close += a.TriangleIds[p] >= 0 && ColourDifference(a, b, p) <= 6;
  EXPECT_GE(double(close), 0.99 * double(a.Stats.MapPixels));
}

TEST(MapRayCaster, DirectVolumeRenderingFindsTheWallAndCorrectsOpacityForTheStep)
{
  MapTestSceneOptions o;
  o.Length = 50.0;
  const MapTestScene scene = MakeMapTestScene(o);
  const MapVolume volume = scene.Volume();
  MapRenderOptions opt = Small(300);
  opt.Mode = MapRenderMode::DirectVolume;
  opt.OpacityFunction = MapTransferFunction::Opacity({ { -700.0, 0.0 }, { -300.0, 0.9 } });
  opt.ColorFunction =
    MapTransferFunction::Color({ { -1000.0, 0.2, 0.2, 0.2 }, { 0.0, 0.95, 0.7, 0.6 } });
  const MapImage d = RenderMap(scene.Map, &volume, opt);
  const MapImage iso = RenderMap(scene.Map, &volume, Small(300));
  CheckNoHoles(d, o);
  EXPECT_EQ(d.Stats.LowOpacityPixels, 0);
  double worst = 0.0;
  for (std::size_t p = 0; p < d.TriangleIds.size(); ++p)
  {
    if (d.TriangleIds[p] < 0)
      continue;
    const Vec3 a(d.HitPoints[3 * p], d.HitPoints[3 * p + 1], d.HitPoints[3 * p + 2]);
    const Vec3 b(iso.HitPoints[3 * p], iso.HitPoints[3 * p + 1], iso.HitPoints[3 * p + 2]);
    worst = std::max(worst, (a - b).norm());
  }
  EXPECT_LT(worst, 0.6) << "mm between the DVR half-opacity point and the -500 HU isosurface";
  // Halving the step: with the opacity correction, the image barely changes.
  MapRenderOptions fine = opt;
  fine.StepFactor = 0.25;
  const MapImage f = RenderMap(scene.Map, &volume, fine);
  double sum = 0.0;
  for (std::size_t p = 0; p < d.TriangleIds.size(); ++p)
    if (d.TriangleIds[p] >= 0)
      sum += ColourDifference(d, f, p) / 3.0;
  EXPECT_LT(sum / double(d.Stats.MapPixels), 0.02 * 255.0);
  // Without the correction the accumulated opacity would differ: check that it matters.
  MapRenderOptions wrong = fine;
  wrong.OpacityUnitDistance = 2.0 * opt.OpacityUnitDistance;
  const MapImage w = RenderMap(scene.Map, &volume, wrong);
  double sumWrong = 0.0;
  for (std::size_t p = 0; p < d.TriangleIds.size(); ++p)
    if (d.TriangleIds[p] >= 0)
      sumWrong += ColourDifference(d, w, p) / 3.0;
  EXPECT_GT(sumWrong, sum);
}

TEST(MapRayCaster, TriangleIdsContainTheirPixels)
{
  MapTestSceneOptions o;
  o.Length = 30.0;
  o.Jitter = 0.3;
  const MapTestScene scene = MakeMapTestScene(o);
  const MapVolume volume = scene.Volume();
  const MapImage im = RenderMap(scene.Map, &volume, Small(400));
  const MapImageGeometry& g = im.Geometry;
  Index bad = 0;
  for (int j = 0; j < g.Height; ++j)
    for (int i = 0; i < g.Width; ++i)
    {
      const std::int32_t t = im.TriangleIds[std::size_t(j) * g.Width + i];
      if (t < 0)
        continue;
      const Triangle& tri = scene.Map.Map.Triangles[std::size_t(t)];
      const Vec2 p = g.PixelCentre(i, j);
      const Vec2 a = scene.Map.Map.Points[tri[0]].head<2>(), b = scene.Map.Map.Points[tri[1]].head<2>(),
                 c = scene.Map.Map.Points[tri[2]].head<2>();
      auto cross = [](const Vec2& u, const Vec2& v) { return u[0] * v[1] - u[1] * v[0]; };
      const double tol = -1e-2 * g.Spacing * (b - a).norm();
      bad += cross(b - a, p - a) < tol || cross(c - b, p - b) < tol || cross(a - c, p - c) < tol;
    }
  EXPECT_EQ(bad, 0);
}

TEST(MapRayCaster, MeshShadingNeedsNoVolume)
{
  MapTestSceneOptions o;
  o.Length = 40.0;
  o.MakeVolume = false;
  const MapTestScene scene = MakeMapTestScene(o);
  MapRenderOptions opt = Small(300);
  opt.Mode = MapRenderMode::MeshShading;
  const MapImage im = RenderMap(scene.Map, nullptr, opt);
  CheckNoHoles(im, o);
  // Normals are radial and the light comes from the axis: |n.l| ~ 1 (the polygonal tube's
  // interpolated normals differ from radial by less than a degree).
  Index good = 0;
  for (std::size_t p = 0; p < im.TriangleIds.size(); ++p)
  {
    if (im.TriangleIds[p] < 0)
      continue;
    const double expected = opt.SurfaceColor[0] * (opt.Lighting.Ambient + opt.Lighting.Diffuse) * 255;
    good += std::abs(im.RGBA[4 * p] - expected) <= 1.5;
  }
  EXPECT_EQ(good, im.Stats.MapPixels);
  opt.Mode = MapRenderMode::MeshCurvature;
  const MapImage cur = RenderMap(scene.Map, nullptr, opt);
  CheckNoHoles(cur, o);
}

TEST(MapRayCaster, RefusesBadInput)
{
  MapTestSceneOptions o;
  o.Length = 20.0;
  const MapTestScene scene = MakeMapTestScene(o);
  const MapVolume volume = scene.Volume();
  auto message = [&](const MapRenderInput& in, const MapVolume* v, const MapRenderOptions& opt) {
    try
    {
      MapRayCaster c(in, v, opt);
    }
    catch (const Error& e)
    {
      return std::string(e.what());
    }
    return std::string();
  };
  const MapRenderOptions opt = Small(100);
  EXPECT_NE(message(scene.Map, nullptr, opt).find("needs a volume"), std::string::npos);
  MapRenderInput in = scene.Map;
  in.CameraPosition.clear();
  EXPECT_NE(message(in, &volume, opt).find("no CameraPosition array"), std::string::npos);
  in = scene.Map;
  in.Position3D.pop_back();
  EXPECT_NE(message(in, &volume, opt).find("Position3D array has"), std::string::npos);
  in = scene.Map;
  in.Position3D[5][1] = std::nan("");
  EXPECT_NE(message(in, &volume, opt).find("not finite"), std::string::npos);
  in = scene.Map;
  in.Map.Triangles.clear();
  EXPECT_NE(message(in, &volume, opt).find("empty"), std::string::npos);
  // A volume that does not enclose the surface: shifted 300 mm away.
  const MapVolume away(scene.Dimensions, scene.Origin + Vec3(300, 0, 0), scene.Spacing,
    scene.Direction, scene.Voxels.data(), MapVoxelType::Float32);
  EXPECT_NE(message(scene.Map, &away, opt).find("does not enclose the surface"), std::string::npos);
  MapRenderOptions bad = opt;
  bad.StepFactor = 0.8;
  EXPECT_NE(message(scene.Map, &volume, bad).find("step factor"), std::string::npos);
  bad = opt;
  bad.Mode = MapRenderMode::DirectVolume;
  EXPECT_NE(message(scene.Map, &volume, bad).find("opacity transfer function"), std::string::npos);
  bad = opt;
  bad.WallValue = std::nan("");
  EXPECT_NE(message(scene.Map, &volume, bad).find("wall value"), std::string::npos);
}

TEST(MapRayCaster, ProgressCanAbort)
{
  MapTestSceneOptions o;
  o.Length = 30.0;
  const MapTestScene scene = MakeMapTestScene(o);
  const MapVolume volume = scene.Volume();
  int calls = 0;
  EXPECT_THROW(RenderMap(scene.Map, &volume, Small(300), 2,
                 [&](double) { return ++calls < 3; }),
    Aborted);
  std::vector<double> seen;
  RenderMap(scene.Map, &volume, Small(200), 1, [&](double f) {
    seen.push_back(f);
    return true;
  });
  ASSERT_GE(seen.size(), 2u);
  EXPECT_EQ(seen.front(), 0.0);
  EXPECT_EQ(seen.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
}
