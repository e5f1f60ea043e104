// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapSkeletalCorrespondence.h"
#include "tubemapSkeletalCorrespondenceRecord.h"

#include "tubemapPointGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace tubemap
{
namespace surface
{
std::vector<double> CumulativeArcLength(const Polyline3& line)
{
  std::vector<double> s(line.size(), 0.0);
  for (std::size_t i = 1; i < line.size(); ++i)
  {
    s[i] = s[i - 1] + (line[i] - line[i - 1]).norm();
  }
  return s;
}

double ArcLengthAt(const std::vector<double>& cumulative, double t)
{
  if (cumulative.empty())
  {
    return 0.0;
  }
  const double last = static_cast<double>(cumulative.size() - 1);
  t = std::clamp(t, 0.0, last);
  const std::size_t k = std::min(static_cast<std::size_t>(t), cumulative.size() - 1);
  if (k + 1 >= cumulative.size())
  {
    return cumulative.back();
  }
  const double a = t - static_cast<double>(k);
  return (1.0 - a) * cumulative[k] + a * cumulative[k + 1];
}
}

namespace
{
// Heaviest chain of items (in the given order) with strictly increasing value. Returns the
// indices of the chosen items, in order. Fenwick tree over value ranks: O(n log n).
std::vector<std::size_t> HeaviestIncreasingChain(
  const std::vector<double>& value, const std::vector<double>& weight)
{
  const std::size_t n = value.size();
  std::vector<double> sorted(value);
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  const std::size_t r = sorted.size();
  // tree[k]: best (total weight, item) over ranks in the Fenwick range of k (1-based).
  std::vector<std::pair<double, long long>> tree(r + 1, { 0.0, -1 });
  std::vector<double> total(n);
  std::vector<long long> prev(n, -1);
  for (std::size_t i = 0; i < n; ++i)
  {
    const std::size_t rank = static_cast<std::size_t>(
      std::lower_bound(sorted.begin(), sorted.end(), value[i]) - sorted.begin()); // 0-based
    // Best chain over ranks < rank (strictly smaller values).
    std::pair<double, long long> best{ 0.0, -1 };
    for (std::size_t k = rank; k > 0; k -= k & (~k + 1))
    {
      if (tree[k].first > best.first)
      {
        best = tree[k];
      }
    }
    total[i] = best.first + weight[i];
    prev[i] = best.second;
    for (std::size_t k = rank + 1; k <= r; k += k & (~k + 1))
    {
      if (total[i] > tree[k].first)
      {
        tree[k] = { total[i], static_cast<long long>(i) };
      }
    }
  }
  std::vector<std::size_t> chain;
  if (n == 0)
  {
    return chain;
  }
  long long end = static_cast<long long>(
    std::max_element(total.begin(), total.end()) - total.begin());
  for (long long i = end; i >= 0; i = prev[i])
  {
    chain.push_back(static_cast<std::size_t>(i));
  }
  std::reverse(chain.begin(), chain.end());
  return chain;
}
}

SkeletalCorrespondence ComputeSkeletalCorrespondence(
  const SlicedSurface& sliced, const Polyline3& centerline, const CorrespondenceOptions& options)
{
  const Index m = static_cast<Index>(centerline.size());
  if (m < 2)
  {
    throw Error("centerline has " + std::to_string(m) + " points; at least 2 are needed");
  }
  for (Index j = 0; j < m; ++j)
  {
    if (!centerline[j].allFinite())
    {
      throw Error("centerline point " + std::to_string(j) + " is not finite");
    }
  }
  const std::vector<Index>& path = sliced.CutPath;
  const Index n = static_cast<Index>(path.size());
  if (n < 2 || sliced.Mesh.Points.size() != sliced.OriginalVertexId.size())
  {
    throw Error("sliced surface has no cut path (run SliceSurface first)");
  }
  SkeletalCorrespondence out;
  const std::vector<double> cum = surface::CumulativeArcLength(centerline);
  out.SkeletonLength = cum.back();
  const double last = static_cast<double>(m - 1);

  // 1-2. Nearest path vertex of every skeleton point; mean index per picked vertex.
  Polyline3 pathPoints(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i)
  {
    pathPoints[i] = sliced.Mesh.Points[path[i]];
  }
  const PointGrid grid(pathPoints);
  std::vector<double> sum(static_cast<std::size_t>(n), 0.0);
  std::vector<double> count(static_cast<std::size_t>(n), 0.0);
  for (Index j = 0; j < m; ++j)
  {
    const Index i = grid.NearestStable(centerline[j]); // ties: smallest path index
    sum[i] += static_cast<double>(j);
    count[i] += 1.0;
  }
  // 3. Fixed ends, then the heaviest strictly increasing chain of picked interior vertices.
  std::vector<Index> items;
  std::vector<double> value, weight;
  const double endWeight = 2.0 * static_cast<double>(m) + 1.0; // more than all points together
  items.push_back(0);
  value.push_back(0.0);
  weight.push_back(endWeight);
  for (Index i = 1; i + 1 < n; ++i)
  {
    if (count[i] > 0.0)
    {
      ++out.PickedPathVertices;
      const double c = sum[i] / count[i];
      if (c > 0.0 && c < last)
      {
        items.push_back(i);
        value.push_back(c);
        weight.push_back(count[i]);
      }
      else
      {
        ++out.RejectedMatches;
      }
    }
  }
  items.push_back(n - 1);
  value.push_back(last);
  weight.push_back(endWeight);
  const std::vector<std::size_t> chain = HeaviestIncreasingChain(value, weight);
  out.RejectedMatches += static_cast<Index>(items.size() - chain.size());
  if (chain.size() < 2 || chain.front() != 0 || chain.back() != items.size() - 1)
  {
    throw Error("internal: skeletal correspondence lost a fixed end");
  }

  // 4. Linear interpolation along the path's arc length between anchors.
  std::vector<double> pathArc(static_cast<std::size_t>(n), 0.0);
  for (Index i = 1; i < n; ++i)
  {
    pathArc[i] = pathArc[i - 1] + (pathPoints[i] - pathPoints[i - 1]).norm();
  }
  std::vector<double> t(static_cast<std::size_t>(n), 0.0);
  for (std::size_t a = 0; a + 1 < chain.size(); ++a)
  {
    const Index i0 = items[chain[a]], i1 = items[chain[a + 1]];
    const double t0 = value[chain[a]], t1 = value[chain[a + 1]];
    const double s0 = pathArc[i0], s1 = pathArc[i1];
    for (Index i = i0; i <= i1; ++i)
    {
      // Path vertices are distinct, so s1 > s0; fall back to index spacing if not.
      const double alpha = s1 > s0 ? (pathArc[i] - s0) / (s1 - s0)
                                   : static_cast<double>(i - i0) / static_cast<double>(i1 - i0);
      t[i] = (1.0 - alpha) * t0 + alpha * t1;
    }
  }
  // 5. Jacobi smoothing with fixed ends (keeps a strictly increasing sequence increasing). k
  //    passes spread a value over a standard deviation of sqrt(k) path vertices.
  long long passes = std::max(0, options.SmoothingIterations);
  if (options.SmoothingSkeletonSegments > 0.0 && pathArc.back() > 0.0)
  {
    const double h = pathArc.back() / static_cast<double>(n - 1);
    const double L = options.SmoothingSkeletonSegments * cum.back() / static_cast<double>(m - 1);
    const double wanted = std::ceil(std::pow(L / h, 2));
    // Bounded work (a path of mm-long edges needs a few passes; 1e-3 mm edges would need 16e6).
    passes = std::max(passes, static_cast<long long>(std::min(wanted, 1.0e5)));
  }
  std::vector<double> next(t); // the ends never change, so one copy serves every pass
  for (long long it = 0; it < passes; ++it)
  {
    for (Index i = 1; i + 1 < n; ++i)
    {
      next[i] = 0.5 * (t[i - 1] + t[i + 1]);
    }
    t.swap(next);
  }
  t.front() = 0.0;
  t.back() = last;
  for (Index i = 1; i < n; ++i)
  {
    if (!(t[i] > t[i - 1]))
    {
      throw Error("internal: skeletal correspondence is not strictly increasing at path vertex " +
        std::to_string(i));
    }
  }
  out.PathParameter = t;
  out.PathArcLength.resize(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i)
  {
    out.PathArcLength[i] = surface::ArcLengthAt(cum, t[i]);
  }

  // Per disk vertex: path vertices on both sides, then hole vertices along the loop.
  const std::size_t nd = sliced.Mesh.Points.size();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out.VertexParameter.assign(nd, nan);
  out.VertexArcLength.assign(nd, nan);
  for (Index i = 0; i < n; ++i)
  {
    out.VertexParameter[path[i]] = t[i];
    if (i < static_cast<Index>(sliced.CutPathDuplicate.size()))
    {
      out.VertexParameter[sliced.CutPathDuplicate[i]] = t[i];
    }
  }
  const std::vector<Index>& loop = sliced.BoundaryLoop;
  const std::size_t nl = loop.size();
  for (std::size_t k = 0; k < nl; ++k)
  {
    if (!std::isnan(out.VertexParameter[loop[k]]))
    {
      continue;
    }
    std::size_t a = k, b = k, da = 0, db = 0;
    while (std::isnan(out.VertexParameter[loop[a]]) && da < nl)
    {
      a = (a + nl - 1) % nl;
      ++da;
    }
    while (std::isnan(out.VertexParameter[loop[b]]) && db < nl)
    {
      b = (b + 1) % nl;
      ++db;
    }
    const double ta = out.VertexParameter[loop[a]], tb = out.VertexParameter[loop[b]];
    const double alpha = static_cast<double>(da) / static_cast<double>(da + db);
    // Write into a side table so later hole vertices still see only path values.
    // ta + alpha (tb - ta): exact when ta == tb ((1 - alpha) ta + alpha tb can overshoot by an ulp).
    out.VertexArcLength[loop[k]] = ta + alpha * (tb - ta);
  }
  for (std::size_t k = 0; k < nl; ++k)
  {
    if (std::isnan(out.VertexParameter[loop[k]]))
    {
      out.VertexParameter[loop[k]] = out.VertexArcLength[loop[k]];
    }
  }
  for (std::size_t v = 0; v < nd; ++v)
  {
    out.VertexArcLength[v] =
      std::isnan(out.VertexParameter[v]) ? nan : surface::ArcLengthAt(cum, out.VertexParameter[v]);
  }
  return out;
}
SkeletalCorrespondence SkeletalCorrespondenceFromVertexValues(const SlicedSurface& sliced,
  std::vector<double> vertexParameter, std::vector<double> vertexArcLength,
  Index centerlinePoints)
{
  const std::size_t nd = sliced.Mesh.Points.size();
  if (vertexParameter.size() != nd || vertexArcLength.size() != nd)
  {
    throw Error("skeletal correspondence has " + std::to_string(vertexParameter.size()) +
      " values but the sliced disk has " + std::to_string(nd) + " vertices");
  }
  if (sliced.CutPath.empty() || sliced.BoundaryLoop.empty())
  {
    throw Error("skeletal correspondence: the sliced disk has no cut path");
  }
  const double last = static_cast<double>(centerlinePoints - 1);
  for (Index v : sliced.BoundaryLoop)
  {
    const double t = vertexParameter[static_cast<std::size_t>(v)];
    // Within the 1e-9 rounding PlaceBoundary accepts, not more.
    if (!std::isfinite(t) || !std::isfinite(vertexArcLength[static_cast<std::size_t>(v)]) ||
      t < -1e-9 || t > last + 1e-9)
    {
      throw Error("skeletal correspondence: boundary vertex " + std::to_string(v) +
        " has parameter " + std::to_string(t) + ", outside [0, " + std::to_string(last) +
        "] of the " + std::to_string(centerlinePoints) +
        "-point centerline (computed for another centerline?)");
    }
  }
  SkeletalCorrespondence out;
  out.PathParameter.reserve(sliced.CutPath.size());
  out.PathArcLength.reserve(sliced.CutPath.size());
  for (Index v : sliced.CutPath)
  {
    if (v < 0 || static_cast<std::size_t>(v) >= nd)
    {
      throw Error("skeletal correspondence: cut-path vertex " + std::to_string(v) +
        " is not a disk vertex");
    }
    out.PathParameter.push_back(vertexParameter[static_cast<std::size_t>(v)]);
    out.PathArcLength.push_back(vertexArcLength[static_cast<std::size_t>(v)]);
  }
  out.VertexParameter = std::move(vertexParameter);
  out.VertexArcLength = std::move(vertexArcLength);
  return out;
}
}
