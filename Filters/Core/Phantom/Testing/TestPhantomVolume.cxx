// SPDX-License-Identifier: BSD-3-Clause
// The phantom's CT-like volume: the -500 HU isosurface is the mesh, tissue classes, polyps,
// determinism (seed, threads), noise, oblique grids, the default grid, bad input.
#include "tubemapColonPhantom.h"
#include "tubemapPhantomTestUtilities.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>

using namespace tubemap;
using namespace tubemap::phantomtest;

namespace
{
// The default 1 mm grid, sampled once for the whole suite.
struct DefaultVolume
{
  VolumeGrid Grid;
  std::vector<float> HU;
  double Seconds = 0.0;
};

const DefaultVolume& Volume()
{
  static const DefaultVolume v = [] {
    DefaultVolume d;
    d.Grid = DefaultPhantom().DefaultGrid(1.0);
    const auto t0 = std::chrono::steady_clock::now();
    d.HU = DefaultPhantom().SampleVolume(d.Grid);
    d.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return d;
  }();
  return v;
}

// A small axis-aligned grid of n^3 voxels centred on c.
VolumeGrid SmallGrid(const Vec3& c, Index n, double spacing)
{
  VolumeGrid g;
  g.Dimensions = { n, n, n };
  g.Spacing = Vec3::Constant(spacing);
  g.Origin = c - Vec3::Constant(0.5 * spacing * static_cast<double>(n - 1));
  return g;
}
}

TEST(PhantomVolume, IsosurfaceMatchesTheMesh)
{
  const DefaultVolume& v = Volume();
  std::cout << "[ timing ] default volume " << v.Grid.Dimensions[0] << " x " << v.Grid.Dimensions[1]
            << " x " << v.Grid.Dimensions[2] << " at 1 mm: " << v.Seconds << " s" << std::endl;
  const TriMesh mesh = DefaultPhantom().Surface();
  const Index dims[3] = { v.Grid.Dimensions[0], v.Grid.Dimensions[1], v.Grid.Dimensions[2] };
  std::size_t within = 0;
  double sumAbs = 0.0;
  for (const Vec3& p : mesh.Points)
  {
    const Vec3 ijk = p - v.Grid.Origin; // 1 mm, axis aligned
    const double hu = Trilinear(v.HU, dims, ijk);
    within += std::abs(hu + 500.0) <= 150.0;
    sumAbs += std::abs(hu + 500.0);
  }
  const double fraction = static_cast<double>(within) / static_cast<double>(mesh.Points.size());
  EXPECT_GE(fraction, 0.95);
  EXPECT_LT(sumAbs / static_cast<double>(mesh.Points.size()), 40.0);
  // And exactly, before interpolation: the continuous model is -500 at every body vertex.
  const PhantomSurface s = DefaultPhantom().SurfaceWithAttributes();
  for (Index i = 0; i < s.BodyVertexCount; i += 53)
  {
    // (On a polyp the wall's outer blur term shifts it by < 1e-4 HU.)
    ASSERT_NEAR(-500.0, DefaultPhantom().SampleHU(s.Mesh.Points[i], 1.0), 1e-3) << i;
  }
}

