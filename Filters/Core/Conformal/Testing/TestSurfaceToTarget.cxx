// SPDX-License-Identifier: BSD-3-Clause
// The composed map f = phi2^-1 o h o phi1: no folds on random deformed tubes mapped onto random
// ribbons (with the default boundary-splitting target triangulation: >= 20 degrees over all of
// S2's triangles, boundary Steiner points exactly on D1's sides), the same without boundary
// splits, exactness on a case with a known answer, refused inputs.
#include "tubemapConformalTestMeshes.h"
#include "../../Common/Testing/tubemapTestSupport.h"
#include "tubemapSurfaceToTarget.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

using namespace tubemap;
using testsupport::ErrorMessage;

namespace
{
using conformal_test::RandomSlicedTube;

// The boundary correspondence of a map built with SplitBoundary: S2's boundary loop runs
// through the polygon vertices in order with Steiner points between them; each Steiner point
// of polygon edge k at parameter t lies, in D2', at (1 - t) D1(loop[k]) + t D1(loop[k + 1]),
// exactly on the side of D1's rectangle that holds both ends; in D2 it lies on a side of the
// target rectangle too (phi2 treats it as an ordinary boundary vertex). Returns the number of
// boundary Steiner points.
std::size_t CheckBoundarySteinerPoints(const conformal_test::SlicedDisk& d,
  const Polyline2& polygon, const SurfaceToTargetMap& m, const std::string& name)
{
  const Index n = static_cast<Index>(polygon.size());
  EXPECT_EQ(m.Target.BoundaryLoop.size(), n + m.Target.BoundarySteinerPoints.size()) << name;
  Index next = 0;
  for (const Index v : m.Target.BoundaryLoop)
  {
    if (v < n)
    {
      EXPECT_EQ(v, next) << name << ": polygon vertices out of order in the target loop";
      next = v + 1;
    }
  }
  EXPECT_EQ(next, n) << name;
  const double w1 = m.SurfaceFlow.Width, h1 = m.SurfaceFlow.Height;
  const double w2 = m.TargetFlow.Width, h2 = m.TargetFlow.Height;
  auto onSide = [](const Vec2& p, double w, double h, double tol) {
    return std::abs(p.x()) <= tol || std::abs(p.x() - w) <= tol || std::abs(p.y()) <= tol ||
      std::abs(p.y() - h) <= tol;
  };
  for (Index k = 0; k < n; ++k)
  {
    // Polygon vertices keep their correspondence: D2' position = D1 of surface vertex loop[k].
    EXPECT_EQ(m.DeformedTargetPositions[k], m.RectanglePositions[d.Loop[k]]) << name;
  }
  for (const auto& b : m.Target.BoundarySteinerPoints)
  {
    const Vec2 a = m.RectanglePositions[d.Loop[b.Edge]];
    const Vec2 c = m.RectanglePositions[d.Loop[(b.Edge + 1) % n]];
    const Vec2 q = m.DeformedTargetPositions[b.Vertex];
    EXPECT_LE((q - ((1.0 - b.Parameter) * a + b.Parameter * c)).norm(), 1e-12 * w1) << name;
    // Exactly on the side both ends share.
    EXPECT_TRUE((a.x() == c.x() && q.x() == a.x()) || (a.y() == c.y() && q.y() == a.y()))
      << name << ": boundary Steiner point " << b.Vertex << " is off D1's side";
    EXPECT_TRUE(onSide(m.TargetRectanglePositions[b.Vertex], w2, h2, 1e-9 * w2)) << name;
    EXPECT_TRUE(onSide(q, w1, h1, 0.0)) << name;
    // And in S2 exactly on its polygon edge.
    const Vec2 s = m.Target.Mesh.Points[b.Vertex].head<2>();
    EXPECT_EQ(s, (1.0 - b.Parameter) * polygon[b.Edge] + b.Parameter * polygon[(b.Edge + 1) % n])
      << name;
  }
  return m.Target.BoundarySteinerPoints.size();
}
}

