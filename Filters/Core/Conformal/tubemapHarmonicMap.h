// SPDX-License-Identifier: BSD-3-Clause
// Harmonic maps of planar triangle meshes with mean-value weights (Floater 2003) and Dirichlet
// boundary conditions.
//
// Why mean-value weights: they are positive for every triangulation, so with the fixed vertices
// on a convex polygon, in boundary order, Tutte/Floater's theorem makes the map a bijection (no
// folded triangle; a triangle can only degenerate if an interior edge joins two boundary vertices
// on the same straight side). They also have linear precision: when the weights come from an
// embedded mesh whose fixed vertices are moved by an affine map, the result is that affine map
// exactly. The weights are computed from `weightPositions` with unsigned angles (always
// positive) and are not symmetric, so the system is solved with a general sparse LU.
#ifndef tubemapHarmonicMap_h
#define tubemapHarmonicMap_h

#include "tubemapSparseSolver.h"
#include "tubemapTypes.h"

#include <vector>

namespace tubemap
{
// triangles: the mesh (any orientation). weightPositions: one 2D position per vertex, used only
// to compute the weights. fixed: per vertex, nonzero for Dirichlet vertices. fixedPositions: per
// vertex; read only where fixed. solver: an LU-type solver factory (default MakeLUSolver).
// Returns a position per vertex (fixed ones copied).
// Throws tubemap::Error on size mismatches, non-finite input, coincident positions within a
// triangle, no fixed vertex, or a free vertex not connected to any fixed one (singular system).
Polyline2 MeanValueHarmonicMap(const std::vector<Triangle>& triangles,
  const Polyline2& weightPositions, const std::vector<char>& fixed,
  const Polyline2& fixedPositions, const SparseSolverFactory& solver = {});
}

#endif
