// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapPointGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tubemap
{
namespace
{
void Box(const Polyline3& points, Vec3& lo, Vec3& hi)
{
  lo = hi = points[0];
  for (const Vec3& p : points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
}
}

PointGrid::PointGrid(const Polyline3& points)
  : Points(points)
{
  const Index n = static_cast<Index>(points.size());
  if (n == 0)
  {
    this->CellStart.assign(2, 0);
    return;
  }
  Vec3 lo, hi;
  Box(points, lo, hi);
  const Vec3 ext = hi - lo;
  const double maxExt = ext.maxCoeff();
  // Cell size from the non-degenerate axes only, so flat (2D) and straight point sets still get
  // about one point per cell.
  double prod = 1.0;
  int dims = 0;
  for (int a = 0; a < 3; ++a)
  {
    if (ext[a] > 1e-9 * maxExt)
    {
      prod *= ext[a];
      ++dims;
    }
  }
  double h = 1.0;
  if (dims > 0 && maxExt > 0.0)
  {
    h = std::pow(prod / static_cast<double>(n), 1.0 / dims);
    h = std::max(h, maxExt / 2097152.0);
  }
  if (!(h > 0.0) || !std::isfinite(h))
  {
    h = 1.0;
  }
  this->Origin = lo;
  // Thin axes (nearly flat sets) can still make too many cells: grow the cell until the grid
  // has at most about two cells per point.
  auto cellCount = [&](double hh) {
    double c = 1.0;
    for (int a = 0; a < 3; ++a)
    {
      c *= std::floor(ext[a] / hh) + 1.0;
    }
    return c;
  };
  const double maxCells = std::max(8.0, 2.0 * static_cast<double>(n));
  while (cellCount(h) > maxCells)
  {
    h *= 1.25;
  }
  this->Bin(h);
}

namespace
{
Polyline3 Lift(const Polyline2& points)
{
  Polyline3 out(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    out[i] = Vec3(points[i].x(), points[i].y(), 0.0);
  }
  return out;
}
}

PointGrid::PointGrid(const Polyline3& points, double cell)
  : Points(points)
{
  if (points.empty())
  {
    this->CellStart.assign(2, 0);
    return;
  }
  Vec3 lo, hi;
  Box(points, lo, hi);
  this->Origin = lo;
  const Vec3 ext = hi - lo;
  double h = std::max({ cell, ext.maxCoeff() / 2048.0, 1e-12 });
  if (!std::isfinite(h))
  {
    h = 1.0;
  }
  // 2048 cells along each of three axes would be billions: cap the count (2D sets never reach it).
  auto cellCount = [&](double hh) {
    double c = 1.0;
    for (int a = 0; a < 3; ++a)
    {
      c *= std::floor(ext[a] / hh) + 1.0;
    }
    return c;
  };
  while (cellCount(h) > 8.0 * 1024.0 * 1024.0)
  {
    h *= 1.25;
  }
  this->Bin(h);
}

PointGrid::PointGrid(const Polyline2& points, double cell)
  : PointGrid(Lift(points), cell)
{
}

void PointGrid::Bin(double h)
{
  const Index n = static_cast<Index>(this->Points.size());
  const Polyline3& points = this->Points;
  Vec3 hi = this->Origin;
  for (const Vec3& p : points)
  {
    hi = hi.cwiseMax(p);
  }
  const Vec3 ext = hi - this->Origin;
  this->H = h;
  this->InvH = 1.0 / h;
  this->NX = std::max<long long>(1, static_cast<long long>(std::floor(ext.x() * this->InvH)) + 1);
  this->NY = std::max<long long>(1, static_cast<long long>(std::floor(ext.y() * this->InvH)) + 1);
  this->NZ = std::max<long long>(1, static_cast<long long>(std::floor(ext.z() * this->InvH)) + 1);
  const long long cells = this->NX * this->NY * this->NZ;
  std::vector<long long> cellOf(static_cast<std::size_t>(n));
  this->CellStart.assign(static_cast<std::size_t>(cells) + 1, 0);
  for (Index i = 0; i < n; ++i)
  {
    long long x, y, z;
    this->CellOf(points[i], x, y, z);
    const long long c = (z * this->NY + y) * this->NX + x;
    cellOf[i] = c;
    ++this->CellStart[c + 1];
  }
  for (long long c = 0; c < cells; ++c)
  {
    this->CellStart[c + 1] += this->CellStart[c];
  }
  this->Sorted.resize(static_cast<std::size_t>(n));
  std::vector<Index> fill(this->CellStart.begin(), this->CellStart.end() - 1);
  for (Index i = 0; i < n; ++i)
  {
    this->Sorted[fill[cellOf[i]]++] = i;
  }
}

void PointGrid::CellOf(const Vec3& p, long long& x, long long& y, long long& z) const
{
  auto clampAxis = [](double v, long long n) {
    if (!(v > 0.0))
    {
      return 0LL;
    }
    const double f = std::floor(v);
    return f >= static_cast<double>(n - 1) ? n - 1 : static_cast<long long>(f);
  };
  x = clampAxis((p.x() - this->Origin.x()) * this->InvH, this->NX);
  y = clampAxis((p.y() - this->Origin.y()) * this->InvH, this->NY);
  z = clampAxis((p.z() - this->Origin.z()) * this->InvH, this->NZ);
}

Index PointGrid::Nearest(const Vec3& q, double* distance) const
{
  if (this->Points.empty())
  {
    if (distance)
    {
      *distance = std::numeric_limits<double>::infinity();
    }
    return -1;
  }
  long long cx, cy, cz;
  this->CellOf(q, cx, cy, cz);
  Index best = -1;
  double bestD2 = std::numeric_limits<double>::infinity();
  const long long maxRing = std::max({ this->NX, this->NY, this->NZ });
  for (long long r = 0; r <= maxRing; ++r)
  {
    // Every point in ring r is at least (r - 1) * H from q (see the header).
    if (best >= 0)
    {
      const double bound = static_cast<double>(r - 1) * this->H;
      if (bound > 0.0 && bound * bound > bestD2)
      {
        break;
      }
    }
    const long long z0 = std::max(0LL, cz - r), z1 = std::min(this->NZ - 1, cz + r);
    const long long y0 = std::max(0LL, cy - r), y1 = std::min(this->NY - 1, cy + r);
    const long long x0 = std::max(0LL, cx - r), x1 = std::min(this->NX - 1, cx + r);
    for (long long z = z0; z <= z1; ++z)
    {
      const bool zEdge = (z == cz - r || z == cz + r);
      for (long long y = y0; y <= y1; ++y)
      {
        const bool yEdge = zEdge || (y == cy - r || y == cy + r);
        auto visitCell = [&](long long x) {
          const long long c = (z * this->NY + y) * this->NX + x;
          for (Index k = this->CellStart[c]; k < this->CellStart[c + 1]; ++k)
          {
            const Index i = this->Sorted[k];
            const double d2 = (this->Points[i] - q).squaredNorm();
            if (d2 < bestD2 || (d2 == bestD2 && i < best))
            {
              bestD2 = d2;
              best = i;
            }
          }
        };
        if (yEdge)
        {
          for (long long x = x0; x <= x1; ++x)
          {
            visitCell(x);
          }
        }
        else
        {
          // Inside the ring's z and y range only the two end columns are new.
          if (cx - r >= 0)
          {
            visitCell(cx - r);
          }
          if (r > 0 && cx + r <= this->NX - 1)
          {
            visitCell(cx + r);
          }
        }
      }
    }
  }
  if (distance)
  {
    *distance = std::sqrt(bestD2);
  }
  return best;
}

Index PointGrid::NearestStable(const Vec3& q, double relativeTolerance, double* distance) const
{
  double d = 0.0;
  Index best = this->Nearest(q, &d);
  if (best >= 0 && relativeTolerance > 0.0 && std::isfinite(d))
  {
    std::vector<Index> ties;
    this->WithinRadius(q, d * (1.0 + relativeTolerance), ties);
    for (Index i : ties)
    {
      best = std::min(best, i);
    }
    d = (this->Points[best] - q).norm();
  }
  if (distance)
  {
    *distance = d;
  }
  return best;
}

void PointGrid::WithinRadius(const Vec3& q, double radius, std::vector<Index>& out) const
{
  if (this->Points.empty() || !(radius >= 0.0))
  {
    return;
  }
  long long x0, y0, z0, x1, y1, z1;
  this->CellOf(q - Vec3::Constant(radius), x0, y0, z0);
  this->CellOf(q + Vec3::Constant(radius), x1, y1, z1);
  const double r2 = radius * radius;
  for (long long z = z0; z <= z1; ++z)
  {
    for (long long y = y0; y <= y1; ++y)
    {
      for (long long x = x0; x <= x1; ++x)
      {
        const long long c = (z * this->NY + y) * this->NX + x;
        for (Index k = this->CellStart[c]; k < this->CellStart[c + 1]; ++k)
        {
          const Index i = this->Sorted[k];
          if ((this->Points[i] - q).squaredNorm() <= r2)
          {
            out.push_back(i);
          }
        }
      }
    }
  }
}
}
