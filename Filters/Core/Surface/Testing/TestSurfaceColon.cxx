// SPDX-License-Identifier: BSD-3-Clause
// The real GCA colon (genus 1): validation, repair, slicing, correspondence, radius and a simple
// 2D boundary around the supine skeleton. Skipped when the shared data is absent.
#include "SurfaceTestUtils.h"
#include "../../Common/Testing/tubemapTestSupport.h"
#include "tubemapMapBoundary.h"
#include "tubemapMeshValidation.h"
#include "tubemapPolygonSimplicity.h"
#include "tubemapTopologyRepair.h"

#ifdef TUBEMAP_SURFACE_HAVE_SKELETON_LAYOUT
#include "tubemapSkeletonLayout.h"
#endif

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

using namespace tubemap;
using namespace tubemap::surface_test;

namespace
{
double Seconds(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void RunColon(const std::string& file, Index expectedPoints)
{
  const std::string path = DataFile("gca-colon/" + file);
  const std::string midlinePath = DataFile("gca-colon/large_intestine_path.json");
  if (path.empty() || midlinePath.empty())
  {
    GTEST_SKIP() << "shared data gca-colon/" << file << " is absent";
  }
  const TriMesh input = ReadLegacyVtkTriangles(path);
  ASSERT_EQ(static_cast<Index>(input.Points.size()), expectedPoints);

  // Validation: closed, manifold, one component, Euler characteristic 0: genus 1.
  auto t0 = std::chrono::steady_clock::now();
  const MeshValidation v = ValidateMesh(input);
  const double tValidate = Seconds(t0);
  const MeshReport& r = v.Report;
  testsupport::ExpectCounts(ReportCounts(r),
    "BoundaryLoops=0 NonManifoldEdges=0 NonManifoldVertices=0 "
    "Components=1 EulerCharacteristic=0 Genus=1");
  EXPECT_EQ(DescribeMeshProblems(r), "genus 1 (repair it first)");

  // Repair: one handle, a small change.
  t0 = std::chrono::steady_clock::now();
  const TopologyRepair rep = RepairTopology(v.Mesh);
  const double tRepair = Seconds(t0);
  EXPECT_EQ(rep.GenusBefore, 1);
  EXPECT_EQ(rep.GenusAfter, 0);
  ASSERT_EQ(rep.Handles.size(), 1u);
  const HandleRepair& h = rep.Handles[0];
  double area = 0.0;
  for (const Triangle& t : v.Mesh.Triangles)
  {
    area += 0.5 * (v.Mesh.Points[t[1]] - v.Mesh.Points[t[0]])
                    .cross(v.Mesh.Points[t[2]] - v.Mesh.Points[t[0]])
                    .norm();
  }
  EXPECT_GT(h.LoopLength, 0.0);
  EXPECT_LT(h.LoopLength, 150.0) << "the handle loop is shorter than a colon circumference";
  EXPECT_LT(h.AreaAffected, 0.02 * area) << "under 2 % of the surface changes";
  const MeshReport after = ValidateMesh(rep.Mesh).Report;
  EXPECT_EQ(DescribeMeshProblems(after), "") << FormatMeshReport(after);
  EXPECT_EQ(after.FlippedTriangles, 0);
  std::printf("[ figures  ] %s: validate %.3f s, repair %.3f s: handle loop %.2f mm (%lld vertices),"
              " faces removed %lld added %lld, area affected %.1f mm^2 of %.0f, %lld roots\n",
    file.c_str(), tValidate, tRepair, h.LoopLength, static_cast<long long>(h.LoopVertices),
    static_cast<long long>(h.FacesRemoved), static_cast<long long>(h.FacesAdded), h.AreaAffected,
    area, static_cast<long long>(h.RootsSearched));

  // The centerline, equally spaced at about 1 mm.
  const Polyline3 midline = ReadMidlinePoints(midlinePath);
  ASSERT_EQ(midline.size(), 1375u);
  Polyline3 centerline;
#ifdef TUBEMAP_SURFACE_HAVE_SKELETON_LAYOUT
  SkeletonLayoutOptions layoutOptions;
  layoutOptions.KeepStages = true;
  const SkeletonLayoutResult first = ComputeSkeletonLayout(midline, {}, layoutOptions);
  centerline = first.Resampled.Points;
#else
  centerline = ResampleEveryMillimetre(midline);
#endif

  // Slicing, correspondence, radius.
  t0 = std::chrono::steady_clock::now();
  const SlicedSurface s = SliceSurface(rep.Mesh, centerline);
  const SkeletalCorrespondence c = ComputeSkeletalCorrespondence(s, centerline);
  const SkeletonRadius radius = ComputeSkeletonRadius(s, c, centerline);
  const double tSlice = Seconds(t0);
  EXPECT_EQ(s.BoundaryLoops, 1);
  EXPECT_EQ(s.EulerCharacteristic, 1);
  MeshValidationOptions keep; // the duplicates must not be merged back
  keep.MergeDuplicatePoints = false;
  const MeshReport disk = ValidateMesh(s.Mesh, keep).Report;
  EXPECT_EQ(disk.BoundaryLoops, 1);
  EXPECT_EQ(disk.EulerCharacteristic, 1);
  EXPECT_EQ(disk.NonManifoldEdges + disk.NonManifoldVertices + disk.FlippedTriangles, 0);
  for (std::size_t i = 1; i < c.PathParameter.size(); ++i)
  {
    ASSERT_GT(c.PathParameter[i], c.PathParameter[i - 1]);
  }
  std::vector<double> rs = radius.Radius;
  std::sort(rs.begin(), rs.end());
  EXPECT_GT(rs.front(), 0.5);
  EXPECT_GT(rs[rs.size() / 2], 5.0);
  EXPECT_LT(rs[rs.size() / 2], 40.0);
  std::printf("[ figures  ] %s: cut path %zu vertices, %.1f mm; correspondence rejected %lld "
              "matches; radius min/median/max %.1f/%.1f/%.1f mm; slice+corr+radius %.3f s\n",
    file.c_str(), s.CutPath.size(), s.CutLength, static_cast<long long>(c.RejectedMatches),
    rs.front(), rs[rs.size() / 2], rs.back(), tSlice);

  // The raw supine projection (x, z) is tangled: placement refuses it.
  Polyline2 projected;
  for (const Vec3& p : centerline)
  {
    projected.emplace_back(p.x(), p.z());
  }
  const BoundaryLoopInput loop = MakeBoundaryLoopInput(s, c);
  EXPECT_GT(FindPolygonSelfIntersections(projected, false).Count, 0);
  try
  {
    PlaceBoundary(projected, radius.Radius, loop);
    ADD_FAILURE() << "a tangled skeleton was accepted";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("untangle it first"), std::string::npos) << e.what();
  }

#ifdef TUBEMAP_SURFACE_HAVE_SKELETON_LAYOUT
  // The skeleton part's chain (supine view) with this radius for its spacing step. The chain
  // resamples its input, so it gets the original midline with the radius interpolated to the
  // midline's points; its resampled centerline is then the one used above (same input, same
  // resampling), point for point.
  const std::vector<double> radiusAtMidline = RadiusAtInputPoints(midline, radius.Radius);
  const SkeletonLayoutResult layout = ComputeSkeletonLayout(midline, radiusAtMidline);
  ASSERT_EQ(layout.Final.Points.size(), centerline.size());
  for (std::size_t j = 0; j < centerline.size(); ++j)
  {
    ASSERT_LT((layout.Resampled.Points[j] - centerline[j]).norm(), 1e-9);
  }
  EXPECT_EQ(layout.IntersectionsAfter, 0);
  EXPECT_GT(layout.IntersectionsProjected, 0);
  t0 = std::chrono::steady_clock::now();
  const BoundaryPolygon b = PlaceBoundary(layout.Final.Points, radius.Radius, loop);
  const double tPlace = Seconds(t0);
  EXPECT_TRUE(IsSimplePolygon(b.Points));
  EXPECT_EQ(FindPolygonSelfIntersections(b.Points).Count, 0);
  EXPECT_EQ(BruteForcePolygonIntersections(b.Points), 0);
  EXPECT_LT(b.SignedArea, 0.0);
  EXPECT_EQ(b.VertexIds, s.BoundaryLoop);
  std::printf("[ figures  ] %s: supine boundary %zu vertices, simple; shrink min factor %.3f, "
              "mean %.3f, %lld of %zu points shrunk, %d extra passes, %d local skeleton "
              "smoothings (max move %.2f mm); placement %.3f s\n",
    file.c_str(), b.Points.size(), b.MinShrinkFactor, b.MeanShrinkFactor,
    static_cast<long long>(b.ShrunkPoints), b.Radius.size(), b.Passes,
    b.SkeletonSmoothingRounds, b.MaxSkeletonDisplacement, tPlace);
#else
  GTEST_SKIP() << "the skeleton part's chain (tubemapSkeletonLayout.h) is not built: the "
                  "untangled supine skeleton is not available";
#endif
}
}

TEST(SurfaceColon, RealColon20k)
{
  RunColon("large_intestine_20k.vtk", 10000);
}

TEST(SurfaceColon, RealColon100k)
{
  RunColon("large_intestine_100k.vtk", 48577);
}
