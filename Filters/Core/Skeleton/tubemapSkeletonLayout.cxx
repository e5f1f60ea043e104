// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapSkeletonLayout.h"

#include "tubemapPolylineOrder.h"

#include "tubemapResample.h"
#include "tubemapSelfIntersections.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace tubemap
{
namespace
{
// Maps a stage's progress [0, 1] to [lo, hi] of the whole chain.
ProgressCallback Stage(const ProgressCallback& progress, double lo, double hi)
{
  if (!progress)
  {
    return {};
  }
  return [progress, lo, hi](double f) { return progress(lo + (hi - lo) * f); };
}

// The placed polyline at the resampled centerline's arc-length fractions, point for point.
Skeleton2 PlaceSkeleton(const Skeleton3& resampled, const Polyline2& placed)
{
  for (const Vec2& p : placed)
  {
    if (!p.allFinite())
    {
      throw Error("placed skeleton: a point is not finite");
    }
  }
  const std::vector<double> arc = CumulativeArcLength(placed);
  if (placed.size() < 2 || !(arc.back() > 0.0))
  {
    throw Error("placed skeleton: needs at least 2 points and a positive length");
  }
  const double length3 = resampled.ArcLength.back(), length2 = arc.back();
  Skeleton2 out;
  out.Radius = resampled.Radius;
  out.OriginalIndex = resampled.OriginalIndex;
  std::size_t k = 1;
  for (double s3 : resampled.ArcLength)
  {
    const double s = std::min(length2, std::max(0.0, s3 / length3 * length2));
    while (k + 1 < arc.size() && arc[k] < s)
    {
      ++k;
    }
    const double span = arc[k] - arc[k - 1];
    const double t = span > 0.0 ? std::min(1.0, std::max(0.0, (s - arc[k - 1]) / span)) : 0.0;
    out.Points.push_back(placed[k - 1] + t * (placed[k] - placed[k - 1]));
  }
  UpdateArcLength(out);
  return out;
}

// Seconds since t, and resets t to now.
double Lap(std::chrono::steady_clock::time_point& t)
{
  const auto now = std::chrono::steady_clock::now();
  const double s = std::chrono::duration<double>(now - t).count();
  t = now;
  return s;
}
}

SkeletonLayoutResult ComputeSkeletonLayout(const Polyline3& centerline,
  const std::vector<double>& radius, const SkeletonLayoutOptions& options,
  const ProgressCallback& progress)
{
  const auto t0 = std::chrono::steady_clock::now();
  SkeletonLayoutResult r;
  const Skeleton3 input = MakeSkeleton3(centerline, radius);
  // Out-of-order points make O(n^2) false crossings for the untangling: refuse them up front.
  const std::string order = DescribePolylineOrder(centerline);
  if (!order.empty())
  {
    throw Error(order);
  }
  r.LengthInput = input.ArcLength.back();
  ReportProgress(progress, 0.0);

  // Resample.
  auto lap = t0;
  Skeleton3 resampled = Resample(input, options.ResampleSpacing);
  r.Length3D = resampled.ArcLength.back();
  r.SecondsResample = Lap(lap);

  // Project.
  switch (options.View)
  {
    case ViewMode::Supine:
      r.Plane = SupineViewPlane();
      break;
    case ViewMode::RightUp:
      r.Plane = MakeViewPlane(options.Right, options.Up);
      break;
    case ViewMode::Direction:
      r.Plane = ViewPlaneFromDirection(options.ViewDirection, options.UpHint);
      break;
    case ViewMode::Automatic:
    {
      const AutoViewResult a = FindBestViewPlane(resampled, options.Auto, Stage(progress, 0.0, 0.3));
      r.Plane = a.Plane;
      r.AutoViewScore = a.Score;
      r.AutoViewEvaluations = a.Evaluations;
      break;
    }
  }
  r.ViewDirection = -r.Plane.Normal;
  if (!options.Placed.empty())
  {
    r.Final = PlaceSkeleton(resampled, options.Placed);
    r.LengthBeforeRestore = r.Length2D = PolylineLength(r.Final.Points);
    r.LengthChangeBeforeRestore = (r.Length2D - r.Length3D) / r.Length3D;
    r.IntersectionsAfter = CountSelfIntersections(r.Final.Points);
    r.Resampled = std::move(resampled);
    r.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ReportProgress(progress, 1.0);
    return r;
  }
  Skeleton2 projected = Project(resampled, r.Plane);
  r.LengthProjected = projected.ArcLength.back();
  r.IntersectionsProjected = CountSelfIntersections(projected.Points);
  r.SecondsProject = Lap(lap);
  ReportProgress(progress, 0.3);

  // Lengthen.
  Skeleton2 lengthened = Lengthen(resampled, projected, &r.Lengthening);
  r.LengthLengthened = lengthened.ArcLength.back();
  r.SecondsLengthen = Lap(lap);

  // Untangle and smooth.
  Skeleton2 untangled =
    Untangle(lengthened, options.Untangling, &r.Untangling, Stage(progress, 0.3, 0.6));
  r.IntersectionsBefore = r.Untangling.InitialIntersections;
  r.Iterations = r.Untangling.Iterations;
  r.Fallbacks = r.Untangling.FallbackCorrections + (r.Untangling.UnbendFactor < 1.0 ? 1 : 0);
  r.SecondsUntangle = Lap(lap);
  Skeleton2 smoothed = Smooth(untangled, options.SmoothAfterUntangling,
    &r.SmoothingAfterUntangling, Stage(progress, 0.6, 0.65));
  r.SecondsSmooth = Lap(lap);

  // Space and smooth.
  const bool hasRadius = !resampled.Radius.empty() || options.Spacing.DefaultRadius > 0.0;
  Skeleton2 spaced;
  if (hasRadius)
  {
    spaced = Space(smoothed, options.Spacing, &r.Spacing, Stage(progress, 0.65, 0.9));
    r.SpacingApplied = true;
  }
  else
  {
    spaced = smoothed;
  }
  r.SecondsSpace = Lap(lap);
  Skeleton2 last = Smooth(spaced, options.SmoothAfterSpacing, &r.SmoothingAfterSpacing,
    Stage(progress, 0.9, 0.98));
  r.SecondsSmooth += Lap(lap);

  // Restore the length (similarity transform about the first point).
  r.LengthBeforeRestore = PolylineLength(last.Points);
  r.LengthChangeBeforeRestore = (r.LengthBeforeRestore - r.Length3D) / r.Length3D;
  if (options.RestoreLength && r.LengthBeforeRestore > 0.0)
  {
    r.ScaleFactor = r.Length3D / r.LengthBeforeRestore;
    const Vec2 origin = last.Points[0];
    for (Vec2& p : last.Points)
    {
      p = origin + r.ScaleFactor * (p - origin);
    }
    UpdateArcLength(last);
  }
  r.Length2D = PolylineLength(last.Points);
  r.IntersectionsAfter = CountSelfIntersections(last.Points);
  {
    // Clearance of the ribbon the spacing made room for: radii taken k times (k = 1: as is).
    const double k = options.Spacing.RibbonWidthFactor;
    Skeleton2 wide;
    const Skeleton2* measured = &last;
    if (k != 1.0)
    {
      wide = last;
      for (double& x : wide.Radius)
      {
        x *= k;
      }
      measured = &wide;
    }
    r.MinClearance = MinClearance(
      *measured, k * options.Spacing.DefaultRadius, options.Spacing.NeighbourArcFactor);
    r.RadiusSegmentViolations = RadiusSegmentViolations(*measured, options.Spacing.RadiusScale,
      k * options.Spacing.DefaultRadius, options.Spacing.NeighbourArcFactor);
  }

  r.Final = std::move(last);
  if (options.KeepStages)
  {
    r.Resampled = std::move(resampled);
    r.Projected = std::move(projected);
    r.Lengthened = std::move(lengthened);
    r.Untangled = std::move(untangled);
    r.Smoothed = std::move(smoothed);
    r.Spaced = std::move(spaced);
  }
  r.Seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ReportProgress(progress, 1.0);
  return r;
}
}
