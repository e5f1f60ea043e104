// SPDX-License-Identifier: BSD-3-Clause
// The whole context preserving map in one call (paper sections 3-5), on plain core types:
//
//   closed mesh + 3D centerline
//     -> ValidateMesh, RepairNonManifold (isolated defects), RepairTopology (genus 0)
//                                                                                 (section 4.1)
//     -> CheckCenterlineUnits, CheckCenterlineFit: the centerline belongs to the surface
//     -> (no radius given: SliceSurface, correspondence and radius on the input centerline,
//        because spacing needs the radius before the 2D skeleton exists)
//     -> ComputeSkeletonLayout: resample, project, lengthen, untangle, smooth, space (section 3)
//     -> ComputeMapBoundary: slice, correspondence, radius, simple 2D boundary    (section 4)
//     -> MapSurfaceToTarget (the conformal part, sections 5.1-5.2): phi1 = Ricci flow of S1 onto
//        the rectangle D1; S2 = the refined constrained Delaunay triangulation of the boundary;
//        phi2 = Ricci flow of S2 onto D2; S2's mesh deformed harmonically onto D1's rectangle with
//        the boundary correspondence (D2', mean-value weights: a bijection, Tutte/Floater); each
//        vertex of D1 located in D2' and mapped by its barycentric coordinates into S2.
//     -> cameras (section 5.3), quality metrics and the map's defects (FindMapDefects).
//
// Orientation: the boundary polygon runs clockwise in loop order (M0 on the +d side, eq. 4),
// while the sliced surface's loop is counter-clockwise seen from outside; the map is therefore a
// mirror image of the outside view, i.e. the surface as seen from inside the lumen, the way a
// radiologist reads it. "Flipped" triangles are those whose orientation in the map differs
// from the map's overall orientation.
#ifndef tubemapContextPreservingMap_h
#define tubemapContextPreservingMap_h

#include "tubemapBoundarySlide.h"
#include "tubemapCenterlineFit.h"
#include "tubemapError.h"
#include "tubemapLongEdgeRefinement.h"
#include "tubemapMapBoundary.h"
#include "tubemapMapDefects.h"
#include "tubemapMeshValidation.h"
#include "tubemapNonManifoldRepair.h"
#include "tubemapSkeletonLayout.h"
#include "tubemapStageMemory.h"
#include "tubemapTopologyRepair.h"
#include "tubemapTypes.h"

#include <string>
#include <utility>
#include <vector>

namespace tubemap
{
struct ContextPreservingMapOptions
{
  bool Repair = true; // remove handles and isolated non-manifold defects (a clean genus-0
                      // input is never changed)
  // Bisect edges longer than this x the median edge length before mapping (decimators' needles,
  // tubemapLongEdgeRefinement.h); 0 = off. Meshes without such edges are not changed.
  double RefineEdgesLongerThan = 4.0;
  // Refuse a centerline that does not belong to the surface (tubemapCenterlineFit.h): other
  // units, outside the surface, out of order, covering only part of the tube.
  bool CheckCenterline = true;
  SkeletonLayoutOptions Layout;
  MapBoundaryOptions Boundary;
  // The boundary ribbon's half-width in radii, k in [1, pi] (tubemapRibbonWidth.h; 1: the
  // paper's). Sets Layout.Spacing.RibbonWidthFactor and Boundary.Boundary.RibbonWidthFactor
  // (whatever they hold), so the spacing makes room for the ribbon it places; pi makes the
  // target's modulus about the surface rectangle's (a nearly conformal map). Outside [1, pi]:
  // tubemap::Error before any work.
  double RibbonWidthFactor = 1.0;
  // Bounded slide of the boundary correspondence (tubemapBoundarySlide.h; ours, issue 21): each
  // cut-path vertex may move along the skeleton towards the position its conformal coordinate
  // asks for, by at most this many local radii of arc length. 0 (default): the paper's
  // correspondence, bit for bit. Negative or not finite: tubemap::Error before any work.
  double BoundarySlideRadii = 0.0;
  double TargetMinAngleDegrees = 20.0; // quality bound of the target triangulation
  // Symmetric sparse solver of both Ricci flows: "default" (CHOLMOD when the build has it, else
  // Eigen's LDLT; the comparison is in tubemapSparseSolver.h) or one of SymmetricSolverNames().
  // An unknown name throws tubemap::Error listing the available ones.
  std::string Solver = "default";
  // The target's triangulation and Ricci flow beside the surface's, on a second thread
  // (SurfaceToTargetOptions::ConcurrentTarget): the same map.
  bool ConcurrentTarget = false;
};

struct ContextPreservingMapResult
{
  MeshReport Input;          // validation of the input mesh
  NonManifoldRepair NonManifold; // what the non-manifold repair changed (before Repair)
  TopologyRepair Repair;     // what repair changed
  LongEdgeRefinement Refinement; // long edges bisected after the repair (its Mesh is cleared)
  CenterlineFit Fit;         // how the centerline lies in the surface (CheckCenterline)
  CenterlineSmoothing Smoothing; // a rough centerline smoothed (Passes > 0), tubemapCenterlineFit.h
  SkeletonLayoutResult Layout;
  MapBoundary Boundary;      // Sliced (S1), Correspondence, Radius, Boundary (S2's polygon)
  BoundarySlide Slide;       // the slid parameters and slide figures (BoundarySlideRadii > 0)

