// SPDX-License-Identifier: BSD-3-Clause
// Validation and half-edge connectivity of a triangulated topological disk.
//
// Every conformal step (Ricci flow, harmonic maps, fold repair) needs a manifold, consistently
// oriented, connected triangle mesh with exactly one boundary loop and Euler characteristic 1.
// BuildDiskTopology checks all of that once and throws tubemap::Error naming the first problem
// ("mesh has 2 boundary loops and Euler characteristic 0 (an annulus), not a disk", "vertex 17
// is non-manifold", "mesh point 5 has a non-finite coordinate", ...).
//
// Half-edges: half-edge 3*f + k of triangle f = (t0, t1, t2) goes from t[k] to t[(k+1) % 3];
// the triangle lies on its left. Twin[h] is the opposite half-edge, or -1 on the boundary.
#ifndef tubemapDiskTopology_h
#define tubemapDiskTopology_h

#include "tubemapTypes.h"

#include <string>
#include <vector>

namespace tubemap
{
struct DiskTopology
{
  Index VertexCount = 0;
  Index FaceCount = 0;
  Index EdgeCount = 0;
  std::vector<Index> Twin;         // per half-edge, -1 on the boundary
  std::vector<char> IsBoundary;    // per vertex
  std::vector<Index> BoundaryLoop; // boundary vertices in order, the mesh on the left (CCW in 2D)

  // Vertex -> incident triangles in CSR form (VertexFacesStart has VertexCount + 1 entries).
  std::vector<Index> VertexFacesStart;
  std::vector<Index> VertexFaces;

  static Index Origin(const TriMesh& mesh, Index h) { return mesh.Triangles[h / 3][h % 3]; }
  static Index Target(const TriMesh& mesh, Index h)
  {
    return mesh.Triangles[h / 3][(h % 3 + 1) % 3];
  }
};

// Validates `mesh` as a disk and builds its connectivity. `what` names the mesh in messages
// ("surface", "target mesh"). Throws tubemap::Error on: no triangles, an index out of range, a
// triangle repeating a vertex, a non-finite coordinate, a vertex used by no triangle, an edge
// shared by more than two triangles or by two triangles with opposite orientations, a
// non-manifold vertex, several connected components, no boundary (closed, with its genus), or
// more than one boundary loop.
DiskTopology BuildDiskTopology(const TriMesh& mesh, const std::string& what = "mesh");

// The boundary loop given by a caller, checked against the mesh. Returns +1 when `loop` runs in
// the direction of topology.BoundaryLoop (interior on the left), -1 when it runs the other way.
// Throws tubemap::Error when `loop` is not the mesh's boundary loop (wrong size, a vertex not on
// the boundary, a repeated vertex, consecutive vertices that do not share a boundary edge).
int CheckBoundaryLoop(const TriMesh& mesh, const DiskTopology& topology,
  const std::vector<Index>& loop, const std::string& what = "mesh");

// Positions in `loop` of the four corners, checked: exactly four, distinct, on the loop and in
// the loop's cyclic order starting at corners[0] (so that side s runs from corners[s] to
// corners[(s+1) % 4] along the loop). Throws tubemap::Error otherwise.
std::vector<Index> CornerPositionsInLoop(
  const std::vector<Index>& loop, const std::vector<Index>& corners, const std::string& what);
}

#endif
