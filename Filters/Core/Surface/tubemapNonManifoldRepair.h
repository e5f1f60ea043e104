// SPDX-License-Identifier: BSD-3-Clause
// Repair of isolated non-manifold edges and vertices, so that a surface with the few defects
// decimators and mesh editors leave (the real colon decimated to 8k faces by vtkQuadricDecimation
// has one dangling triangle on an edge) can still be sliced (paper section 4.1 needs a closed
// 2-manifold). A mesh broken beyond isolated defects is refused, not patched.
//
// What a defect means on a closed tube surface, and what the repair does about it:
//   - a "fin": a small sheet (faces connected through two-face edges) with an open boundary,
//     hanging on non-manifold edges of the surface (an edge with 3 faces is almost always
//     this). It is not part of any closed wall, so its faces are removed;
//   - two walls touching along an edge (4, 6, ... faces on it: two bowel loops pressed
//     together, or two tubes): the faces around the edge are sorted by angle and paired so
//     that each pair bounds one solid wedge (outward normals: per sheet from its signed volume
//     where the sheet is closed but for such edges, else as the input orients it), and each
//     pair gets its own copy of the edge. Pairing the other way would fuse the two lumens
//     through the edge, i.e. add a handle;
//   - two walls touching at a vertex (its faces form more than one fan, "bow-tie"): one copy
//     of the vertex per fan.
// The copies of a split vertex start at the same place, so each is moved Separation (default
// 0.25) of the way toward the mean of its own fan's other vertices: the walls no longer touch
// (and duplicate-point merging does not glue them again).
//
// Input: a mesh cleaned by ValidateMesh (indices valid, no repeated index, no duplicate face).
// Output: the repaired mesh (old vertex ids kept up to the removal of the points only fins used,
// copies appended) and counts. A mesh without defects is returned unchanged (Changed false).
// Refused (tubemap::Error naming the problem): more non-manifold edges, or more non-manifold
// vertices away from them, than Limit(edges) (MaxDefects, and at most MaxDefectFraction of the
// edges); an edge with an odd number of faces left after the fins are removed; faces around an
// edge that do not pair into separate solids; a repair that leaves a non-manifold element.
// Whether the result is closed and a single component is for the caller to check (ValidateMesh).
// Cost: O(n log n); only run when validation found a defect. The 100k-face real colon with one
// fin: the map's validation stage takes 0.31 s instead of 0.07 s (repair and two more
// validations; shared 2-core machine under load, Release).
#ifndef tubemapNonManifoldRepair_h
#define tubemapNonManifoldRepair_h

#include "tubemapError.h"
#include "tubemapMeshValidation.h"
#include "tubemapTypes.h"

#include <string>

namespace tubemap
{
struct NonManifoldRepairOptions
{
  Index MaxDefects = 32;            // non-manifold edges (or lone vertices) repaired at most
  double MaxDefectFraction = 0.01;  // ... and at most this fraction of the edges (at least 1)
  Index MaxFinFaces = 64;           // a dangling sheet with more faces is not a fin
  double Separation = 0.25;         // in [0, 0.9]: how far each copy of a split vertex moves
};

struct NonManifoldRepair
{
  TriMesh Mesh;
  bool Changed = false;
  Index Edges = 0;               // edges of the input
  Index NonManifoldEdges = 0;    // edges with more than two faces (as ValidateMesh counts)
  Index NonManifoldVertices = 0; // vertices whose faces form more than one fan (as ValidateMesh)
  Index LoneNonManifoldVertices = 0; // of those, the ones on no non-manifold edge
  Index FinsRemoved = 0;         // dangling sheets removed
  Index FinTrianglesRemoved = 0;
  Index EdgesSplit = 0;          // non-manifold edges whose faces were paired into separate walls
  Index VerticesSplit = 0;       // vertices given one copy per fan
  Index VerticesAdded = 0;       // the copies
  Index PointsRemoved = 0;       // points only removed fins used
};

// The most non-manifold edges (and, separately, lone non-manifold vertices) repaired on a mesh
// with `edges` edges.
Index NonManifoldDefectLimit(Index edges, const NonManifoldRepairOptions& options = {});

// True when validation found non-manifold elements and nothing that DescribeMeshProblems
// reports before them (empty mesh, NaN points, invalid indices), i.e. when repairing them is
// the next step.
bool NeedsNonManifoldRepair(const MeshReport& report);

NonManifoldRepair RepairNonManifold(
  const TriMesh& mesh, const NonManifoldRepairOptions& options = {});

// "1 non-manifold edge, 2 non-manifold vertices: 1 fin triangle removed, 0 vertices split".
std::string FormatNonManifoldRepair(const NonManifoldRepair& repair);
}

#endif
