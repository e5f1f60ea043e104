// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target for the skeleton untangling core (Skeleton/tubemapUntangle.h) and the whole
// skeleton layout chain (Skeleton/tubemapSkeletonLayout.h).
//
// Input bytes:
//   byte 0: flags. bit 0: coordinates as raw doubles (NaN/Inf/huge/denormal occur), else
//           signed bytes / 2 (a coarse grid: many crossings, overlaps and repeated points);
//           bit 1: with radii (one byte / 16 mm, or a raw double with bit 0); bit 2: run the
//           whole layout on a 3D centerline (z from the bytes too) instead of Untangle on a 2D
//           skeleton; bit 3: Fallback off; bit 4: LengthPreserving off; bit 5: GuardPaperChoice
//           off; bit 6: automatic view (layout only). The layout resamples to at most about 256
//           points (ResampleSpacing = length / 256 for curves longer than 256 mm).
//   byte 1: number of points (0-127); then the points (and radii).
// Properties checked (a violation aborts): with the fallback on, the result has zero
// self-intersections (checked here independently with CountSelfIntersections), the same point
// count and finite points; the layout keeps the resampled 3D length to 1e-6 relative.
// tubemap::Error is a normal outcome (invalid skeletons are refused).
#include "FuzzCommon.h"

#include "tubemapError.h"
#include "tubemapSelfIntersections.h"
#include "tubemapSkeletonLayout.h"
#include "tubemapUntangle.h"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  using namespace tubemap;
  tubemap_fuzz::ByteReader in(data, size);
  const std::uint8_t flags = in.U8();
  const bool raw = flags & 1;
  const bool withRadius = flags & 2;
  const bool layout = flags & 4;
  const int n = in.U8() & 127;
  Polyline3 pts3;
  std::vector<double> radius;
  for (int i = 0; i < n; ++i)
  {
    Vec3 p;
    p.x() = raw ? in.F64() : in.I8() / 2.0;
    p.y() = raw ? in.F64() : in.I8() / 2.0;
    p.z() = layout ? (raw ? in.F64() : in.I8() / 2.0) : 0.0;
    pts3.push_back(p);
    if (withRadius)
    {
      radius.push_back(raw ? in.F64() : in.U8() / 16.0);
    }
  }

  try
  {
    if (!layout)
    {
      Polyline2 pts;
      for (const Vec3& p : pts3)
      {
        pts.emplace_back(p.x(), p.y());
      }
      UntangleOptions options;
      options.Fallback = !(flags & 8);
      options.LengthPreserving = !(flags & 16);
      options.GuardPaperChoice = !(flags & 32);
      UntangleReport report;
      const Skeleton2 out = Untangle(MakeSkeleton2(pts, radius), options, &report);
      FUZZ_REQUIRE(out.Points.size() == pts.size(), "%zu points out of %zu", out.Points.size(),
        pts.size());
      for (const Vec2& p : out.Points)
      {
        FUZZ_REQUIRE(p.allFinite(), "non-finite output point");
      }
      const Index count = CountSelfIntersections(out.Points);
      FUZZ_REQUIRE(count == report.FinalIntersections, "report says %lld, recount %lld",
        (long long)report.FinalIntersections, (long long)count);
      if (options.Fallback)
      {
        FUZZ_REQUIRE(count == 0, "%lld intersections left with the fallback on",
          (long long)count);
      }
    }
    else
    {
      SkeletonLayoutOptions options;
      options.KeepStages = false;
      // At most about 256 resampled points, so one input stays well below the 10 s limit (a
      // fuzzed curve can be metres long; the 1 mm default would give thousands of points).
      double length = 0.0;
      for (std::size_t i = 1; i < pts3.size(); ++i)
      {
        length += (pts3[i] - pts3[i - 1]).norm();
      }
      if (std::isfinite(length) && length > 256.0)
      {
        options.ResampleSpacing = length / 256.0;
      }
      options.Untangling.Fallback = !(flags & 8);
      options.Untangling.LengthPreserving = !(flags & 16);
      options.Untangling.GuardPaperChoice = !(flags & 32);
      if (flags & 64)
      {
        options.View = ViewMode::Automatic;
      }
      const SkeletonLayoutResult res = ComputeSkeletonLayout(pts3, radius, options);
      for (const Vec2& p : res.Final.Points)
      {
        FUZZ_REQUIRE(p.allFinite(), "non-finite output point");
      }
      if (options.Untangling.Fallback)
      {
        const Index count = CountSelfIntersections(res.Final.Points);
        FUZZ_REQUIRE(count == 0 && res.IntersectionsAfter == 0,
          "%lld intersections left (report %lld)", (long long)count,
          (long long)res.IntersectionsAfter);
        FUZZ_REQUIRE(std::abs(res.Length2D - res.Length3D) <= 1e-6 * res.Length3D,
          "2D length %.17g, 3D %.17g", res.Length2D, res.Length3D);
      }
    }
  }
  catch (const Error&)
  {
  }
  return 0;
}
