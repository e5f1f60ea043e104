// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapMapCameras.h"

#include "tubemapError.h"
#include "tubemapSurfacePointGrid.h"

#include <algorithm>
#include <cmath>

namespace tubemap
{
Vec3 PointAtArcLength(const Polyline3& line, const std::vector<double>& cumulative, double s)
{
  if (line.empty())
  {
    throw Error("empty centerline");
  }
  if (line.size() == 1 || s <= 0.0)
  {
    return line.front();
  }
  if (s >= cumulative.back())
  {
    return line.back();
  }
  const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), s);
  const size_t i = static_cast<size_t>(it - cumulative.begin()) - 1;
  const double len = cumulative[i + 1] - cumulative[i];
  const double t = len > 0 ? (s - cumulative[i]) / len : 0.0;
  return (1.0 - t) * line[i] + t * line[i + 1];
}

MapCameras AssignMapCameras(const Polyline2& mapPositions, const std::vector<Index>& boundary,
  const std::vector<double>& boundaryParameter, const Polyline3& centerline)
{
  const size_t n = mapPositions.size();
  if (n == 0 || boundary.empty() || centerline.size() < 2 || boundaryParameter.size() != n)
  {
    throw Error("camera assignment needs map positions, boundary vertices, one parameter per "
                "vertex and a centerline of at least 2 points");
  }
  std::vector<double> cumulative(centerline.size(), 0.0);
  for (size_t i = 1; i < centerline.size(); ++i)
  {
    cumulative[i] = cumulative[i - 1] + (centerline[i] - centerline[i - 1]).norm();
  }
  Polyline3 boundary3;
  boundary3.reserve(boundary.size());
  for (Index b : boundary)
  {
    if (b < 0 || static_cast<size_t>(b) >= n)
    {
      throw Error("camera assignment: a boundary vertex id is out of range");
    }
    if (!std::isfinite(boundaryParameter[static_cast<size_t>(b)]))
    {
      throw Error("camera assignment: a boundary vertex has no skeleton parameter");
    }
    const Vec2& p = mapPositions[static_cast<size_t>(b)];
    boundary3.emplace_back(p.x(), p.y(), 0.0);
  }
  const surface::PointGrid grid(boundary3);
  MapCameras out;
  out.Camera.resize(n);
  out.SkeletonParameter.resize(n);
  out.NearestBoundary.resize(n);
  for (size_t v = 0; v < n; ++v)
  {
    const Vec2& p = mapPositions[v];
    const Index k = grid.Nearest(Vec3(p.x(), p.y(), 0.0));
    const Index b = boundary[static_cast<size_t>(k)];
    out.NearestBoundary[v] = b;
    out.SkeletonParameter[v] = boundaryParameter[static_cast<size_t>(b)];
    out.Camera[v] = PointAtArcLength(centerline, cumulative, out.SkeletonParameter[v]);
  }
  // Boundary vertices keep their own parameter (a tie could pick a neighbour).
  for (Index b : boundary)
  {
    out.NearestBoundary[static_cast<size_t>(b)] = b;
    out.SkeletonParameter[static_cast<size_t>(b)] = boundaryParameter[static_cast<size_t>(b)];
    out.Camera[static_cast<size_t>(b)] =
      PointAtArcLength(centerline, cumulative, boundaryParameter[static_cast<size_t>(b)]);
  }
  return out;
}
}
