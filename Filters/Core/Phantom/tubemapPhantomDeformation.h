// SPDX-License-Identifier: BSD-3-Clause
// The prone scan of the phantom colon (issue 22): the supine phantom deformed as the colon moves
// when the patient turns over, with the exact correspondence of every wall point.
//
// The deformation acts on the phantom's parametric description, so the prone colon is again a
// phantom (a centerline with radius, the same folds and polyps in tube coordinates) and every
// guarantee and check of the phantom holds for it:
//  - Centerline: the control points of the transverse colon (layout points 16-24) and of the
//    sigmoid loop (3-9) move by a seeded vector of 25-50 mm, mostly anterior (-y: gravity points
//    to the table in the prone position), tapered by sin() towards the flexures and the rectum,
//    which stay put (they are fixed to the retroperitoneum). The B-spline on the moved points is
//    taken at its own length: every point of the centerline moves by at most the largest control
//    displacement (a B-spline point is a convex combination of control points), <= 50 mm; a
//    material cross-section's centre also slides along the path (below), measured <= 48.1 mm
//    over seeds 1-50 (not guaranteed by construction; TestPhantomProne checks seeds 1-3).
//  - Radius: each control radius is multiplied by a seeded factor (a global distension change in
//    [0.9, 1.1] times a local one in [0.92, 1.08], clamped to [0.8, 1.2]; radii clamped to
//    [12, 35] mm as the phantom's). At a material point the ratio R'(s')/R(s) differs from the
//    factor where R varies along the path: measured 0.835-1.183 over seeds 1-50.
//  - Material along the path: the start of each anatomical part (PhantomCenterline::Segments:
//    rectum, sigmoid, ..., cecum) and the end stay anchored (the flexures and the rectum are
//    fixed); inside part k the prone-to-supine map is s = K_k + dK_k (w' + b_k sin(2 pi w') /
//    (2 pi)), w' the fraction of the prone part, b_k seeded and clamped so that the stretch
//    ds'/ds stays in [MinimumStretch, MaximumStretch] = [0.86, 1.14] (the 15 % with a
//    margin): a mobile part's change of length is spread along it, as its wall is not tied to
//    the spline's control points.
//  - Twist: the wall turns about the centerline by tau(s) (material arc length s): 0 along the
//    rectum, a seeded 15-35 degrees ramped in along the sigmoid, another ramped in along the
//    transverse colon, clamped to +-MaximumTwist (60 degrees), interpolated between knots with
//    the C2 smootherstep of R(s). The prone angle is theta' = theta + tau(s), both measured in
//    their own centerline's rotation-minimizing frame.
//  - Wall: r'(s', theta') = R'(s') (1 - fold(s, theta)) - polyp(s, theta): the folds and polyps
//    are carried in material coordinates; a polyp keeps its height H (solid tissue) and its
//    footprint follows the wall's stretch.
// If a deformed centerline fails a phantom guarantee (curvature, separation, sigmoid crossing) or
// a part's length changes by more than the stretch bound, the radius change (1, 0.5, 0) and then
// the displacement (1, 0.75, 0.5, 0.25, 0) are shrunk, deterministically; at 0 the prone
// centerline is the supine one (always valid), twist and slide remain.
//
// Correspondence: the supine material point at tube coordinates (s, theta) lying `offset` mm
// outside the lumen surface along the radial direction is, prone, at
//   c'(s') + (r'(s', theta') + offset) u'(theta'),   s' = phi(s), theta' = theta + tau(s),
// which maps the lumen surface to the lumen surface and a polyp's centre (offset H / 2 below the
// apex) to the prone polyp's centre exactly (ColonPhantom::CorrespondingPoint).
#ifndef tubemapPhantomDeformation_h
#define tubemapPhantomDeformation_h

#include "tubemapPhantomCenterline.h"
#include "tubemapTypes.h"

#include <cstdint>
#include <vector>

namespace tubemap
{
// The seeded ingredients of one prone deformation, per layout control point / spline segment.
struct PhantomDeformation
{
  Polyline3 Displacement;           // mm, per control point (full amplitude)
  std::vector<double> RadiusFactor; // per control point (full amplitude)
  std::vector<double> Twist;        // radians, per control point (knot)
  std::vector<double> Slide;        // b_k per anatomical part (the first Segments().size()
                                    // entries), before the stretch clamp

  static constexpr double MaximumDisplacement = 50.0;    // mm
  static constexpr double MinimumStretch = 0.86;         // ds'/ds
  static constexpr double MaximumStretch = 1.14;
  static constexpr double MinimumRadiusFactor = 0.8;
  static constexpr double MaximumRadiusFactor = 1.2;
  static constexpr double MaximumTwist = 60.0 * 3.14159265358979323846 / 180.0; // radians
};

// The deformation of the prone scan of the phantom with this seed (own PRNG streams, so the
// supine phantom is unchanged). controlCount: the layout's number of control points.
PhantomDeformation DrawProneDeformation(std::uint64_t seed, std::size_t controlCount);

// The deformed centerline: the supine one's control points and radii with `scale` x the
// displacement and `radiusScale` x the radius change, for the first (scale, radiusScale) of
// (1, 0.75, 0.5, 0.25, 0) x (1, 0.5, 0) that passes the phantom's guarantees and the stretch
// bound. acceptedScale (and acceptedRadiusScale when given) receive them.
PhantomCenterline BuildProneCenterline(const PhantomCenterline& supine,
  const PhantomDeformation& deformation, double wallThickness, double& acceptedScale,
  double* acceptedRadiusScale = nullptr);

// The material map between the supine and the prone centerline's arc lengths and the twist.
// Default-constructed: the identity (the supine phantom itself).
class PhantomMaterialMap
{
public:
  PhantomMaterialMap() = default;
  PhantomMaterialMap(const PhantomCenterline& supine, const PhantomCenterline& prone,
    const PhantomDeformation& deformation);

  bool IsIdentity() const { return this->SupineKnots.empty(); }
  // Prone arc length s' -> supine (material) arc length s; optionally ds/ds'. Clamped to the ends.
  double ToSupine(double proneArc, double* derivative = nullptr) const;
  // Supine arc length s -> prone s' (the inverse of ToSupine to 1e-12 mm). Clamped to the ends.
  double ToProne(double supineArc) const;
  // tau(s), radians, at supine arc length s; optionally dtau/ds.
  double Twist(double supineArc, double* derivative = nullptr) const;
  // Extremes of ds'/ds over the colon (analytic, per segment).
  double MinimumStretch() const;
  double MaximumStretch() const;
  double SupineLength() const { return this->SupineKnots.empty() ? 0.0 : this->SupineKnots.back(); }
  double ProneLength() const { return this->ProneKnots.empty() ? 0.0 : this->ProneKnots.back(); }

private:
  std::vector<double> SupineKnots; // anchors K_k: the anatomical parts' starts and the end
  std::vector<double> ProneKnots;  // K'_k
  std::vector<double> Slide;       // b_k per part, clamped
  std::vector<double> TwistKnots;  // the supine centerline's knots (KnotArcLengths)
  std::vector<double> TwistAtKnot; // tau_k
};
}

#endif
