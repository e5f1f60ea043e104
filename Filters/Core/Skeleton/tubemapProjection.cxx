// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapProjection.h"

#include "tubemapError.h"

#include <Eigen/Geometry>

#include <cmath>

namespace tubemap
{
ViewPlane MakeViewPlane(const Vec3& right, const Vec3& up)
{
  if (!right.allFinite() || !up.allFinite())
  {
    throw Error("view plane: right or up vector has a non-finite component");
  }
  const double rn = right.norm();
  const double un = up.norm();
  if (!(rn > 0.0))
  {
    throw Error("view plane: right vector is zero");
  }
  if (!(un > 0.0))
  {
    throw Error("view plane: up vector is zero");
  }
  ViewPlane p;
  p.Right = right / rn;
  const Vec3 ortho = up - up.dot(p.Right) * p.Right;
  if (!(ortho.norm() > 1e-9 * un))
  {
    throw Error("view plane: right and up vectors are parallel");
  }
  p.Up = ortho.normalized();
  p.Normal = p.Right.cross(p.Up);
  return p;
}

ViewPlane ViewPlaneFromDirection(const Vec3& viewDirection, const Vec3& upHint)
{
  if (!viewDirection.allFinite())
  {
    throw Error("view direction has a non-finite component");
  }
  const double dn = viewDirection.norm();
  if (!(dn > 0.0) || !std::isfinite(dn))
  {
    throw Error("view direction is zero");
  }
  if (!upHint.allFinite() || !(upHint.norm() > 0.0))
  {
    throw Error("view up hint is zero or non-finite");
  }
  const Vec3 d = viewDirection / dn;
  Vec3 hint = upHint;
  Vec3 up = hint - hint.dot(d) * d;
  if (!(up.norm() > 1e-6 * hint.norm()))
  {
    // The hint is along the view direction: use the axis least aligned with it.
    Eigen::Index axis = 0;
    d.cwiseAbs().minCoeff(&axis);
    hint = Vec3::Unit(axis);
    up = hint - hint.dot(d) * d;
  }
  ViewPlane p;
  p.Normal = -d;
  p.Up = up.normalized();
  p.Right = p.Up.cross(p.Normal);
  return p;
}

void ValidateViewPlane(const ViewPlane& plane)
{
  if (!plane.Right.allFinite() || !plane.Up.allFinite() || !plane.Normal.allFinite())
  {
    throw Error("view plane has a non-finite vector");
  }
  const double tol = 1e-9;
  if (std::abs(plane.Right.norm() - 1.0) > tol || std::abs(plane.Up.norm() - 1.0) > tol ||
    std::abs(plane.Right.dot(plane.Up)) > tol ||
    (plane.Right.cross(plane.Up) - plane.Normal).norm() > tol)
  {
    throw Error("view plane is not orthonormal with Normal = Right x Up");
  }
}

Polyline2 ProjectPoints(const Polyline3& points, const ViewPlane& plane)
{
  ValidateViewPlane(plane);
  Polyline2 out(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    out[i] = Vec2(plane.Right.dot(points[i]), plane.Up.dot(points[i]));
  }
  return out;
}

Skeleton2 Project(const Skeleton3& skeleton, const ViewPlane& plane)
{
  ValidateSkeleton(skeleton, "centerline");
  Skeleton2 out;
  out.Points = ProjectPoints(skeleton.Points, plane);
  out.Radius = skeleton.Radius;
  out.OriginalIndex = skeleton.OriginalIndex;
  out.ArcLength = CumulativeArcLength(out.Points);
  return out;
}
}
