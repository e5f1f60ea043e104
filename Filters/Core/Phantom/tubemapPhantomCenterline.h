// SPDX-License-Identifier: BSD-3-Clause
// The phantom's centerline: a smooth 3D curve from the anus to the cecum with a lumen radius R(s)
// and a rotation-minimizing frame, the skeleton every other part of the phantom is built around.
//
// Construction (deterministic for PhantomParameters::Seed):
//  1. 30 anatomical control points in patient LPS mm (rectum, sigmoid alpha loop, descending
//     colon, splenic flexure, transverse colon sagging deep in front of the sigmoid, hepatic
//     flexure, ascending colon, cecum), each moved by a seeded jitter (ControlPointJitter), each
//     with a seeded radius (RadiusJitter around the anatomical value, clamped to the part's
//     range: rectum 20-25, sigmoid 12-16 (17-21 at the rectosigmoid junction), descending 15-18,
//     flexures 17-25, transverse 20-24, ascending 24-28, cecum 29-34 mm).
//  2. A uniform cubic B-spline on them (C2, so the curvature is continuous; the control polygon
//     is extended by reflection so the curve starts at the first point and ends at the last),
//     scaled about the anus so that its length is the target length (drawn from the seed in
//     [1200, 1600] mm unless PhantomParameters::Length is set). A B-spline is affine invariant,
//     so the scale changes the length exactly; at 1400 mm the colon spans about
//     290 x 195 x 400 mm (x, y, z).
//  3. Sampled at an internal "sweep" spacing h = Length / (2 round(Length)) (about 0.5 mm), with the
//     spline's exact tangents and a rotation-minimizing frame (double reflection, Wang et al.
//     2008). Frame 0's normal points towards the patient's front (-y) as far as the tangent allows.
//  4. R(s) interpolates the control radii by arc length (knot k at the arc length of spline
//     segment k's start) with a C2 quintic smootherstep: no overshoot (R stays within [12, 35] mm)
//     and R'(s) = 0 at both ends, so the hemispherical caps join smoothly.
//  5. Verified; if a check fails the jitter is shrunk (1, 0.7, 0.45, 0.25, 0.1, 0) and the curve
//     rebuilt, deterministically. The unjittered layout passes for every length in [1200, 1600].
//     Checks: curvature radius >= max(1.2 R, R + WallThickness + 1 mm) everywhere (measured as
//     the turning angle between consecutive sweep tangents, with 3 % extra margin); for every two
//     1 mm points i, j more than 2 (R_i + R_j) apart along the curve (the hemispherical end caps
//     included as virtual points beyond the ends), |p_i - p_j| >= R_i + R_j + 2 WallThickness +
//     2 mm; and the sigmoid crosses itself at least once in the frontal (x-z) projection.
//     If no attempt passes, the constructor throws tubemap::Error.
//
// Public centerline: every second sweep sample, i.e. spacing Length / round(Length) (1 mm to
// within 0.05 %), point 0 at the anus, the last point at the cecum's centre of curvature.
#ifndef tubemapPhantomCenterline_h
#define tubemapPhantomCenterline_h

