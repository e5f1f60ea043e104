// SPDX-License-Identifier: BSD-3-Clause
// The composed map f = phi2^-1 o h o phi1 on the colon phantom and on the real GCA colon (20k
// and 100k faces, repaired to genus 0 and sliced by the Surface part), each mapped onto a
// synthetic bent ribbon of the cut's length: zero folded triangles. The phantom is also mapped
// onto the pipeline's own target polygon (ComputeMapBoundary), where the boundary placement
// still pinches the ribbon (another part's open issue): that case is reported, and the repair
// must never make it worse. All with the default boundary-splitting target triangulation: the
// minimum angle over all of S2's triangles is >= 20 degrees.
#include "../../Common/Testing/tubemapLegacyVtkTriangles.h"
#include "tubemapColonPhantom.h"
#include "tubemapConformalTestMeshes.h"
#include "tubemapSlicedSurfaceDisk.h"
#include "tubemapMapBoundary.h"
#include "tubemapMidlineJSON.h"
#include "tubemapSkeletonLayout.h"
#include "tubemapSurfaceSlicing.h"
#include "tubemapSurfaceToTarget.h"
#include "tubemapTopologyRepair.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

using namespace tubemap;

namespace
{
conformal_test::SlicedDisk AsDisk(const SlicedSurface& s, const TriMesh& closed, double* cutLength)
{
  return conformal_test::DiskFromSlicedSurface(s, closed, cutLength);
}

void ExpectNoFolds(const char* name, const conformal_test::SlicedDisk& d, const Polyline2& polygon)
{
  SurfaceToTargetOptions o;
  o.ThrowOnFolds = false;
  const SurfaceToTargetMap m = MapSurfaceToTarget(d.Mesh, d.Loop, d.Corners, polygon, o);
  std::printf("%s: %zu faces, folds %lld before repair, %lld after the local repair, %lld at the "
              "end (%d patches); flipped %lld; Ricci S1 %.3f s (%d iterations), total %.3f s; "
              "target min angle %.2f deg, %zu boundary Steiner points\n",
    name, d.Mesh.Triangles.size(), static_cast<long long>(m.FoldedTrianglesBeforeRepair),
    static_cast<long long>(m.FoldedAfterLocalRepair), static_cast<long long>(m.FoldedTriangles),
    m.UntanglingPatches, static_cast<long long>(m.Quality.FlippedTriangles), m.Seconds.SurfaceFlow,
    m.SurfaceFlow.Iterations, m.Seconds.Total, m.Target.MinAngleDegrees,
    m.Target.BoundarySteinerPoints.size());
  EXPECT_GE(m.Target.MinAngleDegrees, 20.0 - 1e-9) << name;
  EXPECT_EQ(m.FoldedTriangles, 0) << name;
  EXPECT_EQ(m.Quality.FlippedTriangles, 0) << name;
  EXPECT_EQ(m.SurfaceFlow.FoldedTriangles, 0) << name;
  EXPECT_EQ(m.DeformedTargetFolds, 0) << name;
  EXPECT_LE(m.SurfaceFlow.CurvatureResidual, 1e-9) << name;
  for (std::size_t k = 0; k < d.Loop.size(); ++k)
  {
    ASSERT_EQ(m.Positions[d.Loop[k]], polygon[k]) << name;
  }
}

}

TEST(ConformalSurfaceToTargetPhantom, BentRibbonsOfThePhantomsLengthHaveNoFolds)
{
  // Default phantom (seed 1, 74,616 faces once sliced), onto a bent ribbon of the cut's length
  // (30 mm wide) and onto a pinched one (width +/- 70 %, down to 9 mm).
  const ColonPhantom phantom;
  const TriMesh closed = phantom.Surface();
  const SlicedSurface s = SliceSurface(closed, phantom.Centerline());
  double length = 0;
  const conformal_test::SlicedDisk d = AsDisk(s, closed, &length);
  ExpectNoFolds("phantom, bent ribbon", d, conformal_test::RibbonPolygon(d, length, 15.0, 1.0, 5));
  ExpectNoFolds("phantom, pinched ribbon", d,
    conformal_test::RibbonPolygon(d, length, 15.0, 1.2, 7, 0.7, 12.0));
}

