// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapSkeletonRadius.h"

#include "tubemapPointGrid.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace tubemap
{
SkeletonRadius ComputeSkeletonRadius(const SlicedSurface& sliced,
  const SkeletalCorrespondence& correspondence, const Polyline3& centerline,
  const RadiusOptions& options)
{
  const Index m = static_cast<Index>(centerline.size());
  if (m < 2)
  {
    throw Error("centerline has " + std::to_string(m) + " points; at least 2 are needed");
  }
  if (correspondence.PathParameter.size() != sliced.CutPath.size() || sliced.CutPath.empty())
  {
    throw Error("skeletal correspondence does not match the sliced surface");
  }
  SkeletonRadius out;
  out.Method = options.Method;
  std::vector<double> radius(static_cast<std::size_t>(m), 0.0);
  std::vector<char> sampled(static_cast<std::size_t>(m), 0);

  if (options.Method == RadiusOptions::Estimator::PaperCutPath)
  {
    std::vector<double> sum(static_cast<std::size_t>(m), 0.0), weight(sum);
    for (std::size_t i = 0; i < sliced.CutPath.size(); ++i)
    {
      const double t = correspondence.PathParameter[i];
      const Vec3& x = sliced.Mesh.Points[sliced.CutPath[i]];
      const Index j0 = static_cast<Index>(std::floor(t));
      for (Index j = std::max<Index>(0, j0); j <= std::min<Index>(m - 1, j0 + 1); ++j)
      {
        const double w = 1.0 - std::abs(t - static_cast<double>(j));
        if (w > 0.0)
        {
          sum[j] += w * (x - centerline[j]).norm();
          weight[j] += w;
        }
      }
    }
    for (Index j = 0; j < m; ++j)
    {
      if (weight[j] > 0.0)
      {
        radius[j] = sum[j] / weight[j];
        sampled[j] = 1;
      }
    }
  }
  else
  {
    // Unit tangents (central differences) and the slab.
    Polyline3 tangent(static_cast<std::size_t>(m));
    double total = 0.0;
    for (Index j = 0; j < m; ++j)
    {
      const Vec3 d = centerline[std::min(j + 1, m - 1)] - centerline[std::max<Index>(j - 1, 0)];
      const double len = d.norm();
      tangent[j] = len > 0.0 ? Vec3(d / len) : Vec3::Zero();
      if (j > 0)
      {
        total += (centerline[j] - centerline[j - 1]).norm();
      }
    }
    const double half = options.SlabHalfWidth > 0.0 ? options.SlabHalfWidth : total / (m - 1);
    const PointGrid grid(centerline);
    std::vector<std::vector<double>> samples(static_cast<std::size_t>(m));
    // The closed surface's vertices: all disk vertices except the duplicates.
    const Index nv = sliced.ClosedMeshPoints > 0
      ? sliced.ClosedMeshPoints
      : static_cast<Index>(sliced.Mesh.Points.size());
    for (Index v = 0; v < nv; ++v)
    {
      const Vec3& x = sliced.Mesh.Points[v];
      const Index j = grid.NearestStable(x); // ties: smallest skeleton index
      const Vec3 r = x - centerline[j];
      const double axial = r.dot(tangent[j]);
      if (std::abs(axial) <= half)
      {
        samples[j].push_back((r - axial * tangent[j]).norm());
      }
    }
    for (Index j = 0; j < m; ++j)
    {
      std::vector<double>& s = samples[j];
      if (s.empty())
      {
        continue;
      }
      const std::size_t mid = s.size() / 2;
      std::nth_element(s.begin(), s.begin() + mid, s.end());
      double med = s[mid];
      if (s.size() % 2 == 0)
      {
        med = 0.5 * (med + *std::max_element(s.begin(), s.begin() + mid));
      }
      radius[j] = med;
      sampled[j] = 1;
    }
  }

  // Interpolate the gaps.
  Index firstSampled = -1, lastSampled = -1;
  for (Index j = 0; j < m; ++j)
  {
    if (sampled[j])
    {
      ++out.SampledPoints;
      if (firstSampled < 0)
      {
        firstSampled = j;
      }
      lastSampled = j;
    }
  }
  if (firstSampled < 0)
  {
    throw Error("no skeleton point has a surface sample for its radius: is the centerline "
                "inside the surface?");
  }
  for (Index j = 0; j < firstSampled; ++j)
  {
    radius[j] = radius[firstSampled];
  }
  for (Index j = lastSampled + 1; j < m; ++j)
  {
    radius[j] = radius[lastSampled];
  }
  for (Index j = firstSampled; j < lastSampled;)
  {
    Index k = j + 1;
    while (!sampled[k])
    {
      ++k;
    }
    for (Index i = j + 1; i < k; ++i)
    {
      const double a = static_cast<double>(i - j) / static_cast<double>(k - j);
      radius[i] = (1.0 - a) * radius[j] + a * radius[k];
    }
    j = k;
  }
  out.InterpolatedPoints = m - out.SampledPoints;

  // The paper's smoothing: mean of the point and its two neighbours, ends fixed.
  for (int it = 0; it < options.SmoothingIterations; ++it)
  {
    std::vector<double> next(radius);
    for (Index j = 1; j + 1 < m; ++j)
    {
      next[j] = (radius[j - 1] + radius[j] + radius[j + 1]) / 3.0;
    }
    radius.swap(next);
  }
  out.Radius = std::move(radius);
  return out;
}
}
