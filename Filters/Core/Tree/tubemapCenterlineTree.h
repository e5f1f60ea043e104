// SPDX-License-Identifier: BSD-3-Clause
// The centerline TREE of a branching tube (issue 25): segments (branches) meeting at junctions,
// built from a set of 3D polylines in either of two formats.
//
//   - SHARED PREFIX (VMTK's centerline format as it is): every polyline runs from one source
//     point to one outlet, and polylines share their first part (points equal, or within the
//     junction tolerance). Polylines are inserted one after the other: a new polyline follows
//     the tree from the source while each of its points is within the tolerance of the branch
//     it follows (closest point searched forward along that branch, so a branch that later
//     comes back near itself is not mistaken for the way on); at the end of a branch it goes
//     on into the child it is nearest (within the tolerance). Where it first leaves the
//     tolerance, a junction is placed at the closest point on the branch of its last point
//     inside the tolerance (the branch is split there; a point is inserted unless an existing
//     one is within 1e-9 of the branch length), and the rest of the polyline becomes a new
//     child, starting at the junction. The shared parts keep the points of the polyline that
//     was inserted first (input order), not an average.
//   - GRAPH: polylines whose END points meet (within the tolerance); they may be given in any
//     direction. End points are clustered (single linkage within the tolerance) into nodes at
//     the cluster's mean; each polyline's ends are moved onto its nodes. Chains through nodes
//     of degree 2 are joined into one segment. An end point on the interior of another
//     polyline is NOT a junction (the pieces are then reported as disconnected).
//     Polylines given the other way (from the outlets to the source: all LAST points within
//     the tolerance of polyline 0's last point, the first points not) are reversed first.
//   - AUTO (default): shared prefix when there are at least two polylines and all first (or
//     all last) points lie within the tolerance of polyline 0's, otherwise graph. A clean
//     graph given as a star (every polyline starting at the centre) reads the same either way,
//     except where two of its branches leave the centre within the tolerance of each other
//     over more than the tolerance of arc length: shared prefix then merges their first part.
//     Pass Graph to rule that out (the random trees of the tests do).
//
// The tree is rooted: the root node is the source (shared prefix) or, for a graph, the node of
// polyline 0's first point if it is an end (degree 1), else the first end node in input order.
// Segments are oriented away from the root and stored parents first (breadth first), so
// Segments[s].Parent < s. Every segment has at least 2 points, no two consecutive ones equal
// (repeated input points are dropped), its first point is exactly its start node's position
// and its last point exactly its end node's.
//
// Errors (tubemap::Error, message naming the polyline): no polylines; a polyline with fewer
// than 2 points or zero length; a non-finite coordinate; a radius array of the wrong size or a
// negative / non-finite radius; some polylines with a radius and others without; a negative or
// non-finite tolerance; a cycle (graph: a polyline whose two ends meet, or one that closes a
// loop); disconnected pieces (the number of pieces); a shared-prefix polyline that never
// leaves another (it ends inside the tolerance of the tree, e.g. a duplicate) or that goes on
// past the end of an outlet; a tolerance that merges every end point into one node, or the two
// ends of one polyline that are farther apart than it.
#ifndef tubemapCenterlineTree_h
#define tubemapCenterlineTree_h

#include "tubemapTypes.h"

#include <string>
#include <vector>

namespace tubemap
{
// One input polyline: points in order, Radius empty or one per point (VMTK's
// MaximumInscribedSphereRadius).
struct CenterlinePolyline
{
  Polyline3 Points;
  std::vector<double> Radius;
};

enum class CenterlineTreeFormat
{
  Auto,
  SharedPrefix,
  Graph
};

struct CenterlineTreeOptions
{
  CenterlineTreeFormat Format = CenterlineTreeFormat::Auto;
  // mm; < 0: automatic, 1e-3 of the bounding box diagonal of all points.
  double JunctionTolerance = -1.0;
};

struct CenterlineTreeNode
{
  Vec3 Position = Vec3::Zero();
  Index Parent = -1;          // the segment ending here; -1 at the root
  std::vector<Index> Children; // segments starting here, in creation order
};

struct CenterlineTreeSegment
{
  Polyline3 Points;           // from StartNode's position to EndNode's
  std::vector<double> Radius; // empty (no radius given) or one per point
  Index StartNode = 0;
  Index EndNode = 0;
  Index Parent = -1;          // segment ending at StartNode; -1 for segments at the root
  // Input polylines that run along this segment (shared prefix: every polyline through it;
  // graph: the polylines joined into it, in order from the start).
  std::vector<Index> SourcePolylines;
};

struct CenterlineTree
{
  std::vector<CenterlineTreeNode> Nodes; // Nodes[0] is the root
  std::vector<CenterlineTreeSegment> Segments; // parents before children
  CenterlineTreeFormat Format = CenterlineTreeFormat::Graph; // the format used (never Auto)
  double JunctionTolerance = 0.0; // the tolerance used (mm)

  // Nodes with more than one child, or the root with more than one.
  Index JunctionCount() const;
  // Segments with no children (each ends at a branch end).
  Index LeafCount() const;
  // The children of segment s (the segments starting at its end node).
  const std::vector<Index>& ChildSegments(Index s) const
  {
    return this->Nodes[this->Segments[s].EndNode].Children;
  }
};

CenterlineTree BuildCenterlineTree(
  const std::vector<CenterlinePolyline>& polylines, const CenterlineTreeOptions& options = {});

// Throws tubemap::Error unless `tree` satisfies the invariants listed above (node and segment
// links consistent, parents first, end points equal to node positions, >= 2 distinct points,
// finite coordinates, radius sizes). `what` names it in messages.
void ValidateCenterlineTree(
  const CenterlineTree& tree, const std::string& what = "centerline tree");

// Sum of the segments' 3D polyline lengths (mm).
double TreeLength(const CenterlineTree& tree);
}

#endif
