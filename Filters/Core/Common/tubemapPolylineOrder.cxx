// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapPolylineOrder.h"

#include "tubemapMedian.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace tubemap
{
double SegmentToNeighbourRatio(const Polyline3& points)
{
  Polyline3 p;
  std::vector<double> seg;
  for (size_t i = 0; i < points.size(); ++i)
  {
    if (!points[i].allFinite())
    {
      return 1.0; // validation names non-finite points
    }
    if (i == 0 || points[i] != points[i - 1])
    {
      if (i > 0)
      {
        seg.push_back((points[i] - points[i - 1]).norm());
      }
      p.push_back(points[i]);
    }
  }
  const size_t n = p.size();
  if (n < 3)
  {
    return 1.0;
  }
  Vec3 lo = p[0], hi = p[0];
  for (const Vec3& x : p)
  {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  const double diag = (hi - lo).norm();
  // Cells of diag / sqrt(n): a few points per cell along a curve, whatever the order.
  const double h = std::max(diag / std::sqrt(static_cast<double>(n)), diag * 1e-9);
  auto cell = [&](const Vec3& x, int a) {
    return static_cast<long long>(std::floor((x[a] - lo[a]) / h));
  };
  const long long span = static_cast<long long>(std::ceil(diag / h)) + 3; // per axis, bounded
  auto key = [&](long long x, long long y, long long z) { return (x * span + y) * span + z; };
  std::vector<std::pair<long long, Index>> sorted(n);
  for (size_t i = 0; i < n; ++i)
  {
    sorted[i] = { key(cell(p[i], 0), cell(p[i], 1), cell(p[i], 2)), static_cast<Index>(i) };
  }
  std::sort(sorted.begin(), sorted.end());
  std::vector<double> nn;
  nn.reserve(n);
  for (size_t i = 0; i < n; ++i)
  {
    const long long cx = cell(p[i], 0), cy = cell(p[i], 1), cz = cell(p[i], 2);
    double best = std::numeric_limits<double>::infinity();
    // Ring k holds every point closer than k * h; stop once the best found is within it.
    for (long long k = 1; k <= 8 && !(best <= static_cast<double>(k - 1) * h); ++k)
    {
      best = std::numeric_limits<double>::infinity(); // the box of ring k includes ring k - 1
      for (long long x = cx - k; x <= cx + k; ++x)
      {
        for (long long y = cy - k; y <= cy + k; ++y)
        {
          for (long long z = cz - k; z <= cz + k; ++z)
          {
            if (x < 0 || y < 0 || z < 0 || x >= span || y >= span || z >= span)
            {
              continue;
            }
            const long long c = key(x, y, z);
            auto it = std::lower_bound(sorted.begin(), sorted.end(), std::make_pair(c, Index(-1)));
            for (; it != sorted.end() && it->first == c; ++it)
            {
              if (it->second != static_cast<Index>(i))
              {
                best = std::min(best, (p[static_cast<size_t>(it->second)] - p[i]).norm());
              }
            }
          }
        }
      }
    }
    nn.push_back(std::isfinite(best) ? best : 8.0 * h); // isolated: a lower bound
  }
  const double m = Median(nn);
  return m > 0.0 ? Median(seg) / m : 1.0;
}

std::string DescribePolylineOrder(const Polyline3& points, const std::string& what)
{
  const double r = SegmentToNeighbourRatio(points);
  if (r <= MaxSegmentToNeighbourRatio)
  {
    return {};
  }
  char buf[512];
  std::snprintf(buf, sizeof buf,
    "the %s's points are not in order along the curve: its segments are %.3g times longer than "
    "the distance from each point to its nearest neighbour (median); give the points in order "
    "from one end of the tube to the other",
    what.c_str(), r);
  return buf;
}
}
