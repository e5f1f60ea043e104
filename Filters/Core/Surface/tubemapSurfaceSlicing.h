// SPDX-License-Identifier: BSD-3-Clause
// Slicing (paper section 4.1): cut a closed genus-0 surface open into a topological disk
// along a shortest surface path from one end of the centerline to the other.
//
// Steps:
//   1. Source = the mesh vertex nearest the first centerline point; target = the vertex nearest
//      the last point (Target = NearestToLastPoint, default) or the vertex farthest from the
//      source along the surface (FarthestFromSource, the paper's other option). Vertices within
//      1e-9 of the nearest distance tie, and the smallest id wins.
//   2. Dijkstra shortest path over mesh edges (binary heap, edge weight = Euclidean edge length,
//      no extra penalty: as the paper notes, shortest paths already avoid folds and bumps).
//      Lengths are rounded to integer multiples of 2^-30 of the mean edge length (a power of
//      two), so equal-length paths tie exactly; ties go to the smallest-id predecessor. The cut
//      is then the same for a rotated, translated or rescaled copy of the mesh (a regular mesh
//      has many equal-length paths that round-off alone would otherwise decide).
//   3. Punch a hole at each end by removing one face incident to the end vertex: the face of the
//      end vertex's fan farthest (in fan order) from the path edge, so that the path end lies on
//      the hole and both sides of the cut keep faces there. The face must not touch any other
//      path vertex or the other hole.
//   4. Cut along the path: every path vertex, ends included, is duplicated; the faces on the
//      RIGHT of the path (walking source -> target, outward normal up) use the duplicates
//      (SideLabel 1), the faces on its left keep the originals (SideLabel 0 = M0). At each path
//      vertex the side of a face follows the counter-clockwise order of its fan: from the
//      incoming path edge counter-clockwise to the outgoing one is the right side.
//   Result: a disk, V + n vertices (n path vertices), F - 2 faces, one boundary loop, Euler
//   characteristic 1 (checked; a violation throws).
//
// Corners (CornerId): 0 = path start on side 0, 1 = path end on side 0, 2 = path end on side 1,
// 3 = path start on side 1; every other vertex has -1.
// Boundary loop: counter-clockwise seen from outside (outward normal towards the viewer, the
// disk's interior on the left of each boundary edge), starting at corner 0:
//   corner 0, the path's interior vertices on side 0 (source to target), corner 1, the two other
//   vertices of the target hole, corner 2, the path's interior duplicates (target to source),
//   corner 3, the two other vertices of the source hole.
// So the loop has 2 n + 4 vertices, corners at positions 0, n - 1, n + 2 and 2 n + 1.
// Vertex order of the sliced mesh: the input's vertices (same ids), then the n duplicates in
// path order (id V + i duplicates path vertex i). Faces: the input's in order, minus the two
// removed ones.
//
// Input: a single closed, manifold, consistently outward-oriented genus-0 mesh (ValidateMesh and
// RepairTopology first) and the 3D centerline in the same frame and unit.
// Failure modes (tubemap::Error): mesh checks (open, non-manifold, genus != 0, ...), a
// centerline with fewer than 2 points or non-finite points, a centerline point farther from the
// surface than MaxCenterlineDistance x the mesh's bounding-box diagonal ("is it in the mesh's
// frame?"), both ends on the same vertex, a path of fewer than 3 vertices, no valid hole face.
// Cost: O(n log n); 0.09-0.13 s for the 100k-triangle real colon (most of it building and
// checking the connectivity of the closed mesh and of the disk).
#ifndef tubemapSurfaceSlicing_h
#define tubemapSurfaceSlicing_h

#include "tubemapError.h"
#include "tubemapTypes.h"

#include <array>
#include <vector>

namespace tubemap
{
struct SlicingOptions
{
  enum class TargetRule
  {
    NearestToLastPoint, // default: the path ends near the centerline's last point
    FarthestFromSource  // the surface vertex with the largest geodesic distance from the source
  };
  TargetRule Target = TargetRule::NearestToLastPoint;
  // Refuse a centerline point farther than this fraction of the mesh's bounding-box diagonal
  // from every mesh vertex (a centerline in another frame or unit). Relative, so metres and
  // millimetres behave the same.
  double MaxCenterlineDistance = 0.25;
};

struct SlicedSurface
{
  TriMesh Mesh;                       // the disk
  std::vector<Index> OriginalVertexId; // per disk vertex: its vertex in the closed mesh
  std::vector<int> SideLabel;          // per disk vertex: 0 = original (M0), 1 = duplicate
  std::vector<int> CornerId;           // per disk vertex: -1 or 0..3 (see the header)
  std::vector<Index> BoundaryLoop;     // disk vertex ids, counter-clockwise from outside
  std::vector<Index> CutPath;          // closed-mesh vertex ids, source to target (n)
  std::vector<Index> CutPathDuplicate; // disk ids of the duplicates, same order (V + i)
  std::array<Index, 4> Corners{ { -1, -1, -1, -1 } }; // disk ids of corners 0..3
  std::array<Index, 2> RemovedFaces{ { -1, -1 } };    // closed-mesh face ids at source, target
  Index ClosedMeshPoints = 0;  // V
  double CutLength = 0.0;      // mm along the path
  Index EulerCharacteristic = 0;
  Index BoundaryLoops = 0;
};

SlicedSurface SliceSurface(const TriMesh& closedMesh, const Polyline3& centerline,
  const SlicingOptions& options = {}, const ProgressCallback& progress = {});
}

#endif
