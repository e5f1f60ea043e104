// SPDX-License-Identifier: BSD-3-Clause
// Harmonic map between rectangles, point location, fold repair, quality metrics, straightened
// map.
#include "tubemapConformalTestMeshes.h"
#include "tubemapFoldRepair.h"
#include "tubemapFoldUntangling.h"
#include "tubemapHarmonicMap.h"
#include "tubemapMapQuality.h"
#include "tubemapPlanarTriangleLocator.h"
#include "tubemapStraightenedMaps.h"
#include "tubemapTargetTriangulation.h"
#include "tubemapConstants.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

using namespace tubemap;

namespace
{
// A refined triangulation of the rectangle [0, w] x [0, h] with 8 x 3 boundary points per unit.
TargetTriangulation RectangleMesh(double w, double h)
{
  Polyline2 poly;
  const int nx = 24, ny = 7;
  for (int i = 0; i < nx; ++i)
  {
    poly.emplace_back(w * i / nx, 0.0);
  }
  for (int j = 0; j < ny; ++j)
  {
    poly.emplace_back(w, h * j / ny);
  }
  for (int i = nx; i > 0; --i)
  {
    poly.emplace_back(w * i / nx, h);
  }
  for (int j = ny; j > 0; --j)
  {
    poly.emplace_back(0.0, h * j / ny);
  }
  TargetTriangulationOptions o;
  o.MaxEdgeLength = 0.5 * w / nx;
  return TriangulateTargetPolygon(poly, o);
}

Polyline2 Planar(const TriMesh& m)
{
  Polyline2 p(m.Points.size());
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    p[i] = m.Points[i].head<2>();
  }
  return p;
}

// Fixed flags of the rectangle's vertices: its boundary vertices (the first ones) fixed.
std::vector<char> BoundaryFixed(const TargetTriangulation& d2)
{
  std::vector<char> fixed(d2.Mesh.Points.size(), 0);
  std::fill(fixed.begin(), fixed.begin() + d2.BoundaryVertexCount, 1);
  return fixed;
}
}

TEST(ConformalHarmonicMap, ReproducesAnAffineMapBetweenRectangles)
{
  // D2 (a 3 x 1 rectangle with an irregular interior) and D1 = A D2 + b (another rectangle,
  // sheared and rotated: any affine image). With the boundary moved by the affine map, the
  // mean-value harmonic map must be that affine map everywhere (linear precision).
  const TargetTriangulation d2 = RectangleMesh(3.0, 1.0);
  const Polyline2 pos = Planar(d2.Mesh);
  Eigen::Matrix2d A;
  A << 2.5, 0.7, -0.3, 0.4;
  const Vec2 b(10.0, -3.0);
  std::vector<char> fixed(pos.size(), 0);
  Polyline2 target(pos.size());
  for (std::size_t i = 0; i < pos.size(); ++i)
  {
    fixed[i] = i < static_cast<std::size_t>(d2.BoundaryVertexCount);
    target[i] = A * pos[i] + b;
  }
  ASSERT_GT(pos.size(), static_cast<std::size_t>(d2.BoundaryVertexCount) + 100);
  const Polyline2 h = MeanValueHarmonicMap(d2.Mesh.Triangles, pos, fixed, target);
  double err = 0;
  for (std::size_t i = 0; i < pos.size(); ++i)
  {
    err = std::max(err, (h[i] - target[i]).norm());
  }
  EXPECT_LT(err, 1e-9);
  // And a point located in the mapped mesh has the barycentric coordinates of its preimage.
  const PlanarTriangleLocator loc(h, d2.Mesh.Triangles);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int k = 0; k < 200; ++k)
  {
    const Vec2 p(3.0 * U(rng), U(rng));
    const PlanarTriangleLocator::Hit hit = loc.Locate(A * p + b);
    ASSERT_GE(hit.Triangle, 0);
    EXPECT_EQ(hit.Outside, 0.0);
    const Triangle& t = d2.Mesh.Triangles[hit.Triangle];
    const Vec2 back = hit.Barycentric[0] * pos[t[0]] + hit.Barycentric[1] * pos[t[1]] +
      hit.Barycentric[2] * pos[t[2]];
    EXPECT_LT((back - p).norm(), 1e-9);
  }
}

TEST(ConformalHarmonicMap, NonAffineBoundaryOntoConvexPolygonHasNoFolds)
{
  // Tutte / Floater: positive weights and a convex boundary give a bijection, whatever the
  // (order-preserving) boundary correspondence.
  const TargetTriangulation d2 = RectangleMesh(3.0, 1.0);
  const Polyline2 pos = Planar(d2.Mesh);
  const Index nb = d2.BoundaryVertexCount;
  std::vector<char> fixed(pos.size(), 0);
  Polyline2 target(pos.size(), Vec2::Zero());
  for (Index i = 0; i < nb; ++i)
  {
    fixed[i] = 1;
    // Squeeze the boundary parameter strongly towards one end, then put it on a circle.
    const double s = std::pow(static_cast<double>(i) / nb, 2.5);
    target[i] = Vec2(std::cos(2 * Pi * s), std::sin(2 * Pi * s));
  }
  const Polyline2 h = MeanValueHarmonicMap(d2.Mesh.Triangles, pos, fixed, target);
  EXPECT_EQ(CountFoldedTriangles(d2.Mesh.Triangles, h, 1), 0);
}

