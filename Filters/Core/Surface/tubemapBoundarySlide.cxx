// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapBoundarySlide.h"

#include "tubemapError.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

namespace tubemap
{
namespace
{
// Arc length at fractional skeleton index t (linear within a segment).
double ArcAt(const std::vector<double>& arc, double t)
{
  const Index m = static_cast<Index>(arc.size());
  const Index k = std::clamp<Index>(static_cast<Index>(std::floor(t)), 0, m - 2);
  const double a = t - static_cast<double>(k);
  return (1.0 - a) * arc[k] + a * arc[k + 1];
}

// The fractional index at arc length s (clamped to the skeleton); the first of a run of
// zero-length segments.
double ParameterAt(const std::vector<double>& arc, double s)
{
  const Index m = static_cast<Index>(arc.size());
  if (s <= arc.front())
  {
    return 0.0;
  }
  if (s >= arc.back())
  {
    return static_cast<double>(m - 1);
  }
  const Index k = static_cast<Index>(std::upper_bound(arc.begin(), arc.end(), s) - arc.begin()) - 1;
  const double len = arc[k + 1] - arc[k];
  const double a = len > 0.0 ? std::clamp((s - arc[k]) / len, 0.0, 1.0) : 0.0;
  return static_cast<double>(k) + a;
}

// Linear interpolation of y over increasing x, clamped to the ends.
double Interpolate(const std::vector<double>& x, const std::vector<double>& y, double at)
{
  if (at <= x.front())
  {
    return y.front();
  }
  if (at >= x.back())
  {
    return y.back();
  }
  const std::size_t q =
    static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), at) - x.begin());
  const double d = x[q] - x[q - 1];
  const double a = d > 0.0 ? (at - x[q - 1]) / d : 1.0;
  return (1.0 - a) * y[q - 1] + a * y[q];
}

// One side's cut-path vertices sorted along the skeleton: loop ids, parameter, arc length, and
// both conformal coordinates oriented to increase along the skeleton (S2 made non-decreasing
// against round-off: D2's side is straight and in order).
struct Side
{
  std::vector<std::size_t> Ids;
  std::vector<double> T, A, S1, S2;
};

// Checks the common input and collects the two sides.
std::array<Side, 2> CollectSides(const BoundaryLoopInput& loop,
  const std::vector<double>& surfaceCoordinate, const std::vector<double>& targetCoordinate,
  const std::vector<double>& arc, const std::vector<double>& radius, const char* what)
{
  const std::size_t nl = loop.Parameter.size();
  const Index m = static_cast<Index>(arc.size());
  const std::string w(what);
  if (loop.Side.size() != nl || loop.OnPath.size() != nl || surfaceCoordinate.size() != nl ||
    targetCoordinate.size() != nl)
  {
    throw Error(w + ": the loop's parameters, sides, path flags and the two conformal "
                    "coordinates must have one value per loop vertex");
  }
  if (m < 2 || radius.size() != arc.size())
  {
    throw Error(w + ": needs at least 2 skeleton points with an arc length and a radius each "
                    "(got " + std::to_string(arc.size()) + " and " + std::to_string(radius.size()) + ")");
  }
  for (Index j = 0; j < m; ++j)
  {
    if (!std::isfinite(arc[j]) || (j > 0 && arc[j] < arc[j - 1]))
    {
      throw Error(w + ": skeleton arc length at point " + std::to_string(j) +
        " is not finite or decreases");
    }
    if (!std::isfinite(radius[j]) || !(radius[j] > 0.0))
    {
      throw Error(w + ": radius at skeleton point " + std::to_string(j) +
        " must be finite and > 0");
    }
  }
  const double tEnd = static_cast<double>(m - 1);
  std::array<Side, 2> sides;
  for (int side = 0; side < 2; ++side)
  {
    Side& u = sides[side];
    for (std::size_t i = 0; i < nl; ++i)
    {
      if (!loop.OnPath[i] || loop.Side[i] != side)
      {
        continue;
      }
      const double t = loop.Parameter[i];
      if (!(t >= 0.0 && t <= tEnd) || !std::isfinite(surfaceCoordinate[i]) ||
        !std::isfinite(targetCoordinate[i]))
      {
        throw Error(w + ": loop vertex " + std::to_string(i) + " has a parameter outside [0, " +
          std::to_string(m - 1) + "] or a non-finite conformal coordinate");
      }
      u.Ids.push_back(i);
    }
    if (u.Ids.size() < 2)
    {
      throw Error(w + ": side " + std::to_string(side) + " has " + std::to_string(u.Ids.size()) +
        " cut-path vertices; at least 2 are needed");
    }
    // Along the skeleton (stable: equal parameters keep loop order).
    std::stable_sort(u.Ids.begin(), u.Ids.end(),
      [&](std::size_t a, std::size_t b) { return loop.Parameter[a] < loop.Parameter[b]; });
    const double dir =
      targetCoordinate[u.Ids.back()] >= targetCoordinate[u.Ids.front()] ? 1.0 : -1.0;
    for (std::size_t q = 0; q < u.Ids.size(); ++q)
    {
      const std::size_t i = u.Ids[q];
      u.T.push_back(loop.Parameter[i]);
      u.A.push_back(ArcAt(arc, loop.Parameter[i]));
      u.S1.push_back(dir * surfaceCoordinate[i]);
      u.S2.push_back(q > 0 ? std::max(dir * targetCoordinate[i], u.S2.back()) : dir * targetCoordinate[i]);
    }
  }
  return sides;
}