TEST(PhantomVolume, TissueClasses)
{
  const ColonPhantom& ph = DefaultPhantom();
  const PhantomParameters& p = ph.Parameters();
  const PhantomCenterline& c = ph.CenterlineModel();
  int wallChecked = 0;
  for (std::size_t i = 0; i < ph.Centerline().size(); i += 13)
  {
    const double s = ph.CenterlineArcLength()[i];
    // Lumen air on the axis.
    EXPECT_EQ(p.AirHU, ph.SampleHU(ph.Centerline()[i])) << i;
    const PhantomFrame f = c.FrameAt(s);
    for (double theta : { 0.3, 2.0, 4.4 })
    {
      const Vec3 u = std::cos(theta) * f.Normal + std::sin(theta) * f.Binormal;
      const PhantomWallSample w = ph.Wall().Evaluate(s, std::cos(theta), std::sin(theta));
      if (w.PolypId >= 0 || std::abs(w.DrDs) > 0.05)
      {
        continue; // on a fold's flank the radial depth is not the wall's depth
      }
      // Soft tissue in the middle of the wall, fat well outside it.
      EXPECT_NEAR(p.WallHU, ph.SampleHU(f.Origin + (w.Radius + 0.5 * p.WallThickness) * u), 20.0);
      const Vec3 fat = f.Origin + (w.Radius + p.WallThickness + 4.0) * u;
      if (ph.LumenDistance(fat) > p.WallThickness + 3.0)
      {
        EXPECT_EQ(p.FatHU, ph.SampleHU(fat));
      }
      ++wallChecked;
    }
  }
  EXPECT_GT(wallChecked, 100);
  // Far from the colon: fat.
  Vec3 lo, hi;
  ph.Bounds(lo, hi);
  EXPECT_EQ(p.FatHU, ph.SampleHU(lo - Vec3::Constant(10.0)));
  EXPECT_EQ(p.FatHU, ph.SampleHU(Vec3(1e4, -1e4, 3e3)));
  // The default grid's border faces (20 mm margin) are fat.
  const VolumeGrid g = ph.DefaultGrid(1.0);
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int side = 0; side < 2; ++side)
    {
      VolumeGrid face = g;
      face.Dimensions[axis] = 1;
      Index ijk[3] = { 0, 0, 0 };
      ijk[axis] = side ? g.Dimensions[axis] - 1 : 0;
      face.Origin = g.Point(ijk[0], ijk[1], ijk[2]);
      for (float x : ph.SampleVolume(face))
      {
        ASSERT_EQ(static_cast<float>(p.FatHU), x) << "axis " << axis << " side " << side;
      }
    }
  }
}

namespace
{
// F(x) by brute force: every sweep slab that contains x, and the two caps; the smallest value.
double BruteForceDistance(const ColonPhantom& ph, const Vec3& x)
{
  const PhantomCenterline& c = ph.CenterlineModel();
  const Polyline3& P = c.SamplePoints();
  const Polyline3& T = c.SampleTangents();
  const Index n = c.SampleCount();
  double best = std::numeric_limits<double>::infinity();
  for (Index i = 0; i + 1 < n; ++i)
  {
    const double f0 = (x - P[i]).dot(T[i]);
    const double f1 = (x - P[i + 1]).dot(T[i + 1]);
    if (!(f0 >= 0.0 && f1 < 0.0))
    {
      continue;
    }
    // (x - c(t)) . Ttilde(t) = a0 + a1 t + a2 t^2 on [0, 1]: bisection.
    auto q = [&](double t) {
      return (x - (P[i] + t * (P[i + 1] - P[i]))).dot(T[i] + t * (T[i + 1] - T[i]));
    };
    double lo = 0.0, hi = 1.0;
    for (int it = 0; it < 80; ++it)
    {
      const double mid = 0.5 * (lo + hi);
      (q(mid) >= 0.0 ? lo : hi) = mid;
    }
    const double t = 0.5 * (lo + hi);
    const PhantomFrame f = c.FrameAt(i, t);
    Vec3 v = x - f.Origin;
    v -= v.dot(f.Tangent) * f.Tangent;
    const double d = v.norm();
    if (d > 60.0)
    {
      continue;
    }
    const double ct = d > 0 ? v.dot(f.Normal) / d : 1.0, st = d > 0 ? v.dot(f.Binormal) / d : 0.0;
    const PhantomWallSample w = ph.Wall().Evaluate((static_cast<double>(i) + t) * c.SampleSpacing(), ct, st);
    const double g = w.DrDtheta / std::max(d, 0.5 * w.Radius);
    best = std::min(best, (d - w.Radius) / std::sqrt(1.0 + w.DrDs * w.DrDs + g * g));
  }
  if ((x - P[0]).dot(T[0]) < 0.0)
  {
    best = std::min(best, (x - P[0]).norm() - c.RadiusAt(0.0));
  }
  if ((x - P[n - 1]).dot(T[n - 1]) >= 0.0)
  {
    best = std::min(best, (x - P[n - 1]).norm() - c.RadiusAt(ph.Length()));
  }
  return best;
}
}

