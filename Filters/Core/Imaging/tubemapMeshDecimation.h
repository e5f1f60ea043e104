// SPDX-License-Identifier: BSD-3-Clause
// Topology-preserving quadric edge-collapse decimation of a closed triangle mesh, and the
// largest connected component of a mesh (VTK-free, ITK-free).
//
// Why not vtkQuadricDecimation: on this project's shared 2-core machine it takes 9 s for the
// 256k-face contour of the phantom at 1.5 mm (vtkDecimatePro 7.6 s), so the 1.5-million-face
// contour of a 512 x 512 x 400 CT would take about a minute; it also does not promise to keep the
// surface manifold or its genus. This implementation takes about 1 s per million input faces.
//
// Method (Garland & Heckbert 1997): every vertex carries the area-weighted sum of the squared
// distances to the planes of its faces (a quadric); edges are collapsed cheapest first (a bucket
// queue on a logarithmic cost scale, greedy to within 1.1 % of the cost, stale entries skipped by
// vertex stamps) into the point that minimizes the summed quadric (or, when that
// 3 x 3 system is ill-conditioned or its solution lies farther than the edge's length from the
// edge's midpoint, the best of the two end points and the midpoint). A collapse is refused when
//   - the edge does not have exactly two faces, or an end point lies on a boundary;
//   - the link condition fails (the end points share a neighbour other than the two opposite
//     vertices: collapsing would pinch the surface or change its genus), or an opposite vertex
//     would be left with fewer than three edges;
//   - a surrounding face would flip (its normal turns by more than MaxNormalTurn, default 80
//     degrees), or the worst face quality (4 sqrt(3) area / sum of squared edges; 1 for an
//     equilateral triangle) around the edge would fall below MinTriangleQuality (default 0.4)
//     and below what it was before (so collapses that clean up the contour's slivers are
//     allowed). On the phantom's 580k-face contour at 1 mm decimated to 5 %, the smallest angle
//     is then 13.8 degrees (1st percentile 15.7) against 2.1 (8.7) with a bound of 0.05, for
//     30 % more time; the flying-edges contour itself has angles down to 0.
// Refused edges are retried whenever a neighbouring collapse changes them. The surface stays
// closed, manifold, consistently oriented and of the same genus; decimation stops at TargetFaces
// (or when no edge can be collapsed; the report says so).
// Input: a manifold, consistently oriented mesh (boundaries allowed but never collapsed), every
// point finite. Throws tubemap::Error for an index out of range, a non-finite point, or
// TargetFaces < 4. Aborted from the progress callback.
#ifndef tubemapMeshDecimation_h
#define tubemapMeshDecimation_h

#include "tubemapError.h"
#include "tubemapTypes.h"

#include <string>

namespace tubemap
{
struct DecimationOptions
{
  Index TargetFaces = 0;           // required, >= 4
  double MaxNormalTurn = 80.0;     // degrees
  double MinTriangleQuality = 0.4; // in [0, 1); equilateral = 1
};

struct DecimationReport
{
  Index InputFaces = 0;
  Index OutputFaces = 0;
  Index Collapses = 0;
  Index RefusedTopology = 0; // link condition / degree / boundary
  Index RefusedGeometry = 0; // flip or sliver
  bool ReachedTarget = false;
  double MaxQuadricError = 0.0; // largest accepted collapse cost, mm^2 (area weighted)
  std::string Summary() const;
};

TriMesh DecimateMesh(const TriMesh& mesh, const DecimationOptions& options,
  DecimationReport* report = nullptr, const ProgressCallback& progress = {});

// The faces of the largest piece (faces connected through shared vertices; the one with most
// faces) and the points they use,
// renumbered in order of first use. `pieces` receives the number of pieces.
TriMesh LargestComponent(const TriMesh& mesh, Index* pieces = nullptr);
}

#endif
