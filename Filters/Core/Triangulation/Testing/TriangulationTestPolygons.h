// SPDX-License-Identifier: BSD-3-Clause
// Test polygons for the triangulator: squares, combs, spirals, random stars and long wiggly
// ribbons (two offset curves of a smooth random planar curve with a sharp-ish bend).
#ifndef TriangulationTestPolygons_h
#define TriangulationTestPolygons_h

#include "tubemapTypes.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace tubemap
{
namespace testpoly
{
constexpr double Pi = 3.14159265358979323846;

// Square [0, side]^2 with `perSide` points per side (corners included once), counter-clockwise.
inline Polyline2 Square(double side, int perSide)
{
  Polyline2 p;
  const Vec2 c[4] = { Vec2(0, 0), Vec2(side, 0), Vec2(side, side), Vec2(0, side) };
  for (int s = 0; s < 4; ++s)
  {
    for (int k = 0; k < perSide; ++k)
    {
      p.push_back(c[s] + (c[(s + 1) % 4] - c[s]) * (static_cast<double>(k) / perSide));
    }
  }
  return p;
}

inline Polyline2 RegularPolygon(int n, double radius)
{
  Polyline2 p;
  for (int k = 0; k < n; ++k)
  {
    const double a = 2 * Pi * k / n;
    p.emplace_back(radius * std::cos(a), radius * std::sin(a));
  }
  return p;
}

// An L shape (non-convex), counter-clockwise, edges subdivided into `sub` pieces.
inline Polyline2 LShape(int sub)
{
  const Vec2 c[6] = { Vec2(0, 0), Vec2(20, 0), Vec2(20, 8), Vec2(8, 8), Vec2(8, 20), Vec2(0, 20) };
  Polyline2 p;
  for (int s = 0; s < 6; ++s)
  {
    for (int k = 0; k < sub; ++k)
    {
      p.push_back(c[s] + (c[(s + 1) % 6] - c[s]) * (static_cast<double>(k) / sub));
    }
  }
  return p;
}

// A comb: a base bar with `teeth` thin vertical teeth, counter-clockwise.
inline Polyline2 Comb(int teeth, double toothWidth, double gap, double toothHeight)
{
  Polyline2 p;
  const double pitch = toothWidth + gap;
  const double width = teeth * pitch - gap;
  p.emplace_back(0, -5);
  p.emplace_back(width, -5);
  for (int t = teeth - 1; t >= 0; --t)
  {
    const double x0 = t * pitch, x1 = x0 + toothWidth;
    p.emplace_back(x1, toothHeight);
    p.emplace_back(x0, toothHeight);
    if (t > 0)
    {
      p.emplace_back(x0, 0);
      p.emplace_back(x0 - gap, 0);
    }
  }
  return p;
}

// A thick Archimedean spiral arm: `turns` turns, arm width `w`, points every ~step mm.
inline Polyline2 Spiral(double turns, double pitch, double w, double step)
{
  Polyline2 outer, inner;
  const double a0 = 2 * Pi; // start one turn out so the arm never meets the centre
  const double a1 = a0 + 2 * Pi * turns;
  double a = a0;
  while (a <= a1)
  {
    const double r = pitch * a / (2 * Pi);
    outer.emplace_back((r + 0.5 * w) * std::cos(a), (r + 0.5 * w) * std::sin(a));
    inner.emplace_back((r - 0.5 * w) * std::cos(a), (r - 0.5 * w) * std::sin(a));
    a += step / r;
  }
  Polyline2 p = outer;
  for (auto it = inner.rbegin(); it != inner.rend(); ++it)
  {
    p.push_back(*it);
  }
  return p;
}

// Star-shaped around the origin with random radii in [rmin, rmax].
inline Polyline2 RandomStar(int n, double rmin, double rmax, unsigned seed)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> ur(rmin, rmax);
  Polyline2 p;
  for (int k = 0; k < n; ++k)
  {
    const double a = 2 * Pi * k / n;
    const double r = ur(gen);
    p.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return p;
}

// A ribbon of length `length` and width `width` around a smooth random curve with one sharp-ish
// bend (heading turns by `bendDegrees` over ~30 mm, the ribbon shrinks to 40% width there),
// `n` boundary points in all (sides and end caps), counter-clockwise.
inline Polyline2 Ribbon(double length, double width, int n, unsigned seed, double bendDegrees = 100.0)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  double amp[3], lam[3], phase[3];
  for (int k = 0; k < 3; ++k)
  {
    amp[k] = 0.15 + 0.15 * u01(gen);
    lam[k] = 200.0 + 500.0 * u01(gen);
    phase[k] = 2 * Pi * u01(gen);
  }
  const double sBend = length * (0.4 + 0.2 * u01(gen));
  const double bend = bendDegrees * Pi / 180.0;
  const auto heading = [&](double s) {
    double h = 0.5 * bend * (1.0 + std::tanh((s - sBend) / 15.0));
    for (int k = 0; k < 3; ++k)
    {
      h += amp[k] * std::sin(2 * Pi * s / lam[k] + phase[k]);
    }
    return h;
  };
  const auto halfWidth = [&](double s) {
    const double d = (s - sBend) / 40.0;
    return 0.5 * width * (1.0 - 0.6 * std::exp(-d * d));
  };
  // Centreline by integrating the heading (midpoint rule, 0.05 mm steps).
  const double ds = 0.05;
  const int steps = static_cast<int>(std::ceil(length / ds));
  std::vector<Vec2> c(steps + 1);
  c[0] = Vec2(0, 0);
  for (int i = 0; i < steps; ++i)
  {
    const double h = heading((i + 0.5) * ds);
    c[i + 1] = c[i] + ds * Vec2(std::cos(h), std::sin(h));
  }
  const auto at = [&](double s, double side) {
    const double f = std::min(std::max(s / ds, 0.0), static_cast<double>(steps));
    const int i = std::min(static_cast<int>(f), steps - 1);
    const Vec2 pc = c[i] + (f - i) * (c[i + 1] - c[i]);
    const double h = heading(s);
    return Vec2(pc + side * halfWidth(s) * Vec2(-std::sin(h), std::cos(h)));
  };
  // Split n between the two sides and the two caps by length.
  const double step = (2 * length + 2 * width) / n;
  const int cap = std::max(1, static_cast<int>(std::round(width / step)));
  const int side = (n - 2 * cap) / 2;
  const int side2 = n - 2 * cap - side;
  Polyline2 p;
  for (int k = 0; k < side; ++k) // right side, start to end
  {
    p.push_back(at(length * k / side, -1.0));
  }
  for (int k = 0; k < cap; ++k) // end cap, right to left
  {
    p.push_back(at(length, -1.0 + 2.0 * k / cap));
  }
  for (int k = 0; k < side2; ++k) // left side, end to start
  {
    p.push_back(at(length * (1.0 - static_cast<double>(k) / side2), 1.0));
  }
  for (int k = 0; k < cap; ++k) // start cap, left to right
  {
    p.push_back(at(0.0, 1.0 - 2.0 * k / cap));
  }
  return p;
}

// Pushes boundary point i of a counter-clockwise polygon outward (along the outward normal
// of its neighbours' chord) by `height`: a spike with a small interior angle at i.
inline void PushOutward(Polyline2& p, std::size_t i, double height)
{
  const std::size_t n = p.size();
  const Vec2 chord = p[(i + 1) % n] - p[(i + n - 1) % n];
  const Vec2 outward = Vec2(chord.y(), -chord.x()).normalized();
  p[i] += height * outward;
}

// Splits every edge longer than maxEdge into equal pieces no longer than maxEdge.
inline Polyline2 Subdivide(const Polyline2& p, double maxEdge)
{
  Polyline2 out;
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    const Vec2& a = p[i];
    const Vec2& b = p[(i + 1) % p.size()];
    const int k = std::max(1, static_cast<int>(std::ceil((b - a).norm() / maxEdge)));
    for (int j = 0; j < k; ++j)
    {
      out.push_back(a + (b - a) * (static_cast<double>(j) / k));
    }
  }
  return out;
}

inline Polyline2 Reversed(Polyline2 p)
{
  std::reverse(p.begin(), p.end());
  return p;
}
}
}

#endif
