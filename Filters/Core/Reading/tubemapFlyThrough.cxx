// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapFlyThrough.h"

#include "tubemapError.h"
#include "tubemapReadingNumber.h"
#include "tubemapTriangleBVH.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

namespace tubemap
{
namespace reading
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

void CheckOptions(const FlyThroughOptions& o)
{
  if (!(o.StepMM > 0) || !std::isfinite(o.StepMM))
  {
    throw Error("fly-through step must be positive, got " + Number(o.StepMM));
  }
  if (!(o.FieldOfViewDegrees > 0 && o.FieldOfViewDegrees < 180))
  {
    throw Error("field of view must be in (0, 180) degrees, got " + Number(o.FieldOfViewDegrees));
  }
  if (!(o.MaxTurnDegreesPerMM > 0) || !std::isfinite(o.MaxTurnDegreesPerMM))
  {
    throw Error("maximum turn must be positive, got " + Number(o.MaxTurnDegreesPerMM));
  }
  if (!(o.LookAheadMM >= 0) || !std::isfinite(o.LookAheadMM))
  {
    throw Error("look-ahead must be >= 0, got " + Number(o.LookAheadMM));
  }
  if (!(o.UpHint.allFinite() && o.UpHint.norm() > 0))
  {
    throw Error("up hint must be a non-zero vector");
  }
}

// Rotates unit vector `from` towards unit vector `to` by at most `maxAngle` radians.
Vec3 TurnTowards(const Vec3& from, const Vec3& to, double maxAngle)
{
  const double c = std::clamp(from.dot(to), -1.0, 1.0);
  const double angle = std::acos(c);
  if (angle <= maxAngle)
  {
    return to;
  }
  Vec3 axis = from.cross(to);
  if (axis.norm() < 1e-12)
  {
    // Opposite: any perpendicular axis.
    axis = from.unitOrthogonal();
  }
  return Eigen::AngleAxisd(maxAngle, axis.normalized()) * from;
}

// The minimal rotation taking unit a to unit b, applied to v.
Vec3 Transport(const Vec3& v, const Vec3& a, const Vec3& b)
{
  const Vec3 axis = a.cross(b);
  const double s = axis.norm();
  if (s < 1e-15)
  {
    return v;
  }
  const double angle = std::atan2(s, a.dot(b));
  return Eigen::AngleAxisd(angle, axis / s) * v;
}

// Point at arc length s of the polyline with cumulative lengths `arc`.
Vec3 PointAt(const Polyline3& p, const std::vector<double>& arc, double s)
{
  if (s <= 0)
  {
    return p.front();
  }
  if (s >= arc.back())
  {
    return p.back();
  }
  const size_t k = static_cast<size_t>(std::upper_bound(arc.begin(), arc.end(), s) - arc.begin());
  const double len = arc[k] - arc[k - 1];
  const double w = len > 0 ? (s - arc[k - 1]) / len : 0.0;
  return (1 - w) * p[k - 1] + w * p[k];
}
}

