// SPDX-License-Identifier: BSD-3-Clause
// Mesh checks used by the phantom's tests: topology, orientation, enclosed volume, winding
// number, and a grid-accelerated triangle-triangle self-intersection count. Test code only (the
// Surface part of the core owns the library's mesh validation).
#ifndef tubemapPhantomTestUtilities_h
#define tubemapPhantomTestUtilities_h

#include "tubemapTypes.h"

namespace tubemap
{
class ColonPhantom;
}

#include <string>
#include <utility>
#include <vector>

namespace tubemap
{
namespace phantomtest
{
// The default phantom, built once for all the tests of an executable.
const ColonPhantom& DefaultPhantom();

struct MeshTopology
{
  Index Vertices = 0;        // referenced vertices
  Index UnusedVertices = 0;  // vertices no triangle references
  Index Edges = 0;
  Index Faces = 0;
  Index BoundaryEdges = 0;     // edges with one triangle
  Index NonManifoldEdges = 0;  // edges with more than two triangles
  Index InconsistentEdges = 0; // interior edges traversed the same way by both triangles
  Index NonManifoldVertices = 0; // vertices whose triangles do not form one closed fan
  Index DegenerateFaces = 0;     // repeated vertex index
  Index Components = 0;          // connected through shared edges
  Index EulerCharacteristic() const { return Vertices - Edges + Faces; }
};

MeshTopology AnalyzeTopology(const TriMesh& mesh);

// gtest expectations: one closed, manifold, consistently and outward oriented genus-0 surface
// without degenerate faces or unused vertices (every phantom surface, supine or prone).
void ExpectClosedGenus0(const TriMesh& mesh);

// Signed enclosed volume (positive for outward normals), mm^3.
double SignedVolume(const TriMesh& mesh);

// Generalized winding number of the closed mesh around p (1 inside, 0 outside).
double WindingNumber(const TriMesh& mesh, const Vec3& p);

// Pairs of triangles that intersect other than along their shared vertices or edge; counts at
// most maxPairs and returns them.
std::vector<std::pair<Index, Index>> SelfIntersections(const TriMesh& mesh, Index maxPairs = 100);

// Trilinear interpolation of a volume (i fastest) at continuous index coordinates.
double Trilinear(const std::vector<float>& volume, const Index dims[3], const Vec3& ijk);
}
}

#endif
