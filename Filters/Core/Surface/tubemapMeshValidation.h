// SPDX-License-Identifier: BSD-3-Clause
// Mesh validation and cleaning before slicing (paper section 4.1 needs a closed genus-0 surface).
//
// ValidateMesh(mesh) counts every problem the later steps care about and returns a cleaned copy:
//   1. points with NaN/Inf coordinates are counted; triangles that use them, or an index outside
//      [0, points), are dropped (the mesh stays unusable: see DescribeMeshProblems);
//   2. duplicate points closer than MergeTolerance x bounding-box diagonal (default 1e-7, i.e.
//      35 nm on a 35 cm colon) are merged into the lowest-numbered one (transitively);
//   3. degenerate triangles are dropped: a repeated index (after merging), or zero area, i.e.
//      |(b - a) x (c - a)| <= ZeroAreaTolerance x (longest edge)^2 (default 1e-12, a height
//      below 1e-12 of the edge). Dropping a zero-area triangle whose vertices are distinct opens
//      the mesh there; the report then shows the boundary (such slivers need an edge flip, which
//      validation does not attempt);
//   4. exact duplicate triangles (same three vertices, either orientation) keep the first copy;
//   5. unreferenced points are removed (the order of the remaining points is kept);
//   6. edges: boundary edges (one face), manifold edges (two), non-manifold edges (> 2 faces);
//      boundary loops = connected groups of boundary edges;
//   7. vertices whose faces form more than one fan (connected through manifold edges) are
//      non-manifold (e.g. two cones touching at their apex);
//   8. orientation: manifold edges whose two faces run them in the same direction are counted;
//      with Reorient (default) every face component is made consistent by a flood fill
//      (impossible for a non-orientable component: Orientable = false), and every closed
//      component with negative signed volume is flipped so that normals point outward;
//   9. components (faces connected through shared vertices), Euler characteristic V - E + F,
//      genus = (2 C - chi - B) / 2 (C components, B boundary loops), defined only for an
//      edge- and vertex-manifold orientable mesh.
// When nothing needs cleaning the returned mesh is identical to the input (same order, same
// bits) and PointMap is the identity. Runs in O(n log n); 0.02 s for the 20k-triangle and
// 0.08-0.10 s for the 100k-triangle real colon (shared 2-core machine, Release).
#ifndef tubemapMeshValidation_h
#define tubemapMeshValidation_h

#include "tubemapError.h"
#include "tubemapTypes.h"

#include <string>
#include <vector>

namespace tubemap
{
struct MeshValidationOptions
{
  bool MergeDuplicatePoints = true;
  double MergeTolerance = 1e-7; // relative to the bounding-box diagonal; 0 merges exact copies
  bool DropDegenerateTriangles = true;
  double ZeroAreaTolerance = 1e-12; // relative, see step 3 above
  bool DropDuplicateTriangles = true;
  bool RemoveUnreferencedPoints = true;
  bool Reorient = true; // consistent, and outward for closed components
};

// All counts refer to the input unless marked "cleaned".
struct MeshReport
{
  Index InputPoints = 0;
  Index InputTriangles = 0;
  Index NonFinitePoints = 0;        // points with a NaN or Inf coordinate
  Index InvalidIndexTriangles = 0;  // index outside [0, points): dropped
  Index NonFiniteTriangles = 0;     // triangles using a non-finite point: dropped
  Index MergedPoints = 0;           // points merged into an earlier duplicate
  Index RepeatedIndexTriangles = 0; // dropped
  Index ZeroAreaTriangles = 0;      // dropped
  Index DuplicateTriangles = 0;     // dropped
  Index UnreferencedPoints = 0;     // removed
  Index Points = 0;                 // cleaned
  Index Triangles = 0;              // cleaned
  Index Edges = 0;                  // cleaned
  Index BoundaryEdges = 0;
  Index BoundaryLoops = 0;
  Index NonManifoldEdges = 0;
  Index NonManifoldVertices = 0;
  Index InconsistentEdges = 0; // before reorientation
  bool Orientable = true;
  Index FlippedTriangles = 0; // by reorientation
  Index Components = 0;
  Index EulerCharacteristic = 0;
  Index Genus = -1;           // -1 when undefined (non-manifold or non-orientable)
  double SignedVolume = 0.0;  // of the cleaned mesh, mm^3 (> 0: outward normals)
  double BoundingBoxDiagonal = 0.0;
  double MergeDistance = 0.0; // absolute merge tolerance that was used, mm
};

struct MeshValidation
{
  MeshReport Report;
  TriMesh Mesh;                // the cleaned mesh
  std::vector<Index> PointMap; // input point -> cleaned point, -1 when removed
};

// Never throws on bad geometry (it reports it); throws tubemap::Aborted when the progress
// callback asks to stop.
MeshValidation ValidateMesh(const TriMesh& mesh, const MeshValidationOptions& options = {},
  const ProgressCallback& progress = {});

// What makes a cleaned mesh unusable for slicing, as one line ("" when it is usable), the
// first problem first: "mesh is empty", "mesh has NaN coordinates (3 points)",
// "non-manifold edges: 4", "non-manifold vertices: 2", "open boundary with 3 loops",
// "2 components", "mesh is not orientable", "genus 1 (repair it first)".
// With requireGenusZero = false a closed manifold orientable mesh of any genus passes.
std::string DescribeMeshProblems(const MeshReport& report, bool requireGenusZero = true);

// Throws tubemap::Error with DescribeMeshProblems(report, requireGenusZero) when it is not "".
void RequireUsableMesh(const MeshReport& report, bool requireGenusZero = true);

// One-line human-readable summary of all counts (for logs and the benchmark).
std::string FormatMeshReport(const MeshReport& report);
}

#endif
