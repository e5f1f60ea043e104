// SPDX-License-Identifier: BSD-3-Clause
// The colon's air segments, in colon order, from a CT and a colon label (issue 24, item 1;
// VTK-free, ITK-free).
//
// A collapsed or fluid-filled stretch splits the insufflated lumen into several air components;
// the CT-only path keeps one (the largest, or the one at a seed), so the map would silently show
// part of the colon. Given a colon label (e.g. TotalSegmentator's label 20) on the CT's grid:
//   1. The label's centerline: tubemapLumenCenterline on the label mask (the penalized minimal
//      path between its two tips). It crosses the collapsed parts, which the label still
//      covers, so its arc length is the colon's. A label in pieces (26-connected; a CT slab
//      that cuts the colon, a segmentation's breaks) gets one centerline per piece of at least
//      MinLabelPieceVolume, chained into one: the piece with the lowest tip (world z, the feet:
//      the rectum) first, from that tip, then from the current end to the unused piece with
//      the nearest tip, joined by a straight bridge. A bridge is a guess at the colon's course
//      where the label says nothing: its length is the tips' distance, a lower bound of the
//      missing colon's; the bridges are reported.
//   2. Colon air: voxels below AirThreshold within LabelMargin mm of the label (a box dilation
//      by ceil(LabelMargin / spacing) voxels: a label drawn on the wall's inner edge still holds
//      its lumen air), labelled into components (Connectivity); those of at least
//      MinSegmentVolume are the segments.
//   3. Each segment's interval along the colon: the arc lengths of its voxels' nearest centerline
//      points (voxels sampled about every 1.5 mm), sorted, split where consecutive values jump
//      by more than MaxArcJump mm, and the stretch with the most samples kept: where a segment
//      abuts another part of the colon (a flexure folded onto itself) its wall voxels can lie
//      nearer that part's centerline, and those few would otherwise stretch the interval over
//      it. Segments are sorted by the interval's middle; the gaps are the parts of
//      [0, colon length] no segment covers, when at least MinGap mm long.
// Each segment also gets a seed point: of its sampled voxels off the grid's faces with their 6
// neighbours in the segment (else of all), the one nearest to its interval's middle on the
// centerline (the CT-only lumen segmentation takes it to keep that
// component, see tubemapLumenMask.h).
//
// Failure modes (tubemap::Error): an invalid grid, a null CT or label, a label with no voxel
// ("colon label has no voxel"), a label too small for a centerline, no air segment in the label
// ("no air in the colon label: ..."), invalid options. tubemap::Aborted from the callback.
// Cost: the label's centerline (its bounding box) plus one pass over the label's box.
#ifndef tubemapColonSegments_h
#define tubemapColonSegments_h

#include "tubemapImagingGrid.h"
#include "tubemapLumenCenterline.h"
#include "tubemapLumenMask.h"
#include "tubemapVoxelRuns.h"

#include <cstdint>
#include <utility>
#include <vector>

namespace tubemap
{
struct ColonSegmentsOptions
{
  double AirThreshold = -800.0;    // HU, as the lumen segmentation's default
  int Connectivity = 26;           // 6, 18 or 26
  double LabelMargin = DefaultColonLabelMargin; // mm
  double MinSegmentVolume = 1000.0; // mm^3 (1 mL): smaller pockets are not segments
  double MaxArcJump = 10.0;        // mm, see step 3
  double MinGap = 5.0;             // mm
  double MinLabelPieceVolume = 5000.0; // mm^3 (5 mL): smaller label pieces are left out
  int Threads = 0;                 // 0: ImagingThreadCount()
};

struct ColonSegment
{
  double StartArc = 0.0; // mm along the colon centerline (rectum = 0)
  double EndArc = 0.0;
  Index Voxels = 0;
  double Volume = 0.0;   // mm^3
  Vec3 SeedPoint = Vec3::Zero(); // world mm, a voxel of the segment
  double Length() const { return this->EndArc - this->StartArc; }
};

struct ColonGap
{
  double StartArc = 0.0;
  double EndArc = 0.0;
  double Length() const { return this->EndArc - this->StartArc; }
};

struct ColonSegments
{
  LumenCenterline Centerline;           // of the label
  Index LabelVoxels = 0;
  Index LabelPieces = 0;                // label pieces chained into the centerline
  // Arc intervals, mm, of the parts of the centerline no lumen gives: the straight bridges
  // between label pieces, or the crossings of tissue between air components (tubemapColonCourse).
  std::vector<std::pair<double, double>> Bridges;
  std::vector<ColonSegment> Segments;   // colon order (rectum first)
  std::vector<ColonGap> Gaps;           // colon order
  Index SmallComponents = 0;            // air components in the label below MinSegmentVolume
  // From the CT alone (tubemapColonCourse.h): candidate air components the chain did not reach
  // (lungs, stomach, small bowel pockets), and their volume, mm^3. 0 with a label.
  Index LeftOutComponents = 0;
  double LeftOutVolume = 0.0;
  double ColonLength() const { return this->Centerline.Length; }
  // Sum of the segments' interval lengths, overlaps counted once, over the colon length.
  double AirLengthFraction() const;
  // Index of the segment covering the longest stretch of the colon (-1 when none).
  Index LongestSegment() const;
};

// hu and colon have grid.VoxelCount() values (i fastest); colon: nonzero = colon.
ColonSegments FindColonSegments(const float* hu, const std::uint8_t* colon, const ImagingGrid& grid,
  const ColonSegmentsOptions& options = {}, const ProgressCallback& progress = {});
ColonSegments FindColonSegments(const std::int16_t* hu, const std::uint8_t* colon,
  const ImagingGrid& grid, const ColonSegmentsOptions& options = {},
  const ProgressCallback& progress = {});
ColonSegments FindColonSegments(const double* hu, const std::uint8_t* colon,
  const ImagingGrid& grid, const ColonSegmentsOptions& options = {},
  const ProgressCallback& progress = {});

// Steps 3-4 above on a given centerline (shared with tubemapColonCourse, so that both define a
// segment's interval, its seed point and the gaps alike). On entry out.Centerline is set and
// out.Segments holds one segment per selected component of `components` (the labelling of
// `air`): segmentOf[c] is its index, -1 for the other components; Voxels and Volume are the
// caller's. PlaceColonSegments = ProjectColonSegments (step 3: each segment's StartArc, EndArc
// and SeedPoint, the segments' order unchanged) + OrderColonSegments (the segments sorted in
// colon order, the gaps of at least minGap mm appended to out.Gaps).
void PlaceColonSegments(const VoxelRuns& air, const RunComponents& components,
  const std::vector<Index>& segmentOf, const ImagingGrid& grid, double maxArcJump, double minGap,
  ColonSegments& out, const ProgressCallback& progress = {});
void ProjectColonSegments(const VoxelRuns& air, const RunComponents& components,
  const std::vector<Index>& segmentOf, const ImagingGrid& grid, double maxArcJump,
  ColonSegments& out, const ProgressCallback& progress = {});
void OrderColonSegments(ColonSegments& out, double minGap);
}

#endif
