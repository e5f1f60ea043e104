// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapMapCameras.h"

#include "tubemapError.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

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

double CameraEndSetback(
  const Polyline3& centerline, const std::vector<double>& radius, bool atStart, double window)
{
  if (radius.size() != centerline.size() || centerline.empty())
  {
    return 0.0;
  }
  const size_t n = centerline.size();
  double walked = 0.0, best = 0.0;
  for (size_t k = 0; k < n && walked <= window; ++k)
  {
    const size_t i = atStart ? k : n - 1 - k;
    if (k > 0)
    {
      const size_t prev = atStart ? i - 1 : i + 1;
      walked += (centerline[i] - centerline[prev]).norm();
    }
    if (std::isfinite(radius[i]) && walked <= window)
    {
      best = std::max(best, radius[i]);
    }
  }
  return best;
}

namespace
{
// Non-decreasing least-squares fit of y over sorted x (pool adjacent violators); returns the
// breakpoints (one per pooled block: mean x, mean y) of the piecewise-linear interpolant.
std::vector<std::pair<double, double>> MonotoneFit(const std::vector<std::pair<double, double>>& xy)
{
  struct Block
  {
    double SumX, SumY, Count, LastX;
  };
  std::vector<Block> blocks;
  blocks.reserve(xy.size());
  for (const auto& p : xy)
  {
    // Points at the same x (the two sides of the cut at one path vertex) are pooled first:
    // their disagreement is no violation of monotonicity.
    if (!blocks.empty() && blocks.back().LastX == p.first)
    {
      blocks.back().SumX += p.first;
      blocks.back().SumY += p.second;
      blocks.back().Count += 1.0;
    }
    else
    {
      blocks.push_back({ p.first, p.second, 1.0, p.first });
    }
    // Merge while the previous block's mean is above this one's (or at the same x: one value
    // per x keeps the interpolant a function).
    while (blocks.size() > 1)
    {
      const Block& b = blocks.back();
      const Block& a = blocks[blocks.size() - 2];
      const bool violates = a.SumY / a.Count > b.SumY / b.Count;
      const bool sameX = a.SumX / a.Count >= b.SumX / b.Count;
      if (!violates && !sameX)
      {
        break;
      }
      const Block merged{ a.SumX + b.SumX, a.SumY + b.SumY, a.Count + b.Count, b.LastX };
      blocks.pop_back();
      blocks.back() = merged;
    }
  }
  std::vector<std::pair<double, double>> out;
  out.reserve(blocks.size());
  for (const Block& b : blocks)
  {
    out.emplace_back(b.SumX / b.Count, b.SumY / b.Count);
  }
  return out;
}

double Interpolate(const std::vector<std::pair<double, double>>& f, double x)
{
  if (x <= f.front().first)
  {
    return f.front().second;
  }
  if (x >= f.back().first)
  {
    return f.back().second;
  }
  const auto it = std::upper_bound(f.begin(), f.end(), x,
    [](double v, const std::pair<double, double>& p) { return v < p.first; });
  const auto& b = *it;
  const auto& a = *(it - 1);
  const double t = (x - a.first) / (b.first - a.first);
  return a.second + t * (b.second - a.second);
}
}

