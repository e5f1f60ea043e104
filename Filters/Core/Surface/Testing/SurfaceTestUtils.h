// SPDX-License-Identifier: BSD-3-Clause
// Test-only helpers of the Surface part: tiny readers for the real data, mesh generators with
// known answers (tubes, tori, voxel surfaces of any genus), random curves.
#ifndef SurfaceTestUtils_h
#define SurfaceTestUtils_h

#include "tubemapMeshValidation.h"
#include "tubemapTypes.h"

#include "../../Common/Testing/tubemapLegacyVtkTriangles.h"

#include <cstdint>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace tubemap
{
namespace surface_test
{
// The shared data folder (TUBEMAP_DATA_DIR) joined with `relative`; "" when the file is absent.
// A mesh report's topology counters by member name, for testsupport::ExpectCounts.
std::map<std::string, long long> ReportCounts(const MeshReport& r);

std::string DataFile(const std::string& relative);

// Legacy ASCII VTK polydata: POINTS then POLYGONS (triangles only). Throws on anything else.
TriMesh ReadLegacyVtkTriangles(const std::string& path);

// The "points" array of a GCA midline JSON file.
Polyline3 ReadMidlinePoints(const std::string& path);

// Resamples a polyline to count points at equal arc-length steps (first and last kept).
Polyline3 ResampleByArcLength(const Polyline3& line, std::size_t count);
// The same with one point per millimetre of length (round(length) + 1 points): the centerline
// the tests use when the skeleton part is not built.
Polyline3 ResampleEveryMillimetre(const Polyline3& line);

// A closed tube around `axis` (equally spaced points, at least 2) with radius radius(s) at
// arc length s, `around` vertices per ring, rings at every axis point, hemispherical caps of
// capRings rings each. Outward oriented.
TriMesh MakeTube(const Polyline3& axis, const std::function<double(double)>& radius,
  int around = 32, int capRings = 6);

// A torus around the z axis: major radius R, minor radius r, nu x nv quads split in two.
TriMesh MakeTorus(double R, double r, int nu, int nv);

// The boundary surface of a set of unit voxels (each face split into sub x sub squares, two
// triangles each), outward oriented. Voxels must be face-connected without edge-only or
// vertex-only contacts for the result to be manifold.
struct Voxel
{
  int X, Y, Z;
};
TriMesh MakeVoxelSurface(const std::vector<Voxel>& voxels, int sub = 2);

// A 1-voxel-thick plate of (2g + 1) x 3 voxels with g one-voxel holes: genus g.
TriMesh MakeHandlePlate(int genus, int sub = 2);

// A closed tetrahedron (outward) with vertices offset by `at`, scaled by `size`.
TriMesh MakeTetrahedron(const Vec3& at = Vec3::Zero(), double size = 1.0);

// Appends b to a (indices shifted).
void AppendMesh(TriMesh& a, const TriMesh& b);

// Uniform double in [0, 1) from a 64-bit engine, the same on every platform.
inline double Uniform(std::mt19937_64& rng)
{
  return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
}

// A random smooth planar curve of `count` points spaced `step` apart whose curvature is a
// random sum of sines; retried until it does not self-intersect (exact test). maxTurn bounds
// the total turning in radians.
Polyline2 RandomSmoothCurve(std::mt19937_64& rng, std::size_t count, double step, double maxTurn);

// O(n^2) reference test: the number of intersecting segment pairs of a closed polygon, with
// the same rules as FindPolygonSelfIntersections (all pairs tested, no grid).
long long BruteForcePolygonIntersections(const Polyline2& polygon);

// A closed tube around a planar arc (bend radius R in the xy plane; R <= 0: straight along x)
// of axis length L, radius radius(s) at axis arc length s, with hemispherical caps, and its
// centerline: equally spaced points (about `spacing` apart) from 0.7 r inside the first cap to
// 0.7 r inside the last one. Skeleton = the centerline's (x, y).
struct TubeCase
{
  TriMesh Mesh;
  Polyline3 Centerline;
  Polyline2 Skeleton;
  std::vector<double> S;          // axis arc length of every centerline point (< 0 in a cap)
  std::vector<double> TrueRadius; // radius(S) where 0 <= S <= L, else NaN
  double Length = 0.0;
};
TubeCase MakeArcTube(double R, double L, const std::function<double(double)>& radius,
  int around = 32, double spacing = 1.0);

// RadiusAtInputPoints: Common/Testing/tubemapLegacyVtkTriangles.h (shared with the conformal tests).
using test_support::RadiusAtInputPoints;

// Mesh with every point multiplied by s.
TriMesh Scaled(const TriMesh& mesh, double s);
}
}

#endif
