// SPDX-License-Identifier: BSD-3-Clause
// Tube coordinates around a centerline polyline: arc length s, angle theta in a rotation-
// minimizing frame, distance d from the axis. The common parametrisation of a supine and a
// prone scan in the registration (tubemapSupineProneRegistration.h).
//
// Frame: tangents by central differences, the normal of the first point towards the patient's
// front (-y, LPS) as far as the tangent allows (the phantom's convention, so that both scans of
// one patient start with the same anatomical angle), carried by double reflection (Wang et al.
// 2008). Angles are measured from Normal towards Binormal = Tangent x Normal, in [0, 2 pi).
#ifndef tubemapTubeCoordinates_h
#define tubemapTubeCoordinates_h

#include "tubemapError.h"
#include "tubemapTypes.h"

#include <vector>

namespace tubemap
{
struct TubePoint
{
  double Arc = 0.0;      // mm along the centerline, clamped to [0, Length]
  double Angle = 0.0;    // radians in [0, 2 pi)
  double Distance = 0.0; // mm from the axis, in the normal plane
  double Beyond = 0.0;   // mm past an end along its tangent (> 0 beyond the first or last point)
};

class TubeCoordinates
{
public:
  // Throws tubemap::Error for fewer than 3 points, a non-finite point or a zero length.
  explicit TubeCoordinates(const Polyline3& centerline);

  double Length() const { return this->Arcs.back(); }
  const Polyline3& Points() const { return this->P; }
  const std::vector<double>& ArcLengths() const { return this->Arcs; }

  // The nearest point of the polyline (exhaustive over its points, then the two segments at
  // the nearest one) and the angle there.
  TubePoint Project(const Vec3& point) const;
  // Origin and frame at arc length s (clamped), interpolated between the polyline's points.
  void Frame(double arc, Vec3& origin, Vec3& tangent, Vec3& normal, Vec3& binormal) const;
  // The point at (s, theta, d).
  Vec3 Point(double arc, double angle, double distance) const;
  // Unsigned curvature at each polyline point, 1/mm (turning angle of the neighbouring
  // tangents over their distance).
  std::vector<double> Curvature() const;

private:
  Polyline3 P, T, N;
  std::vector<double> Arcs;
};
}

#endif
