// SPDX-License-Identifier: BSD-3-Clause
// Issue 23, item 3: the wall area hidden behind one annular fold of a straight tube, computed by
// the wall coverage (tubemapWallCoverage.h), against its closed form (within 3 %).
#include "tubemapWallCoverage.h"

#include "tubemapReadingTestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace tubemap;
using namespace tubemap::reading;

namespace
{
constexpr double Pi = 3.14159265358979323846;

// Wall area with centroid z > zMin whose state lacks `bit`.
double HiddenAreaBeyond(const TriMesh& m, const CoverageResult& r, double zMin, std::uint8_t bit)
{
  double a = 0;
  for (size_t t = 0; t < m.Triangles.size(); ++t)
  {
    const Vec3& p = m.Points[static_cast<size_t>(m.Triangles[t][0])];
    const Vec3& q = m.Points[static_cast<size_t>(m.Triangles[t][1])];
    const Vec3& s = m.Points[static_cast<size_t>(m.Triangles[t][2])];
    if ((p + q + s).z() / 3 > zMin && !(r.State[t] & bit))
    {
      a += 0.5 * (q - p).cross(s - p).norm();
    }
  }
  return a;
}
}

// The area hidden behind an annular fold, against its closed form.
//
// Geometry (cylindrical coordinates r, z; all in mm): a straight open tube of radius R along the
// z axis with one annular fold, an inward ridge of height h and half-width w at z0:
// r(z) = R - h max(0, 1 - |z - z0| / w). Antegrade cameras on the axis at z <= zc = z0 - d,
// looking along +z with a cone wide enough (see below), no view-distance limit.
//
// A camera at (0, zc) sees the wall r = R beyond the fold only over the ridge's apex
// (R - h, z0): the ray through the apex meets r = R at z_s = zc + d R / (R - h), so the wall
// in [z0 + w, z_s] is in the shadow, of length d R / (R - h) - d - w = d h / (R - h) - w. The
// ridge's back slope (z0, z0 + w) faces away from every camera in front of the fold (its inward
// normal is proportional to (-1, h / w) in (r, z), and (camera - point) . normal = r - (h / w)
// (z - zc) < 0 since (h / w) d > R), so it is hidden too: a frustum between radii R - h and R
// of slant sqrt(h^2 + w^2), area pi (2R - h) sqrt(h^2 + w^2).
// A camera farther back (d' > d) casts the longer shadow d' h / (R - h) - w starting at the same
// place, so the shadows are nested and the last camera before the fold decides:
//   hidden(z > z0) = pi (2R - h) sqrt(h^2 + w^2) + 2 pi R (d h / (R - h) - w).
// Beyond z_s the last camera sees the wall at an angle atan(R / (z - zc)) <= atan((R - h) / d)
// from its axis, inside a 120-degree cone when (R - h) / d <= tan 60.
// The mesh: rings every 0.1 mm (the apex and feet of the ridge on rings), 256 per ring; a face
// counts as seen when its centroid is; the polygonal rings change the areas by < 1e-4.
TEST(AnnularFold, HiddenAreaMatchesTheClosedForm)
{
  const double R = 10, h = 4, w = 0.5, z0 = 30;
  const TriMesh tube = readingtest::Tube(0, 60, 600, 256, [&](double z) {
    return R - h * std::max(0.0, 1 - std::fabs(z - z0) / w);
  });
  CoverageOptions o;
  o.ViewDistanceMM = 1000;
  for (double d : { 10.0, 6.0 })
  {
    const CameraPath ante = readingtest::AxisPath(2, z0 - d, 1, 120);
    const CoverageResult r = ComputeWallCoverage(tube, ante, CameraPath{}, o);
    const double expected = Pi * (2 * R - h) * std::sqrt(h * h + w * w) + 2 * Pi * R * (d * h / (R - h) - w);
    const double got = HiddenAreaBeyond(tube, r, z0, SeenAntegrade);
    EXPECT_NEAR(got / expected, 1.0, 0.03) << "d = " << d << ": " << got << " mm2, closed form " << expected;
    std::printf("fold: d = %.0f mm: hidden %.2f mm2, closed form %.2f mm2 (%.2f %%), %lld rays, %.2f s\n",
      d, got, expected, 100 * (got / expected - 1), static_cast<long long>(r.RaysCast), r.Seconds);
    // Without retrograde cameras nothing is seen retrograde, and "either" is antegrade.
    EXPECT_EQ(r.AreaRetrograde, 0.0);
    EXPECT_DOUBLE_EQ(r.FractionEither, r.FractionAntegrade);
  }
  // With only the farthest camera, the shadow is its own (d = 28), longer.
  {
    const CameraPath one = readingtest::AxisPath(2, 2, 1, 120);
    const CoverageResult r = ComputeWallCoverage(tube, one, CameraPath{}, o);
    const double d = 28;
    const double expected = Pi * (2 * R - h) * std::sqrt(h * h + w * w) + 2 * Pi * R * (d * h / (R - h) - w);
    EXPECT_NEAR(HiddenAreaBeyond(tube, r, z0, SeenAntegrade) / expected, 1.0, 0.03);
  }
}

