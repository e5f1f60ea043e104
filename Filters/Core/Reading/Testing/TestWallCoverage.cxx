// SPDX-License-Identifier: BSD-3-Clause
// Wall coverage (tubemapWallCoverage.h) and its BVH against brute force, both directions,
// patches (really hidden; joined across a seam), cameras that see them, the painted map, and
// the named errors. The closed-form fold shadow is in TestAnnularFold.cxx.
#include "tubemapWallCoverage.h"

#include "tubemapCoverageImage.h"
#include "../../Common/Testing/tubemapTestSupport.h"
#include "tubemapError.h"
#include "tubemapReadingTestMeshes.h"
#include "tubemapTriangleBVH.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>

using namespace tubemap;
using namespace tubemap::reading;

namespace
{
constexpr double Pi = 3.14159265358979323846;

// Segment-triangle test written independently of the BVH's (barycentric solve by Cramer's
// rule on the 3 x 3 system a + t d = v0 + u e1 + v e2).
bool BruteBlocked(const TriMesh& m, const Vec3& a, const Vec3& b, Index skip, double tol = 1e-7)
{
  const Vec3 d = b - a;
  for (size_t t = 0; t < m.Triangles.size(); ++t)
  {
    if (static_cast<Index>(t) == skip)
    {
      continue;
    }
    const Vec3& v0 = m.Points[static_cast<size_t>(m.Triangles[t][0])];
    const Vec3 e1 = m.Points[static_cast<size_t>(m.Triangles[t][1])] - v0;
    const Vec3 e2 = m.Points[static_cast<size_t>(m.Triangles[t][2])] - v0;
    // Columns -d, e1, e2; Cramer's rule with triple products.
    const Vec3 rhs = a - v0;
    const double det = (-d).dot(e1.cross(e2));
    if (std::fabs(det) < 1e-300)
    {
      continue;
    }
    const Vec3 x(rhs.dot(e1.cross(e2)) / det, (-d).dot(rhs.cross(e2)) / det, (-d).dot(e1.cross(rhs)) / det);
    if (x[0] > tol && x[0] < 1 - tol && x[1] >= 0 && x[2] >= 0 && x[1] + x[2] <= 1)
    {
      return true;
    }
  }
  return false;
}

}

TEST(TriangleBVH, AgreesWithBruteForceOnACrumpledSphere)
{
  // A sphere of radius 10 with radial noise, 40 x 80 vertices: segments between random points
  // inside and outside cross it or not; the BVH and the brute force must agree on each.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  TriMesh m;
  const int nt = 40, np = 80;
  for (int i = 0; i <= nt; ++i)
  {
    for (int j = 0; j < np; ++j)
    {
      const double th = Pi * i / nt, ph = 2 * Pi * j / np;
      const double r = 10 + 1.5 * u(rng);
      m.Points.emplace_back(r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph), r * std::cos(th));
    }
  }
  for (int i = 0; i < nt; ++i)
  {
    for (int j = 0; j < np; ++j)
    {
      const Index a = i * np + j, b = i * np + (j + 1) % np, c = a + np, d = b + np;
      m.Triangles.push_back({ a, b, d });
      m.Triangles.push_back({ a, d, c });
    }
  }
  const TriangleBVH bvh(m.Points, m.Triangles);
  int blocked = 0;
  for (int k = 0; k < 3000; ++k)
  {
    const Vec3 a = 14 * Vec3(u(rng), u(rng), u(rng)), b = 14 * Vec3(u(rng), u(rng), u(rng));
    const bool x = bvh.SegmentBlocked(a, b, -1), y = BruteBlocked(m, a, b, -1);
    ASSERT_EQ(x, y) << "segment " << k;
    blocked += x;
    // Nearest distance against the minimum over all triangles (sampled finely).
  }
  EXPECT_GT(blocked, 300);
  EXPECT_LT(blocked, 2700);
  // Nearest distance: at a vertex it is 0; from the centre, at most the smallest radius... the
  // exact check: it is <= the distance to every vertex and >= the distance to every vertex
  // minus the longest edge.
  for (int k = 0; k < 200; ++k)
  {
    const Vec3 q = 14 * Vec3(u(rng), u(rng), u(rng));
    double vmin = std::numeric_limits<double>::infinity();
    for (const Vec3& p : m.Points)
    {
      vmin = std::min(vmin, (p - q).norm());
    }
    const double d = bvh.NearestDistance(q);
    EXPECT_LE(d, vmin + 1e-12);
    EXPECT_GE(d, vmin - 3.5); // the longest edge of this mesh is under 3.5 mm
  }
  EXPECT_EQ(bvh.NearestDistance(m.Points[123]), 0.0);
}

