// SPDX-License-Identifier: BSD-3-Clause
// Supine-prone registration of one colon (issue 22), first version: both scans in tube
// coordinates around their centerlines (tubemapTubeCoordinates.h), matched along the path by
// their wall profiles, then around it, then point by point.
//
//  1. Wall profiles (tubemapWallProfile.h): r(s, theta) of each scan on 1 mm x 10 degree bins.
//     A prone centerline given the other way round (its smoothed radius profile correlates
//     better with the supine one reversed) is reversed first (Quality().ProneReversed).
//  2. Along the path: dynamic time warping of two profiles per 1 mm bin, each z-scored per scan
//     so a global distension change does not count: the fold signal (ring mean radius over its
//     15 mm Gaussian mean, minus 1: the haustral folds as dips, fixed to the wall, the densest
//     landmarks) and the log of the smoothed radius (wide cecum, narrow sigmoid; weight 0.5).
//     The centerline's curvature is not used: an extracted centerline's curvature is noisy (its
//     z-scored mismatch 0.13-0.22 on CT-extracted pairs, 0.01-0.03 on the phantom's own) and the
//     mobile parts bend differently when they move; with weight 0.25 it slid the warp by up to
//     52 mm on CT-extracted walls (phantom seed 4, 1.2 mm CT). Steps (1,1), (2,3), (3,2) (local
//     stretch between 2/3 and 3/2), within a band of 12 % of the length around the diagonal;
//     ends matched to ends (CT-extracted centerlines run 19-23 mm past the rectal end and 31-35
//     mm past the cecal end of the phantom's, alike in both scans, so the arcs still match
//     within 2 mm). The path gives s' = S(s), smoothed (3 mm) and made non-decreasing.
//  3. Around the path: windows of 13 mm every 4 mm of the supine arc; in each, the circular
//     cross-correlation of the two walls' angular variation over 72 candidate offsets (5
//     degrees), the prone wall sampled at S(s). Each ring's mean and angular harmonics 1 and 2
//     are removed first: they are where the centerline runs in the lumen and how its normal plane
//     cuts a bend, not the wall (a smoothed, extracted centerline is off centre at the bends,
//     differently in the two scans; with them the offset slipped to another fold lobe, 114
//     degrees off, over the last 400 mm of CT-extracted seed 2: the 44.8 mm polyp). Folds are
//     three-lobed and give three equal peaks, so the offsets are chosen jointly by a Viterbi path
//     that pays 0.3 per window per (offset step)^2 and starts from 0 (both frames start anterior
//     at the anus, tubemapTubeCoordinates.h): continuity picks the right lobe. The chosen offsets
//     are refined by a parabola and smoothed (8 mm, weighted by each window's angular variation).
//  4. A supine point (s, theta, d) -> (S(s), theta + delta(s)) at the same depth relative to
//     the wall: c'(s') + (r'(s', theta') + d - r(s, theta)) u'(theta').
// Confidence (Quality, RegistrationQuality::Rule()): low when
//  - the length ratio is outside [0.8, 1.25];
//  - the mean fold + radius cost along the warping path exceeds 0.2 (the profiles are z-scored:
//    one colon costs 0.01-0.07 from 1.2 mm CTs, 0.01-0.15 from the phantom surfaces; two
//    colons 0.30-0.46 from phantom surfaces but only 0.09-0.26 from CTs, whose smoothed folds
//    any warp lines up: the cost alone does not separate CT-extracted walls);
//  - the fold signals correlate below 0.5 after the match;
//  - the angular correlation (windows weighted by their squared weight) is below 0.5: one colon
//    0.58-0.70 from 1.2 mm CTs (0.96-0.99 from the phantom surfaces; about 0.2 from 2.5 mm CTs,
//    whose folds are barely resolved: flagged, polyps 8-11 mm off), two colons 0.29-0.40 from
//    1.2 mm CTs;
//  - the smoothed offset delta(s) travels more than 200 degrees along the path (total
//    variation): one colon 96-168 from 1.2 mm CTs, 39-69 from the phantom surfaces; two colons
//    179-389; an offset that slips to another fold lobe adds 120 (the CT-extracted pairs whose
//    dense error was 13-14 mm before the harmonics were removed travelled 204-255).
// Measured on phantom seeds 1-20 (Testing/Sweeps/sweep_supine_prone.py, its --ct mode; README).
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
  // Its two terms (weighted): fold signal, log radius; and the curvature mismatch along the path
  // (z-scored, not in the cost: reported only).
  double FoldCost = 0.0, RadiusCost = 0.0, CurvatureCost = 0.0;
  double OffsetTravel = 0.0;        // total variation of the smoothed delta(s), degrees
  bool ProneReversed = false;       // the prone centerline was given cecum -> anus
  bool LowConfidence = false;
  std::string Reason;               // why LowConfidence (empty otherwise)

  static constexpr double MinimumLengthRatio = 0.8;
  static constexpr double MaximumLengthRatio = 1.25;
  static constexpr double MinimumProfileCorrelation = 0.5;
  static constexpr double MinimumAngularCorrelation = 0.5;
  static constexpr double MaximumOffsetTravel = 200.0; // degrees
  static constexpr double MaximumPathCost = 0.2;
  // The rule in words, from the constants above (registration.json "confidence").
  static std::string Rule();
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