TEST(ConformalSurfaceToTargetPhantom, PipelinePolygonRepairNeverMakesItWorse)
{
  // The phantom onto the target polygon as the pipeline builds it (skeleton layout, slicing,
  // boundary placement). Until the pinch in the boundary placement is fixed (another part),
  // folds can remain there: they are counted, and each repair stage may only reduce them.
  const ColonPhantom phantom;
  const TriMesh closed = phantom.Surface();
  const SkeletonLayoutResult layout = ComputeSkeletonLayout(phantom.Centerline(), phantom.Radius());
  const MapBoundary b = ComputeMapBoundary(closed, layout.Resampled.Points, layout.Final.Points);
  const std::vector<Index> corners(b.Sliced.Corners.begin(), b.Sliced.Corners.end());
  SurfaceToTargetOptions o;
  o.ThrowOnFolds = false;
  const SurfaceToTargetMap m =
    MapSurfaceToTarget(b.Sliced.Mesh, b.Sliced.BoundaryLoop, corners, b.Boundary.Points, o);
  std::printf("phantom, pipeline polygon (min shrink factor %.4f): folds %lld before repair, "
              "%lld after the local repair, %lld at the end (%d patches, %lld with all vertices "
              "on the polygon), repair %.3f s; target min angle %.2f deg, %zu boundary Steiner "
              "points\n",
    b.Boundary.MinShrinkFactor, static_cast<long long>(m.FoldedTrianglesBeforeRepair),
    static_cast<long long>(m.FoldedAfterLocalRepair), static_cast<long long>(m.FoldedTriangles),
    m.UntanglingPatches, static_cast<long long>(m.FoldedBoundaryTriangles), m.Seconds.Repair,
    m.Target.MinAngleDegrees, m.Target.BoundarySteinerPoints.size());
  // The pipeline's own polygon has no corner sharper than 20 degrees: the boundary splits bring
  // every triangle of S2 to the bound (3.9 degrees without them at commit 796772d).
  EXPECT_GE(m.Target.MinAngleDegrees, 20.0 - 1e-9);
  EXPECT_LE(m.FoldedAfterLocalRepair, m.FoldedTrianglesBeforeRepair);
  EXPECT_LE(m.FoldedTriangles, m.FoldedAfterLocalRepair);
  EXPECT_EQ(m.Quality.FlippedTriangles, m.FoldedTriangles);
  if (b.Boundary.MinShrinkFactor > 0.5)
  {
    // Once the boundary placement no longer pinches, the target holds here too.
    EXPECT_EQ(m.FoldedTriangles, 0);
  }
}

TEST(ConformalSurfaceToTargetPhantom, RealColonOnBentRibbonsHasNoFolds)
{
  const std::string dir = TUBEMAP_DATA_DIR "/gca-colon/";
  Midline midline;
  try
  {
    midline = ReadMidlineJSON(dir + "large_intestine_path.json");
  }
  catch (const Error&)
  {
    GTEST_SKIP() << "real colon data not found in " << dir;
  }
  for (const char* file : { "large_intestine_20k.vtk", "large_intestine_100k.vtk" })
  {
    TriMesh raw;
    if (!test_support::ReadLegacyVtkTriangles(dir + file, raw))
    {
      GTEST_SKIP() << dir << file << " not found";
    }
    const TopologyRepair repaired = RepairTopology(raw);
    ASSERT_EQ(repaired.GenusAfter, 0);
    const SlicedSurface s = SliceSurface(repaired.Mesh, midline.Points);
    double length = 0;
    const conformal_test::SlicedDisk d = AsDisk(s, repaired.Mesh, &length);
    const std::string name = std::string("real colon ") + file;
    ExpectNoFolds(name.c_str(), d, conformal_test::RibbonPolygon(d, length, 15.0, 1.0, 5));
    ExpectNoFolds((name + ", pinched").c_str(), d,
      conformal_test::RibbonPolygon(d, length, 15.0, 1.2, 7, 0.7, 12.0));
  }
}