TEST(ConformalHarmonicMap, RefusesBadInput)
{
  const TargetTriangulation d2 = RectangleMesh(2.0, 1.0);
  Polyline2 pos = Planar(d2.Mesh);
  std::vector<char> none(pos.size(), 0);
  EXPECT_THROW(MeanValueHarmonicMap(d2.Mesh.Triangles, pos, none, pos), Error);
  std::vector<char> shortFlags(pos.size() - 1, 1);
  EXPECT_THROW(MeanValueHarmonicMap(d2.Mesh.Triangles, pos, shortFlags, pos), Error);
  std::vector<char> fixed(pos.size(), 1);
  pos[3].x() = std::nan("");
  EXPECT_THROW(MeanValueHarmonicMap(d2.Mesh.Triangles, pos, fixed, pos), Error);
}

TEST(ConformalFoldRepair, UntanglesAFoldedGrid)
{
  const TargetTriangulation d2 = RectangleMesh(3.0, 1.0);
  Polyline2 pos = Planar(d2.Mesh);
  const Index nb = d2.BoundaryVertexCount;
  const std::vector<char> fixed = BoundaryFixed(d2);
  // Throw a few interior vertices across their neighbours.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-0.15, 0.15);
  for (std::size_t i = nb; i < pos.size(); i += 37)
  {
    pos[i] += Vec2(U(rng), U(rng));
  }
  const Index before = CountFoldedTriangles(d2.Mesh.Triangles, pos, 1);
  ASSERT_GT(before, 0);
  const FoldRepairResult r = RepairFoldsLocally(d2.Mesh.Triangles, pos, fixed, 1);
  EXPECT_EQ(r.FoldedBefore, before);
  EXPECT_EQ(r.FoldedAfter, 0);
  EXPECT_EQ(CountFoldedTriangles(d2.Mesh.Triangles, pos, 1), 0);
  EXPECT_GT(r.MovedVertices, 0);
  // Boundary untouched.
  for (Index i = 0; i < nb; ++i)
  {
    EXPECT_EQ(pos[i], d2.Mesh.Points[i].head<2>());
  }
}

TEST(ConformalFoldUntangling, InflatesACrushedRegionAndKeepsTheBoundary)
{
  // A conformal map crushes a thin protrusion to triangles of 1e-14 of the mean area (the
  // TotalSegmentator CT): not folded, but they show nothing. Collapse the interior vertices of a
  // patch of the grid onto one point (plus round-off) and untangle with the grid's own shapes as
  // reference: no triangle may stay below DegenerateRelativeArea x the mean area, and none fold.
  const TargetTriangulation d2 = RectangleMesh(3.0, 1.0);
  Polyline2 pos = Planar(d2.Mesh);
  const Index nb = d2.BoundaryVertexCount;
  const std::vector<char> fixed = BoundaryFixed(d2);
  const std::vector<Triangle>& tris = d2.Mesh.Triangles;
  std::vector<Eigen::Matrix2d> reference(tris.size());
  for (std::size_t f = 0; f < tris.size(); ++f)
  {
    reference[f].col(0) = pos[tris[f][1]] - pos[tris[f][0]];
    reference[f].col(1) = pos[tris[f][2]] - pos[tris[f][0]];
  }
  const Vec2 centre(1.5, 0.5);
  Index crushed = 0;
  for (std::size_t i = nb; i < pos.size(); ++i)
  {
    if ((pos[i] - centre).norm() < 0.25)
    {
      pos[i] = centre + 1e-9 * (pos[i] - centre);
      ++crushed;
    }
  }
  ASSERT_GT(crushed, 3);
  double mean = 0;
  for (const Triangle& t : tris)
  {
    mean += std::abs(SignedArea(pos, t));
  }
  mean /= static_cast<double>(tris.size());
  const auto smallest = [&]() {
    double m = std::numeric_limits<double>::infinity();
    for (const Triangle& t : tris)
    {
      m = std::min(m, SignedArea(pos, t));
    }
    return m;
  };
  ASSERT_LT(smallest(), 1e-12 * mean);
  ASSERT_EQ(CountFoldedTriangles(tris, pos, 1), 0);
  const FoldUntangleResult r = UntangleFolds(tris, pos, fixed, 1, reference);
  EXPECT_EQ(r.FoldedBefore, 0);
  EXPECT_GT(r.DegenerateBefore, 0);
  EXPECT_EQ(r.DegenerateAfter, 0);
  EXPECT_EQ(r.FoldedAfter, 0);
  EXPECT_EQ(CountFoldedTriangles(tris, pos, 1), 0);
  EXPECT_GT(smallest(), FoldUntangleOptions().DegenerateRelativeArea * mean);
  for (Index i = 0; i < nb; ++i)
  {
    EXPECT_EQ(pos[i], d2.Mesh.Points[i].head<2>());
  }
  // With the floor off, crushed triangles are left as they are (only folds are work).
  Polyline2 again = Planar(d2.Mesh);
  for (std::size_t i = nb; i < again.size(); ++i)
  {
    if ((again[i] - centre).norm() < 0.25)
    {
      again[i] = centre + 1e-9 * (again[i] - centre);
    }
  }
  FoldUntangleOptions off;
  off.DegenerateRelativeArea = 0;
  const FoldUntangleResult r0 = UntangleFolds(tris, again, fixed, 1, reference, off);
  EXPECT_EQ(r0.Patches, 0);
  EXPECT_EQ(r0.MovedVertices, 0);
}

