// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapMapBoundary.h"

#include <string>

namespace tubemap
{
MapBoundary ComputeMapBoundary(const TriMesh& closedMesh, const Polyline3& centerline,
  const Polyline2& skeleton2D, const MapBoundaryOptions& options,
  const ProgressCallback& progress)
{
  if (centerline.size() != skeleton2D.size())
  {
    throw Error("centerline has " + std::to_string(centerline.size()) +
      " points but the 2D skeleton has " + std::to_string(skeleton2D.size()) +
      "; they must correspond point by point");
  }
  MapBoundary out;
  auto stage = [&](double a, double b) -> ProgressCallback {
    if (!progress)
    {
      return {};
    }
    return [=](double f) { return progress(a + (b - a) * f); };
  };
  out.Sliced = SliceSurface(closedMesh, centerline, options.Slicing, stage(0.0, 0.6));
  out.Correspondence =
    ComputeSkeletalCorrespondence(out.Sliced, centerline, options.Correspondence);
  ReportProgress(progress, 0.7);
  out.Radius = ComputeSkeletonRadius(out.Sliced, out.Correspondence, centerline, options.Radius);
  ReportProgress(progress, 0.85);
  out.Boundary = PlaceBoundary(skeleton2D, out.Radius.Radius,
    MakeBoundaryLoopInput(out.Sliced, out.Correspondence), options.Boundary);
  ReportProgress(progress, 1.0);
  return out;
}

std::vector<double> MeasureCenterlineRadius(const TriMesh& closedMesh, const Polyline3& centerline,
  const MapBoundaryOptions& options, const ProgressCallback& progress)
{
  const SlicedSurface pre = SliceSurface(closedMesh, centerline, options.Slicing, progress);
  const SkeletalCorrespondence pc =
    ComputeSkeletalCorrespondence(pre, centerline, options.Correspondence);
  return ComputeSkeletonRadius(pre, pc, centerline, options.Radius).Radius;
}
}
