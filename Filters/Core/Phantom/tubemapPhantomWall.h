// SPDX-License-Identifier: BSD-3-Clause
// The phantom's lumen wall in tube coordinates: the lumen radius r(s, theta) around the
// centerline, with haustral folds and sessile polyps, and the polyp records.
//
//   r(s, theta) = R(s) * (1 - fold(s, theta)) - polyp(s, theta)
//
// s is the arc length along the centerline (mm), theta the angle in the centerline's
// rotation-minimizing frame (from PhantomFrame::Normal towards PhantomFrame::Binormal), R(s)
// PhantomCenterline::RadiusAt. Both terms only ever make the lumen narrower, so the tube never
// exceeds R(s), the radius the centerline's non-self-intersection guarantee is computed for.
//
// Haustral fold k (centre s_k, depth fraction d_k, phase phi_k):
//   fold = d_k * (0.7 + 0.3 cos(3 (theta - phi_k))) * (1 + cos(pi (s - s_k) / w)) / 2, |s - s_k| < w
// i.e. a smooth ridge across the lumen, w = FoldHalfWidth, deepest midway between three
// teniae-like angles (phi_k + pi/3 + 2 pi j / 3), where its depth drops to 40 % of the maximum.
// Folds start half a spacing after the rectum (the rectum has none), are FoldSpacingMin..Max
// apart (seeded), and stop 40 mm + w before the end of the cecum, so they never overlap and
// never touch an end cap.
//
// Polyp p (diameter D, arc length s_p, angle theta_p; height H = D / 2, footprint radius a = D):
//   polyp = H (1 - rho^2 / a^2)^2 for rho < a, rho^2 = (s - s_p)^2 + (R(s_p) wrap(theta - theta_p))^2
// a smooth dome (C1 at its rim) whose apex curvature radius is D / 2 (that of a hemisphere of
// diameter D) and whose width at half height is 1.08 D; "diameter" therefore means the dome's
// apparent size, its full width at half height. The recorded Center is on the dome's axis
// halfway between its base (the wall without the polyp) and its apex:
//   Center = c(s_p) + (R(s_p) (1 - fold(s_p, theta_p)) - H / 2) u(theta_p),
// inside soft tissue with the polyp, inside the lumen's air without it (H / 2 from the wall).
#ifndef tubemapPhantomWall_h
#define tubemapPhantomWall_h

#include "tubemapPhantomCenterline.h"
#include "tubemapPhantomDeformation.h"
#include "tubemapPhantomParameters.h"
#include "tubemapTypes.h"

#include <vector>

namespace tubemap
{
struct HaustralFold
{
  double ArcLength = 0.0; // centre along the centerline, mm
  double Depth = 0.0;     // fraction of R(s) at the fold's deepest angle
  double Phase = 0.0;     // phi_k, radians
};

struct Polyp
{
  int Id = 0;             // 0, 1, ... in the order of PhantomParameters::PolypDiameters
  double Diameter = 0.0;  // mm (full width at half height of the dome)
  double Height = 0.0;    // mm, D / 2
  Vec3 Center = Vec3::Zero(); // mm, patient LPS (see above)
  Vec3 Apex = Vec3::Zero();   // the dome's tip, on the lumen surface
  Vec3 Base = Vec3::Zero();   // where the wall would be without the polyp
  double ArcLength = 0.0; // s_p, mm
  double Angle = 0.0;     // theta_p, radians in [0, 2 pi)
};

// The lumen radius and its partial derivatives, for the surface and the volume.
struct PhantomWallSample
{
  double Radius = 0.0;   // r(s, theta), mm
  double DrDs = 0.0;     // dr/ds
  double DrDtheta = 0.0; // dr/dtheta, mm per radian
  // The same without the polyps, R(s) (1 - fold): where the wall's outer side is (a polyp is a
  // solid dome on the wall, so the tissue extends from the lumen to WallThickness behind this).
  double BaseRadius = 0.0;
  double BaseDrDs = 0.0;
  double BaseDrDtheta = 0.0;
  int PolypId = -1; // the polyp whose dome covers (s, theta), or -1
};

class PhantomWall
{
public:
  // Places the folds and the polyps (seeded streams separate from the centerline's). Keeps a
  // pointer to centerline, which must outlive the wall (ColonPhantom owns both). Throws
  // tubemap::Error for invalid parameters and when the polyps cannot be placed (too many for the
  // colon's length).
  PhantomWall(const PhantomCenterline& centerline, const PhantomParameters& parameters);
  // The prone wall (tubemapPhantomDeformation.h): material's folds and polyps carried onto the
  // deformed centerline by map, r'(s', theta') = R'(s') (1 - fold(s, theta)) - polyp(s, theta)
  // with s = map.ToSupine(s'), theta = theta' - map.Twist(s). Keeps pointers to both, which must
  // outlive the wall. Folds() and Polyps() are given in the prone centerline's coordinates.
  PhantomWall(const PhantomCenterline& centerline, const PhantomWall& material,
    const PhantomMaterialMap& map);

  // r(s, theta) with derivatives; theta given as (cos theta, sin theta), which must be a unit
  // vector. s outside [0, Length] is clamped.
  PhantomWallSample Evaluate(double s, double cosTheta, double sinTheta) const;
  double Radius(double s, double theta) const;
  // The wall without the polyps: R(s) (1 - fold(s, theta)).
  double RadiusWithoutPolyps(double s, double theta) const;

  const std::vector<HaustralFold>& Folds() const { return this->FoldList; }
  const std::vector<Polyp>& Polyps() const { return this->PolypList; }

private:
  // Sets p's Base, Apex and Center on the wall at its (ArcLength, Angle).
  void PlacePolyp(Polyp& p, const PhantomCenterline& centerline) const;
  double FoldTerm(double s, double c, double sn, double* dfds, double* dfdtheta) const;
  // The polyp dome's height h(s, theta) (0 outside every dome) and its partial derivatives;
  // id receives the polyp or -1.
  double PolypTerm(double s, double c, double sn, double* dhds, double* dhdtheta, int* id) const;
  PhantomWallSample EvaluateDeformed(double s, double c, double sn) const;

  const PhantomWall* Material = nullptr; // the supine wall, for a prone one
  const PhantomMaterialMap* Map = nullptr;

  const PhantomCenterline* Centerline = nullptr;
  double HalfWidth = 6.0;
  std::vector<HaustralFold> FoldList;
  std::vector<double> FoldCos3;
  std::vector<double> FoldSin3;
  std::vector<Polyp> PolypList;
  std::vector<double> PolypWallRadius; // R(s_p): converts angle to wall distance
  // Bucket table over s (1 mm): the only fold (or -1) and the only polyp (or -1) whose support
  // may contain a point of the bucket.
  std::vector<int> FoldBucket;
  std::vector<int> PolypBucket;
};
}

#endif
