// SPDX-License-Identifier: BSD-3-Clause
// Resampling a 3D centerline to (nearly) equal spacing: the first step of the skeleton layout
// ("all operations are performed on a discretized version of the skeleton with initial equal
// spacing between points", paper section 3).
#ifndef tubemapResample_h
#define tubemapResample_h

#include "tubemapSkeletonTypes.h"

namespace tubemap
{
// Resamples `input` to m + 1 points at equal steps of ARC LENGTH along the input polyline,
// m = max(2, round(L / spacing)), so the step is L / m (within half a step of `spacing`, mm,
// default 1). The first and last points are the input's end points exactly. The output's
// chords equal the step on straight parts and are slightly shorter where the input bends
// inside a step; ArcLength is recomputed from the output chords.
//
// Radius (when present) and OriginalIndex are interpolated linearly in arc length; with
// OriginalIndex = 0..n-1 on input (MakeSkeleton3) the output OriginalIndex is the fractional
// input point index. Consecutive repeated input points (zero-length segments) are skipped.
//
// Throws tubemap::Error for: invalid input (see ValidateCenterline: fewer than 3 points,
// non-finite coordinates, bad radii, zero length, or ArcLength/OriginalIndex of the wrong
// size), a spacing that is not finite and > 0, or more than 50 million output points.
Skeleton3 Resample(const Skeleton3& input, double spacing = 1.0);
}

#endif
