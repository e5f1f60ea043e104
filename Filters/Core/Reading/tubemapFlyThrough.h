// SPDX-License-Identifier: BSD-3-Clause
// Endoluminal fly-through cameras along the centerline, antegrade and retrograde (the reading
// of a CT colonography: a reader flies through the colon in both directions).
//
// Definitions:
// - Positions: the centerline resampled every StepMM of arc length (its first and last points
//   included), so every camera is on the centerline: as far from the wall as the lumen allows.
//   Antegrade travels in the centerline's point order, retrograde in reverse.
// - Desired view direction at a position: towards the centerline point LookAheadMM farther
//   along the path (a chord, so a bend is anticipated instead of looked into).
// - Smoothness: the camera turns towards the desired direction by at most MaxTurnDegreesPerMM
//   x StepMM between consecutive cameras, so the angle between consecutive view directions
//   never exceeds that bound (a guarantee, not a tendency: tests check it).
// - Up: an initial up (UpHint made perpendicular to the first view direction) carried along by
//   parallel transport (each step rotates it by the minimal rotation taking the previous view
//   direction to the next), so the view does not roll.
// - Clearance: with a wall mesh, each camera's distance to the nearest wall point. Cameras
//   nearer than MinClearanceMM at either end of the path (where a centerline runs into the cap
//   of the lumen) are dropped; interior ones are kept and counted (ClearanceViolations).
//
// All lengths in mm. Failure modes (tubemap::Error naming the problem): fewer than 2 centerline
// points, a non-finite point, a centerline shorter than StepMM, parameters out of range
// (StepMM <= 0, FieldOfViewDegrees outside (0, 180), MaxTurnDegreesPerMM <= 0, LookAheadMM
// < 0, a zero UpHint), no camera left after the clearance trim.
#ifndef tubemapFlyThrough_h
#define tubemapFlyThrough_h

#include "tubemapTypes.h"

#include <limits>
#include <vector>

namespace tubemap
{
namespace reading
{
struct FlyThroughOptions
{
  double StepMM = 1.0;               // camera spacing along the centerline
  double FieldOfViewDegrees = 90.0;  // full angle of the (circular) view cone
  double MaxTurnDegreesPerMM = 3.0;  // bound on the change of view direction
  double LookAheadMM = 15.0;         // chord length of the desired view direction
  double MinClearanceMM = 1.0;       // end cameras nearer the wall are dropped
  Vec3 UpHint = Vec3(0, 0, 1);       // patient LPS: superior
};

struct CameraFrame
{
  Vec3 Position = Vec3::Zero();
  Vec3 Direction = Vec3::UnitX(); // unit view direction
  Vec3 Up = Vec3::UnitZ();        // unit, perpendicular to Direction
  double FieldOfViewDegrees = 90.0;
  double ArcLength = 0.0; // mm along the centerline from its first point (the same for both directions)
  double Clearance = std::numeric_limits<double>::quiet_NaN(); // mm to the wall; NaN: no wall given
};

struct CameraPath
{
  std::vector<CameraFrame> Frames;
  bool Antegrade = true;
  double MaxTurnDegreesPerMM = 0.0; // measured: largest angle between consecutive directions / step
  double MinClearance = std::numeric_limits<double>::quiet_NaN();
  Index ClearanceViolations = 0;    // interior cameras nearer the wall than MinClearanceMM
  Index TrimmedFrames = 0;          // end cameras dropped for clearance
};

struct FlyThrough
{
  CameraPath Antegrade, Retrograde;
};

// The two paths along `centerline`; `wall` (may be null) gives the clearance.
FlyThrough ComputeFlyThrough(
  const Polyline3& centerline, const TriMesh* wall, const FlyThroughOptions& options = {});

// One path travelling along `centerline` in its point order.
CameraPath ComputeCameraPath(
  const Polyline3& centerline, const TriMesh* wall, const FlyThroughOptions& options = {});
}
}

#endif