TEST(ConformalMapQuality, SimilarityShearAndFlip)
{
  // A 3D surface (a bent strip) mapped isometrically is distortion-free; a shear has the
  // analytic ratio of singular values; a reflected triangle is counted as flipped.
  const conformal_test::SlicedDisk d = conformal_test::CutCylinder(12, 6, 1.0, 2.0);
  // Unroll the cylinder: (angle * r, z) is an isometry of each flat facet only approximately,
  // so use the facets' own flat development instead: a planar mesh lifted to 3D by a rotation.
  TriMesh flat = d.Mesh;
  Polyline2 map(flat.Points.size());
  Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  for (std::size_t i = 0; i < flat.Points.size(); ++i)
  {
    const int k = static_cast<int>(i % 13), j = static_cast<int>(i / 13);
    const Vec2 p(0.3 * k + 0.05 * j, 0.4 * j);
    map[i] = 2.0 * p; // a similarity of the planar mesh
    flat.Points[i] = R * Vec3(p.x(), p.y(), 0.0);
  }
  MapQuality q = ComputeMapQuality(flat, map);
  EXPECT_EQ(q.FlippedTriangles, 0);
  EXPECT_NEAR(q.MaxDistortion, 1.0, 1e-12);
  EXPECT_NEAR(q.MeanDistortion, 1.0, 1e-12);
  EXPECT_NEAR(q.MeanAbsLogAreaRatio, 0.0, 1e-12);
  // Shear (x, y) -> (x + 0.5 y, y): singular value ratio ((1 + sqrt(1.0625 + ...)))/...
  Eigen::Matrix2d S;
  S << 1.0, 0.5, 0.0, 1.0;
  Polyline2 sheared(map.size());
  for (std::size_t i = 0; i < map.size(); ++i)
  {
    sheared[i] = S * map[i];
  }
  q = ComputeMapQuality(flat, sheared);
  const Eigen::JacobiSVD<Eigen::Matrix2d> svd(S);
  const double ratio = svd.singularValues()[0] / svd.singularValues()[1];
  EXPECT_NEAR(q.MaxDistortion, ratio, 1e-12);
  EXPECT_NEAR(q.MeanDistortion, ratio, 1e-12);
  // Fold one triangle by moving an interior vertex across.
  Polyline2 folded = map;
  folded[2 * 13 + 5] += Vec2(0.0, 2.0);
  q = ComputeMapQuality(flat, folded, 1);
  EXPECT_GT(q.FlippedTriangles, 0);
  EXPECT_THROW(ComputeMapQuality(flat, Polyline2(3)), Error);
}

TEST(ConformalStraightenedMaps, RadiusStraightenedStrip)
{
  // D1 = [0, 10] x [0, 2]; skeleton of length 100 with radius 5 + s / 20.
  Polyline2 rect = { Vec2(0, 0), Vec2(10, 0), Vec2(10, 2), Vec2(0, 2), Vec2(5, 1), Vec2(2.5, 1.5) };
  std::vector<double> s, r;
  for (int i = 0; i <= 10; ++i)
  {
    s.push_back(10.0 * i);
    r.push_back(5.0 + 0.5 * i);
  }
  const Polyline2 out = RadiusStraightenedMap(rect, 10.0, 2.0, s, r);
  EXPECT_LT((out[0] - Vec2(0, -5)).norm(), 1e-12);
  EXPECT_LT((out[1] - Vec2(100, -10)).norm(), 1e-12);
  EXPECT_LT((out[2] - Vec2(100, 10)).norm(), 1e-12);
  EXPECT_LT((out[3] - Vec2(0, 5)).norm(), 1e-12);
  EXPECT_LT((out[4] - Vec2(50, 0)).norm(), 1e-12);
  EXPECT_LT((out[5] - Vec2(25, 0.5 * 6.25)).norm(), 1e-12);
  EXPECT_THROW(RadiusStraightenedMap(rect, 10.0, 2.0, { 0.0 }, { 1.0 }), Error);
  EXPECT_THROW(RadiusStraightenedMap(rect, 10.0, 2.0, { 0.0, 0.0 }, { 1.0, 1.0 }), Error);
  EXPECT_THROW(RadiusStraightenedMap(rect, 10.0, 2.0, { 0.0, 1.0 }, { 1.0, -1.0 }), Error);
  EXPECT_THROW(RadiusStraightenedMap(rect, 0.0, 2.0, s, r), Error);
}
