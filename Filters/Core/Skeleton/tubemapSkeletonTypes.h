// SPDX-License-Identifier: BSD-3-Clause
// The skeleton (centerline) records passed between the steps of the skeleton layout
// (paper section 3), with the per-point data every step carries.
//
// Per point, every step's output has:
//   - ArcLength (mm): distance along that step's own polyline from its first point (so after
//     projection it is the 2D projected arc length, after lengthening it equals the 3D one);
//     ArcLengthArrayName = tubemap::ArrayNames::ArcLength.
//   - OriginalIndex: the position of the point on the ORIGINAL input centerline, as a
//     fractional point index: 12.25 means a quarter of the way (by arc length) from input
//     point 12 to input point 13. Steps after resampling keep the point count and copy it, so
//     it always refers back to the input the user gave (ArrayNames::OriginalIndex).
//   - Radius (mm, optional): empty when the input had none, else one value per point
//     (linearly interpolated in arc length by resampling, copied by the other steps).
#ifndef tubemapSkeletonTypes_h
#define tubemapSkeletonTypes_h

#include "tubemapTypes.h"

#include <string>
#include <vector>

namespace tubemap
{
struct Skeleton3
{
  Polyline3 Points;
  std::vector<double> Radius;        // empty, or one per point
  std::vector<double> ArcLength;     // one per point
  std::vector<double> OriginalIndex; // one per point
};

struct Skeleton2
{
  Polyline2 Points;
  std::vector<double> Radius;
  std::vector<double> ArcLength;
  std::vector<double> OriginalIndex;
};

// A skeleton from raw input points: ArcLength computed, OriginalIndex = 0, 1, ..., n-1, Radius
// copied (may be empty). Validates like ValidateCenterline.
Skeleton3 MakeSkeleton3(const Polyline3& points, const std::vector<double>& radius = {});
Skeleton2 MakeSkeleton2(const Polyline2& points, const std::vector<double>& radius = {});

// Throws tubemap::Error naming the problem when: fewer than 3 points ("centerline has 2
// points; at least 3 are needed"), a non-finite coordinate, a radius array of the wrong size,
// a negative or non-finite radius, or zero total length. `what` names the input in messages.
void ValidateCenterline(const Polyline3& points, const std::vector<double>& radius,
  const std::string& what = "centerline");
void ValidateCenterline(const Polyline2& points, const std::vector<double>& radius,
  const std::string& what = "skeleton");

// Checks the array sizes of a skeleton record (ArcLength, OriginalIndex, Radius) against its
// point count, and the points as ValidateCenterline does.
void ValidateSkeleton(const Skeleton3& s, const std::string& what = "centerline");
void ValidateSkeleton(const Skeleton2& s, const std::string& what = "skeleton");

std::vector<double> CumulativeArcLength(const Polyline3& points);
std::vector<double> CumulativeArcLength(const Polyline2& points);
double PolylineLength(const Polyline3& points);
double PolylineLength(const Polyline2& points);

// Recomputes s.ArcLength from s.Points.
void UpdateArcLength(Skeleton2& s);
}

#endif
