// SPDX-License-Identifier: BSD-3-Clause
// An analytic U-shaped colon for the colon segment tests (TestColonSegments, TestColonCourse): leg A
// up from the rectum at z = 0, a half circle on top, leg B down; collapsed stretches of arc length
// hold tissue in the CT and stay colon in the label. Its arc length and distance for any point.
#ifndef ColonTestScene_h
#define ColonTestScene_h

#include "tubemapLumenCenterline.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace tubemap
{
namespace colonscene
{
constexpr double kPi = 3.14159265358979323846;
constexpr double R = 10.0;       // lumen radius, mm
constexpr double Half = 40.0;    // half the distance between the legs, mm
constexpr double LegA = 200.0;   // leg A: x = -40, z from 0 up to 200 (the rectum at z = 0)
constexpr double LegB = 170.0;   // leg B: x = +40, z from 200 down to 30
inline const double Bend = kPi * Half;  // the semicircle on top
inline const double Total = LegA + Bend + LegB;

// Arc length of the axis point nearest p, and the distance to it.
inline void Nearest(const Vec3& p, double& s, double& d)
{
  auto leg = [&](double x, double z0, double z1, double s0, bool up) {
    const double z = std::clamp(p.z(), std::min(z0, z1), std::max(z0, z1));
    const double dist = std::hypot(std::hypot(p.x() - x, p.y()), p.z() - z);
    return std::make_pair(dist, up ? s0 + (z - z0) : s0 + (z0 - z));
  };
  auto a = leg(-Half, 0.0, LegA, 0.0, true);
  auto b = leg(Half, LegA, LegA - LegB, LegA + Bend, false);
  // The bend: centre (0, 0, LegA), in the xz half-plane z >= LegA.
  double t = std::atan2(p.z() - LegA, -p.x()); // 0 at leg A's top, pi at leg B's
  t = std::clamp(t, 0.0, kPi);
  const Vec3 c(-Half * std::cos(t), 0.0, LegA + Half * std::sin(t));
  const std::pair<double, double> bend((p - c).norm(), LegA + Half * t);
  auto best = a;
  for (const auto& q : { b, bend })
  {
    if (q.first < best.first)
    {
      best = q;
    }
  }
  d = best.first;
  s = best.second;
}

// The true arc length at arc `a` of an extracted centerline: of the axis point nearest the
// centerline point there (so the comparison does not depend on the centerline's own length
// error, about 1 % from the voxel path's wiggle).
inline double TrueArcAt(const LumenCenterline& c, double a)
{
  std::size_t i = 1;
  while (i + 1 < c.ArcLength.size() && c.ArcLength[i] < a)
  {
    ++i;
  }
  const double t = std::clamp((a - c.ArcLength[i - 1]) / (c.ArcLength[i] - c.ArcLength[i - 1]), 0.0, 1.0);
  const Vec3 p = (1.0 - t) * c.Points[i - 1] + t * c.Points[i];
  double s = 0.0, d = 0.0;
  Nearest(p, s, d);
  return s;
}

struct Colon
{
  ImagingGrid Grid;
  std::vector<float> HU;
  std::vector<std::uint8_t> Label;
};

// Collapsed stretches [a, b) of arc length: tissue in the CT, still colon in the label.
inline Colon MakeColon(const std::vector<std::pair<double, double>>& collapsed, double spacing)
{
  Colon c;
  c.Grid.Origin = Vec3(-Half - R - 8.0, -R - 8.0, -8.0);
  c.Grid.Spacing = Vec3::Constant(spacing);
  c.Grid.Dimensions = { { static_cast<Index>((2 * Half + 2 * R + 16.0) / spacing) + 1,
    static_cast<Index>((2 * R + 16.0) / spacing) + 1,
    static_cast<Index>((LegA + Half + R + 16.0) / spacing) + 1 } };
  const Index n = c.Grid.VoxelCount();
  c.HU.assign(static_cast<std::size_t>(n), 40.0f);
  c.Label.assign(static_cast<std::size_t>(n), 0);
  for (Index k = 0; k < c.Grid.Dimensions[2]; ++k)
    for (Index j = 0; j < c.Grid.Dimensions[1]; ++j)
      for (Index i = 0; i < c.Grid.Dimensions[0]; ++i)
      {
        const Vec3 p = c.Grid.Point(i, j, k);
        double s = 0.0, d = 0.0;
        Nearest(p, s, d);
        if (d >= R || s <= 0.0 || s >= Total || (s <= 1e-9 && p.z() < 0.0))
        {
          continue;
        }
        const Index v = c.Grid.Linear(i, j, k);
        c.Label[v] = 1;
        bool shut = false;
        for (const auto& iv : collapsed)
        {
          shut = shut || (s >= iv.first && s < iv.second);
        }
        c.HU[v] = shut ? 40.0f : -1000.0f;
      }
  return c;
}
}
}

#endif