TEST(PhantomVolume, AcceleratedLookupMatchesBruteForce)
{
  // Random points around the colon (within 30 mm of the axis, the caps included): the grid
  // accelerated walk finds the same slab as trying all of them, wherever it matters (lumen,
  // wall and the blur around it).
  const ColonPhantom& ph = DefaultPhantom();
  const PhantomCenterline& c = ph.CenterlineModel();
  std::uint64_t state = 12345;
  auto uniform = [&]() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) * (1.0 / 9007199254740992.0);
  };
  int compared = 0;
  for (int k = 0; k < 1500; ++k)
  {
    const double s = (uniform() * 1.1 - 0.05) * ph.Length();
    const Vec3 dir = Vec3(uniform() - 0.5, uniform() - 0.5, uniform() - 0.5).normalized();
    const Vec3 x = c.FrameAt(s).Origin + (5.0 + 30.0 * uniform()) * dir;
    const double brute = BruteForceDistance(ph, x);
    if (brute > ph.Parameters().WallThickness + 4.0)
    {
      continue;
    }
    ++compared;
    ASSERT_NEAR(brute, ph.LumenDistance(x), 1e-6) << "point " << x.transpose();
  }
  EXPECT_GT(compared, 500);
}

TEST(PhantomVolume, PolypsAreTissueWhereTheLumenWouldBeAir)
{
  const ColonPhantom& ph = DefaultPhantom();
  PhantomParameters p = ph.Parameters();
  p.PolypDiameters.clear();
  const ColonPhantom plain(p);
  ASSERT_EQ(3u, ph.Polyps().size());
  for (const Polyp& q : ph.Polyps())
  {
    SCOPED_TRACE("polyp " + std::to_string(q.Id) + ", " + std::to_string(q.Diameter) + " mm");
    // One sampled grid voxel exactly at the centre, and the point query.
    const VolumeGrid g = SmallGrid(q.Center, 3, 1.0);
    const std::vector<float> with = ph.SampleVolume(g);
    const std::vector<float> without = plain.SampleVolume(g);
    EXPECT_GT(with[13], -200.0f);
    EXPECT_LT(without[13], -800.0f);
    EXPECT_GT(ph.SampleHU(q.Center), -200.0);
    EXPECT_LT(plain.SampleHU(q.Center), -800.0);
    // The apex is on the -500 surface, the base inside the tissue.
    EXPECT_NEAR(-500.0, ph.SampleHU(q.Apex), 1e-3);
    EXPECT_GT(ph.SampleHU(q.Base), 0.0);
  }
}

TEST(PhantomVolume, DeterministicForSeedAndThreadCount)
{
  const ColonPhantom& ph = DefaultPhantom();
  const VolumeGrid g = SmallGrid(ph.Polyps()[1].Center, 40, 0.7);
  const std::vector<float> a = ph.SampleVolume(g, 15.0);
  const std::vector<float> b = ph.SampleVolume(g, 15.0);
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(float)));
  PhantomParameters p = ph.Parameters();
  p.Threads = 1;
  const std::vector<float> c = ColonPhantom(p).SampleVolume(g, 15.0);
  EXPECT_EQ(0, std::memcmp(a.data(), c.data(), a.size() * sizeof(float)));
  p.Threads = 3;
  const std::vector<float> d = ColonPhantom(p).SampleVolume(g, 15.0);
  EXPECT_EQ(0, std::memcmp(a.data(), d.data(), a.size() * sizeof(float)));
  // Another seed: another colon, other noise.
  p.Seed = 2;
  const std::vector<float> e = ColonPhantom(p).SampleVolume(g, 15.0);
  EXPECT_NE(0, std::memcmp(a.data(), e.data(), a.size() * sizeof(float)));
  // A large part of the default grid (80 slices through the middle of the colon) is reproducible
  // too, with and without noise.
  VolumeGrid slab = ph.DefaultGrid(1.0);
  slab.Origin = slab.Point(0, 0, slab.Dimensions[2] / 2 - 40);
  slab.Dimensions[2] = 80;
  for (double noise : { 0.0, 10.0 })
  {
    const std::vector<float> first = ph.SampleVolume(slab, noise);
    const std::vector<float> second = ph.SampleVolume(slab, noise);
    EXPECT_EQ(0, std::memcmp(first.data(), second.data(), first.size() * sizeof(float)));
  }
}

