// SPDX-License-Identifier: BSD-3-Clause
// Camera assignment for rendering the map (paper section 5.3). The paper: "the nearest boundary
// vertex is found for each inner vertex. The boundary vertex's corresponding skeleton point is
// then taken to be the camera position for that vertex."
//
// Taken literally (nearest in the flattened map) the camera field is piecewise constant: where
// the nearest boundary vertex switches from one side of the ribbon to the other, or along the
// boundary's smoothing, neighbouring vertices got cameras up to 30 mm apart (1,031 map edges
// over 10 mm on the default phantom), and the light direction jumped with them (patches with
// staircase borders in map.png). So each vertex keeps the paper's idea, the skeleton point of
// the boundary vertex that "belongs" to it, but reads it off a continuous coordinate:
//
//   1. x(v) = the vertex's longitudinal coordinate in the rectangle map phi1 (D1, Figure 9):
//      the real part of a conformal map of the cut tube, harmonic over the mesh, so continuous
//      and smooth, and constant around each ring of the tube (exactly so on a torus section,
//      by symmetry); both sides of the cut carry the same x.
//   2. F = the boundary's correspondence as a function of x: the pairs (x(b), s(b)) of the
//      boundary vertices b (s = their skeleton arc length, section 4.2), sorted by x and made
//      monotone (pool adjacent violators, since the two cut sides and round-off can disagree
//      slightly), interpolated linearly (clamped outside).
//   3. F is smoothed along x with a Gaussian (SmoothingLength, default 15 mm of centerline): the
//      correspondence itself can advance 14 mm of skeleton over one 2 mm boundary edge (the
//      inner side of a tight bend of the real colon), which would be a 14 mm camera step.
//      s(v) = F(x(v)) is the camera parameter; SkeletonParameter keeps it unclamped.
//   4. Camera(v) = the 3D centerline point at arc length clamp(s(v), a0, L - a1), a0 and a1 the
//      end setbacks (the pipeline passes CameraEndSetback: the tube's radius near each
//      end; at most L / 4). Without the setback the
//      end cap's rays start at the centerline's end point, which can lie on or near the cap
//      (an extracted centerline ends at the last lumen voxels): grazing rays, a fan of streaks.
//      One radius inside, the cap is seen roughly squarely (within 45 degrees at its rim for a
//      hemispherical cap centred on the end point, squarely at its apex).
//
// Bound: the camera is 1-Lipschitz in s (a chord is never longer than its arc), so over a map
// edge (v, w) it moves at most |F(x(v)) - F(x(w))|. On a bend of radius rho (tube radius R) the
// wall moves along the tube by (1 +- R / rho) per mm of centerline, so the camera moves at most
// rho / (rho - R) times the axial component of the 3D edge (the inner side of the bend); on a
// straight tube at most the edge's length. The smoothing never steepens F and flattens the
// bends shorter than its window. Measured (largest camera step over a map edge / over the
// edge's 3D length): default phantom 6.4 mm / 2.2 (before: 30.1 mm / 16), real 100k colon
// 9.0 mm / 3.9 (before: 29.4 mm / 34). Tested in TestMapCameras.cxx and, on map.vtp of the
// phantom and the real colon, in Testing/Python/test_map_cameras.py.
//
// The camera always lies on the centerline (inside the lumen when the centerline is, which
// CheckCenterlineFit enforces in the pipeline).
#ifndef tubemapMapCameras_h
#define tubemapMapCameras_h

#include "tubemapTypes.h"

#include <vector>

namespace tubemap
{
struct MapCameraOptions
{
  // Cameras stay at least this far (mm, along the centerline) from its start / end; each is
  // limited to a quarter of the centerline's length. Negative values are refused.
  double StartSetback = 0.0;
  double EndSetback = 0.0;
  // Gaussian smoothing of F (step 3), its standard deviation in mm of centerline; 0: none.
  // Measured on the real 100k colon (map edges with a camera jump over 10 mm / the largest):
  // 0 mm: 22 / 15.0 mm, 3: 7 / 14.1, 6: 1 / 11.8, 10: 1 / 10.2, 15: 0 / 9.0. About one colon
  // radius, so each camera still sits within about one radius of its ring's skeleton point.
  double SmoothingLength = 15.0;
  // Negative or non-finite values are refused.
};

struct MapCameras
{
  Polyline3 Camera;                      // per vertex, mm
  std::vector<double> SkeletonParameter; // per vertex: s(v) = F(x(v)), mm along the centerline
  double StartSetback = 0.0;             // the setbacks used (after the L / 4 limit), mm
  double EndSetback = 0.0;
};

// `rectangle`: per vertex position in the rectangle map phi1 (x along the tube); `boundary`:
// the boundary vertex ids; `boundaryParameter`: per vertex arc length (mm) along `centerline`
// (only the boundary vertices' values are read). Throws tubemap::Error for empty or
// inconsistent input, a non-finite rectangle position or boundary parameter, boundary vertices
// that all share one x, or a negative setback.
MapCameras AssignMapCameras(const Polyline2& rectangle, const std::vector<Index>& boundary,
  const std::vector<double>& boundaryParameter, const Polyline3& centerline,
  const MapCameraOptions& options = {});

// The setback for one end (StartSetback or EndSetback): the largest radius within `window` mm
// of that end along the centerline. The radius measured at the very end point is no measure of
// the lumen there (an extracted centerline ends where the lumen closes in: 2.8 mm on the real
// colon, whose last 30 mm are 20 mm wide). Empty or mismatched `radius`, or none finite: 0.
double CameraEndSetback(const Polyline3& centerline, const std::vector<double>& radius, bool atStart,
  double window = 30.0);

// The camera step of the pipeline (section 5.3) on plain data, as the one-step map and the
// vtkTubeMapMapCameras filter run it: AssignMapCameras with the end setbacks of
// CameraEndSetback(centerline, radius), and the straight strip of the paper's Figure 12 (x = the
// rectangle's x scaled to the centerline's length, y = the rectangle's y across a width that
// follows the radius). rectangle: phi1 per vertex in [0, width] x [0, height]; loop: the
// boundary vertices; loopParameter: per vertex skeleton arc length (the correspondence, only
// the loop's values are read); centerline: the resampled 3D centerline; radius: per centerline
// point (the measured one, section 4.3). Throws what AssignMapCameras throws, and for a radius
// of another size than the centerline or a non-positive width or height.
struct MapCameraStep
{
  MapCameras Cameras;
  Polyline2 Straight; // per vertex, mm
};
MapCameraStep ComputeMapCameraStep(const Polyline2& rectangle, double width, double height,
  const std::vector<Index>& loop, const std::vector<double>& loopParameter,
  const Polyline3& centerline, const std::vector<double>& radius);

// The point at arc length s (mm, clamped to [0, length]) along a polyline.
Vec3 PointAtArcLength(const Polyline3& line, const std::vector<double>& cumulative, double s);
}

#endif