TEST(ConformalSurfaceToTarget, RandomTubesOnRandomRibbonsHaveNoFolds)
{
  // Default options: the target triangulation splits boundary edges, so every triangle of S2
  // reaches the 20 degree bound (the ribbons have no input feature sharper than that).
  EXPECT_TRUE(SurfaceToTargetOptions().Triangulation.SplitBoundary);
  Index foldedBefore = 0, repaired = 0, outside = 0;
  std::size_t steiner = 0;
  double worstDistortion = 0, meanDistortion = 0, seconds = 0, minAngle = 180;
  const int cases = 100;
  for (int seed = 1; seed <= cases; ++seed)
  {
    const conformal_test::SlicedDisk d = RandomSlicedTube(static_cast<std::uint32_t>(seed));
    const Polyline2 ribbon = conformal_test::RibbonPolygon(d, 14.0, 0.9, 1.2, 1000u + seed);
    SurfaceToTargetMap m;
    ASSERT_NO_THROW(m = MapSurfaceToTarget(d.Mesh, d.Loop, d.Corners, ribbon)) << "seed " << seed;
    EXPECT_GE(m.Target.MinAngleDegrees, 20.0 - 1e-9) << "seed " << seed;
    minAngle = std::min(minAngle, m.Target.MinAngleDegrees);
    steiner += CheckBoundarySteinerPoints(d, ribbon, m, "seed " + std::to_string(seed));
    EXPECT_EQ(m.FoldedTriangles, 0) << "seed " << seed;
    EXPECT_EQ(m.Quality.FlippedTriangles, 0) << "seed " << seed;
    EXPECT_EQ(m.DeformedTargetFolds, 0) << "seed " << seed;
    EXPECT_EQ(m.SurfaceFlow.FoldedTriangles, 0) << "seed " << seed;
    EXPECT_LE(m.SurfaceFlow.CurvatureResidual, 1e-9);
    EXPECT_LE(m.TargetFlow.CurvatureResidual, 1e-9);
    // Boundary vertices land exactly on their polygon vertices.
    for (std::size_t k = 0; k < d.Loop.size(); ++k)
    {
      ASSERT_EQ(m.Positions[d.Loop[k]], ribbon[k]);
    }
    foldedBefore += m.FoldedTrianglesBeforeRepair;
    repaired += m.RepairedVertices;
    outside += m.PointsOutside;
    worstDistortion = std::max(worstDistortion, m.Quality.MaxDistortion);
    meanDistortion += m.Quality.MeanDistortion / cases;
    seconds += m.Seconds.Total;
  }
  std::printf("%d tubes: %lld folded triangles before repair, %lld vertices repaired, "
              "%lld located outside D2', mean distortion %.3f, worst %.2f, %.3f s per map; "
              "target min angle %.2f deg, %zu boundary Steiner points\n",
    cases, static_cast<long long>(foldedBefore), static_cast<long long>(repaired),
    static_cast<long long>(outside), meanDistortion, worstDistortion, seconds / cases, minAngle,
    steiner);
  // The case must split boundary edges, or it tests nothing new.
  EXPECT_GT(steiner, 0u);
}

TEST(ConformalSurfaceToTarget, WithoutBoundarySplitsTheTargetBoundaryIsThePolygon)
{
  // SplitBoundary = false: S2's boundary is the polygon edge for edge (the previous behaviour);
  // the map still has no fold, and the same inputs with the default get >= 20 degrees everywhere
  // where this one, with the boundary fixed, is allowed less.
  double minOff = 180, minOn = 180;
  for (int seed = 1; seed <= 10; ++seed)
  {
    const conformal_test::SlicedDisk d = RandomSlicedTube(static_cast<std::uint32_t>(seed));
    const Polyline2 ribbon = conformal_test::RibbonPolygon(d, 14.0, 0.9, 1.2, 1000u + seed);
    SurfaceToTargetOptions o;
    o.Triangulation.SplitBoundary = false;
    const SurfaceToTargetMap off = MapSurfaceToTarget(d.Mesh, d.Loop, d.Corners, ribbon, o);
    const SurfaceToTargetMap on = MapSurfaceToTarget(d.Mesh, d.Loop, d.Corners, ribbon);
    EXPECT_TRUE(off.Target.BoundarySteinerPoints.empty()) << "seed " << seed;
    ASSERT_EQ(off.Target.BoundaryLoop.size(), ribbon.size()) << "seed " << seed;
    for (std::size_t k = 0; k < ribbon.size(); ++k)
    {
      ASSERT_EQ(off.Target.BoundaryLoop[k], static_cast<Index>(k)) << "seed " << seed;
    }
    for (const SurfaceToTargetMap* m : { &off, &on })
    {
      EXPECT_EQ(m->FoldedTriangles, 0) << "seed " << seed;
      EXPECT_EQ(m->Quality.FlippedTriangles, 0) << "seed " << seed;
      EXPECT_EQ(m->DeformedTargetFolds, 0) << "seed " << seed;
      for (std::size_t k = 0; k < d.Loop.size(); ++k)
      {
        ASSERT_EQ(m->Positions[d.Loop[k]], ribbon[k]) << "seed " << seed;
      }
    }
    EXPECT_GE(on.Target.MinAngleDegrees, 20.0 - 1e-9) << "seed " << seed;
    minOff = std::min(minOff, off.Target.MinAngleDegrees);
    minOn = std::min(minOn, on.Target.MinAngleDegrees);
  }
  std::printf("10 ribbons: target min angle %.2f deg with boundary splits, %.2f without\n",
    minOn, minOff);
  EXPECT_GE(minOn, minOff - 1e-9);
}