double RadiusAt(const std::vector<double>& radius, double t)
{
  return ArcAt(radius, t); // the same linear interpolation
}
}

BoundarySlide SlideBoundaryParameters(const BoundaryLoopInput& loop,
  const std::vector<double>& surfaceCoordinate, const std::vector<double>& targetCoordinate,
  const std::vector<double>& arc, const std::vector<double>& radius,
  const BoundarySlideOptions& options)
{
  if (!(std::isfinite(options.MaxSlideRadii) && options.MaxSlideRadii >= 0.0))
  {
    throw Error("boundary slide: the bound must be finite and >= 0 local radii, got " +
      std::to_string(options.MaxSlideRadii));
  }
  if (!(options.Keep >= 0.0 && options.Keep < 1.0))
  {
    throw Error("boundary slide: Keep must be in [0, 1), got " + std::to_string(options.Keep));
  }
  const std::array<Side, 2> sides =
    CollectSides(loop, surfaceCoordinate, targetCoordinate, arc, radius, "boundary slide");
  // Per side and vertex: the wanted slide delta (mm; T2 through the side's (s2, t)) and its
  // bound B.
  std::array<std::vector<double>, 2> delta, bound;
  for (int side = 0; side < 2; ++side)
  {
    const Side& u = sides[side];
    for (std::size_t q = 0; q < u.Ids.size(); ++q)
    {
      delta[side].push_back(ArcAt(arc, Interpolate(u.S2, u.T, u.S1[q])) - u.A[q]);
      bound[side].push_back(options.MaxSlideRadii * RadiusAt(radius, u.T[q]));
    }
  }
  // The drift left, rest = delta - slide (see the header): common to both sides where they
  // share their parameters (SliceSurface's duplicates do), as small as the bound allows.
  const bool paired = sides[0].T == sides[1].T;
  std::array<std::vector<double>, 2> rest;
  for (int side = 0; side < 2; ++side)
  {
    const std::size_t n = sides[side].Ids.size();
    rest[side].resize(n);
    for (std::size_t q = 0; q < n; ++q)
    {
      const double d = delta[side][q], b = bound[side][q];
      if (paired)
      {
        const double e = delta[1 - side][q], c = bound[1 - side][q];
        const double lo = std::max(d - b, e - c), hi = std::min(d + b, e + c);
        rest[side][q] = lo <= hi ? std::clamp(0.0, lo, hi) : 0.5 * (d + e);
      }
      else
      {
        rest[side][q] = std::clamp(0.0, d - b, d + b);
      }
    }
  }
  BoundarySlide out;
  out.Parameter = loop.Parameter;
  Index moved = 0;
  double sumSlide = 0.0, sumBefore = 0.0, sumAfter = 0.0;
  for (int side = 0; side < 2; ++side)
  {
    const Side& u = sides[side];
    const std::size_t n = u.Ids.size();
    // The bound's order-safe interval [lo, hi] around each arc length (see the header).
    std::vector<double> lo(n), hi(n);
    for (std::size_t q = 0; q < n; ++q)
    {
      lo[q] = u.A[q] - bound[side][q];
      hi[q] = u.A[q] + bound[side][q];
    }
    for (std::size_t q = 1; q < n; ++q)
    {
      lo[q] = std::max(lo[q], lo[q - 1]);
    }
    for (std::size_t q = n - 1; q-- > 0;)
    {
      hi[q] = std::min(hi[q], hi[q + 1]);
    }
    double previous = -std::numeric_limits<double>::infinity();
    for (std::size_t q = 0; q < n; ++q)
    {
      const double a0 = u.A[q], wanted = a0 + delta[side][q];
      double next = a0;
      if (q > 0 && q + 1 < n && options.MaxSlideRadii > 0.0)
      {
        // Within the bound (where the sides disagree by more than it, the mean is left).
        const double slide =
          std::clamp(delta[side][q] - rest[side][q], -bound[side][q], bound[side][q]);
        out.BoundedVertices += std::abs(slide - delta[side][q]) > 1e-9 * (1.0 + std::abs(a0)) ? 1 : 0;
        const double ordered = std::max(previous, std::clamp(a0 + slide, lo[q], hi[q]));
        previous = ordered;
        next = a0 + (1.0 - options.Keep) * (ordered - a0);
        out.Parameter[u.Ids[q]] = ParameterAt(arc, next);
        next = ArcAt(arc, out.Parameter[u.Ids[q]]);
      }
      const double slide = std::abs(next - a0);
      out.MaxSlide = std::max(out.MaxSlide, slide);
      sumSlide += slide;
      sumBefore += std::abs(wanted - a0);
      sumAfter += std::abs(wanted - next);
      ++moved;
    }
  }
  out.MeanSlide = sumSlide / static_cast<double>(moved);
  out.MeanDriftBefore = sumBefore / static_cast<double>(moved);
  out.MeanDriftAfter = sumAfter / static_cast<double>(moved);
  return out;
}

