// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapLengthen.h"

#include "tubemapError.h"

#include <cmath>
#include <sstream>

namespace tubemap
{
Skeleton2 Lengthen(const Skeleton3& skeleton3D, const Skeleton2& projected,
  LengthenReport* report, double degenerateTolerance)
{
  ValidateSkeleton(skeleton3D, "centerline");
  const std::size_t n = skeleton3D.Points.size();
  if (projected.Points.size() != n)
  {
    throw Error("lengthening: the projection has " + std::to_string(projected.Points.size()) +
      " points but the 3D skeleton has " + std::to_string(n));
  }
  if (projected.ArcLength.size() != n || projected.OriginalIndex.size() != n ||
    (!projected.Radius.empty() && projected.Radius.size() != n))
  {
    throw Error("lengthening: the projection's point data arrays have the wrong size");
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    if (!projected.Points[i].allFinite())
    {
      throw Error("lengthening: projected point " + std::to_string(i) + " is not finite");
    }
  }
  if (!std::isfinite(degenerateTolerance) || degenerateTolerance < 0.0 ||
    degenerateTolerance >= 1.0)
  {
    throw Error("lengthening: degenerate tolerance must be in [0, 1)");
  }
  std::vector<double> length(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k)
  {
    length[k] = (skeleton3D.Points[k + 1] - skeleton3D.Points[k]).norm();
    if (!(length[k] > 0.0))
    {
      throw Error("lengthening: centerline points " + std::to_string(k) + " and " +
        std::to_string(k + 1) + " coincide (zero-length segment); resample first");
    }
  }
  // Directions of the projected segments; degenerate ones are marked.
  std::vector<Vec2> dir(n - 1, Vec2::Zero());
  std::vector<bool> valid(n - 1, false);
  Index firstValid = -1;
  Index degenerate = 0;
  for (std::size_t k = 0; k + 1 < n; ++k)
  {
    const Vec2 d = projected.Points[k + 1] - projected.Points[k];
    const double dn = d.norm();
    if (dn > degenerateTolerance * length[k] && dn > 0.0)
    {
      dir[k] = d / dn;
      valid[k] = true;
      if (firstValid < 0)
      {
        firstValid = static_cast<Index>(k);
      }
    }
    else
    {
      ++degenerate;
    }
  }
  Vec2 current = firstValid >= 0 ? dir[firstValid] : Vec2(1.0, 0.0);
  Skeleton2 out;
  out.Points.resize(n);
  out.Points[0] = projected.Points[0];
  for (std::size_t k = 0; k + 1 < n; ++k)
  {
    if (valid[k])
    {
      current = dir[k];
    }
    out.Points[k + 1] = out.Points[k] + length[k] * current;
  }
  out.Radius = projected.Radius;
  out.OriginalIndex = projected.OriginalIndex;
  out.ArcLength = CumulativeArcLength(out.Points);
  if (report)
  {
    report->DegenerateSegments = degenerate;
  }
  return out;
}

std::vector<double> TurningAngles(const Polyline2& points)
{
  const std::size_t n = points.size();
  std::vector<double> a(n, 0.0);
  for (std::size_t k = 1; k + 1 < n; ++k)
  {
    const Vec2 d0 = points[k] - points[k - 1];
    const Vec2 d1 = points[k + 1] - points[k];
    if (d0.squaredNorm() == 0.0 || d1.squaredNorm() == 0.0)
    {
      continue;
    }
    a[k] = std::atan2(d0.x() * d1.y() - d0.y() * d1.x(), d0.dot(d1));
  }
  return a;
}
}
