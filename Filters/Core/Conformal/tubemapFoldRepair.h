// SPDX-License-Identifier: BSD-3-Clause
// Folded (flipped) triangles of a planar map, and a local repair that moves free vertices into
// the kernel of their star.
//
// A triangle is folded when its signed area times `orientationSign` is <= 0 (degenerate
// triangles count as folded). `orientationSign` is the orientation every triangle should have:
// +1 for counter-clockwise, -1 for clockwise (a map that mirrors the input mesh).
//
// Repair (documented choice): Gauss-Seidel passes over the free vertices of folded triangles;
// each is moved to the centroid of the kernel of its star polygon (the region where all its
// triangles have the right orientation, the intersection of one half-plane per opposite edge).
// A vertex whose kernel is empty moves to the mean of its neighbours instead (a Laplacian step,
// which breaks dead-locks where tangled neighbours block each other) and its free neighbours
// join the active set, so the repaired region grows until it can be untangled. This is local and changes nothing away from
// the folds; it can fail (e.g. a folded triangle whose three vertices are all fixed), which the
// result reports. For convex fixed boundaries a global fallback exists: MeanValueHarmonicMap.
#ifndef tubemapFoldRepair_h
#define tubemapFoldRepair_h

#include "tubemapTypes.h"

#include <vector>

namespace tubemap
{
// Signed area of triangle t (positive when counter-clockwise).
double SignedArea(const Polyline2& pos, const Triangle& t);

// Number of folded triangles; if `folded` is given it receives one flag per triangle.
Index CountFoldedTriangles(const std::vector<Triangle>& triangles, const Polyline2& pos,
  int orientationSign, std::vector<char>* folded = nullptr);

struct FoldRepairResult
{
  Index FoldedBefore = 0;
  Index FoldedAfter = 0;
  Index MovedVertices = 0; // distinct vertices moved
  int Passes = 0;
};

// Repairs folds in place. fixed: per vertex, nonzero for vertices that must not move (the
// boundary). Stops when no fold is left or after maxPasses passes.
FoldRepairResult RepairFoldsLocally(const std::vector<Triangle>& triangles, Polyline2& pos,
  const std::vector<char>& fixed, int orientationSign, int maxPasses = 100);
}

#endif