TEST(WallCoverage, BothDirectionsSeeTheFoldFromBothSidesAndPatchesAreReallyHidden)
{
  // Two folds; antegrade and retrograde paths along the axis. Each direction misses the wall
  // behind each fold, which the other direction sees. Unseen faces of every patch are checked
  // by the brute-force segment test from every camera that has them in view.
  const double R = 10, h = 4, w = 0.5;
  auto radius = [&](double z) {
    double r = R;
    for (double z0 : { 25.0, 45.0 })
    {
      r = std::min(r, R - h * std::max(0.0, 1 - std::fabs(z - z0) / w));
    }
    return r;
  };
  const TriMesh tube = readingtest::Tube(0, 70, 350, 64, radius);
  const CameraPath ante = readingtest::AxisPath(1, 69, 1, 100, true);
  CameraPath retro = readingtest::AxisPath(1, 69, 1, 100, false);
  std::reverse(retro.Frames.begin(), retro.Frames.end());
  CoverageOptions o;
  o.ViewDistanceMM = 60;
  o.MinPatchAreaMM2 = 5;
  const CoverageResult r = ComputeWallCoverage(tube, ante, retro, o);
  EXPECT_GT(r.FractionEither, r.FractionAntegrade + 0.05);
  EXPECT_GT(r.FractionEither, r.FractionRetrograde + 0.05);
  EXPECT_GE(r.FractionAntegrade, r.FractionBoth);
  EXPECT_NEAR(r.AreaAntegrade + r.AreaRetrograde - r.AreaBoth, r.AreaEither, 1e-6 * r.TotalArea);
  // Antegrade alone: two shadows, one behind each fold.
  const CoverageResult a = ComputeWallCoverage(tube, ante, CameraPath{}, o);
  int behind = 0;
  for (const UnseenPatch& p : a.Patches)
  {
    behind += p.Area > 100 ? 1 : 0;
  }
  EXPECT_GE(behind, 2);
  const WallFaces faces = ComputeWallFaces(tube, Polyline3{ Vec3(0, 0, 35) });
  for (const CoverageResult* res : { &r, &a })
  {
    for (const UnseenPatch& p : res->Patches)
    {
      EXPECT_GE(p.Area, 5.0);
      // Every face's state, and a sample of at most 25 faces per patch (spread over it) for
      // the brute force: the test stays under a few seconds.
      const size_t stride = std::max<size_t>(1, p.Faces.size() / 25);
      for (size_t i = 0; i < p.Faces.size(); ++i)
      {
        const Index f = p.Faces[i];
        ASSERT_EQ(res->State[static_cast<size_t>(f)], Unseen);
        if (i % stride)
        {
          continue;
        }
        for (const CameraPath* path : { &ante, static_cast<const CameraPath*>(&retro) })
        {
          if (res == &a && path == &retro)
          {
            continue;
          }
          for (const CameraFrame& c : path->Frames)
          {
            if (InViewIgnoringOcclusion(c, faces.Centroids[static_cast<size_t>(f)], faces.Normals[static_cast<size_t>(f)], 60))
            {
              EXPECT_TRUE(BruteBlocked(tube, c.Position, faces.Centroids[static_cast<size_t>(f)], f))
                << "face " << f << " is visible from a camera";
            }
          }
        }
      }
      // Its camera sees its point: in view and unblocked.
      if (p.LineOfSight)
      {
        EXPECT_TRUE(InViewIgnoringOcclusion(p.Camera, p.Position, faces.Normals[static_cast<size_t>(p.Face)], 60));
        EXPECT_FALSE(BruteBlocked(tube, p.Camera.Position, p.Position, p.Face));
        EXPECT_LT(p.Camera.Position.head<2>().norm(), 1e-12) << "a path position";
      }
    }
  }
  // The patches' areas add up to at most the unseen area; sorted largest first.
  double sum = 0;
  for (size_t i = 0; i < r.Patches.size(); ++i)
  {
    sum += r.Patches[i].Area;
    if (i)
    {
      EXPECT_GE(r.Patches[i - 1].Area, r.Patches[i].Area);
    }
  }
  EXPECT_LE(sum, r.TotalArea - r.AreaEither + 1e-9);
}

