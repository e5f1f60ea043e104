// SPDX-License-Identifier: BSD-3-Clause
// Synthetic inputs for the conformal tests and benchmark: cut cylinders and frustums with
// analytic moduli, capped (randomly deformed) tubes sliced open like the paper's section 4.1
// (one face removed at each end of a Dijkstra path, cut along the path), and 2D ribbons around a
// skeleton whose boundary corresponds vertex for vertex with a sliced tube's boundary loop.
#ifndef tubemapConformalTestMeshes_h
#define tubemapConformalTestMeshes_h

#include "tubemapTypes.h"

#include <cstdint>
#include <vector>

namespace tubemap
{
namespace conformal_test
{
// A disk with its boundary loop and 4 corners in loop order; side 0 (c0 -> c1) and side 2 are
// the long sides (the cut), sides 1 and 3 the ends.
struct SlicedDisk
{
  TriMesh Mesh;
  std::vector<Index> Loop;
  std::vector<Index> Corners;
  // Per loop entry: the side it starts (0..3) and its parameter along the strip in [0, 1]:
  // for long sides the arc-length fraction along the cut path (0 at the c0/c3 end), for the ends
  // the fraction along the end side.
  std::vector<int> LoopSide;
  std::vector<double> LoopParameter;
};

// Cylinder of radius r and length L, `around` vertices per ring (regular polygon), `rings`
// rings, cut along a generator. Modulus (height / width) = ring perimeter / L.
SlicedDisk CutCylinder(int around, int rings, double radius, double length);

// Frustum with ring radii r1 (first ring) to r2 (last), axial height h, cut along a generator.
SlicedDisk CutFrustum(int around, int rings, double r1, double r2, double height);

// Shape of a capped tube: centerline, radius and caps.
struct TubeShape
{
  double Length = 10.0;       // along x before bending
  double Radius = 1.0;
  // Smooth random deformation (0 = straight circular tube). Seeded.
  double Bend = 0.0;          // centerline amplitude, multiples of Length
  double RadiusVariation = 0.0; // relative, along the tube and around it
  double Folds = 0.0;         // relative amplitude of haustra-like rings
  std::uint32_t Seed = 1;
};

// A deformed tube's shape in one expression: Length, Radius, Bend, RadiusVariation, Folds, Seed.
inline TubeShape DeformedTube(double length, double radius, double bend, double radiusVariation,
  double folds, std::uint32_t seed)
{
  return TubeShape{ length, radius, bend, radiusVariation, folds, seed }; // in member order
}

// Closed capped tube (genus 0): `around` vertices per ring, `rings` tube rings, `capRings`
// rings per hemispherical cap plus a pole vertex. gradedCaps: cap ring spacing shrinks
// geometrically towards the poles (so that a one-face hole at a pole is well resolved).
// Vertex 0 is the first pole, vertex 1 the last pole.
TriMesh CappedTube(const TubeShape& shape, int around, int rings, int capRings,
  bool gradedCaps = false);

// Slices a closed genus-0 mesh open like the paper: Dijkstra path from `start` to `end`, one
// face removed at each end (a face at the end vertex that does not contain the path's next
// vertex), cut along the path (its left side gets the duplicated vertices).
SlicedDisk SliceAlongShortestPath(const TriMesh& closed, Index start, Index end);

// The random colon-like tube of the surface-to-target tests (length 12, radius 1, bend 0.25,
// radius variation 0.35, folds 0.12, seeded), capped with 4 rings and sliced from pole to pole.
SlicedDisk RandomSlicedTube(std::uint32_t seed, int around = 16, int rings = 60);

// A ribbon of half-width halfWidth(s) around a random smooth skeleton of length `length`
// (seeded; maxTurn bounds the tangent's angle, radians), whose boundary corresponds vertex for
// vertex with disk.Loop: long-side vertices at their LoopParameter along the skeleton, offset
// by -/+ halfWidth (side 0 on the right of the skeleton so the polygon is counter-clockwise),
// end vertices evenly along the ends.
// The half-width varies as halfWidth (1 + widthVariation sin(2 pi waves s / length + phase)).
Polyline2 RibbonPolygon(const SlicedDisk& disk, double length, double halfWidth, double maxTurn,
  std::uint32_t seed, double widthVariation = 0.25, double waves = 2.0);

// Wiggly ribbon polygon with `perSide` vertices on each long side (and 2 on each end), e.g.
// 1400 x 30 mm with 1000 per side for the CDT tests.
Polyline2 WigglyRibbon(double length, double width, int perSide, std::uint32_t seed);

// Star-shaped random polygon (simple by construction).
Polyline2 RandomStarPolygon(int n, std::uint32_t seed);
}
}

#endif