TEST(ConformalSurfaceToTarget, OwnRectangleAsTargetGivesPhi1)
{
  // When the target polygon is the surface's own rectangle D1 (its boundary vertices at their
  // D1 positions), phi2 is the identity, h is the identity (mean-value weights reproduce affine
  // maps) and f must equal phi1.
  const conformal_test::SlicedDisk d = RandomSlicedTube(5, 12, 30);
  const RicciFlowResult phi1 = RicciFlowToRectangle(d.Mesh, d.Loop, d.Corners);
  Polyline2 poly(d.Loop.size());
  for (std::size_t k = 0; k < d.Loop.size(); ++k)
  {
    poly[k] = phi1.UV[d.Loop[k]];
  }
  const SurfaceToTargetMap m = MapSurfaceToTarget(d.Mesh, d.Loop, d.Corners, poly);
  EXPECT_NEAR(m.TargetModulus, m.SurfaceModulus, 1e-9);
  double err = 0;
  for (std::size_t v = 0; v < d.Mesh.Points.size(); ++v)
  {
    err = std::max(err, (m.Positions[v] - phi1.UV[v]).norm());
  }
  EXPECT_LT(err, 1e-9 * phi1.Width);
}

TEST(ConformalSurfaceToTarget, BadInputIsRefused)
{
  const conformal_test::SlicedDisk d = RandomSlicedTube(3, 12, 30);
  const Polyline2 ribbon = conformal_test::RibbonPolygon(d, 14.0, 0.9, 1.0, 7);
  // Boundary correspondence of the wrong size.
  Polyline2 shorter(ribbon.begin(), ribbon.end() - 1);
  EXPECT_NE(ErrorMessage([&] { MapSurfaceToTarget(d.Mesh, d.Loop, d.Corners, shorter); })
              .find("correspond one to one"),
    std::string::npos);
  // A NaN coordinate on the surface and in the polygon.
  TriMesh nanMesh = d.Mesh;
  nanMesh.Points[7].y() = std::nan("");
  EXPECT_NE(ErrorMessage([&] { MapSurfaceToTarget(nanMesh, d.Loop, d.Corners, ribbon); }).find("non-finite"),
    std::string::npos);
  Polyline2 nanPoly = ribbon;
  nanPoly[3].x() = std::nan("");
  EXPECT_NE(ErrorMessage([&] { MapSurfaceToTarget(d.Mesh, d.Loop, d.Corners, nanPoly); }).find("non-finite"),
    std::string::npos);
  // A corner that is not on the boundary, and three corners.
  std::vector<Index> corners = d.Corners;
  Index interior = 0;
  while (std::find(d.Loop.begin(), d.Loop.end(), interior) != d.Loop.end())
  {
    ++interior;
  }
  corners[2] = interior;
  EXPECT_NE(ErrorMessage([&] { MapSurfaceToTarget(d.Mesh, d.Loop, corners, ribbon); }).find("not on the boundary"),
    std::string::npos);
  std::vector<Index> three(d.Corners.begin(), d.Corners.begin() + 3);
  EXPECT_NE(ErrorMessage([&] { MapSurfaceToTarget(d.Mesh, d.Loop, three, ribbon); }).find("exactly 4"),
    std::string::npos);
  // Not a disk: the closed tube (genus 0, no boundary) and an annulus (one hole only).
  conformal_test::TubeShape shape;
  const TriMesh closed = conformal_test::CappedTube(shape, 12, 20, 3);
  EXPECT_NE(ErrorMessage([&] { RicciFlowToRectangle(closed, {}, { 0, 1, 2, 3 }); }).find("closed"),
    std::string::npos);
  TriMesh annulus = closed;
  annulus.Triangles.pop_back();
  annulus.Triangles.erase(annulus.Triangles.begin());
  EXPECT_NE(ErrorMessage([&] { RicciFlowToRectangle(annulus, {}, { 0, 1, 2, 3 }); }).find("not a topological disk"),
    std::string::npos);
  // A self-intersecting target polygon.
  Polyline2 crossed = ribbon;
  std::swap(crossed[2], crossed[crossed.size() / 2]);
  EXPECT_NE(ErrorMessage([&] { MapSurfaceToTarget(d.Mesh, d.Loop, d.Corners, crossed); }).find("not simple"),
    std::string::npos);
}

