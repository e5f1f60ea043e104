// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapWallProfile.h"

#include "tubemapConstants.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace tubemap
{
WallProfile::WallProfile(
  const TubeCoordinates& tube, const Polyline3& wall, double arcStep, int angleBins)
  : NAngle(angleBins)
  , Step(arcStep)
{
  if (!(arcStep > 0.0) || angleBins < 8)
  {
    throw Error("wall profile: arc step must be > 0 and at least 8 angle bins");
  }
  this->NArc = static_cast<int>(std::floor(tube.Length() / arcStep)) + 1;
  const std::size_t cells = static_cast<std::size_t>(this->NArc) * this->NAngle;
  std::vector<double> sum(cells, 0.0), weight(cells, 0.0);
  const double sigma = 1.5 * arcStep;
  const int reach = static_cast<int>(std::ceil(3.0 * sigma / arcStep));
  std::size_t used = 0;
  for (const Vec3& p : wall)
  {
    const TubePoint t = tube.Project(p);
    if (t.Beyond > 0.5 * arcStep || !std::isfinite(t.Distance))
    {
      continue;
    }
    ++used;
    const double x = t.Arc / arcStep;
    const int i0 = static_cast<int>(std::lround(x));
    const double a = t.Angle / (2.0 * Pi) * this->NAngle;
    const int j0 = static_cast<int>(std::floor(a));
    const double fa = a - j0;
    for (int i = std::max(0, i0 - reach); i <= std::min(this->NArc - 1, i0 + reach); ++i)
    {
      const double dx = (static_cast<double>(i) - x) * arcStep / sigma;
      const double w = std::exp(-0.5 * dx * dx);
      for (int q = 0; q < 2; ++q)
      {
        const int j = ((j0 + q) % this->NAngle + this->NAngle) % this->NAngle;
        const double wq = w * (q == 0 ? 1.0 - fa : fa);
        const std::size_t c = static_cast<std::size_t>(i) * this->NAngle + j;
        sum[c] += wq * t.Distance;
        weight[c] += wq;
      }
    }
  }
  if (used == 0)
  {
    throw Error("wall profile: no wall vertex lies along the centerline");
  }
  // Filled cells: a weight of at least a few percent of one vertex (far Gaussian tails only
  // would make a bin from a distant ring).
  constexpr double kMinWeight = 0.05;
  this->R.assign(cells, 0.0);
  int coveredBins = 0;
  std::vector<char> filled(cells, 0);
  for (int i = 0; i < this->NArc; ++i)
  {
    bool any = false;
    for (int j = 0; j < this->NAngle; ++j)
    {
      const std::size_t c = static_cast<std::size_t>(i) * this->NAngle + j;
      if (weight[c] > kMinWeight)
      {
        this->R[c] = sum[c] / weight[c];
        filled[c] = 1;
        any = true;
      }
    }
    coveredBins += any ? 1 : 0;
  }
  this->Covered = static_cast<double>(coveredBins) / this->NArc;
  if (this->Covered < 0.5)
  {
    throw Error("wall profile: the wall covers only " +
      std::to_string(static_cast<int>(100.0 * this->Covered)) +
      " % of the centerline (the surface and the centerline do not belong together)");
  }
  // Fill empty cells from the nearest filled one along the arc (same angle), else the ring.
  for (int j = 0; j < this->NAngle; ++j)
  {
    int last = -1;
    std::vector<int> prev(this->NArc, -1), next(this->NArc, -1);
    for (int i = 0; i < this->NArc; ++i)
    {
      if (filled[static_cast<std::size_t>(i) * this->NAngle + j])
      {
        last = i;
      }
      prev[i] = last;
    }
    last = -1;
    for (int i = this->NArc - 1; i >= 0; --i)
    {
      if (filled[static_cast<std::size_t>(i) * this->NAngle + j])
      {
        last = i;
      }
      next[i] = last;
    }
    for (int i = 0; i < this->NArc; ++i)
    {
      const std::size_t c = static_cast<std::size_t>(i) * this->NAngle + j;
      if (filled[c])
      {
        continue;
      }
      int src = prev[i];
      if (src < 0 || (next[i] >= 0 && next[i] - i < i - src))
      {
        src = next[i];
      }
      if (src >= 0)
      {
        this->R[c] = this->R[static_cast<std::size_t>(src) * this->NAngle + j];
      }
    }
  }
  this->Mean.assign(this->NArc, 0.0);
  for (int i = 0; i < this->NArc; ++i)
  {
    double m = 0.0;
    for (int j = 0; j < this->NAngle; ++j)
    {
      m += this->R[static_cast<std::size_t>(i) * this->NAngle + j];
    }
    this->Mean[i] = m / this->NAngle;
  }
}

double WallProfile::Radius(double arc, double angle) const
{
  const double x = std::min(std::max(arc / this->Step, 0.0), static_cast<double>(this->NArc - 1));
  const int i0 = std::min(static_cast<int>(std::floor(x)), this->NArc - 1);
  const int i1 = std::min(i0 + 1, this->NArc - 1);
  const double fx = x - i0;
  double a = std::fmod(angle, 2.0 * Pi);
  if (a < 0.0)
  {
    a += 2.0 * Pi;
  }
  const double y = a / (2.0 * Pi) * this->NAngle;
  const int j0 = static_cast<int>(std::floor(y)) % this->NAngle;
  const int j1 = (j0 + 1) % this->NAngle;
  const double fy = y - std::floor(y);
  auto at = [&](int i, int j) { return this->R[static_cast<std::size_t>(i) * this->NAngle + j]; };
  return (1.0 - fx) * ((1.0 - fy) * at(i0, j0) + fy * at(i0, j1)) +
    fx * ((1.0 - fy) * at(i1, j0) + fy * at(i1, j1));
}
}
