// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapTubeCoordinates.h"

#include "tubemapConstants.h"
#include "tubemapRotationMinimizingFrame.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace tubemap
{
TubeCoordinates::TubeCoordinates(const Polyline3& centerline)
  : P(centerline)
{
  const std::size_t n = this->P.size();
  if (n < 3)
  {
    throw Error("tube coordinates: the centerline has " + std::to_string(n) +
      " points (at least 3 needed)");
  }
  this->Arcs.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
  {
    if (!this->P[i].allFinite())
    {
      throw Error("tube coordinates: centerline point " + std::to_string(i) + " is not finite");
    }
    if (i > 0)
    {
      this->Arcs[i] = this->Arcs[i - 1] + (this->P[i] - this->P[i - 1]).norm();
    }
  }
  if (!(this->Arcs.back() > 0.0))
  {
    throw Error("tube coordinates: the centerline has zero length");
  }
  this->T.resize(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    const Vec3 d = this->P[std::min(i + 1, n - 1)] - this->P[i > 0 ? i - 1 : 0];
    this->T[i] = d.norm() > 0.0 ? d.normalized() : (i > 0 ? this->T[i - 1] : Vec3::UnitZ());
  }
  this->N = RotationMinimizingNormals(this->P, this->T);
}

void TubeCoordinates::Frame(
  double arc, Vec3& origin, Vec3& tangent, Vec3& normal, Vec3& binormal) const
{
  arc = std::min(std::max(arc, 0.0), this->Length());
  auto it = std::upper_bound(this->Arcs.begin(), this->Arcs.end(), arc);
  std::size_t k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(1, it - this->Arcs.begin()));
  k = std::min(k, this->Arcs.size() - 1);
  const double span = this->Arcs[k] - this->Arcs[k - 1];
  const double f = span > 0.0 ? (arc - this->Arcs[k - 1]) / span : 0.0;
  origin = this->P[k - 1] + f * (this->P[k] - this->P[k - 1]);
  tangent = (this->T[k - 1] + f * (this->T[k] - this->T[k - 1])).normalized();
  Vec3 nn = this->N[k - 1] + f * (this->N[k] - this->N[k - 1]);
  nn -= nn.dot(tangent) * tangent;
  normal = nn.normalized();
  binormal = tangent.cross(normal);
}

Vec3 TubeCoordinates::Point(double arc, double angle, double distance) const
{
  Vec3 o, t, n, b;
  this->Frame(arc, o, t, n, b);
  return o + distance * (std::cos(angle) * n + std::sin(angle) * b);
}

TubePoint TubeCoordinates::Project(const Vec3& point) const
{
  const std::size_t n = this->P.size();
  std::size_t best = 0;
  double bestD = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i)
  {
    const double d = (this->P[i] - point).squaredNorm();
    if (d < bestD)
    {
      bestD = d;
      best = i;
    }
  }
  // Refine on the two segments at the nearest point.
  double arc = this->Arcs[best];
  double bestSeg = bestD;
  for (std::size_t s : { best > 0 ? best - 1 : best, best })
  {
    if (s + 1 >= n)
    {
      continue;
    }
    const Vec3 e = this->P[s + 1] - this->P[s];
    const double len2 = e.squaredNorm();
    if (!(len2 > 0.0))
    {
      continue;
    }
    const double t = std::min(std::max((point - this->P[s]).dot(e) / len2, 0.0), 1.0);
    const double d = (this->P[s] + t * e - point).squaredNorm();
    if (d < bestSeg)
    {
      bestSeg = d;
      arc = this->Arcs[s] + t * (this->Arcs[s + 1] - this->Arcs[s]);
    }
  }
  // Move along the interpolated frame until the point lies in its normal plane (the chord's
  // nearest point is off by up to a few tenths of a mm on bends), so Point(Project(p)) == p.
  Vec3 o, t, nn, b;
  double along = 0.0;
  for (int it = 0; it < 30; ++it)
  {
    this->Frame(arc, o, t, nn, b);
    along = (point - o).dot(t);
    const double moved = std::min(std::max(arc + along, 0.0), this->Length());
    if (std::abs(moved - arc) < 1e-9)
    {
      break;
    }
    arc = moved;
  }
  this->Frame(arc, o, t, nn, b);
  TubePoint out;
  out.Arc = arc;
  Vec3 v = point - o;
  along = v.dot(t);
  if ((arc <= 0.0 && along < 0.0) || (arc >= this->Length() && along > 0.0))
  {
    out.Beyond = std::abs(along);
  }
  v -= along * t;
  out.Distance = v.norm();
  double a = std::atan2(v.dot(b), v.dot(nn));
  if (a < 0.0)
  {
    a += 2.0 * Pi;
  }
  out.Angle = a;
  return out;
}

std::vector<double> TubeCoordinates::Curvature() const
{
  const std::size_t n = this->P.size();
  std::vector<double> k(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i)
  {
    const double c = std::min(1.0, std::max(-1.0, this->T[i - 1].dot(this->T[i + 1])));
    const double ds = this->Arcs[i + 1] - this->Arcs[i - 1];
    k[i] = ds > 0.0 ? std::acos(c) / ds : 0.0;
  }
  k[0] = k[1];
  k[n - 1] = k[n - 2];
  return k;
}
}