MapCameras AssignMapCameras(const Polyline2& rectangle, const std::vector<Index>& boundary,
  const std::vector<double>& boundaryParameter, const Polyline3& centerline,
  const MapCameraOptions& options)
{
  const size_t n = rectangle.size();
  if (n == 0 || boundary.size() < 2 || centerline.size() < 2 || boundaryParameter.size() != n)
  {
    throw Error("camera assignment needs rectangle positions, boundary vertices, one parameter "
                "per vertex and a centerline of at least 2 points");
  }
  if (!(options.StartSetback >= 0.0) || !(options.EndSetback >= 0.0))
  {
    throw Error("camera assignment: the end setbacks must be >= 0 mm");
  }
  if (!(options.SmoothingLength >= 0.0) || !std::isfinite(options.SmoothingLength))
  {
    throw Error("camera assignment: the smoothing length must be a finite value >= 0 mm");
  }
  for (size_t v = 0; v < n; ++v)
  {
    if (!rectangle[v].allFinite())
    {
      throw Error("camera assignment: rectangle position of vertex " + std::to_string(v) +
        " is not finite");
    }
  }
  std::vector<double> cumulative(centerline.size(), 0.0);
  for (size_t i = 1; i < centerline.size(); ++i)
  {
    cumulative[i] = cumulative[i - 1] + (centerline[i] - centerline[i - 1]).norm();
  }
  const double length = cumulative.back();

  std::vector<std::pair<double, double>> xs;
  xs.reserve(boundary.size());
  for (Index b : boundary)
  {
    if (b < 0 || static_cast<size_t>(b) >= n)
    {
      throw Error("camera assignment: a boundary vertex id is out of range");
    }
    const double s = boundaryParameter[static_cast<size_t>(b)];
    if (!std::isfinite(s))
    {
      throw Error("camera assignment: a boundary vertex has no skeleton parameter");
    }
    xs.emplace_back(rectangle[static_cast<size_t>(b)].x(), s);
  }
  std::sort(xs.begin(), xs.end());
  if (!(xs.back().first > xs.front().first))
  {
    throw Error("camera assignment: the boundary vertices share one rectangle x (degenerate "
                "rectangle map)");
  }
  // The rectangle's x may run against the skeleton (a mirrored map): fit F decreasing then.
  const bool decreasing = xs.front().second > xs.back().second;
  if (decreasing)
  {
    for (auto& p : xs)
    {
      p.second = -p.second;
    }
  }
  std::vector<std::pair<double, double>> f = MonotoneFit(xs);
  if (decreasing)
  {
    for (auto& p : f)
    {
      p.second = -p.second;
    }
  }

  // Smooth F with a Gaussian of SmoothingLength mm of centerline (in x: times the mean x per
  // mm): the correspondence can advance many mm of skeleton over one boundary edge (13.9 mm over
  // a 2.1 mm edge on the real colon), and the cameras would step with it. A positive kernel
  // keeps F monotone and never steepens it.
  const double x0 = xs.front().first, x1 = xs.back().first;
  const double sigma = options.SmoothingLength * (x1 - x0) / std::max(length, 1e-12);
  std::vector<std::pair<double, double>> g;
  if (sigma > 0.0 && f.size() > 1)
  {
    const double h = std::max(sigma / 4.0, (x1 - x0) / 1e6);
    const Index m = static_cast<Index>(std::ceil((x1 - x0) / h)) + 1;
    std::vector<double> raw(static_cast<size_t>(m));
    for (Index i = 0; i < m; ++i)
    {
      raw[static_cast<size_t>(i)] = Interpolate(f, x0 + static_cast<double>(i) * h);
    }
    const int half = static_cast<int>(std::ceil(3.0 * sigma / h));
    std::vector<double> kernel(static_cast<size_t>(2 * half + 1));
    double total = 0.0;
    for (int k = -half; k <= half; ++k)
    {
      const double t = k * h / sigma;
      total += kernel[static_cast<size_t>(k + half)] = std::exp(-0.5 * t * t);
    }
    g.resize(static_cast<size_t>(m));
    for (Index i = 0; i < m; ++i)
    {
      double acc = 0.0;
      for (int k = -half; k <= half; ++k)
      {
        // Constant extension past the ends (F is clamped there anyway).
        const Index j = std::clamp<Index>(i + k, 0, m - 1);
        acc += kernel[static_cast<size_t>(k + half)] * raw[static_cast<size_t>(j)];
      }
      g[static_cast<size_t>(i)] = { x0 + static_cast<double>(i) * h, acc / total };
    }
  }
  else
  {
    g = f;
  }

  MapCameras out;
  out.StartSetback = std::min(options.StartSetback, 0.25 * length);
  out.EndSetback = std::min(options.EndSetback, 0.25 * length);
  const double lo = out.StartSetback, hi = length - out.EndSetback;
  out.Camera.resize(n);
  out.SkeletonParameter.resize(n);
  for (size_t v = 0; v < n; ++v)
  {
    const double s = Interpolate(g, rectangle[v].x());
    out.SkeletonParameter[v] = s;
    out.Camera[v] = PointAtArcLength(centerline, cumulative, std::clamp(s, lo, hi));
  }
  return out;
}

MapCameraStep ComputeMapCameraStep(const Polyline2& rectangle, double width, double height,
  const std::vector<Index>& loop, const std::vector<double>& loopParameter,
  const Polyline3& centerline, const std::vector<double>& radius)
{
  if (radius.size() != centerline.size() || centerline.size() < 2)
  {
    throw Error("cameras: the centerline has " + std::to_string(centerline.size()) +
      " points but the radius " + std::to_string(radius.size()) +
      " values (one per point, at least 2 points)");
  }
  if (!(width > 0.0) || !(height > 0.0) || !std::isfinite(width) || !std::isfinite(height))
  {
    throw Error("cameras: the rectangle's width and height must be positive and finite (" +
      std::to_string(width) + " x " + std::to_string(height) + ")");
  }
  // The camera parameter follows phi1's x (continuous over the map); the cameras stay about a
  // radius inside the centerline's ends so that the caps are not seen grazing.
  MapCameraOptions options;
  options.StartSetback = CameraEndSetback(centerline, radius, true);
  options.EndSetback = CameraEndSetback(centerline, radius, false);
  MapCameraStep out;
  out.Cameras = AssignMapCameras(rectangle, loop, loopParameter, centerline, options);
  std::vector<double> cum(centerline.size(), 0.0);
  for (size_t i = 1; i < centerline.size(); ++i)
  {
    cum[i] = cum[i - 1] + (centerline[i] - centerline[i - 1]).norm();
  }
  out.Straight.resize(rectangle.size());
  for (size_t v = 0; v < rectangle.size(); ++v)
  {
    const double s = rectangle[v].x() / width * cum.back();
    const auto it = std::upper_bound(cum.begin(), cum.end(), s);
    const size_t i = std::min(
      radius.size() - 1, static_cast<size_t>(std::max<long>(0, it - cum.begin() - 1)));
    out.Straight[v] = Vec2(s, (rectangle[v].y() / height - 0.5) * 2.0 * radius[i]);
  }
  return out;
}
}