std::vector<double> ConformalWidthFactor(const BoundaryLoopInput& loop,
  const std::vector<double>& surfaceCoordinate, const std::vector<double>& targetCoordinate,
  const std::vector<double>& arc, const std::vector<double>& radius,
  const ConformalWidthOptions& options)
{
  if (!(std::isfinite(options.WindowRadii) && options.WindowRadii > 0.0) ||
    !(std::isfinite(options.MaxFactor) && options.MaxFactor >= 1.0))
  {
    throw Error("conformal width: the window must be > 0 radii and the largest factor >= 1");
  }
  const std::array<Side, 2> sides =
    CollectSides(loop, surfaceCoordinate, targetCoordinate, arc, radius, "conformal width");
  const std::size_t m = arc.size();
  std::vector<double> logRate(m, 0.0);
  for (const Side& u : sides)
  {
    const double span1 = u.S1.back() - u.S1.front(), span2 = u.S2.back() - u.S2.front();
    if (!(span1 > 0.0 && span2 > 0.0))
    {
      throw Error("conformal width: a side's conformal coordinates do not increase along the "
                  "skeleton");
    }
    for (std::size_t j = 0; j < m; ++j)
    {
      const double half = options.WindowRadii * radius[j];
      const double lo = std::max(arc[j] - half, u.A.front()), hi = std::min(arc[j] + half, u.A.back());
      const double r1 = (Interpolate(u.A, u.S1, hi) - Interpolate(u.A, u.S1, lo)) / span1;
      const double r2 = (Interpolate(u.A, u.S2, hi) - Interpolate(u.A, u.S2, lo)) / span2;
      if (r1 > 0.0 && r2 > 0.0)
      {
        logRate[j] += 0.5 * std::log(r1 / r2);
      }
    }
  }
  // Measured alternatives (real colon 20k / 100k, k = pi, slide bound r): factors relative to
  // their median instead of the spans, 0.112 / 0.159 with the modulus ratio 0.88 on the 100k;
  // narrowing only (factors <= 1), 0.130 / 0.179, ratio 0.82 on the 100k.
  const double cap = std::log(options.MaxFactor);
  std::vector<double> factor(m);
  for (std::size_t j = 0; j < m; ++j)
  {
    factor[j] = std::exp(-std::clamp(logRate[j], -cap, cap));
  }
  return factor;
}
}
