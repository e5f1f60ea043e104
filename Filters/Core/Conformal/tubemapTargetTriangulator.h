// SPDX-License-Identifier: BSD-3-Clause
// Internal to the target triangulation (tubemapTargetTriangulation.h): the triangle mesh being
// built (triangles with neighbours and constrained-edge flags, exact point location, flips and
// point insertion with Lawson legalization), and the steps that give the constrained Delaunay
// triangulation of the polygon before refinement: ear clipping, adjacency, Lawson flips.
// Decisions use the exact predicates of tubemapPredicates2D.h.
#ifndef tubemapTargetTriangulator_h
#define tubemapTargetTriangulator_h

#include "tubemapTypes.h"
#include "tubemapConstants.h"

#include <array>
#include <utility>
#include <vector>

namespace tubemap
{
namespace target
{
struct Tri
{
  std::array<int, 3> V;  // counter-clockwise
  std::array<int, 3> N;  // neighbour across the edge opposite V[k], -1 on the boundary
  std::array<char, 3> C; // edge opposite V[k] is a boundary (constrained) edge
  int Stamp = 0;
};

class Triangulator
{
public:
  Polyline2 P;
  Index NBoundary = 0;
  std::vector<Tri> T;
  std::vector<int> VertexTri; // one triangle per vertex
  Index Flips = 0;

  static int Index3(const Tri& t, int v)
  {
    return t.V[0] == v ? 0 : (t.V[1] == v ? 1 : 2);
  }
  // The index in t.N of the neighbour n (0 when n is not one).
  static int NeighbourIndex(const Tri& t, int n)
  {
    return t.N[2] == n ? 2 : (t.N[1] == n ? 1 : 0);
  }
  void SetNeighbour(int t, int old, int now);
  void Touch(int t);

  // Flips the edge opposite V[k] of triangle t. The quad must be strictly convex.
  void Flip(int t, int k);

  // Restores local Delaunay around vertex p (Lawson), starting from the edges opposite p.
  void Legalize(std::vector<std::pair<int, int>>& stack);

  // Inserts point index p strictly inside triangle t.
  void InsertInTriangle(int t, int p, std::vector<std::pair<int, int>>& stack);

  // Inserts point p on the boundary edge opposite V[k] of triangle t (SplitBoundary): t becomes
  // (a, b, p) and a new triangle (a, p, c), both with a boundary edge.
  void InsertOnBoundaryEdge(int t, int k, int p, std::vector<std::pair<int, int>>& stack);

  // The triangle t and index k such that the edge opposite V[k] joins a and b (either
  // direction); false when no triangle around a has it.
  bool FindEdge(int a, int b, int& tOut, int& kOut) const;

  // Inserts point p on the (non-constrained) edge opposite V[k] of triangle t.
  void InsertOnEdge(int t, int k, int p, std::vector<std::pair<int, int>>& stack);

  enum class WalkResult
  {
    Inside,
    OnEdge,
    OnVertex,
    Blocked
  };
  // Walks from triangle t towards point q; stops at a boundary edge (Blocked).
  WalkResult Locate(const Vec2& q, int& t, int& edge) const;
};


// Smallest angle of triangle (a, b, c) in radians; corner receives its vertex (0, 1, 2).
double MinAngle(const Vec2& a, const Vec2& b, const Vec2& c, int* corner = nullptr);

Vec2 Circumcenter(const Vec2& a, const Vec2& b, const Vec2& c);

// Ears of the simple polygon in counter-clockwise order (area2: twice its signed area; lo, hi:
// its bounding box; meanEdge: its mean edge length, the grid cell). Throws when no ear is found.
std::vector<std::array<int, 3>> ClipEars(
  const Polyline2& polygon, double area2, const Vec2& lo, const Vec2& hi, double meanEdge);

// Fills tr.T and tr.VertexTri from the ears: neighbours across shared edges, polygon edges
// constrained.
void ConnectEars(Triangulator& tr, const std::vector<std::array<int, 3>>& ears, Index n);

// Lawson flips of every unconstrained edge to the constrained Delaunay triangulation.
void FlipToDelaunay(Triangulator& tr, Index n);
}
}

#endif
