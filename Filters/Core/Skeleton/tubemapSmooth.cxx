// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapSmooth.h"

#include "tubemapSelfIntersections.h"

#include <cmath>

namespace tubemap
{
Skeleton2 Smooth(const Skeleton2& input, const SmoothOptions& options, SmoothReport* reportOut,
  const ProgressCallback& progress)
{
  ValidateSkeleton(input, "skeleton");
  if (options.Iterations < 0)
  {
    throw Error("smoothing: the number of iterations must be >= 0");
  }
  if (!std::isfinite(options.Factor) || !(options.Factor > 0.0) || options.Factor > 1.0)
  {
    throw Error("smoothing: the factor must be in (0, 1]");
  }
  const bool taubin = options.Method == SmoothMethod::Taubin;
  if (taubin &&
    (!std::isfinite(options.InflateFactor) || !(options.InflateFactor < 0.0) ||
      options.InflateFactor < -1.0))
  {
    throw Error("smoothing: the inflate factor must be in [-1, 0)");
  }
  SmoothReport report;
  Skeleton2 out = input;
  Polyline2& P = out.Points;
  const Index n = static_cast<Index>(P.size());
  report.LengthBefore = PolylineLength(P);
  SegmentGrid grid;
  Polyline2 target(n);
  const int steps = options.Iterations * (taubin ? 2 : 1);
  for (int it = 0; it < steps; ++it)
  {
    ReportProgress(progress, static_cast<double>(it) / steps);
    const double f = (taubin && it % 2 == 1) ? options.InflateFactor : options.Factor;
    grid.Build(P);
    for (Index k = 1; k + 1 < n; ++k)
    {
      target[k] = P[k] + f * (0.5 * (P[k - 1] + P[k + 1]) - P[k]);
    }
    for (Index k = 1; k + 1 < n; ++k)
    {
      Vec2 q = target[k];
      if (q == P[k])
      {
        continue;
      }
      bool ok = !PointMoveCreatesIntersection(P, grid, k, q);
      if (!ok)
      {
        q = 0.5 * (P[k] + target[k]);
        ok = q != P[k] && !PointMoveCreatesIntersection(P, grid, k, q);
      }
      if (!ok)
      {
        ++report.MovesRejected;
        continue;
      }
      grid.MovePoint(P, k, q); // k is interior: both its segments are re-binned
      ++report.MovesApplied;
    }
    if (!taubin || it % 2 == 1)
    {
      ++report.Iterations;
    }
  }
  report.LengthAfter = PolylineLength(P);
  UpdateArcLength(out);
  ReportProgress(progress, 1.0);
  if (reportOut)
  {
    *reportOut = report;
  }
  return out;
}
}