TEST(ConformalSurfaceToTarget, ConcurrentTargetGivesTheSameMapAndErrors)
{
  // ConcurrentTarget (S2 and phi2 on a second thread beside phi1): the same bits as one after
  // the other, and a failure named as one after the other names it (the surface's first).
  for (int seed = 1; seed <= 4; ++seed)
  {
    const conformal_test::SlicedDisk d = RandomSlicedTube(static_cast<std::uint32_t>(seed));
    const Polyline2 ribbon = conformal_test::RibbonPolygon(d, 14.0, 0.9, 1.2, 2000u + seed);
    SurfaceToTargetOptions serial, concurrent;
    concurrent.ConcurrentTarget = true;
    const SurfaceToTargetMap a = MapSurfaceToTarget(d.Mesh, d.Loop, d.Corners, ribbon, serial);
    const SurfaceToTargetMap b = MapSurfaceToTarget(d.Mesh, d.Loop, d.Corners, ribbon, concurrent);
    ASSERT_EQ(a.Positions.size(), b.Positions.size()) << "seed " << seed;
    for (std::size_t i = 0; i < a.Positions.size(); ++i)
    {
      ASSERT_EQ(a.Positions[i], b.Positions[i]) << "seed " << seed << ", vertex " << i;
      ASSERT_EQ(a.RectanglePositions[i], b.RectanglePositions[i]) << "seed " << seed;
    }
    EXPECT_EQ(a.Target.Mesh.Triangles, b.Target.Mesh.Triangles) << "seed " << seed;
    EXPECT_EQ(a.TargetRectanglePositions, b.TargetRectanglePositions) << "seed " << seed;
    EXPECT_EQ(a.SurfaceModulus, b.SurfaceModulus) << "seed " << seed;
    EXPECT_EQ(a.TargetModulus, b.TargetModulus) << "seed " << seed;
    EXPECT_EQ(a.FoldedTriangles, b.FoldedTriangles) << "seed " << seed;
  }
  const conformal_test::SlicedDisk d = RandomSlicedTube(3, 12, 30);
  const Polyline2 ribbon = conformal_test::RibbonPolygon(d, 14.0, 0.9, 1.0, 7);
  SurfaceToTargetOptions concurrent;
  concurrent.ConcurrentTarget = true;
  // The target fails alone (a self-intersecting polygon), then both fail: the surface's error.
  Polyline2 crossed = ribbon;
  std::swap(crossed[2], crossed[crossed.size() / 2]);
  EXPECT_NE(ErrorMessage([&] { MapSurfaceToTarget(d.Mesh, d.Loop, d.Corners, crossed, concurrent); })
              .find("not simple"),
    std::string::npos);
  TriMesh nanMesh = d.Mesh;
  nanMesh.Points[7].y() = std::nan("");
  const std::string serialError =
    ErrorMessage([&] { MapSurfaceToTarget(nanMesh, d.Loop, d.Corners, crossed); });
  EXPECT_NE(serialError.find("non-finite"), std::string::npos) << serialError;
  EXPECT_EQ(ErrorMessage([&] { MapSurfaceToTarget(nanMesh, d.Loop, d.Corners, crossed, concurrent); }),
    serialError);
}

