// SPDX-License-Identifier: BSD-3-Clause
// Half-edge connectivity of an oriented triangle mesh, and the topology checks the Surface
// part needs before it cuts a mesh. Internal helper (namespace tubemap::surface).
//
// Half-edge h = 3 f + k runs from Triangles[f][k] to Triangles[f][(k + 1) % 3], so faces, next
// and previous half-edges are implicit; only twins and the per-vertex lists are stored.
// Orientation convention: a face (a, b, c) is counter-clockwise seen from the side its normal
// (b - a) x (c - a) points to, i.e. from outside for an outward-oriented closed mesh.
#ifndef tubemapSurfaceHalfEdges_h
#define tubemapSurfaceHalfEdges_h

#include "tubemapTypes.h"

#include <vector>

namespace tubemap
{
namespace surface
{
class HalfEdges
{
public:
  // Builds the connectivity. Throws tubemap::Error when a triangle has an index out of range or
  // a repeated index, or when a directed edge occurs twice (the mesh is not consistently
  // oriented, or an edge has more than two faces).
  explicit HalfEdges(const TriMesh& mesh);

  Index NumberOfVertices() const { return static_cast<Index>(this->OutStart.size()) - 1; }
  Index NumberOfHalfEdges() const { return static_cast<Index>(this->TwinOf.size()); }
  Index NumberOfBoundaryHalfEdges() const { return this->Boundary; }

  static Index Face(Index h) { return h / 3; }
  static Index Next(Index h) { return h % 3 == 2 ? h - 2 : h + 1; }
  static Index Prev(Index h) { return h % 3 == 0 ? h + 2 : h - 1; }
  Index Origin(Index h) const { return (*this->Tris)[h / 3][h % 3]; }
  Index Target(Index h) const { return this->Tgt[h]; }
  // The opposite half-edge, -1 on a boundary.
  Index Twin(Index h) const { return this->TwinOf[h]; }

  // Next outgoing half-edge counter-clockwise around Origin(h); -1 when h's face is the last
  // one before a boundary.
  Index RotateCCW(Index h) const { return this->TwinOf[Prev(h)]; }
  // Next outgoing half-edge clockwise around Origin(h); -1 at a boundary.
  Index RotateCW(Index h) const
  {
    const Index t = this->TwinOf[h];
    return t < 0 ? -1 : Next(t);
  }

  // Outgoing half-edges of vertex v (unordered).
  const Index* OutBegin(Index v) const { return this->Out.data() + this->OutStart[v]; }
  const Index* OutEnd(Index v) const { return this->Out.data() + this->OutStart[v + 1]; }
  Index Valence(Index v) const { return this->OutStart[v + 1] - this->OutStart[v]; }

  // The half-edge from -> to, -1 if there is none.
  Index Find(Index from, Index to) const;

private:
  const std::vector<Triangle>* Tris;
  std::vector<Index> Tgt; // target vertex per half-edge (avoids the divisions on hot paths)
  std::vector<Index> TwinOf;
  std::vector<Index> OutStart;
  std::vector<Index> Out;
  Index Boundary = 0;
};

// Checks that `mesh` is a single closed, edge- and vertex-manifold, consistently oriented
// triangle surface whose every point is used and finite, and returns its genus. Throws
// tubemap::Error naming the first problem found ("mesh is empty", "open boundary: 12 boundary
// edges", "2 components", "vertex 17 is non-manifold", "12 unreferenced points", ...).
// `what` names the input in messages (e.g. "mesh").
Index CheckClosedSurface(const TriMesh& mesh, const HalfEdges& he, const char* what = "mesh");

// Sum of triangle areas (mm^2) of the faces listed.
double FacesArea(const TriMesh& mesh, const std::vector<Index>& faces);
}
}

#endif
