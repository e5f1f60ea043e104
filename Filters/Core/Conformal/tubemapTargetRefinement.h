// SPDX-License-Identifier: BSD-3-Clause
// Internal to the target triangulation (tubemapTargetTriangulation.h): quality refinement of the
// constrained Delaunay triangulation of the polygon (Ruppert/Chew: circumcentres of bad
// triangles, off-centres and equilateral apexes where a circumcentre encroaches the boundary),
// boundary splitting (SplitBoundary, tubemapTargetBoundarySplitting.cxx) and chord splitting
// (SplitChords). One object per triangulation: construct, Run(), then read the boundary
// subsegments and bounds for the output.
#ifndef tubemapTargetRefinement_h
#define tubemapTargetRefinement_h

#include "tubemapTargetBoxGrid.h"
#include "tubemapTargetTriangulation.h"
#include "tubemapTargetTriangulator.h"

#include <utility>
#include <vector>

namespace tubemap
{
namespace target
{
class Refinement
{
public:
  // tr holds the constrained Delaunay triangulation of polygon (area2: twice its signed area;
  // lo, hi: its bounding box; meanEdge: its mean edge length); result receives the boundary
  // Steiner points.
  Refinement(const Polyline2& polygon, const TargetTriangulationOptions& options, double area2,
    const Vec2& lo, const Vec2& hi, double meanEdge, Triangulator& tr, TargetTriangulation& result);

  // Refines (progress from 0.35 to 0.95).
  void Run(const ProgressCallback& progress);

  // A boundary vertex on an input edge at parameter T (0: polygon[i], 1: polygon[i + 1]).
  struct OnEdge
  {
    double T;
    int V;
  };
  const Polyline2& Polygon;
  const Index N;
  const TargetTriangulationOptions& Options;
  const double Area2;
  Triangulator& Tr;
  TargetTriangulation& Result;
  // Boundary edges binned by their diametral circles (encroachment tests), and their lengths.
  BoxGrid BoundaryGrid;
  std::vector<double> BoundaryLength;
  std::vector<double> VertexH; // longer boundary edge at each polygon vertex
  double MinAngleBound = 0.0;  // MinAngleDegrees in radians
  double MaxEdge2 = 0.0;
  // Boundary subsegments (SplitBoundary): per input edge i, the boundary vertices on it by
  // increasing parameter; boundary Steiner vertices record their edge and parameter.
  std::vector<std::vector<OnEdge>> Sub;

private:
  // First boundary edge whose diametral lens (120 degrees) strictly contains q, or -1.
  Index Encroached(const Vec2& q) const;
  // Inserts q, located by walking from triangle start (on an unconstrained edge only when
  // allowEdge); false when it lies on a vertex, a boundary edge or outside.
  bool InsertAt(int start, const Vec2& q, bool allowEdge);
  bool IsBoundaryVertex(int v) const;
  // Grows the per-vertex flags to the vertices inserted since (interior ones).
  void MarkInterior();
  // Chords (interior edges between two boundary vertices) split at their midpoints. Done after
  // the quality refinement (which removes most chords on its own), so that midpoints of chords
  // between nearly collinear boundary vertices (flat ears) do not seed slivers; refinement then
  // runs again on the triangles around the midpoints.
  Index SplitChords();
  // Whether triangle t is too large or has too small an angle (input corners excepted).
  bool IsBad(int t) const;
  // Queues the triangles around vertex p (both ways round: p may be on the boundary).
  void QueueAround(int p);
  // Queues the triangles made since the last call.
  void QueueNewTriangles();
  // Empties the queue and queues every triangle.
  void RestartQueue();
  // Reused slots were touched too: requeues the triangles around the newest point.
  void RequeueAroundNewPoint();
  // One bad triangle t: its circumcentre, or what replaces it (boundary split, off-centre, apex).
  void RefineTriangle(int t);
  // The circumcentre encroaches (or is blocked): try points between the midpoint of the
  // shortest edge and the circumcentre, off-centre style, that encroach nothing and stay
  // at least 0.3 x the shortest edge from the vertices around them.
  bool InsertOffCentre(int t, const Vec2& cc);
  // Try the apex of the equilateral triangle on the boundary edge that blocks it. True when a
  // point was inserted.
  bool InsertApex(int t, Index enc);

  // Boundary splitting (tubemapTargetBoundarySplitting.cxx).
  // SplitBoundary: splits subsegment j of input edge i at its parameter midpoint (a point of the
  // input edge itself, computed from its ends). Refused below MinBoundarySplitFraction of the
  // input edge, so that small input angles cannot make it cascade.
  bool SplitSubsegment(Index i, std::size_t j);
  // The input edge and subsegment of the boundary edge (u, v).
  bool SubsegmentOf(int u, int v, Index& i, std::size_t& j) const;
  // Splits every subsegment whose diametral circle strictly contains q; returns how many.
  Index SplitEncroachedBy(const Vec2& q);
  // Splits the subsegments whose own triangle's apex lies in their diametral circle (Ruppert's
  // encroachment in a constrained Delaunay triangulation), until none is left.
  Index SplitEncroachedSubsegments();

  std::vector<std::pair<int, int>> Stack; // edges to legalize
  std::vector<char> BoundaryFlag;
  std::vector<Index> VertexEdge; // input edge of a boundary Steiner vertex
  std::vector<char> ApexTried;
  std::vector<std::pair<int, int>> Queue; // (triangle, stamp)
  std::size_t Head = 0;
  Index Steiner = 0;
  std::size_t LastTriangleCount = 0;
};
}
}

#endif
