// SPDX-License-Identifier: BSD-3-Clause
// Topology repair to genus 0: remove handles by cutting along a shortest non-separating cycle
// and capping the two holes. Needed because the slicing of paper section 4.1 assumes a
// sphere-like surface, while real segmentations carry handles where two bowel loops touch
// (the GCA colon is genus 1).
//
// Method (chosen over voxel opening because it changes only the faces next to one short loop
// and keeps every other vertex and triangle as it was):
//   1. Z2 homology annotation. A dual spanning tree C (breadth-first over faces) and a primal
//      spanning tree T of the edges not in C leave 2g edges (tree-cotree decomposition); the
//      dual cycle through C closed by leftover edge i is cocycle i. A primal cycle is
//      non-separating iff it crosses some cocycle an odd number of times, so each edge gets a
//      bit mask (bit i: the edge is on cocycle i) and a cycle's class is the XOR of its edges.
//   2. Shortest non-separating cycle (exact in the edge graph, edge weight = length in mm). A
//      shortest non-separating cycle through a root r consists of two shortest paths from r
//      plus one edge (three-path condition), so one Dijkstra from r finds it: the best
//      non-tree edge (u, v) with d(u) + |uv| + d(v) minimal and a nonzero class. Every
//      non-separating cycle crosses a cocycle, so only the end points of cocycle edges need to
//      be roots; each Dijkstra stops at half the best length found so far, which makes the
//      search local once a short handle loop is known. Sixteen roots spread over the cocycles
//      run first to get a good bound, then all the others.
//   3. Cut and cap. The cycle's vertices are duplicated (faces on its right, walking around
//      each vertex counter-clockwise, get the copies), which opens two holes with the same
//      rim. Each rim vertex is then pulled RimSeparation (default 0.5) of the way toward the
//      mean of its own side's other neighbours, so the two rims no longer coincide and the
//      surface does not touch itself. Each hole gets a cap: concentric rings (each about half
//      as many vertices as the one outside it) zipped together and closed by a fan of at most
//      six triangles, then CapSmoothingIterations (default 2) uniform Laplacian passes on the
//      cap's interior vertices only.
//   4. Repeat until genus 0 (each cut lowers the genus by exactly one; checked).
// Input: a single closed, manifold, consistently oriented mesh with every point used and
// finite (run ValidateMesh first). A genus-0 input is returned bit for bit unchanged.
// Output: the repaired mesh (old vertex ids kept; duplicates and cap vertices appended; old
// faces kept in order with rim corners renumbered, cap faces appended) and a report per handle.
// Failure modes (tubemap::Error): the input checks above, more than MaxHandles handles, or a
// cut that does not lower the genus (an edge graph too coarse to hold a simple short cycle).
// Cost: O(n log n) per root Dijkstra, bounded to the ball of half the best cycle length. The
// real colon (genus 1): 0.03 s at 20k triangles (124 roots), 0.18-0.26 s at 100k (259 roots),
// one core of the shared 2-core machine, Release.
#ifndef tubemapTopologyRepair_h
#define tubemapTopologyRepair_h

#include "tubemapError.h"
#include "tubemapTypes.h"

#include <vector>

namespace tubemap
{
struct TopologyRepairOptions
{
  Index MaxHandles = 64;         // refuse meshes with more handles than this
  double RimSeparation = 0.5;    // in [0, 0.9]: how far each rim vertex moves into its side
  int CapSmoothingIterations = 2; // uniform Laplacian passes on the cap interior
};

// What one handle removal changed.
struct HandleRepair
{
  double LoopLength = 0.0;  // mm, length of the cut cycle (in the mesh before this repair)
  Index LoopVertices = 0;
  Index FacesRemoved = 0;   // 0 with this method: faces are re-attached, never deleted
  Index FacesAdded = 0;     // cap triangles (both caps)
  Index VerticesAdded = 0;  // rim duplicates + cap interior vertices
  Index VerticesMoved = 0;  // rim vertices pulled apart (both rims)
  double AreaModified = 0.0; // mm^2 of the original faces touching the cycle (before the change)
  double CapArea = 0.0;      // mm^2 of the two caps
  double AreaAffected = 0.0; // AreaModified + CapArea
  Index RootsSearched = 0;   // Dijkstra roots used to find the cycle
  std::vector<Index> Loop;   // the cycle's vertex ids in the mesh it was cut from
};

struct TopologyRepair
{
  TriMesh Mesh;
  Index GenusBefore = 0;
  Index GenusAfter = 0;
  bool Changed = false;
  std::vector<HandleRepair> Handles;
};

TopologyRepair RepairTopology(const TriMesh& mesh, const TopologyRepairOptions& options = {},
  const ProgressCallback& progress = {});

// Genus of a single closed manifold oriented mesh (throws tubemap::Error otherwise).
Index ClosedSurfaceGenus(const TriMesh& mesh);

// The shortest non-separating cycle of a closed manifold oriented mesh of genus >= 1, as a
// closed vertex list (consecutive vertices share an edge, last joins first). length (mm) and
// rootsSearched are filled when not null. Throws tubemap::Error for genus 0.
std::vector<Index> ShortestNonSeparatingCycle(
  const TriMesh& mesh, double* length = nullptr, Index* rootsSearched = nullptr);
}

#endif
