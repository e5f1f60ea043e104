// SPDX-License-Identifier: BSD-3-Clause
// Untangling of folded triangles in a planar map with a fixed (possibly non-convex) boundary:
// the repair of last resort of the composed map f = phi2^-1 o h o phi1 (tubemapSurfaceToTarget.h).
//
// Why it is needed: f places every surface vertex exactly where the (bijective) piecewise-linear
// map phi2^-1 o h sends it, but a surface triangle is straight between its three images, so it
// can fold where that map bends strongly inside the triangle. On the phantom that happens where
// the boundary placement pinched the ribbon to keep it simple (shrink factors down to 0.0075):
// 429 of 74,616 triangles, 140 of them left by the local kernel repair (tubemapFoldRepair.h).
// A Tutte / mean-value re-embedding is no remedy there: the target polygon is not convex, so
// Floater's theorem does not apply.
//
// Method (documented choice): the regularized untangling functional of Garanzha, Kaporin,
// Kudryavtseva, Protais, Ray and Sokolov ("Foldover-free maps in 50 lines of code", ACM TOG
// 2021), minimised over growing patches around the remaining folds. Each triangle t has a
// reference shape R_t (two edge vectors, given by the caller: for the composed map, the surface
// triangle's D1 shape mapped by the Jacobian of phi2^-1 o h at its centroid, so it is positively
// oriented and has the local anisotropy the map asks for) and a Jacobian J = X R_t^-1 from
// reference to current edges X; with d = det J and chi(d, eps) = (d + sqrt(eps^2 + d^2)) / 2 > 0,
//   E = sum_t [ (1 - theta) |J|_F^2 / chi(d) + theta (d^2 + 1) / chi(d) ],  theta = 1/128
// (each triangle weighs the same, unlike the paper's area weights: see the .cxx),
// is finite for every configuration (folded ones included) and becomes a barrier against
// d <= 0 as eps -> 0. It is minimised by L-BFGS for a decreasing sequence of eps (their update
// rule), with the patch's outer vertices and the map's boundary vertices fixed. A patch starts
// as the Rings-ring neighbourhood of a connected group of folds; while folds remain inside it
// the patch is grown (doubling the rings) up to MaxRings. The result is checked: folds that
// remain are reported, never hidden. It cannot succeed where no fold-free straight-line
// embedding exists (e.g. a triangle whose three vertices are fixed and folded, or an interior
// edge between two boundary vertices whose segment leaves the polygon).
//
// Input: triangles, positions (in place), fixed flags per vertex (the boundary), the expected
// orientation (+1 counter-clockwise, -1 clockwise), and per triangle the reference edge matrix
// (columns: edge 0->1 and edge 0->2, in the frame of pos, with the expected orientation). Every
// triangle of a patch needs a usable reference (finite, with the expected orientation); a patch
// holding an unusable one is not optimised, so the caller supplies a fallback shape there (the
// composition uses the 3D triangle's own shape).
// Cost: proportional to the patch sizes. Throws tubemap::Error on size mismatches or
// non-finite positions. A patch whose optimisation does not reduce its folds is restored.
#ifndef tubemapFoldUntangling_h
#define tubemapFoldUntangling_h

#include "tubemapTypes.h"

#include <Eigen/Core>

#include <vector>

namespace tubemap
{
struct FoldUntangleOptions
{
  int Rings = 3;         // initial patch: this many rings of triangles around each fold group
  int MaxRings = 24;     // largest patch tried (rings double: 3, 6, 12, 24)
  int MaxOuterIterations = 30;  // eps decreases
  int MaxInnerIterations = 200; // L-BFGS iterations per eps
  Index MaxPatchVertices = 20000; // a larger patch is not optimised (bounds the cost)
  // Total work, in triangle-energy evaluations per triangle of the whole map (all patches, all
  // iterations): 1000 x 74,616 triangles is about 2 s on the phantom. Deterministic.
  double WorkPerTriangle = 1000.0;
  // ... but at least this many (about 5 s): the TotalSegmentator CT's 12.5k-face surface starts
  // with 269 folds and 39 crushed triangles and needs more than 2e7 (it stopped with 44 left).
  double MinimumWork = 2e8;
  // A triangle whose oriented area is at most this fraction of its reference area (times the
  // map's overall ratio of area to reference area; the mean map area where its reference is
  // unusable) is treated like a fold (a patch grows around it and must remove it): a conformal
  // map crushes a thin protrusion of the surface exponentially, to triangles of 1e-14 of the
  // mean area measured on a CT's extracted colon, which show nothing of the wall; a triangle
  // whose reference is itself a sliver is not. 0 = only true folds.
  // (tubemapMapDefects reports "zero_area_triangles" at 1e-8 against the 3D area; this is
  // stricter so that a repaired map passes that check with a margin.)
  double DegenerateRelativeArea = 1e-6;
};

struct FoldUntangleResult
{
  Index FoldedBefore = 0;
  Index FoldedAfter = 0;
  Index DegenerateBefore = 0; // not folded, but at most DegenerateRelativeArea x mean |area|
  Index DegenerateAfter = 0;
  Index MovedVertices = 0;
  int Patches = 0;  // patch optimisations run (all groups, all growth steps)
  int LargestRings = 0;
  bool OutOfWork = false; // stopped by WorkPerTriangle with folds left
};

FoldUntangleResult UntangleFolds(const std::vector<Triangle>& triangles, Polyline2& pos,
  const std::vector<char>& fixed, int orientationSign,
  const std::vector<Eigen::Matrix2d>& referenceEdges, const FoldUntangleOptions& options = {});
}

#endif
