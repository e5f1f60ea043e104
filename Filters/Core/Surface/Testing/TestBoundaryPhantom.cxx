// SPDX-License-Identifier: BSD-3-Clause
// Skeleton layout (paper section 3, with the spacing of 3.4) followed by the boundary placement
// (4.4) on the default phantom, seeds 1..10: the ribbon fits without pinches.
#if defined(TUBEMAP_SURFACE_HAVE_SKELETON_LAYOUT) && defined(TUBEMAP_SURFACE_HAVE_PHANTOM)
#include "tubemapColonPhantom.h"
#include "tubemapMapBoundary.h"
#include "tubemapPolygonSimplicity.h"
#include "tubemapSkeletonLayout.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <vector>

using namespace tubemap;

TEST(SurfacePhantomBoundary, SpacedSkeletonGivesAnUnpinchedRibbon)
{
  // Before the separation stage of the spacing (Clearance 0, the paper's radius-segment rule
  // only) the same seeds gave shrink factors down to 0.005 (mean 0.74-0.76): two sections of
  // the untangled loop touched.
  double worstMin = 1.0, worstMean = 1.0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed)
  {
    PhantomParameters p;
    p.Seed = seed;
    const ColonPhantom phantom(p);
    SkeletonLayoutOptions o; // keeps the stages: the boundary needs the resampled centerline
    const SkeletonLayoutResult layout = ComputeSkeletonLayout(phantom.Centerline(), phantom.Radius(), o);
    EXPECT_EQ(layout.IntersectionsAfter, 0) << "seed " << seed;
    EXPECT_NEAR(layout.Length2D, layout.Length3D, 1e-9 * layout.Length3D) << "seed " << seed;
    const double separation = MinPointSeparation(layout.Final, 0.0, o.Spacing.NeighbourArcFactor);
    EXPECT_GE(separation, 1.1) << "seed " << seed;
    const MapBoundary b = ComputeMapBoundary(phantom.Surface(), layout.Resampled.Points, layout.Final.Points);
    const BoundaryPolygon& poly = b.Boundary;
    EXPECT_TRUE(IsSimplePolygon(poly.Points)) << "seed " << seed;
    EXPECT_GE(poly.MinShrinkFactor, 0.5) << "seed " << seed;
    EXPECT_GE(poly.MeanShrinkFactor, 0.95) << "seed " << seed;
    worstMin = std::min(worstMin, poly.MinShrinkFactor);
    worstMean = std::min(worstMean, poly.MeanShrinkFactor);
    std::printf("[ figures  ] phantom seed %2llu: %zu skeleton points, separation %.3f, spacing "
                "%d passes, length change before restore %+.2f %%, boundary %zu vertices, shrink "
                "min %.3f mean %.4f (%lld points shrunk, %d passes)\n",
      static_cast<unsigned long long>(seed), layout.Final.Points.size(), separation,
      layout.Spacing.SeparationPasses, 100.0 * layout.LengthChangeBeforeRestore,
      poly.Points.size(), poly.MinShrinkFactor, poly.MeanShrinkFactor,
      static_cast<long long>(poly.ShrunkPoints), poly.Passes);
  }
  std::printf("[ figures  ] phantom seeds 1-10: smallest shrink factor %.3f, smallest mean %.4f\n",
    worstMin, worstMean);
}
#endif

