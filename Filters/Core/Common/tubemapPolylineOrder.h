// SPDX-License-Identifier: BSD-3-Clause
// Is a polyline given in order along its curve? In a polyline whose points follow the curve,
// each segment is about as long as the distance from a point to its nearest other point; in
// one whose points are shuffled (an unordered point list saved as a line), segments jump across
// the curve and are many times longer. Every later stage assumes the order (the skeleton's
// untangling of O(n^2) false crossings ran for hours), so the pipeline refuses such input.
#ifndef tubemapPolylineOrder_h
#define tubemapPolylineOrder_h

#include "tubemapTypes.h"

#include <string>

namespace tubemap
{
// The median length of the polyline's non-zero segments over the median distance from each
// distinct point to its nearest other point; 1 for fewer than 3 distinct points. About 1 for a
// polyline in order (0.5 to 2 for uneven sampling), n / 3 or more for shuffled points.
// O(n log n + n sqrt n) worst case.
double SegmentToNeighbourRatio(const Polyline3& points);

// Above this ratio the points are taken to be out of order.
constexpr double MaxSegmentToNeighbourRatio = 5.0;

// Empty when SegmentToNeighbourRatio <= MaxSegmentToNeighbourRatio; otherwise the message
// ("the centerline's points are not in order along the curve: ...").
std::string DescribePolylineOrder(const Polyline3& points, const std::string& what = "centerline");
}

#endif
