// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapInputFrame.h"

#include <cmath>

namespace tubemap
{
namespace
{
bool Bounds(const Polyline3& p, Vec3& lo, Vec3& hi)
{
  if (p.empty())
  {
    return false;
  }
  lo = hi = p[0];
  for (const Vec3& x : p)
  {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  return true;
}

// The same steps on each coordinate (the one-step map's order: translate, then scale).
Vec3 Scaled(const Vec3& x, int k)
{
  return Vec3(ScaleBy(x.x(), k), ScaleBy(x.y(), k), ScaleBy(x.z(), k));
}
}

int MillimetreExponent(const Polyline3& meshPoints)
{
  Vec3 lo, hi;
  if (!Bounds(meshPoints, lo, hi))
  {
    return 0;
  }
  double d = (hi - lo).norm();
  if (!std::isfinite(d) || d <= 0.0)
  {
    return 0; // validation names the problem
  }
  int k = 0;
  for (; k < 4 && d < 10.0; ++k)
  {
    d *= 1000.0;
  }
  for (; k > -4 && d >= 1e4; --k)
  {
    d /= 1000.0;
  }
  return k;
}

double ScaleBy(double x, int k)
{
  for (; k > 0; --k)
  {
    x *= 1000.0;
  }
  for (; k < 0; ++k)
  {
    x /= 1000.0;
  }
  return x;
}

InputFrame ChooseInputFrame(const Polyline3& meshPoints)
{
  InputFrame f;
  Vec3 lo, hi;
  if (!Bounds(meshPoints, lo, hi))
  {
    return f;
  }
  const Vec3 centre = 0.5 * (lo + hi);
  const double scale = ScaleBy(1.0, MillimetreExponent(meshPoints));
  if (centre.allFinite() && centre.norm() * scale > LocalFrameDistance)
  {
    f.Origin = centre;
    // The exponent of the moved mesh (as the one-step map always chose it).
    Polyline3 moved = meshPoints;
    for (Vec3& p : moved)
    {
      p -= centre;
    }
    f.Exponent = MillimetreExponent(moved);
  }
  else
  {
    f.Exponent = MillimetreExponent(meshPoints);
  }
  return f;
}

Vec3 PointToFrame(const Vec3& p, const InputFrame& f)
{
  return Scaled(f.Translated() ? Vec3(p - f.Origin) : p, f.Exponent);
}

Vec3 PointFromFrame(const Vec3& q, const InputFrame& f)
{
  const Vec3 s = Scaled(q, -f.Exponent);
  return f.Translated() ? Vec3(s + f.Origin) : s;
}

Vec2 PlanarPointFromFrame(const Vec2& q, const InputFrame& f, const Vec3& right, const Vec3& up)
{
  const Vec2 s(ScaleBy(q.x(), -f.Exponent), ScaleBy(q.y(), -f.Exponent));
  return f.Translated() ? Vec2(s + Vec2(right.dot(f.Origin), up.dot(f.Origin))) : s;
}
}
