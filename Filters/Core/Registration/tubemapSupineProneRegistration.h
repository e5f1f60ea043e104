// SPDX-License-Identifier: BSD-3-Clause
// Supine-prone registration of one colon (issue 22), first version: both scans in tube
// coordinates around their centerlines (tubemapTubeCoordinates.h), matched along the path by
// their wall profiles, then around it, then point by point.
//
//  1. Wall profiles (tubemapWallProfile.h): r(s, theta) of each scan on 1 mm x 10 degree bins.
//     A prone centerline given the other way round (its smoothed radius profile correlates
//     better with the supine one reversed) is reversed first (Quality().ProneReversed).
//  2. Along the path: dynamic time warping of three profiles per 1 mm bin, each z-scored per scan
//     so a global distension change does not count: the fold signal (ring mean radius over its
//     15 mm Gaussian mean, minus 1: the haustral folds as dips, fixed to the wall, the densest
//     landmarks), the log of the smoothed radius (wide cecum, narrow sigmoid; weight 0.5) and
//     the smoothed curvature (flexures; weight 0.25, low because the mobile parts bend
//     differently when they move). Steps (1,1), (2,3), (3,2) (local stretch between 2/3 and 3/2),
//     within a band of 12 % of the length around the diagonal; ends matched to ends. The path
//     gives s' = S(s), smoothed (3 mm) and made non-decreasing.
//  3. Around the path: windows of 13 mm every 4 mm of the supine arc; in each, the circular
//     cross-correlation of the two walls' angular variation (the ring mean removed) over 72
//     candidate offsets (5 degrees), the prone wall sampled at S(s). Folds are three-lobed and
//     give three equal peaks, so the offsets are chosen jointly by a Viterbi path that pays
//     0.05 per window per (offset step)^2 and starts from 0 (both frames start anterior at the
//     anus, tubemapTubeCoordinates.h): continuity picks the right lobe. The chosen offsets are
//     refined by a parabola and smoothed (8 mm, weighted by each window's angular variation).
//  4. A supine point (s, theta, d) -> (S(s), theta + delta(s)) at the same depth relative to
//     the wall: c'(s') + (r'(s', theta') + d - r(s, theta)) u'(theta').
// Confidence (Quality): low when the length ratio is outside [0.8, 1.25], when the mean fold +
// radius cost along the warping path exceeds MaximumPathCost (0.2; the profiles are z-scored, so
// unrelated profiles cost about 1.5 unwarped; the curvature term is left out of the rule
// because the mobile parts bend differently when they move and an extracted centerline's
// curvature is noisy at its ends), when the fold signals correlate below 0.5 after the match,
// or when the angular correlation (windows weighted by their squared weight) is below 0.3 (a
// wall without folds or features). Measured (TestRegistration, test_register_prone.py, one
// phantom pair through CT-extracted maps): one colon supine/prone costs 0.04-0.06 (0.13
// through map folders, whose skeleton is the map's smoothed one; 0.05 from surfaces extracted
// from the CTs), two colons of different seeds 0.33-0.36; their fold correlations stay at
// 0.8-0.85 and their angular correlations at 0.64-0.70 (same colon 0.53 from the CTs, 0.98
// from the phantom surfaces), so the cost, not the correlations, separates them.
#ifndef tubemapSupineProneRegistration_h
#define tubemapSupineProneRegistration_h

#include "tubemapTubeCoordinates.h"
#include "tubemapTypes.h"
#include "tubemapWallProfile.h"

#include <chrono>
#include <string>
#include <vector>

namespace tubemap
{
struct RegistrationQuality
{
  double LengthRatio = 1.0;         // prone / supine centerline length
  double ProfileCorrelation = 0.0;  // Pearson, supine fold signal vs prone fold signal at S(s)
  double AngularCorrelation = 0.0;  // weighted mean normalized cross-correlation at delta(s)
  double PathCost = 0.0;            // mean local cost along the warping path (z-scored units)
  // Its three terms (weighted): fold signal, log radius, curvature.
  double FoldCost = 0.0, RadiusCost = 0.0, CurvatureCost = 0.0;
  bool ProneReversed = false;       // the prone centerline was given cecum -> anus
  bool LowConfidence = false;
  std::string Reason;               // why LowConfidence (empty otherwise)

  static constexpr double MinimumLengthRatio = 0.8;
  static constexpr double MaximumLengthRatio = 1.25;
  static constexpr double MinimumProfileCorrelation = 0.5;
  static constexpr double MinimumAngularCorrelation = 0.3;
  static constexpr double MaximumPathCost = 0.2;
};

class SupineProneRegistration
{
public:
  // centerlines: anus -> cecum in both scans; walls: the lumen surface vertices. Throws
  // tubemap::Error naming the problem (a centerline or a wall that cannot be used).
  SupineProneRegistration(const Polyline3& supineCenterline, const Polyline3& supineWall,
    const Polyline3& proneCenterline, const Polyline3& proneWall);

  // The predicted prone position of a supine point (on or near the wall, e.g. a polyp centre).
  Vec3 Predict(const Vec3& supinePoint) const;
  // The other way, the exact inverse of the same match (not a second registration with the
  // roles swapped, which would give a different, inconsistent match): a prone point
  // (s', theta', d) -> (S^-1(s'), theta' - delta(S^-1(s'))) at the same depth relative to the
  // wall. S is non-decreasing; where it is flat (a supine stretch matched to one prone bin)
  // S^-1 takes the middle of that stretch.
  Vec3 PredictSupine(const Vec3& pronePoint) const;
  // s' = S(s) and delta(s), radians.
  double ProneArc(double supineArc) const;
  double AngleOffset(double supineArc) const;
  // s = S^-1(s'), clamped to [0, supine length].
  double SupineArc(double proneArc) const;

  const RegistrationQuality& Quality() const { return this->Q; }
  const TubeCoordinates& SupineTube() const { return this->SupineAxis; }
  const TubeCoordinates& ProneTube() const { return this->ProneAxis; }
  double Seconds() const { return this->Elapsed; }

private:
  void MatchArcs();
  void MatchAngles();
  // Predict (toProne) and PredictSupine: one formula, the roles of the scans swapped.
  Vec3 Carry(const Vec3& point, bool toProne) const;

  std::chrono::steady_clock::time_point Start = std::chrono::steady_clock::now(); // first member

  TubeCoordinates SupineAxis;
  TubeCoordinates ProneAxis;
  WallProfile SupineWallProfile;
  WallProfile ProneWallProfile;
  std::vector<double> ArcMap;      // S at each supine bin (mm)
  std::vector<double> OffsetArc;   // window centres (supine mm)
  std::vector<double> Offset;      // delta at each window (radians, unwrapped)
  RegistrationQuality Q;
  double Elapsed = 0.0;
};
}

#endif
