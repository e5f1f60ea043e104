// SPDX-License-Identifier: BSD-3-Clause
// Which parts of the colon wall a fly-through shows, and the connected patches it misses.
//
// Definitions (per face, sampled at its centroid q with its normal n pointing into the lumen):
// camera c (position p, unit view direction d, full cone angle fov) sees the face when
//   1. |q - p| <= ViewDistanceMM (farther wall is too small on the screen to be read);
//   2. the angle between q - p and d is at most fov / 2 (a circular view cone);
//   3. the face is front-facing: (p - q) . n > 0;
//   4. no other wall triangle crosses the open segment p -> q (occlusion by folds).
// A face's state: seen antegrade (bit 1), retrograde (bit 2), both (3) or unseen (0).
// Coverage fractions are by area: antegrade, retrograde, and "both" = seen in at least one of
// the two passes (the reading of both directions, as in the clinical studies).
//
// Why CPU ray casting with a BVH (tubemapTriangleBVH.h) and not a depth buffer per camera: the
// answer is needed per face, exactly, for 100k faces from 1,500 cameras with wide (up to 170
// degree) fields of view, where a perspective depth buffer needs a cube map and a resolution
// fine enough that small faces behind folds do not fall between pixels; ray casting tests the
// face itself, and a face stops being tested once a camera of each direction has seen it, so
// the cost goes to the faces that are actually hard to see. Measured (tubemapCoverageBenchmark,
// the real 100k-face colon from 1,500 cameras): 1.85 s on the loaded 2-core machine; README.md.
//
// The orientation of the normals (the mesh's winding is assumed consistent) is chosen so that
// most of the wall area, by area, faces its nearest camera: the cameras are inside the lumen.
// (Not the signed volume: that needs a closed surface, and a map's wall is cut open.)
//
// Unseen patches: connected components of unseen faces (adjacent: sharing an edge, where
// vertices are identified through `vertexIdentity`, e.g. a sliced map's OriginalVertexId, so a
// patch is not cut by the map's seam), kept when their area is at least MinPatchAreaMM2. For
// each: area, the area-weighted centroid moved to the centroid of the patch face nearest to it
// (a point on the wall), that face, and a camera that sees it: the nearest path position (either
// direction) with an unblocked line of sight within ViewDistanceMM to the front side of that
// face, re-aimed at it (LineOfSight true); when no path position has one, the nearest path
// position aimed at it (LineOfSight false).
//
// Failure modes (tubemap::Error): no faces, an index out of range, non-finite points, no camera,
// a non-unit or non-finite camera direction, a field of view outside (0, 180), ViewDistanceMM
// <= 0, MinPatchAreaMM2 < 0, a vertexIdentity of the wrong size.
#ifndef tubemapWallCoverage_h
#define tubemapWallCoverage_h

#include "tubemapFlyThrough.h"
#include "tubemapTypes.h"

#include <cstdint>
#include <vector>

namespace tubemap
{
namespace reading
{
enum FaceVisibility : std::uint8_t
{
  Unseen = 0,
  SeenAntegrade = 1,
  SeenRetrograde = 2,
  SeenBoth = 3
};

struct CoverageOptions
{
  double ViewDistanceMM = 60.0;
  double MinPatchAreaMM2 = 0.0;
  int Threads = 0; // 0: std::thread::hardware_concurrency()
};

struct UnseenPatch
{
  std::vector<Index> Faces;
  double Area = 0.0;
  Vec3 Position = Vec3::Zero(); // on the wall (centroid of Face)
  Index Face = -1;              // the patch face nearest to its area-weighted centroid
  CameraFrame Camera;           // a camera that sees Position (see LineOfSight)
  bool CameraAntegrade = true;  // the path its position comes from
  Index CameraIndex = -1;       // index of the position in that path
  bool LineOfSight = false;
};

struct CoverageResult
{
  std::vector<std::uint8_t> State; // per face, FaceVisibility
  double TotalArea = 0.0;
  double AreaAntegrade = 0.0, AreaRetrograde = 0.0, AreaEither = 0.0, AreaBoth = 0.0;
  double FractionAntegrade = 0.0, FractionRetrograde = 0.0;
  double FractionEither = 0.0; // coverage_both: seen in at least one direction
  double FractionBoth = 0.0;   // seen in each of the two directions
  std::vector<UnseenPatch> Patches; // largest first
  Index RaysCast = 0;
  double Seconds = 0.0;
};

// `vertexIdentity`: empty (vertices are their indices) or one id per wall point.
CoverageResult ComputeWallCoverage(const TriMesh& wall, const CameraPath& antegrade,
  const CameraPath& retrograde, const CoverageOptions& options = {},
  const std::vector<Index>& vertexIdentity = {});

// Per face: the wall's centroids, unit normals pointing into the lumen (oriented as above,
// towards `insidePoints`), and areas (what the coverage uses; for tests and the CLI).
struct WallFaces
{
  Polyline3 Centroids, Normals;
  std::vector<double> Areas;
};
WallFaces ComputeWallFaces(const TriMesh& wall, const Polyline3& insidePoints);

// Whether camera `c` sees point q with inward normal n, ignoring occlusion (tests 1-3 above).
bool InViewIgnoringOcclusion(
  const CameraFrame& c, const Vec3& q, const Vec3& n, double viewDistance);
}
}

#endif
