// SPDX-License-Identifier: BSD-3-Clause
// The whole skeleton layout of paper section 3, with the paper's order and defaults:
//   resample (1 mm) -> project (3.1) -> lengthen (3.2) -> untangle (3.3) -> smooth
//   -> space (3.4) -> smooth -> restore length.
// Defaults of the steps (see their headers): untangling with the length-preserving variants,
// stall fallback and length recovery; smoothing Taubin lambda|mu, 10 iterations, ends fixed,
// intersection-safe; spacing first separates non-neighbouring sections to 1.15 (r_i + r_j) so
// that the boundary ribbons fit (ours, see tubemapSpacing.h), then applies the paper's
// radius-segment criterion (one radius, a 5 % margin, falloff over 4 points, at most 200 passes).
//
// The last step is ours: it scales the final 2D skeleton uniformly about its first point so
// that its length equals the (resampled) 3D length again. A similarity transform cannot create
// intersections, so it is safe; it undoes the few per cent that abutment averaging,
// smoothing and the spacing's separation (4-6 % on the phantom) shave off. The length change BEFORE
// this step is reported (LengthChangeBeforeRestore), and RestoreLength = false switches it off.
//
// View: Supine (default; the canonical coronal view of tubemapPatientOrientation.h for
// centerlines in patient LPS coordinates), RightUp (given vectors, MakeViewPlane), Direction
// (a view direction and an up hint, ViewPlaneFromDirection) or Automatic (FindBestViewPlane).
//
// Radius: the centerline's radius when given, otherwise Spacing.DefaultRadius; with neither,
// spacing has nothing to do (SpacingApplied = false) and the clearance is +infinity.
#ifndef tubemapSkeletonLayout_h
#define tubemapSkeletonLayout_h

#include "tubemapAutoView.h"
#include "tubemapLengthen.h"
#include "tubemapSmooth.h"
#include "tubemapSpacing.h"
#include "tubemapUntangle.h"

namespace tubemap
{
enum class ViewMode
{
  Supine,
  RightUp,
  Direction,
  Automatic
};

struct SkeletonLayoutOptions
{
  double ResampleSpacing = 1.0; // mm
  ViewMode View = ViewMode::Supine;
  Vec3 Right = Vec3(1, 0, 0);         // ViewMode::RightUp
  Vec3 Up = Vec3(0, 0, 1);            // ViewMode::RightUp
  Vec3 ViewDirection = Vec3(0, 1, 0); // ViewMode::Direction
  Vec3 UpHint = Vec3(0, 0, 1);        // ViewMode::Direction
  AutoViewOptions Auto;               // ViewMode::Automatic
  UntangleOptions Untangling;
  SmoothOptions SmoothAfterUntangling;
  SpacingOptions Spacing;
  SmoothOptions SmoothAfterSpacing;
  bool RestoreLength = true;
  bool KeepStages = true; // store every stage's skeleton in the result (for figures)
  // A 2D skeleton given instead of laid out (ours, issue 24: one segment of the colon mapped
  // onto its stretch of the whole colon's layout, so the segments lie in colon order on one
  // map). Non-empty: the centerline is resampled and the view plane chosen as usual, then the
  // final skeleton is this polyline at the resampled points' arc-length fractions (lengthening,
  // untangling, smoothing and spacing are skipped: the whole colon's layout did them). At least
  // 2 points, finite, of positive length; otherwise tubemap::Error.
  Polyline2 Placed;
};

struct SkeletonLayoutResult
{
  ViewPlane Plane;
  Vec3 ViewDirection = Vec3(0, 1, 0); // from the viewer into the scene
  ViewScore AutoViewScore;            // ViewMode::Automatic only
  Index AutoViewEvaluations = 0;

  // Per-stage skeletons (empty unless KeepStages, except Final).
  Skeleton3 Resampled;
  Skeleton2 Projected, Lengthened, Untangled, Smoothed, Spaced;
  Skeleton2 Final;

  // Figures.
  double LengthInput = 0.0;   // mm, the input centerline's polyline length
  double Length3D = 0.0;      // mm, the resampled centerline's length (what lengthening keeps)
  double LengthProjected = 0.0;
  double LengthLengthened = 0.0;
  double LengthBeforeRestore = 0.0;
  double LengthChangeBeforeRestore = 0.0; // (LengthBeforeRestore - Length3D) / Length3D
  double ScaleFactor = 1.0;               // applied by RestoreLength
  double Length2D = 0.0;                  // mm, final
  Index IntersectionsProjected = 0;
  Index IntersectionsBefore = 0; // of the lengthened skeleton, before untangling
  Index IntersectionsAfter = 0;  // of the final skeleton (verified, always 0 with fallback)
  Index Iterations = 0;          // untangling corrections
  Index Fallbacks = 0;           // untangling fallback corrections + last-resort use
  bool SpacingApplied = false;
  double MinClearance = 0.0;     // of the final skeleton, see tubemapSpacing.h (radii x
                                 // Spacing.RibbonWidthFactor, like the two below)
  Index RadiusSegmentViolations = 0; // of the final skeleton
  LengthenReport Lengthening;
  UntangleReport Untangling;
  SmoothReport SmoothingAfterUntangling;
  SpacingReport Spacing;
  SmoothReport SmoothingAfterSpacing;
  double Seconds = 0.0; // wall time of the whole chain
  // Wall time per step: resample, project (with the automatic view search), lengthen,
  // untangle, the two smoothings together, spacing.
  double SecondsResample = 0.0, SecondsProject = 0.0, SecondsLengthen = 0.0,
         SecondsUntangle = 0.0, SecondsSmooth = 0.0, SecondsSpace = 0.0;
};

// Runs the chain. Throws tubemap::Error for invalid input (see ValidateCenterline: fewer than
// 3 points, non-finite coordinates, bad radii, zero length; points out of order along the
// curve, tubemapPolylineOrder.h) or options (zero view vectors,
// bad spacing...); tubemap::Aborted when `progress` says stop.
// Placed: see SkeletonLayoutOptions::Placed.
SkeletonLayoutResult ComputeSkeletonLayout(const Polyline3& centerline,
  const std::vector<double>& radius = {}, const SkeletonLayoutOptions& options = {},
  const ProgressCallback& progress = {});
}

#endif