TEST(ConformalSurfaceToTarget, RandomTubesOnPinchedBentRibbonsHaveNoFolds)
{
  // 100 random smooth tube deformations onto random non-convex bent ribbons whose width varies
  // by +/- 70 % (4 waves, tangent turning up to 1.5 rad): the composition folds some triangles
  // before repair, the local kernel repair leaves some, the patch untangling must leave none.
  Index foldedBefore = 0, afterLocal = 0;
  int patches = 0;
  std::size_t steiner = 0;
  double minAngle = 180, minAway = 180;
  const int cases = 100;
  for (int seed = 1; seed <= cases; ++seed)
  {
    const conformal_test::SlicedDisk d = RandomSlicedTube(static_cast<std::uint32_t>(seed));
    const Polyline2 ribbon =
      conformal_test::RibbonPolygon(d, 14.0, 0.9, 1.5, 1000u + seed, 0.7, 4.0);
    SurfaceToTargetMap m;
    ASSERT_NO_THROW(m = MapSurfaceToTarget(d.Mesh, d.Loop, d.Corners, ribbon)) << "seed " << seed;
    // The pinches are input features (necks, neighbouring edges differing by more than 3x),
    // where the fixed polygon vertices force smaller angles: the bound holds away from them.
    EXPECT_GE(m.Target.MinAngleAwayFromFeaturesDegrees, 20.0 - 1e-9) << "seed " << seed;
    minAngle = std::min(minAngle, m.Target.MinAngleDegrees);
    minAway = std::min(minAway, m.Target.MinAngleAwayFromFeaturesDegrees);
    steiner += CheckBoundarySteinerPoints(d, ribbon, m, "seed " + std::to_string(seed));
    EXPECT_EQ(m.FoldedTriangles, 0) << "seed " << seed;
    EXPECT_EQ(m.Quality.FlippedTriangles, 0) << "seed " << seed;
    EXPECT_EQ(m.DeformedTargetFolds, 0) << "seed " << seed;
    for (std::size_t k = 0; k < d.Loop.size(); ++k)
    {
      ASSERT_EQ(m.Positions[d.Loop[k]], ribbon[k]) << "the boundary never moves";
    }
    foldedBefore += m.FoldedTrianglesBeforeRepair;
    afterLocal += m.FoldedAfterLocalRepair;
    patches += m.UntanglingPatches;
  }
  std::printf("%d tubes on pinched ribbons: %lld folded before repair, %lld after the local "
              "repair, 0 after untangling (%d patches); target min angle %.2f deg over all "
              "triangles, %.2f away from input features, %zu boundary Steiner points\n",
    cases, static_cast<long long>(foldedBefore), static_cast<long long>(afterLocal), patches,
    minAngle, minAway, steiner);
  EXPECT_GT(steiner, 0u);
  // The case must exercise both repair stages, or it tests nothing.
  EXPECT_GT(foldedBefore, 0);
  EXPECT_GT(afterLocal, 0);
}

TEST(ConformalSurfaceToTarget, ImpossibleCornerTriangleIsNamed)
{
  // A ribbon so bent at its end that a surface triangle whose three vertices are all polygon
  // vertices (it cuts off a corner) is oriented the wrong way: no straight-line map with this
  // boundary exists, and the error says so instead of returning a folded map.
  const conformal_test::SlicedDisk d = RandomSlicedTube(94);
  const Polyline2 ribbon = conformal_test::RibbonPolygon(d, 14.0, 0.9, 1.8, 1094u, 0.8, 5.0);
  std::string msg = "no error";
  try
  {
    MapSurfaceToTarget(d.Mesh, d.Loop, d.Corners, ribbon);
  }
  catch (const Error& e)
  {
    msg = e.what();
  }
  EXPECT_NE(msg.find("all three vertices on the target polygon"), std::string::npos) << msg;
  SurfaceToTargetOptions o;
  o.ThrowOnFolds = false;
  const SurfaceToTargetMap m = MapSurfaceToTarget(d.Mesh, d.Loop, d.Corners, ribbon, o);
  EXPECT_EQ(m.FoldedBoundaryTriangles, 1);
  EXPECT_EQ(m.FoldedTriangles, 1);
}