TEST(PhantomVolume, NoiseStatistics)
{
  const ColonPhantom& ph = DefaultPhantom();
  Vec3 lo, hi;
  ph.Bounds(lo, hi);
  // Pure fat, far from the colon.
  const VolumeGrid g = SmallGrid(lo - Vec3::Constant(60.0), 50, 1.0);
  const double sigma = 20.0;
  const std::vector<float> v = ph.SampleVolume(g, sigma);
  double sum = 0.0, sum2 = 0.0;
  for (float x : v)
  {
    sum += x;
    sum2 += static_cast<double>(x) * x;
  }
  const double n = static_cast<double>(v.size());
  const double mean = sum / n;
  const double sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(ph.Parameters().FatHU, mean, 0.5);
  EXPECT_NEAR(sigma, sd, 0.3);
  // Neighbouring voxels are uncorrelated.
  double c = 0.0;
  for (std::size_t i = 0; i + 1 < v.size(); ++i)
  {
    c += (v[i] - mean) * (v[i + 1] - mean);
  }
  EXPECT_LT(std::abs(c / (n - 1) / (sd * sd)), 0.02);
  // Without noise: exactly fat.
  for (float x : ph.SampleVolume(g))
  {
    ASSERT_EQ(static_cast<float>(ph.Parameters().FatHU), x);
  }
}

TEST(PhantomVolume, ObliqueGridsMatchPointSamples)
{
  const ColonPhantom& ph = DefaultPhantom();
  const Vec3 c = ph.Polyps()[2].Center;
  VolumeGrid g;
  g.Dimensions = { 17, 13, 11 };
  g.Spacing = Vec3(0.6, 0.8, 1.25);
  g.Direction = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  g.Origin = c - g.Direction * Vec3(5.0, 5.0, 6.0);
  const std::vector<float> v = ph.SampleVolume(g);
  for (Index k = 0; k < g.Dimensions[2]; ++k)
    for (Index j = 0; j < g.Dimensions[1]; ++j)
      for (Index i = 0; i < g.Dimensions[0]; ++i)
      {
        const double expected = ph.SampleHU(g.Point(i, j, k), 1.25);
        ASSERT_NEAR(expected, v[i + g.Dimensions[0] * (j + g.Dimensions[1] * k)], 1e-3);
      }
  // A sheared (gantry-tilted) grid is accepted as well.
  VolumeGrid sheared = g;
  sheared.Direction = Eigen::Matrix3d::Identity();
  sheared.Direction.col(2) = Vec3(0.0, std::sin(0.3), std::cos(0.3));
  EXPECT_NO_THROW(ph.SampleVolume(sheared));
  // The int16 buffer is the rounded float one.
  std::vector<std::int16_t> s(static_cast<std::size_t>(g.VoxelCount()));
  ph.SampleVolume(g, s.data());
  for (std::size_t i = 0; i < s.size(); ++i)
  {
    ASSERT_EQ(static_cast<std::int16_t>(std::nearbyint(v[i])), s[i]);
  }
}

