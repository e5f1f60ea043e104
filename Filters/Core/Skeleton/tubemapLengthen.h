// SPDX-License-Identifier: BSD-3-Clause
// Lengthening (paper section 3.2, eqs. 2-3): rebuild the projected skeleton from straight
// segments whose lengths are the 3D segment lengths, turning at every interior point by the
// projected skeleton's signed turning angle.
//
// The paper rotates all following points about each point in turn (quadratic). Applying the
// same rotations incrementally is equivalent and linear: segment k of the result keeps the
// DIRECTION of projected segment k and takes the LENGTH of 3D segment k:
//   p'_0 = q_0,   p'_{k+1} = p'_k + L3D_k * (q_{k+1} - q_k) / |q_{k+1} - q_k|.
// So every turning angle equals the projected one (with its sign relative to the plane normal:
// counter-clockwise as seen by the viewer is positive) and the total length equals the 3D
// length up to rounding (relative error ~1e-15).
//
// Degenerate projected segments: a segment with |q_{k+1} - q_k| <= DegenerateTolerance * L3D_k
// (the centerline runs along the view direction there) has no direction; it takes the previous
// segment's direction (the turning angle at its start is 0 and the next one is measured from
// the previous valid direction). Leading degenerate segments take the first valid direction;
// if every projected segment is degenerate the result is a straight line along +x.
#ifndef tubemapLengthen_h
#define tubemapLengthen_h

#include "tubemapSkeletonTypes.h"

namespace tubemap
{
struct LengthenReport
{
  Index DegenerateSegments = 0; // projected segments that reused a neighbour's direction
};

// skeleton3D: the resampled 3D skeleton; projected: its projection (same point count,
// Project()). Output: Points as above, ArcLength (= 3D arc length), OriginalIndex and Radius
// copied from `projected`.
// Throws tubemap::Error when the point counts differ, either input is invalid, a 3D segment
// has zero length ("centerline points 4 and 5 coincide"), or the tolerance is not in [0, 1).
Skeleton2 Lengthen(const Skeleton3& skeleton3D, const Skeleton2& projected,
  LengthenReport* report = nullptr, double degenerateTolerance = 1e-9);

// Signed turning angle (radians, in (-pi, pi]) at every point of a 2D polyline:
// atan2(cross(d_{k-1}, d_k), dot(d_{k-1}, d_k)) with d_k = p_{k+1} - p_k; 0 at the two end
// points and where either segment has zero length.
std::vector<double> TurningAngles(const Polyline2& points);
}

#endif