TEST(WallCoverage, PatchesJoinAcrossIdentifiedVerticesAndTheMapIsPainted)
{
  // The tube cut open along one line of vertices (as a map is): duplicated vertices with the
  // same identity keep a shadow that spans the cut in one patch.
  TriMesh tube = readingtest::Tube(0, 40, 200, 32, [](double z) {
    return 10 - 4 * std::max(0.0, 1 - std::fabs(z - 20) / 0.5);
  });
  const Index n = static_cast<Index>(tube.Points.size());
  std::vector<Index> identity(static_cast<size_t>(n));
  for (Index i = 0; i < n; ++i)
  {
    identity[static_cast<size_t>(i)] = i;
  }
  // Faces using vertex j = 0 of a ring from the side j = 31 get a copy of it.
  for (Triangle& t : tube.Triangles)
  {
    const bool wraps = (t[0] % 32 == 31) || (t[1] % 32 == 31) || (t[2] % 32 == 31);
    for (Index& v : t)
    {
      if (wraps && v % 32 == 0)
      {
        const Index copy = static_cast<Index>(tube.Points.size());
        tube.Points.push_back(tube.Points[static_cast<size_t>(v)]);
        identity.push_back(v);
        v = copy;
      }
    }
  }
  const CameraPath ante = readingtest::AxisPath(1, 15, 1, 120);
  CoverageOptions o;
  o.ViewDistanceMM = 100;
  o.MinPatchAreaMM2 = 1;
  const CoverageResult cut = ComputeWallCoverage(tube, ante, CameraPath{}, o);
  const CoverageResult joined = ComputeWallCoverage(tube, ante, CameraPath{}, o, identity);
  // Beyond the fold: one ring-shaped shadow (before it: the wall beside the first cameras).
  auto beyond = [](const CoverageResult& r) {
    int k = 0;
    for (const UnseenPatch& p : r.Patches)
    {
      k += p.Position.z() > 20 ? 1 : 0;
    }
    return k;
  };
  EXPECT_EQ(beyond(joined), 1);
  EXPECT_EQ(beyond(cut), 2); // the cut splits the ring
  EXPECT_EQ(cut.State, joined.State);

  // Paint a flat stand-in map (x = angle index, y = z) and count the painted states.
  TriMesh map = tube;
  for (size_t i = 0; i < map.Points.size(); ++i)
  {
    const Vec3& p = tube.Points[i];
    double a = std::atan2(p.y(), p.x());
    a = a < -1e-9 ? a + 2 * Pi : a;
    if (static_cast<Index>(i) >= n)
    {
      a = 2 * Pi; // the copies close the map on the right
    }
    map.Points[i] = Vec3(10 * a, p.z(), 0);
  }
  const CoverageImage img = PaintCoverageMap(map, joined.State, 256);
  size_t red = 0, blue = 0;
  for (size_t k = 0; k + 3 < img.RGBA.size(); k += 4)
  {
    red += img.RGBA[k] == 220 && img.RGBA[k + 1] == 30 ? 1 : 0;
    blue += img.RGBA[k] == 70 && img.RGBA[k + 1] == 130 ? 1 : 0;
  }
  EXPECT_GT(red, 0u);
  EXPECT_GT(blue, red);
  EXPECT_THROW(PaintCoverageMap(map, std::vector<std::uint8_t>(3), 256), Error);
}

TEST(WallCoverage, BadInputIsNamed)
{
  const TriMesh tube = readingtest::Tube(0, 40, 40, 16, [](double) { return 10.0; });
  const CameraPath ante = readingtest::AxisPath(1, 30, 1, 90);
  auto fails = [](const std::function<void()>& fn, const char* phrase) {
    const std::string m = testsupport::ErrorMessage(fn);
    EXPECT_NE(m.find(phrase), std::string::npos) << phrase << ": " << m;
  };
  fails([&] { ComputeWallCoverage(TriMesh{}, ante, {}); }, "no faces");
  fails([&] { ComputeWallCoverage(tube, CameraPath{}, CameraPath{}); }, "no camera");
  CameraPath bad = ante;
  bad.Frames[3].FieldOfViewDegrees = 180;
  fails([&] { ComputeWallCoverage(tube, bad, {}); }, "antegrade camera 3 has a field of view");
  bad = ante;
  bad.Frames[2].Direction = Vec3(0, 0, 2);
  fails([&] { ComputeWallCoverage(tube, {}, bad); }, "retrograde camera 2");
  CoverageOptions o;
  o.ViewDistanceMM = 0;
  fails([&] { ComputeWallCoverage(tube, ante, {}, o); }, "view distance");
  o = {};
  o.MinPatchAreaMM2 = -1;
  fails([&] { ComputeWallCoverage(tube, ante, {}, o); }, "minimum patch area");
  fails([&] { ComputeWallCoverage(tube, ante, {}, {}, std::vector<Index>(3)); }, "vertex identity");
  TriMesh broken = tube;
  broken.Triangles[5][1] = 99999;
  fails([&] { ComputeWallCoverage(broken, ante, {}); }, "refers to point");
}
