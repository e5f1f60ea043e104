// SPDX-License-Identifier: BSD-3-Clause
// The composed map f = phi2^-1 o h o phi1: no folds on random deformed tubes mapped onto random
// ribbons, exactness on a case with a known answer, refused inputs.
#include "tubemapConformalTestMeshes.h"
#include "tubemapSurfaceToTarget.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

using namespace tubemap;

namespace
{
conformal_test::SlicedDisk RandomTube(std::uint32_t seed, int around = 16, int rings = 60)
{
  conformal_test::TubeShape shape;
  shape.Length = 12.0;
  shape.Radius = 1.0;
  shape.Bend = 0.25;
  shape.RadiusVariation = 0.35;
  shape.Folds = 0.12;
  shape.Seed = seed;
  const TriMesh closed = conformal_test::CappedTube(shape, around, rings, 4);
  return conformal_test::SliceAlongShortestPath(closed, 0, 1);
}
}

TEST(ConformalSurfaceToTarget, RandomTubesOnRandomRibbonsHaveNoFolds)
{
  Index foldedBefore = 0, repaired = 0, outside = 0;
  double worstDistortion = 0, meanDistortion = 0, seconds = 0;
  const int cases = 100;
  for (int seed = 1; seed <= cases; ++seed)
  {
    const conformal_test::SlicedDisk d = RandomTube(static_cast<std::uint32_t>(seed));
    const Polyline2 ribbon = conformal_test::RibbonPolygon(d, 14.0, 0.9, 1.2, 1000u + seed);
    SurfaceToTargetMap m;
    ASSERT_NO_THROW(m = MapSurfaceToTarget(d.Mesh, d.Loop, d.Corners, ribbon)) << "seed " << seed;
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
              "%lld located outside D2', mean distortion %.3f, worst %.2f, %.3f s per map\n",
    cases, static_cast<long long>(foldedBefore), static_cast<long long>(repaired),
    static_cast<long long>(outside), meanDistortion, worstDistortion, seconds / cases);
}

TEST(ConformalSurfaceToTarget, OwnRectangleAsTargetGivesPhi1)
{
  // When the target polygon is the surface's own rectangle D1 (its boundary vertices at their
  // D1 positions), phi2 is the identity, h is the identity (mean-value weights reproduce affine
  // maps) and f must equal phi1.
  const conformal_test::SlicedDisk d = RandomTube(5, 12, 30);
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
  const conformal_test::SlicedDisk d = RandomTube(3, 12, 30);
  const Polyline2 ribbon = conformal_test::RibbonPolygon(d, 14.0, 0.9, 1.0, 7);
  auto message = [](auto&& f) {
    try
    {
      f();
    }
    catch (const Error& e)
    {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // Boundary correspondence of the wrong size.
  Polyline2 shorter(ribbon.begin(), ribbon.end() - 1);
  EXPECT_NE(message([&] { MapSurfaceToTarget(d.Mesh, d.Loop, d.Corners, shorter); })
              .find("correspond one to one"),
    std::string::npos);
  // A NaN coordinate on the surface and in the polygon.
  TriMesh nanMesh = d.Mesh;
  nanMesh.Points[7].y() = std::nan("");
  EXPECT_NE(message([&] { MapSurfaceToTarget(nanMesh, d.Loop, d.Corners, ribbon); }).find("non-finite"),
    std::string::npos);
  Polyline2 nanPoly = ribbon;
  nanPoly[3].x() = std::nan("");
  EXPECT_NE(message([&] { MapSurfaceToTarget(d.Mesh, d.Loop, d.Corners, nanPoly); }).find("non-finite"),
    std::string::npos);
  // A corner that is not on the boundary, and three corners.
  std::vector<Index> corners = d.Corners;
  Index interior = 0;
  while (std::find(d.Loop.begin(), d.Loop.end(), interior) != d.Loop.end())
  {
    ++interior;
  }
  corners[2] = interior;
  EXPECT_NE(message([&] { MapSurfaceToTarget(d.Mesh, d.Loop, corners, ribbon); }).find("not on the boundary"),
    std::string::npos);
  std::vector<Index> three(d.Corners.begin(), d.Corners.begin() + 3);
  EXPECT_NE(message([&] { MapSurfaceToTarget(d.Mesh, d.Loop, three, ribbon); }).find("exactly 4"),
    std::string::npos);
  // Not a disk: the closed tube (genus 0, no boundary) and an annulus (one hole only).
  conformal_test::TubeShape shape;
  const TriMesh closed = conformal_test::CappedTube(shape, 12, 20, 3);
  EXPECT_NE(message([&] { RicciFlowToRectangle(closed, {}, { 0, 1, 2, 3 }); }).find("closed"),
    std::string::npos);
  TriMesh annulus = closed;
  annulus.Triangles.pop_back();
  annulus.Triangles.erase(annulus.Triangles.begin());
  EXPECT_NE(message([&] { RicciFlowToRectangle(annulus, {}, { 0, 1, 2, 3 }); }).find("not a topological disk"),
    std::string::npos);
  // A self-intersecting target polygon.
  Polyline2 crossed = ribbon;
  std::swap(crossed[2], crossed[crossed.size() / 2]);
  EXPECT_NE(message([&] { MapSurfaceToTarget(d.Mesh, d.Loop, d.Corners, crossed); }).find("not simple"),
    std::string::npos);
}

TEST(ConformalSurfaceToTarget, RandomTubesOnPinchedBentRibbonsHaveNoFolds)
{
  // 100 random smooth tube deformations onto random non-convex bent ribbons whose width varies
  // by +/- 70 % (4 waves, tangent turning up to 1.5 rad): the composition folds some triangles
  // before repair, the local kernel repair leaves some, the patch untangling must leave none.
  Index foldedBefore = 0, afterLocal = 0;
  int patches = 0;
  const int cases = 100;
  for (int seed = 1; seed <= cases; ++seed)
  {
    const conformal_test::SlicedDisk d = RandomTube(static_cast<std::uint32_t>(seed));
    const Polyline2 ribbon =
      conformal_test::RibbonPolygon(d, 14.0, 0.9, 1.5, 1000u + seed, 0.7, 4.0);
    SurfaceToTargetMap m;
    ASSERT_NO_THROW(m = MapSurfaceToTarget(d.Mesh, d.Loop, d.Corners, ribbon)) << "seed " << seed;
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
              "repair, 0 after untangling (%d patches)\n",
    cases, static_cast<long long>(foldedBefore), static_cast<long long>(afterLocal), patches);
  // The case must exercise both repair stages, or it tests nothing.
  EXPECT_GT(foldedBefore, 0);
  EXPECT_GT(afterLocal, 0);
}

TEST(ConformalSurfaceToTarget, ImpossibleCornerTriangleIsNamed)
{
  // A ribbon so bent at its end that a surface triangle whose three vertices are all polygon
  // vertices (it cuts off a corner) is oriented the wrong way: no straight-line map with this
  // boundary exists, and the error says so instead of returning a folded map.
  const conformal_test::SlicedDisk d = RandomTube(94);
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