CameraPath ComputeCameraPath(
  const Polyline3& centerline, const TriMesh* wall, const FlyThroughOptions& o)
{
  CheckOptions(o);
  if (centerline.size() < 2)
  {
    throw Error("centerline has " + std::to_string(centerline.size()) +
      " points, at least 2 are needed for a fly-through");
  }
  std::vector<double> arc(centerline.size(), 0.0);
  for (size_t i = 0; i < centerline.size(); ++i)
  {
    if (!centerline[i].allFinite())
    {
      throw Error("centerline point " + std::to_string(i) + " is not finite");
    }
    if (i > 0)
    {
      arc[i] = arc[i - 1] + (centerline[i] - centerline[i - 1]).norm();
    }
  }
  const double length = arc.back();
  if (!(length >= o.StepMM))
  {
    throw Error("centerline is " + Number(length) + " mm long, shorter than the step of " +
      Number(o.StepMM) + " mm");
  }
  // Even spacing of at most StepMM between the first and the last point.
  const Index n = static_cast<Index>(std::ceil(length / o.StepMM - 1e-9)) + 1;
  const double step = length / static_cast<double>(n - 1);
  const double maxTurn = o.MaxTurnDegreesPerMM * Pi / 180.0 * step;
  const double lookAhead = std::max(o.LookAheadMM, step);

  CameraPath path;
  path.Frames.resize(static_cast<size_t>(n));
  Vec3 previous = Vec3::Zero();
  for (Index i = 0; i < n; ++i)
  {
    CameraFrame& f = path.Frames[static_cast<size_t>(i)];
    const double s = step * static_cast<double>(i);
    f.ArcLength = s;
    f.Position = PointAt(centerline, arc, s);
    f.FieldOfViewDegrees = o.FieldOfViewDegrees;
    // Near the end the chord shortens; it is taken from at least one step back so the last
    // cameras keep looking along the path's final direction.
    const double s0 = std::min(s, length - lookAhead);
    Vec3 desired = PointAt(centerline, arc, s0 + lookAhead) - PointAt(centerline, arc, std::max(s0, 0.0));
    desired = desired.norm() > 1e-12 ? Vec3(desired.normalized()) : (i ? previous : Vec3::UnitX());
    f.Direction = i == 0 ? desired : TurnTowards(previous, desired, maxTurn);
    f.Direction.normalize();
    if (i == 0)
    {
      Vec3 up = o.UpHint.normalized();
      up -= up.dot(f.Direction) * f.Direction;
      if (up.norm() < 1e-6)
      {
        up = f.Direction.unitOrthogonal();
      }
      f.Up = up.normalized();
    }
    else
    {
      const CameraFrame& g = path.Frames[static_cast<size_t>(i - 1)];
      Vec3 up = Transport(g.Up, g.Direction, f.Direction);
      up -= up.dot(f.Direction) * f.Direction; // against drift
      f.Up = up.normalized();
      const double turn = std::acos(std::clamp(g.Direction.dot(f.Direction), -1.0, 1.0));
      path.MaxTurnDegreesPerMM = std::max(path.MaxTurnDegreesPerMM, turn * 180.0 / Pi / step);
    }
    previous = f.Direction;
  }
  if (wall && !wall->Triangles.empty())
  {
    const TriangleBVH bvh(wall->Points, wall->Triangles);
    for (CameraFrame& f : path.Frames)
    {
      f.Clearance = bvh.NearestDistance(f.Position);
    }
    size_t first = 0, last = path.Frames.size();
    while (first < last && path.Frames[first].Clearance < o.MinClearanceMM)
    {
      ++first;
    }
    while (last > first && path.Frames[last - 1].Clearance < o.MinClearanceMM)
    {
      --last;
    }
    if (first == last)
    {
      throw Error("every fly-through camera is within " + Number(o.MinClearanceMM) +
        " mm of the wall (is the centerline inside the surface?)");
    }
    path.TrimmedFrames = static_cast<Index>(first + (path.Frames.size() - last));
    path.Frames = std::vector<CameraFrame>(path.Frames.begin() + first, path.Frames.begin() + last);
    path.MinClearance = std::numeric_limits<double>::infinity();
    for (const CameraFrame& f : path.Frames)
    {
      path.MinClearance = std::min(path.MinClearance, f.Clearance);
      path.ClearanceViolations += f.Clearance < o.MinClearanceMM ? 1 : 0;
    }
  }
  return path;
}

FlyThrough ComputeFlyThrough(
  const Polyline3& centerline, const TriMesh* wall, const FlyThroughOptions& options)
{
  FlyThrough result;
  result.Antegrade = ComputeCameraPath(centerline, wall, options);
  Polyline3 reversed(centerline.rbegin(), centerline.rend());
  result.Retrograde = ComputeCameraPath(reversed, wall, options);
  result.Retrograde.Antegrade = false;
  // ArcLength is measured from the centerline's first point for both paths.
  double total = 0;
  for (size_t i = 1; i < centerline.size(); ++i)
  {
    total += (centerline[i] - centerline[i - 1]).norm();
  }
  for (CameraFrame& f : result.Retrograde.Frames)
  {
    f.ArcLength = total - f.ArcLength;
  }
  return result;
}
}
}
