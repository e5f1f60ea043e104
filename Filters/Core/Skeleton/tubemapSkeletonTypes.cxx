// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapSkeletonTypes.h"

#include "tubemapError.h"

#include <cmath>
#include <sstream>

namespace tubemap
{
namespace
{
template <class P>
void ValidatePoints(const P& points, const std::vector<double>& radius, const std::string& what)
{
  const std::size_t n = points.size();
  if (n < 3)
  {
    throw Error(what + " has " + std::to_string(n) + " point" + (n == 1 ? "" : "s") +
      "; at least 3 are needed");
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    if (!points[i].allFinite())
    {
      throw Error(what + " point " + std::to_string(i) + " has a non-finite coordinate");
    }
  }
  if (!radius.empty())
  {
    if (radius.size() != n)
    {
      throw Error(what + " has " + std::to_string(n) + " points but " +
        std::to_string(radius.size()) + " radius values");
    }
    for (std::size_t i = 0; i < n; ++i)
    {
      if (!std::isfinite(radius[i]) || radius[i] < 0.0)
      {
        std::ostringstream os;
        os << what << " radius at point " << i << " is " << radius[i]
           << "; radii must be finite and >= 0";
        throw Error(os.str());
      }
    }
  }
  double length = 0.0;
  for (std::size_t i = 0; i + 1 < n; ++i)
  {
    length += (points[i + 1] - points[i]).norm();
  }
  if (!(length > 0.0))
  {
    throw Error(what + " has zero length (all points coincide)");
  }
  if (!std::isfinite(length))
  {
    throw Error(what + " length overflows (coordinates too large)");
  }
}

template <class S>
void ValidateRecord(const S& s, const std::string& what)
{
  ValidatePoints(s.Points, s.Radius, what);
  const std::size_t n = s.Points.size();
  if (s.ArcLength.size() != n || s.OriginalIndex.size() != n)
  {
    throw Error(what + " has " + std::to_string(n) + " points but " +
      std::to_string(s.ArcLength.size()) + " arc lengths and " +
      std::to_string(s.OriginalIndex.size()) + " original indices");
  }
}

template <class P>
std::vector<double> Cumulative(const P& points)
{
  std::vector<double> s(points.size(), 0.0);
  for (std::size_t i = 1; i < points.size(); ++i)
  {
    s[i] = s[i - 1] + (points[i] - points[i - 1]).norm();
  }
  return s;
}

// A skeleton record of the points (validated; `what` names them in errors) with their radius,
// arc length and their own indices as OriginalIndex.
template <class S, class P>
S MakeRecord(const P& points, const std::vector<double>& radius, const char* what)
{
  ValidatePoints(points, radius, what);
  S s;
  s.Points = points;
  s.Radius = radius;
  s.ArcLength = Cumulative(points);
  s.OriginalIndex.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    s.OriginalIndex[i] = static_cast<double>(i);
  }
  return s;
}
}

void ValidateCenterline(
  const Polyline3& points, const std::vector<double>& radius, const std::string& what)
{
  ValidatePoints(points, radius, what);
}

void ValidateCenterline(
  const Polyline2& points, const std::vector<double>& radius, const std::string& what)
{
  ValidatePoints(points, radius, what);
}

void ValidateSkeleton(const Skeleton3& s, const std::string& what)
{
  ValidateRecord(s, what);
}

void ValidateSkeleton(const Skeleton2& s, const std::string& what)
{
  ValidateRecord(s, what);
}

Skeleton3 MakeSkeleton3(const Polyline3& points, const std::vector<double>& radius)
{
  return MakeRecord<Skeleton3>(points, radius, "centerline");
}

Skeleton2 MakeSkeleton2(const Polyline2& points, const std::vector<double>& radius)
{
  return MakeRecord<Skeleton2>(points, radius, "skeleton");
}

std::vector<double> CumulativeArcLength(const Polyline3& points)
{
  return Cumulative(points);
}

std::vector<double> CumulativeArcLength(const Polyline2& points)
{
  return Cumulative(points);
}

double PolylineLength(const Polyline3& points)
{
  const auto s = Cumulative(points);
  return s.empty() ? 0.0 : s.back();
}

double PolylineLength(const Polyline2& points)
{
  const auto s = Cumulative(points);
  return s.empty() ? 0.0 : s.back();
}

void UpdateArcLength(Skeleton2& s)
{
  s.ArcLength = Cumulative(s.Points);
}
}
