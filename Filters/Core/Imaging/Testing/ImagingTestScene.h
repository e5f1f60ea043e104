// SPDX-License-Identifier: BSD-3-Clause
// A small analytic abdomen for the imaging tests: a body of soft tissue in outside air, a
// U-shaped air-filled "colon" (two vertical legs joined by a half circle below), a lung blob at
// the head end with parenchyma-like HU, and a small gas bubble; all in world mm, sampled on any
// grid with a partial-volume edge (an erf profile of width `blur` mm).
#ifndef ImagingTestScene_h
#define ImagingTestScene_h

#include "tubemapImagingGrid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace tubemap
{
namespace testscene
{
struct Scene
{
  Vec3 BodyCenter{ 50.0, 40.0, 0.0 };
  double BodyA = 46.0, BodyB = 36.0; // ellipse semi-axes (x, y) of the body cylinder
  // The U: legs at x = 30 and 70 from z = 25 to 50, half circle of radius 20 centred (50, 40, 25).
  Vec3 ArcCenter{ 50.0, 40.0, 25.0 };
  double ArcRadius = 20.0;
  double LegTop = 50.0;
  double TubeRadius = 6.0;
  bool HasLung = true;
  Vec3 LungCenter{ 50.0, 40.0, 72.0 };
  double LungRadius = 12.0;
  bool HasBubble = true;
  Vec3 BubbleCenter{ 50.0, 15.0, 40.0 };
  double BubbleRadius = 3.0;
  bool Fluid = false;     // the posterior half (y > 40) of the tube holds tagged fluid
  double FluidHU = 600.0;
  double Blur = 0.6;      // mm, partial-volume width
  double Noise = 0.0;     // HU, deterministic pseudo-noise amplitude

  // Distance to the U's axis (two segments and a half circle).
  double AxisDistance(const Vec3& p) const
  {
    auto segment = [](const Vec3& p, const Vec3& a, const Vec3& b) {
      const Vec3 ab = b - a;
      const double t = std::min(1.0, std::max(0.0, (p - a).dot(ab) / ab.squaredNorm()));
      return (p - (a + t * ab)).norm();
    };
    const Vec3 l0(this->ArcCenter[0] - this->ArcRadius, this->ArcCenter[1], this->ArcCenter[2]);
    const Vec3 r0(this->ArcCenter[0] + this->ArcRadius, this->ArcCenter[1], this->ArcCenter[2]);
    double d = std::min(segment(p, l0, Vec3(l0[0], l0[1], this->LegTop)),
      segment(p, r0, Vec3(r0[0], r0[1], this->LegTop)));
    const Vec3 q = p - this->ArcCenter;
    if (q[2] <= 0.0)
    {
      const double inPlane = std::hypot(q[0], q[2]);
      d = std::min(d, std::hypot(inPlane - this->ArcRadius, q[1]));
    }
    return d;
  }
  // The U's axis as a dense polyline from the top of the left leg to the top of the right leg.
  Polyline3 Axis(double step = 0.25) const
  {
    Polyline3 out;
    const double x0 = this->ArcCenter[0] - this->ArcRadius, x1 = this->ArcCenter[0] + this->ArcRadius;
    const double y = this->ArcCenter[1], zc = this->ArcCenter[2];
    for (double z = this->LegTop; z > zc; z -= step)
    {
      out.emplace_back(x0, y, z);
    }
    const int n = static_cast<int>(std::ceil(M_PI * this->ArcRadius / step));
    for (int i = 0; i <= n; ++i)
    {
      const double a = M_PI + M_PI * i / n; // from (-R, 0) below to (+R, 0)
      out.emplace_back(this->ArcCenter[0] + this->ArcRadius * std::cos(a), y,
        zc + this->ArcRadius * std::sin(a));
    }
    for (double z = zc + step; z <= this->LegTop + 1e-9; z += step)
    {
      out.emplace_back(x1, y, z);
    }
    return out;
  }
  double AxisLength() const { return 2.0 * (this->LegTop - this->ArcCenter[2]) + M_PI * this->ArcRadius; }

  static double Step(double signedDistance, double blur)
  {
    // 0 well inside (negative distance), 1 well outside.
    return 0.5 * (1.0 + std::erf(signedDistance / (blur * std::sqrt(2.0))));
  }
  double PseudoNoise(const Vec3& p) const
  {
    if (this->Noise == 0.0)
    {
      return 0.0;
    }
    const double h = std::sin(p[0] * 12.9898 + p[1] * 78.233 + p[2] * 37.719) * 43758.5453;
    return this->Noise * 2.0 * (h - std::floor(h) - 0.5);
  }
  double HU(const Vec3& p) const
  {
    const double air = -1000.0, tissue = 40.0;
    const double bx = (p[0] - this->BodyCenter[0]) / this->BodyA;
    const double by = (p[1] - this->BodyCenter[1]) / this->BodyB;
    const double body = (std::sqrt(bx * bx + by * by) - 1.0) * std::min(this->BodyA, this->BodyB);
    double v = air + (tissue - air) * Step(-body, this->Blur); // tissue inside the body
    const double tube = this->AxisDistance(p) - this->TubeRadius;
    double lumen = air;
    if (this->Fluid)
    {
      const double f = Step(p[1] - this->ArcCenter[1], this->Blur); // 1 posterior
      lumen = air + (this->FluidHU - air) * f;
    }
    v = lumen + (v - lumen) * Step(tube, this->Blur);
    if (this->HasLung)
    {
      const double lung = (p - this->LungCenter).norm() - this->LungRadius;
      v = -860.0 + (v + 860.0) * Step(lung, this->Blur);
    }
    if (this->HasBubble)
    {
      const double bubble = (p - this->BubbleCenter).norm() - this->BubbleRadius;
      v = air + (v - air) * Step(bubble, this->Blur);
    }
    return v + this->PseudoNoise(p);
  }
  bool InTube(const Vec3& p) const { return this->AxisDistance(p) < this->TubeRadius; }
};

inline ImagingGrid AxisGrid(double spacing, const Vec3& lo, const Vec3& hi)
{
  ImagingGrid g;
  for (int a = 0; a < 3; ++a)
  {
    g.Dimensions[static_cast<size_t>(a)] = static_cast<Index>(std::floor((hi[a] - lo[a]) / spacing)) + 1;
  }
  g.Origin = lo;
  g.Spacing = Vec3::Constant(spacing);
  return g;
}

template <class F>
std::vector<float> Sample(const ImagingGrid& g, const F& f)
{
  std::vector<float> out(static_cast<size_t>(g.VoxelCount()));
  for (Index k = 0; k < g.Dimensions[2]; ++k)
  {
    for (Index j = 0; j < g.Dimensions[1]; ++j)
    {
      for (Index i = 0; i < g.Dimensions[0]; ++i)
      {
        out[static_cast<size_t>(g.Linear(i, j, k))] = static_cast<float>(f(g.Point(i, j, k)));
      }
    }
  }
  return out;
}

// Distance from a point to a polyline.
inline double DistanceToPolyline(const Vec3& p, const Polyline3& line)
{
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < line.size(); ++i)
  {
    const Vec3 ab = line[i + 1] - line[i];
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::min(1.0, std::max(0.0, (p - line[i]).dot(ab) / len2)) : 0.0;
    best = std::min(best, (p - (line[i] + t * ab)).norm());
  }
  return best;
}
}
}

#endif