  // Per vertex of the sliced mesh (Boundary.Sliced.Mesh):
  Polyline2 Map;             // f: the context preserving map, mm
  Polyline2 Rectangle;       // phi1: D1 (the paper's Figure 9)
  Polyline2 Straight;        // a straight strip whose width follows the radius (Figure 12)
  Polyline3 Camera;          // ray origin for rendering (section 5.3)
  std::vector<double> SkeletonParameter; // mm along the 3D centerline

  // Target domain S2.
  TriMesh Target;            // the refined triangulation of the boundary polygon (z = 0)
  double TargetMinAngle = 0; // degrees

  // Per triangle of the sliced mesh.
  std::vector<double> Distortion;   // sigma1 / sigma2 of the 3D -> map affine map (>= 1)
  std::vector<double> LogAreaRatio; // log((map area / total) / (3D area / total))

  // Figures.
  double ModulusSurface = 0;  // H / W of D1
  double ModulusTarget = 0;   // H / W of D2
  Index FlippedTriangles = 0;
  double DistortionMean = 0;  // area weighted
  double DistortionMax = 0;
  double MeanAbsBeltrami = 0; // area-weighted mean |mu| = (K - 1) / (K + 1) (tubemapMapQuality.h)
  Index BoundarySelfIntersections = 0;
  double MapAspect = 0;       // bounding-box long side / short side of the map
  double StraightAspect = 0;  // the same for the straight strip
  int RicciIterationsSurface = 0, RicciIterationsTarget = 0;
  double RicciResidualSurface = 0, RicciResidualTarget = 0;
  Index FoldsSurface = 0, FoldsTarget = 0; // folded triangles left in D1 / D2 (0 expected)
  Index FoldsRepairedSurface = 0, FoldsRepairedTarget = 0; // folds the Ricci flow repaired
  // What is wrong with the map (tubemapMapDefects.h), empty and Valid when nothing is. A
  // defective map is still returned (the caller decides; the CLI writes it, marked). Arc-length
  // ranges and messages are in mm whatever the input's units.
  bool Valid = false;
  std::vector<MapDefect> Defects;
  bool RadiusMeasuredForLayout = false; // no radius given: measured on the surface (stage "radius")
  Vec3 FrameOrigin = Vec3::Zero(); // subtracted from the input while mapping (far from the origin)
  double UnitScale = 1.0; // the input was multiplied by this to be in mm (1000: it was in metres)
  std::string Solver;     // the sparse solver both Ricci flows used ("default" resolved)
  std::vector<std::pair<std::string, double>> StageSeconds;
  // Per stage, in StageSeconds' order: resident MiB at its start and its peak (-1: unknown, e.g.
  // StageMemoryMeter not enabled by the process, or no /proc).
  std::vector<std::pair<std::string, StageMemory>> StageMiB;
};

// Units: every length parameter is in mm (1 mm resampling, clearances, ...). An input whose
// bounding-box diagonal is not in [10, 10^4) (a mesh in metres, or in micrometres) is scaled by
// the power of 1000 that brings it there, mapped, and every length of the result scaled back, so
// the map is covariant with the input's units (UnitScale says what was applied; the step reports
// nested in Layout and Boundary, other than their geometry and lengths, stay in mm).
// Position: an input more than 10 m (after the unit scaling) from the origin is mapped in a frame
// centred on its mesh and every position of the result moved back (FrameOrigin; 2D results by
// its projection), so coordinates 1e8 mm from the origin map like those near it.
// radius: per centerline point, in the input's units (e.g. the phantom's or an extracted centerline's Radius
// array); empty: measured on the surface. Throws tubemap::Error naming the stage and the
// problem; tubemap::Aborted when `progress` asks to stop.
ContextPreservingMapResult ComputeContextPreservingMap(const TriMesh& mesh,
  const Polyline3& centerline, const std::vector<double>& radius = {},
  const ContextPreservingMapOptions& options = {}, const ProgressCallback& progress = {});
// The same, consuming the mesh: it is freed once validated, so a large input is not held
// through the Ricci flows (the peak memory of the map).
ContextPreservingMapResult ComputeContextPreservingMap(TriMesh&& mesh,
  const Polyline3& centerline, const std::vector<double>& radius = {},
  const ContextPreservingMapOptions& options = {}, const ProgressCallback& progress = {});

// An alternative composition, kept for comparison and tests: h computed on S1's mesh (D1 -> D2'
// with the boundary correspondence) and each h-image located in S2's D2 layout. S1 with its D1
// positions and boundary loop, S2 with its D2 positions; loop position k of S1 corresponds to S2
// vertex k. Returns the S2 (plane) position of every S1 vertex.
Polyline2 ComposeRectangleMaps(const TriMesh& s1, const Polyline2& d1,
  const std::vector<Index>& s1Loop, const TriMesh& s2, const Polyline2& d2,
  const ProgressCallback& progress = {});
}

#endif