TEST(PhantomVolume, DefaultGridCoversTheColon)
{
  const ColonPhantom& ph = DefaultPhantom();
  const VolumeGrid g = ph.DefaultGrid();
  EXPECT_TRUE(g.Direction.isIdentity());
  EXPECT_TRUE(g.Spacing.isApprox(Vec3::Ones()));
  const Vec3 last = g.Point(g.Dimensions[0] - 1, g.Dimensions[1] - 1, g.Dimensions[2] - 1);
  for (const Vec3& p : ph.Surface().Points)
  {
    ASSERT_TRUE((p - g.Origin).minCoeff() >= 20.0 + ph.Parameters().WallThickness - 1e-9);
    ASSERT_TRUE((last - p).minCoeff() >= 20.0 + ph.Parameters().WallThickness - 1e-9);
  }
  const VolumeGrid h = ph.DefaultGrid(0.5, 5.0);
  EXPECT_TRUE(h.Spacing.isApprox(Vec3::Constant(0.5)));
  EXPECT_NEAR(static_cast<double>(h.Dimensions[0]), 2.0 * static_cast<double>(g.Dimensions[0] - 1) - 60.0, 3.0);
  EXPECT_THROW(ph.DefaultGrid(0.0), Error);
  EXPECT_THROW(ph.DefaultGrid(-1.0), Error);
  EXPECT_THROW(ph.DefaultGrid(1.0, -1.0), Error);
  EXPECT_THROW(ph.DefaultGrid(std::nan("")), Error);
}

TEST(PhantomVolume, BadGridsAndArgumentsThrow)
{
  const ColonPhantom& ph = DefaultPhantom();
  const VolumeGrid good = SmallGrid(ph.Centerline()[100], 4, 1.0);
  std::vector<float> buffer(64);
  auto expectError = [&](const VolumeGrid& g, const char* what) {
    try
    {
      ph.SampleVolume(g, buffer.data());
      ADD_FAILURE() << "no error for " << what;
    }
    catch (const Error& e)
    {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  VolumeGrid g = good;
  g.Spacing[1] = -1.0;
  expectError(g, "spacing");
  g = good;
  g.Spacing[0] = std::nan("");
  expectError(g, "spacing");
  g = good;
  g.Dimensions[2] = 0;
  expectError(g, "dimension");
  g = good;
  g.Origin[0] = std::nan("");
  expectError(g, "origin");
  g = good;
  g.Direction(0, 0) = 2.0;
  expectError(g, "length");
  g = good;
  g.Direction.col(2) = g.Direction.col(0);
  expectError(g, "singular");
  g = good;
  g.Direction(1, 1) = std::nan("");
  expectError(g, "not finite");
  EXPECT_THROW(ph.SampleVolume(good, static_cast<float*>(nullptr)), Error);
  EXPECT_THROW(ph.SampleVolume(good, buffer.data(), -1.0), Error);
  EXPECT_THROW(ph.SampleVolume(good, buffer.data(), std::nan("")), Error);
  EXPECT_THROW(ph.SampleHU(Vec3(std::nan(""), 0, 0)), Error);
  EXPECT_THROW(ph.SampleHU(Vec3::Zero(), 0.0), Error);
  EXPECT_THROW(ph.LumenDistance(Vec3(0, std::nan(""), 0)), Error);
  EXPECT_NO_THROW(ph.SampleVolume(good, buffer.data()));
}

TEST(PhantomVolume, ProgressAndAbort)
{
  const ColonPhantom& ph = DefaultPhantom();
  VolumeGrid g = SmallGrid(ph.Centerline()[500], 32, 1.0);
  std::vector<float> buffer(static_cast<std::size_t>(g.VoxelCount()));
  double last = -1.0;
  bool monotone = true;
  ph.SampleVolume(g, buffer.data(), 0.0, [&](double f) {
    monotone = monotone && f >= last && f >= 0.0 && f <= 1.0;
    last = f;
    return true;
  });
  EXPECT_TRUE(monotone);
  EXPECT_EQ(1.0, last);
  EXPECT_THROW(ph.SampleVolume(g, buffer.data(), 0.0, [](double f) { return f < 0.5; }), Aborted);
}
