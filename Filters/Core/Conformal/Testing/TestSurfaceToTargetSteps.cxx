// SPDX-License-Identifier: BSD-3-Clause
// The five steps of the composition on plain data (tubemapSurfaceToTarget.h), as the VTK step
// filters call them: chained by hand they give MapSurfaceToTarget's map bit for bit (the
// one-step code is their chain), and each refuses inputs of the wrong size or a target boundary
// out of order with an error naming the problem.
#include "tubemapConformalTestMeshes.h"
#include "../../Common/Testing/tubemapTestSupport.h"
#include "tubemapSurfaceToTarget.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>

using namespace tubemap;
using testsupport::ErrorMessage;
using testsupport::NoError;

TEST(ConformalSurfaceToTargetSteps, ChainedStepsEqualTheOneCallBitForBit)
{
  for (std::uint32_t seed : { 2u, 9u })
  {
    const conformal_test::SlicedDisk d = conformal_test::RandomSlicedTube(seed);
    const Polyline2 polygon = conformal_test::RibbonPolygon(d, 14.0, 0.9, 1.0, seed);
    const SurfaceToTargetOptions options;
    const SurfaceToTargetMap one = MapSurfaceToTarget(d.Mesh, d.Loop, d.Corners, polygon, options);

    const RicciFlowResult phi1 = RicciFlowToRectangle(d.Mesh, d.Loop, d.Corners, options.SurfaceFlow);
    const TargetTriangulation s2 = TriangulateTargetDomain(polygon, options);
    const RicciFlowResult phi2 = RicciFlowOfTarget(s2, static_cast<Index>(polygon.size()),
      TargetCornerPositions(d.Loop, d.Corners), options.TargetFlow);
    Polyline2 boundaryD1(d.Loop.size());
    for (std::size_t k = 0; k < d.Loop.size(); ++k)
    {
      boundaryD1[k] = phi1.UV[d.Loop[k]];
    }
    const DeformedTarget h = DeformTargetOntoRectangle(s2, phi2.UV, phi2.OrientationSign, boundaryD1);
    const SurfaceComposition f = ComposeSurfaceMap(d.Mesh, d.Loop, polygon, phi1.UV, s2.Mesh,
      h.Positions, phi1.OrientationSign * phi2.OrientationSign, options);

    ASSERT_EQ(f.Positions.size(), one.Positions.size());
    EXPECT_TRUE(phi1.UV == one.RectanglePositions) << "seed " << seed;
    EXPECT_TRUE(phi2.UV == one.TargetRectanglePositions) << "seed " << seed;
    EXPECT_TRUE(h.Positions == one.DeformedTargetPositions) << "seed " << seed;
    EXPECT_TRUE(f.Positions == one.Positions) << "seed " << seed;
    EXPECT_TRUE(f.Quality.Distortion == one.Quality.Distortion) << "seed " << seed;
    EXPECT_EQ(f.FoldedTriangles, one.FoldedTriangles);
    EXPECT_EQ(h.Folds, one.DeformedTargetFolds);
    EXPECT_EQ(f.FoldedTriangles, 0);
  }
}

TEST(ConformalSurfaceToTargetSteps, MismatchedInputsAreRefused)
{
  const conformal_test::SlicedDisk d = conformal_test::RandomSlicedTube(4);
  const Polyline2 polygon = conformal_test::RibbonPolygon(d, 14.0, 0.9, 1.0, 4);
  const RicciFlowResult phi1 = RicciFlowToRectangle(d.Mesh, d.Loop, d.Corners);
  const TargetTriangulation s2 = TriangulateTargetDomain(polygon);
  const Index n = static_cast<Index>(polygon.size());
  const std::vector<Index> corners = TargetCornerPositions(d.Loop, d.Corners);
  const RicciFlowResult phi2 = RicciFlowOfTarget(s2, n, corners);
  Polyline2 boundaryD1(d.Loop.size());
  for (std::size_t k = 0; k < d.Loop.size(); ++k)
  {
    boundaryD1[k] = phi1.UV[d.Loop[k]];
  }

  // phi2 of a target whose loop skips a polygon vertex.
  TargetTriangulation broken = s2;
  broken.BoundaryLoop.erase(broken.BoundaryLoop.begin() + 3);
  EXPECT_NE(ErrorMessage([&] { RicciFlowOfTarget(broken, n, corners); }).find("boundary loop"),
    std::string::npos);
  // Corners that are not on the loop in order.
  std::vector<Index> swapped(d.Corners.begin(), d.Corners.end());
  std::swap(swapped[1], swapped[2]);
  EXPECT_NE(ErrorMessage([&] { TargetCornerPositions(d.Loop, swapped); }), NoError);
  // h with D2 of the wrong size.
  Polyline2 shortD2(phi2.UV.begin(), phi2.UV.end() - 1);
  EXPECT_NE(ErrorMessage([&] { DeformTargetOntoRectangle(s2, shortD2, 1, boundaryD1); })
              .find("do not match"),
    std::string::npos);
  // The composition with a polygon of another size than the loop, and D2' of another size than
  // the target.
  const DeformedTarget h = DeformTargetOntoRectangle(s2, phi2.UV, phi2.OrientationSign, boundaryD1);
  Polyline2 shortPolygon(polygon.begin(), polygon.end() - 1);
  EXPECT_NE(ErrorMessage([&] {
    ComposeSurfaceMap(d.Mesh, d.Loop, shortPolygon, phi1.UV, s2.Mesh, h.Positions, 1);
  }).find("must match"),
    std::string::npos);
  Polyline2 shortH(h.Positions.begin(), h.Positions.end() - 1);
  EXPECT_NE(ErrorMessage([&] {
    ComposeSurfaceMap(d.Mesh, d.Loop, polygon, phi1.UV, s2.Mesh, shortH, 1);
  }).find("must match"),
    std::string::npos);
}
