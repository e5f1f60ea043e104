// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapPolygonSimplicity.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace tubemap
{
namespace surface
{
namespace
{
// Error-free transformations: a + b = x + y and a * b = x + y exactly.
inline void TwoSum(double a, double b, double& x, double& y)
{
  x = a + b;
  const double bv = x - a;
  const double av = x - bv;
  y = (a - av) + (b - bv);
}

inline void TwoProduct(double a, double b, double& x, double& y)
{
  x = a * b;
  y = std::fma(a, b, -x);
}

// Sign of the exact sum of the terms: grow a non-overlapping expansion one term at a time
// (components end up in increasing magnitude, so the last nonzero one carries the sign).
int ExactSumSign(const std::array<double, 12>& terms)
{
  std::array<double, 13> e{};
  std::size_t len = 0;
  for (double b : terms)
  {
    double q = b;
    for (std::size_t i = 0; i < len; ++i)
    {
      double h;
      TwoSum(q, e[i], q, h);
      e[i] = h;
    }
    e[len++] = q;
  }
  for (std::size_t i = len; i-- > 0;)
  {
    if (e[i] != 0.0)
    {
      return e[i] > 0.0 ? 1 : -1;
    }
  }
  return 0;
}
}

int ExactOrientation(const Vec2& a, const Vec2& b, const Vec2& c)
{
  const double detLeft = (a.x() - c.x()) * (b.y() - c.y());
  const double detRight = (a.y() - c.y()) * (b.x() - c.x());
  const double det = detLeft - detRight;
  // Floating-point filter: (3 + 16 eps) eps bounds the error of det relative to the terms.
  const double bound = 3.3306690738754716e-16 * (std::abs(detLeft) + std::abs(detRight));
  if (det > bound)
  {
    return 1;
  }
  if (-det > bound)
  {
    return -1;
  }
  // Exact: det = ax by - ax cy - cx by - ay bx + ay cx + cy bx (the cx cy terms cancel).
  std::array<double, 12> t{};
  TwoProduct(a.x(), b.y(), t[0], t[1]);
  TwoProduct(-a.x(), c.y(), t[2], t[3]);
  TwoProduct(-c.x(), b.y(), t[4], t[5]);
  TwoProduct(-a.y(), b.x(), t[6], t[7]);
  TwoProduct(a.y(), c.x(), t[8], t[9]);
  TwoProduct(c.y(), b.x(), t[10], t[11]);
  return ExactSumSign(t);
}

namespace
{
// For p collinear with [a, b]: whether p lies on the closed segment (exact comparisons).
inline bool WithinBox(const Vec2& a, const Vec2& b, const Vec2& p)
{
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
    std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}
}

bool ClosedSegmentsMeet(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d)
{
  if (std::max(a.x(), b.x()) < std::min(c.x(), d.x()) ||
    std::max(c.x(), d.x()) < std::min(a.x(), b.x()) ||
    std::max(a.y(), b.y()) < std::min(c.y(), d.y()) ||
    std::max(c.y(), d.y()) < std::min(a.y(), b.y()))
  {
    return false;
  }
  const int o1 = ExactOrientation(a, b, c);
  const int o2 = ExactOrientation(a, b, d);
  const int o3 = ExactOrientation(c, d, a);
  const int o4 = ExactOrientation(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0)
  {
    return true;
  }
  return (o1 == 0 && WithinBox(a, b, c)) || (o2 == 0 && WithinBox(a, b, d)) ||
    (o3 == 0 && WithinBox(c, d, a)) || (o4 == 0 && WithinBox(c, d, b));
}
}

SelfIntersections FindPolygonSelfIntersections(
  const Polyline2& points, bool closed, Index maxPairs)
{
  SelfIntersections out;
  const Index n = static_cast<Index>(points.size());
  const Index ns = closed ? (n >= 3 ? n : 0) : std::max<Index>(0, n - 1);
  if (closed && n > 0 && n < 3)
  {
    out.DegenerateSegments = n; // not a polygon
    return out;
  }
  if (ns == 0)
  {
    return out;
  }
  auto end = [&](Index s) { return (s + 1) % n; };
  std::vector<char> usable(static_cast<std::size_t>(ns), 1);
  double total = 0.0;
  Index lengths = 0;
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (Index s = 0; s < ns; ++s)
  {
    const Vec2 &a = points[s], &b = points[end(s)];
    if (!a.allFinite() || !b.allFinite())
    {
      usable[s] = 0;
      ++out.DegenerateSegments;
      continue;
    }
    if (a == b)
    {
      ++out.DegenerateSegments;
    }
    total += (b - a).norm();
    ++lengths;
    lo = lo.cwiseMin(a.cwiseMin(b));
    hi = hi.cwiseMax(a.cwiseMax(b));
  }
  auto neighbours = [&](Index i, Index j) { // i < j
    return j == i + 1 || (closed && i == 0 && j == ns - 1);
  };
  auto record = [&](Index i, Index j) {
    ++out.Count;
    if (maxPairs < 0 || static_cast<Index>(out.Pairs.size()) < maxPairs)
    {
      out.Pairs.emplace_back(i, j);
    }
  };
  // Neighbours: fold-back at the shared vertex.
  for (Index s = 0; s + 1 < ns || (closed && s < ns); ++s)
  {
    const Index t = (s + 1) % ns;
    if (!usable[s] || !usable[t] || (closed && ns == 1))
    {
      continue;
    }
    const Vec2 &a = points[s], &b = points[end(s)], &c = points[end(t)];
    if (a != b && b != c && surface::ExactOrientation(a, b, c) == 0 &&
      (a - b).dot(c - b) > 0.0)
    {
      record(std::min(s, t), std::max(s, t));
    }
  }
  if (lengths == 0)
  {
    return out;
  }
  // Grid over the segments' boxes.
  const Vec2 ext = hi - lo;
  double h = total / static_cast<double>(lengths);
  if (!(h > 0.0))
  {
    h = std::max(ext.maxCoeff(), 1.0);
  }
  long long nx = 1, ny = 1;
  std::vector<long long> start;
  std::vector<Index> cells;
  std::vector<std::array<long long, 4>> range(static_cast<std::size_t>(ns));
  for (int attempt = 0; attempt < 64; ++attempt, h *= 2.0)
  {
    nx = static_cast<long long>(std::floor(ext.x() / h)) + 1;
    ny = static_cast<long long>(std::floor(ext.y() / h)) + 1;
    if (static_cast<double>(nx) * static_cast<double>(ny) > 4.0 * ns + 16.0)
    {
      continue;
    }
    long long inserts = 0;
    auto cell = [&](double v, double o, long long nmax) {
      const long long c = static_cast<long long>(std::floor((v - o) / h));
      return std::clamp(c, 0LL, nmax - 1);
    };
    for (Index s = 0; s < ns; ++s)
    {
      if (!usable[s])
      {
        continue;
      }
      const Vec2 &a = points[s], &b = points[end(s)];
      range[s] = { cell(std::min(a.x(), b.x()), lo.x(), nx), cell(std::min(a.y(), b.y()), lo.y(), ny),
        cell(std::max(a.x(), b.x()), lo.x(), nx), cell(std::max(a.y(), b.y()), lo.y(), ny) };
      inserts += (range[s][2] - range[s][0] + 1) * (range[s][3] - range[s][1] + 1);
    }
    if (inserts > 64LL * ns + 1024)
    {
      continue;
    }
    start.assign(static_cast<std::size_t>(nx * ny) + 1, 0);
    for (Index s = 0; s < ns; ++s)
    {
      if (!usable[s])
      {
        continue;
      }
      for (long long y = range[s][1]; y <= range[s][3]; ++y)
      {
        for (long long x = range[s][0]; x <= range[s][2]; ++x)
        {
          ++start[y * nx + x + 1];
        }
      }
    }
    for (long long c = 0; c < nx * ny; ++c)
    {
      start[c + 1] += start[c];
    }
    cells.resize(static_cast<std::size_t>(inserts));
    std::vector<long long> fill(start.begin(), start.end() - 1);
    for (Index s = 0; s < ns; ++s)
    {
      if (!usable[s])
      {
        continue;
      }
      for (long long y = range[s][1]; y <= range[s][3]; ++y)
      {
        for (long long x = range[s][0]; x <= range[s][2]; ++x)
        {
          cells[fill[y * nx + x]++] = s;
        }
      }
    }
    break;
  }
  if (start.empty())
  {
    // Could not bin (absurd extents): fall back to all pairs.
    cells.clear();
    for (Index s = 0; s < ns; ++s)
    {
      if (usable[s])
      {
        cells.push_back(s);
        range[s] = { 0, 0, 0, 0 };
      }
    }
    start = { 0, static_cast<long long>(cells.size()) };
    nx = ny = 1;
  }
  for (long long c = 0; c + 1 < static_cast<long long>(start.size()); ++c)
  {
    const long long cx = c % nx, cy = c / nx;
    for (long long p = start[c]; p < start[c + 1]; ++p)
    {
      const Index i0 = cells[p];
      for (long long q = p + 1; q < start[c + 1]; ++q)
      {
        const Index j0 = cells[q];
        const Index i = std::min(i0, j0), j = std::max(i0, j0);
        if (neighbours(i, j))
        {
          continue;
        }
        // Test each pair only in the first cell the two share.
        if (std::max(range[i][0], range[j][0]) != cx || std::max(range[i][1], range[j][1]) != cy)
        {
          continue;
        }
        if (surface::ClosedSegmentsMeet(points[i], points[end(i)], points[j], points[end(j)]))
        {
          record(i, j);
        }
      }
    }
  }
  std::sort(out.Pairs.begin(), out.Pairs.end());
  return out;
}

bool IsSimplePolygon(const Polyline2& polygon)
{
  return polygon.size() >= 3 && FindPolygonSelfIntersections(polygon, true, 0).Simple();
}

double PolygonSignedArea2(const Polyline2& polygon)
{
  double a = 0.0;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i)
  {
    const Vec2& p = polygon[i];
    const Vec2& q = polygon[(i + 1) % n];
    a += p.x() * q.y() - p.y() * q.x();
  }
  return a;
}
}