#include "tubemapPhantomParameters.h"
#include "tubemapTypes.h"

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace tubemap
{
// An orthonormal frame on the centerline: Tangent along increasing arc length,
// Normal x Binormal = Tangent. Lumen angle theta is measured from Normal towards Binormal.
struct PhantomFrame
{
  Vec3 Origin = Vec3::Zero();
  Vec3 Tangent = Vec3::UnitZ();
  Vec3 Normal = Vec3::UnitX();
  Vec3 Binormal = Vec3::UnitY();
};

// One anatomical part of the colon as an arc-length interval [Begin, End] in mm.
struct PhantomSegment
{
  std::string Name; // "rectum", "sigmoid", "descending", "splenic flexure", "transverse",
                    // "hepatic flexure", "ascending", "cecum"
  double Begin = 0.0;
  double End = 0.0;
};

class PhantomCenterline
{
public:
  // Builds and verifies the centerline; throws tubemap::Error on invalid parameters or when no
  // attempt satisfies the guarantees (see above).
  explicit PhantomCenterline(const PhantomParameters& parameters);
  // A centerline through given control points (one per anatomical layout point, as
  // ControlPoints()) with given radii, at the spline's own length (no jitter, no scaling): the
  // prone phantom's deformed centerline (tubemapPhantomDeformation.h). Throws tubemap::Error for
  // a wrong number of points or when a guarantee above fails (the message names it).
  PhantomCenterline(const Polyline3& controls, const std::vector<double>& radii,
    double wallThickness);

  // Total arc length of the spline, mm: the arc-length parameter s of every ground truth (folds,
  // polyps, surface vertices). The public 1 mm polyline's chords are shorter than the arcs they
  // span by h^3 kappa^2 / 24, about 0.01 mm over the whole colon (< 2e-5 relative).
  double Length() const { return this->TotalLength; }

  // Public centerline: about 1 mm spacing, round(Length) + 1 points, with R at each point and the
  // spline arc length s of each point (i * Length / round(Length)).
  const Polyline3& Points() const { return this->PublicPoints; }
  const std::vector<double>& Radius() const { return this->PublicRadius; }
  const std::vector<double>& ArcLength() const { return this->PublicArcLength; }

  // Internal sweep samples (about 0.5 mm): what the surface rings and the volume interpolate.
  Index SampleCount() const { return static_cast<Index>(this->SweepPoints.size()); }
  double SampleSpacing() const { return this->Spacing; }
  const Polyline3& SamplePoints() const { return this->SweepPoints; }
  const Polyline3& SampleTangents() const { return this->SweepTangents; }
  const Polyline3& SampleNormals() const { return this->SweepNormals; }

  // Lumen radius R(s) in mm (before folds and polyps), s clamped to [0, Length]; optionally its
  // derivative dR/ds.
  double RadiusAt(double s, double* derivative = nullptr) const;

  // The frame at arc length s (clamped to [0, Length]): position and frame are interpolated
  // linearly between the two neighbouring sweep samples and re-orthonormalized. The volume
  // sampler inverts exactly this interpolation, which is why mesh vertices lie on its isosurface.
  PhantomFrame FrameAt(double s) const;
  // The same for sweep interval `segment` (0 .. SampleCount()-2) at fraction t in [0, 1].
  PhantomFrame FrameAt(Index segment, double t) const;

  // Anatomical parts, in order from the anus.
  const std::vector<PhantomSegment>& Segments() const { return this->AnatomicalSegments; }
  // The arc-length interval of a named part; throws tubemap::Error for an unknown name.
  const PhantomSegment& Segment(const std::string& name) const;

  // The jittered, scaled control points and their radii (diagnostics, tests).
  const Polyline3& ControlPoints() const { return this->Controls; }
  const std::vector<double>& ControlRadii() const { return this->ControlRadius; }
  // Arc length of each control point's knot (the start of spline segment k; the last knot is
  // the end): where R(s) takes the control radii, and what the prone material map anchors.
  const std::vector<double>& KnotArcLengths() const { return this->KnotArcLength; }

  // Diagnostics of the accepted attempt: its number (0 = full jitter), the smallest ratio
  // curvature radius / max(1.2 R, R + WallThickness + 1) (>= 1.03), the smallest
  // separation slack |p_i - p_j| - (R_i + R_j + 2 WallThickness + 2) in mm (>= 0), and the number
  // of self-crossings of the sigmoid in the x-z projection (>= 1).
  int Attempt() const { return this->AcceptedAttempt; }
  double MinimumCurvatureRatio() const { return this->CurvatureRatio; }
  double MinimumSeparationSlack() const { return this->SeparationSlack; }
  int SigmoidCrossings() const { return this->Crossings; }

  // The guarantee constants (documented above).
  static constexpr double CurvatureFactor = 1.2;
  static constexpr double SeparationMargin = 2.0;

private:
  bool Build(const Polyline3& controls, const std::vector<double>& radii, double targetLength,
    double wallThickness, std::string& failure);

  double TotalLength = 0.0;
  double Spacing = 0.5;
  Polyline3 PublicPoints;
  std::vector<double> PublicRadius;
  std::vector<double> PublicArcLength;
  Polyline3 SweepPoints;
  Polyline3 SweepTangents;
  Polyline3 SweepNormals;
  Polyline3 Controls;
  std::vector<double> ControlRadius;
  std::vector<double> KnotArcLength;
  std::vector<PhantomSegment> AnatomicalSegments;
  int AcceptedAttempt = 0;
  double CurvatureRatio = 0.0;
  double SeparationSlack = 0.0;
  int Crossings = 0;
};
}

#endif