#if defined(TUBEMAP_SURFACE_HAVE_SKELETON_LAYOUT) && defined(TUBEMAP_SURFACE_HAVE_PHANTOM)
TEST(SurfacePhantomBoundary, FineMeshCorrespondenceHasNoJumps)
{
  // Issue 9: the phantom at its raw resolution (rings 0.43 mm apart, 1.6M faces with 224
  // vertices per ring; fewer here, same rings). The paper's 10 smoothing passes cover ~3 path
  // vertices, 1.3 mm of the path: where the cut path runs along the inner side of a tight bend,
  // the correspondence stalled over 15 vertices and then jumped up to 3.2 mm per vertex (8x the
  // median step), a shear the maps could not follow (6 flipped triangles at 1.6M faces). With
  // the smoothing over SmoothingSkeletonSegments skeleton segments: 2.8x.
  PhantomParameters p;
  const ColonPhantom phantom(p);
  const SkeletonLayoutResult layout = ComputeSkeletonLayout(phantom.Centerline(), phantom.Radius());
  const TriMesh mesh = phantom.SurfaceWithAttributes(0.43, 64).Mesh;
  const SlicedSurface s = SliceSurface(mesh, layout.Resampled.Points);
  for (const double segments : { 0.0, CorrespondenceOptions().SmoothingSkeletonSegments })
  {
    CorrespondenceOptions o;
    o.SmoothingSkeletonSegments = segments;
    const SkeletalCorrespondence c = ComputeSkeletalCorrespondence(s, layout.Resampled.Points, o);
    std::vector<double> step;
    for (std::size_t i = 1; i < c.PathArcLength.size(); ++i)
    {
      // Away from the ends, where the path leaves the centerline for the caps.
      if (c.PathArcLength[i - 1] > 20.0 && c.PathArcLength[i] < c.SkeletonLength - 20.0)
      {
        step.push_back(c.PathArcLength[i] - c.PathArcLength[i - 1]);
      }
    }
    ASSERT_GT(step.size(), 1000u);
    const double largest = *std::max_element(step.begin(), step.end());
    std::nth_element(step.begin(), step.begin() + step.size() / 2, step.end());
    const double median = step[step.size() / 2];
    std::printf("[ figures  ] phantom, rings 0.43 mm: %zu path vertices, smoothing over %.0f "
                "skeleton segments: correspondence step median %.3f mm, largest %.3f mm (%.1fx)\n",
      c.PathArcLength.size(), segments, median, largest, largest / median);
    if (segments > 0.0)
    {
      EXPECT_LT(largest, 4.0 * median);
    }
  }
}
#endif

#if defined(TUBEMAP_SURFACE_HAVE_SKELETON_LAYOUT) && defined(TUBEMAP_SURFACE_HAVE_PHANTOM)
#include "tubemapSkeletalCorrespondenceRecord.h"

#include <cmath>
#include <cstring>

namespace
{
bool SameBits(const std::vector<double>& a, const std::vector<double>& b)
{
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}
}

TEST(SurfacePhantomBoundary, CorrespondenceFromVertexValuesIsTheComputedOne)
{
  // The step filters store the correspondence per disk vertex and rebuild it: the radius and the
  // boundary computed from the rebuilt record must be those of the original, bit for bit.
  const ColonPhantom phantom{ PhantomParameters() };
  const SkeletonLayoutResult layout = ComputeSkeletonLayout(phantom.Centerline(), phantom.Radius());
  const Polyline3& c3 = layout.Resampled.Points;
  const MapBoundary b = ComputeMapBoundary(phantom.Surface(), c3, layout.Final.Points);
  const Index m = static_cast<Index>(c3.size());
  const SkeletalCorrespondence r = SkeletalCorrespondenceFromVertexValues(
    b.Sliced, b.Correspondence.VertexParameter, b.Correspondence.VertexArcLength, m);
  EXPECT_TRUE(SameBits(r.PathParameter, b.Correspondence.PathParameter));
  EXPECT_TRUE(SameBits(r.PathArcLength, b.Correspondence.PathArcLength));
  const SkeletonRadius radius = ComputeSkeletonRadius(b.Sliced, r, c3);
  EXPECT_TRUE(SameBits(radius.Radius, b.Radius.Radius));
  const BoundaryPolygon poly =
    PlaceBoundary(layout.Final.Points, radius.Radius, MakeBoundaryLoopInput(b.Sliced, r));
  ASSERT_EQ(poly.Points.size(), b.Boundary.Points.size());
  for (std::size_t i = 0; i < poly.Points.size(); ++i)
  {
    ASSERT_EQ(poly.Points[i], b.Boundary.Points[i]) << i;
  }
  // Refused: another centerline (fewer points than the parameters reach), sizes of another
  // disk, a boundary vertex without a parameter.
  EXPECT_THROW(SkeletalCorrespondenceFromVertexValues(
                 b.Sliced, b.Correspondence.VertexParameter, b.Correspondence.VertexArcLength, m / 2),
    Error);
  std::vector<double> shorter = b.Correspondence.VertexParameter;
  shorter.pop_back();
  EXPECT_THROW(SkeletalCorrespondenceFromVertexValues(
                 b.Sliced, shorter, b.Correspondence.VertexArcLength, m), Error);
  std::vector<double> hole = b.Correspondence.VertexParameter;
  hole[static_cast<std::size_t>(b.Sliced.BoundaryLoop[3])] = std::nan("");
  EXPECT_THROW(SkeletalCorrespondenceFromVertexValues(
                 b.Sliced, hole, b.Correspondence.VertexArcLength, m), Error);
}
#endif
