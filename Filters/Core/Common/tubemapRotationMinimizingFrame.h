// SPDX-License-Identifier: BSD-3-Clause
// The rotation-minimizing normals of a polyline by double reflection (Wang, Juettler, Zheng and
// Liu, "Computation of rotation minimizing frames", ACM TOG 2008): exact for circular arcs,
// second order otherwise. The phantom sweeps its wall with them and the supine-prone
// registration measures the angle about the centerline in them, so both use this one copy.
#ifndef tubemapRotationMinimizingFrame_h
#define tubemapRotationMinimizingFrame_h

#include "tubemapTypes.h"

namespace tubemap
{
// points and tangents (unit, one per point) of equal size >= 1. The first normal is -y made
// perpendicular to the first tangent (x when the tangent is within 1e-3 of y: a body's
// posterior-to-anterior axis when the curve starts along the body axis), then carried along.
inline Polyline3 RotationMinimizingNormals(const Polyline3& points, const Polyline3& tangents)
{
  Polyline3 normals(points.size(), Vec3::Zero());
  if (points.empty())
  {
    return normals;
  }
  const Vec3& t0 = tangents[0];
  Vec3 n0 = -Vec3::UnitY() - (-Vec3::UnitY()).dot(t0) * t0;
  if (n0.norm() < 1e-3)
  {
    n0 = Vec3::UnitX() - Vec3::UnitX().dot(t0) * t0;
  }
  normals[0] = n0.normalized();
  for (std::size_t i = 0; i + 1 < points.size(); ++i)
  {
    // Reflect in the bisector plane of the chord, then in the one taking the reflected
    // tangent to the next.
    const Vec3 v1 = points[i + 1] - points[i];
    const double c1 = v1.squaredNorm();
    Vec3 r = normals[i];
    Vec3 t = tangents[i];
    if (c1 > 0.0)
    {
      r -= (2.0 / c1) * v1.dot(r) * v1;
      t -= (2.0 / c1) * v1.dot(t) * v1;
    }
    const Vec3 v2 = tangents[i + 1] - t;
    const double c2 = v2.squaredNorm();
    if (c2 > 1e-30)
    {
      r -= (2.0 / c2) * v2.dot(r) * v2;
    }
    const Vec3& tn = tangents[i + 1];
    r -= r.dot(tn) * tn;
    normals[i + 1] = r.normalized();
  }
  return normals;
}
}

#endif
