// SPDX-License-Identifier: BSD-3-Clause
// Orthogonal projection of the 3D skeleton onto a view plane (paper section 3.1, eq. 1):
//   x' = u . p,  y' = v . p,
// with u, v the plane's right and up vectors. The view plane type and the supine view are the
// shared ones of Common/tubemapPatientOrientation.h (ViewPlane: Right, Up, Normal = Right x Up
// pointing towards the viewer; SupineViewPlane(): Right = +x, Up = +z, Normal = -y in patient
// LPS coordinates, i.e. the coronal view from the front with the patient's right on the
// viewer's left). Choosing the plane automatically is in tubemapAutoView.h.
#ifndef tubemapProjection_h
#define tubemapProjection_h

#include "tubemapPatientOrientation.h"
#include "tubemapSkeletonTypes.h"

namespace tubemap
{
// A view plane from right and up vectors (any length): Right is normalised, Up is made
// orthogonal to it (Gram-Schmidt) and normalised, Normal = Right x Up.
// Throws tubemap::Error when either vector is zero or non-finite, or when they are parallel
// (the component of up orthogonal to right is below 1e-9 of |up|).
ViewPlane MakeViewPlane(const Vec3& right, const Vec3& up);

// A view plane for a viewer looking along `viewDirection` (from the eye into the scene; the
// plane's Normal is -viewDirection). Up is the projection of `upHint` (default +z, the
// patient's head) onto the plane; when the hint is (nearly) parallel to the view direction
// (orthogonal part below 1e-6 of |hint|) the coordinate axis least aligned with the view
// direction is used as hint instead (documented fallback, so every non-zero direction works).
// Right = Up x Normal, so Right x Up = Normal.
// Throws tubemap::Error for a zero or non-finite view direction or a zero/non-finite hint.
ViewPlane ViewPlaneFromDirection(const Vec3& viewDirection, const Vec3& upHint = Vec3(0, 0, 1));

// Throws tubemap::Error unless the plane is finite and orthonormal to 1e-9 with
// Normal = Right x Up.
void ValidateViewPlane(const ViewPlane& plane);

// Projects points: (Right . p, Up . p).
Polyline2 ProjectPoints(const Polyline3& points, const ViewPlane& plane);

// Projects a skeleton: OriginalIndex and Radius are copied, ArcLength is the 2D arc length of
// the projection. Throws tubemap::Error for an invalid skeleton (ValidateSkeleton) or plane.
// A projected skeleton may have zero 2D length (a straight centerline seen end-on); that is
// allowed here and handled by Lengthen.
Skeleton2 Project(const Skeleton3& skeleton, const ViewPlane& plane);
}

#endif
