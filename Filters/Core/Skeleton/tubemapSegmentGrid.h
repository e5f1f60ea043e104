// SPDX-License-Identifier: BSD-3-Clause
// A uniform grid over the segments of a 2D polyline, for near-linear intersection and
// proximity queries, with cheap updates when points move.
//
// Segment i joins point i and point i+1 (for a closed polyline, segment n-1 joins n-1 and 0).
// Each segment is binned into every cell its bounding box overlaps. The grid covers the
// polyline's bounding box enlarged by a margin; segments that move outside it are clamped into
// the border cells, which keeps every query correct (only slower), and Build() can be called
// again to re-fit. The cell size defaults to the mean segment length, enlarged when needed so
// that the grid never has more than about 10 cells per segment.
//
// Not thread-safe: queries use an internal visit stamp (a grid is cheap to build per thread).
#ifndef tubemapSegmentGrid_h
#define tubemapSegmentGrid_h

#include "tubemapTypes.h"

#include <array>
#include <cstdint>
#include <vector>

namespace tubemap
{
class SegmentGrid
{
public:
  SegmentGrid() = default;

  // Bins all segments of `points`. cellSize <= 0 picks the default; margin (same unit as the
  // points, >= 0) enlarges the covered box on every side, for polylines that will move.
  void Build(const Polyline2& points, bool closed = false, double cellSize = 0.0,
    double margin = 0.0);

  Index SegmentCount() const { return static_cast<Index>(this->SegmentCells.size()); }
  double CellSize() const { return this->H; }

  // True when p lies inside the box the grid was built over (queries stay fast there).
  bool Covers(const Vec2& p) const
  {
    return p.x() >= this->X0 && p.y() >= this->Y0 && p.x() <= this->X0 + this->NX * this->H &&
      p.y() <= this->Y0 + this->NY * this->H;
  }

  // Re-bins segment s whose end points are now a and b.
  void Update(Index s, const Vec2& a, const Vec2& b);

  // Moves point k of the open polyline the grid holds to q and re-bins its one or two segments
  // (the step every point-moving pass of the skeleton layout makes after its checks).
  void MovePoint(Polyline2& points, Index k, const Vec2& q);

  // Calls visit(segment) once for each segment binned in a cell overlapping the box
  // [lo, hi] (a superset of the segments whose bounding box meets it). visit returns true to
  // stop early; Visit returns true when it was stopped.
  template <class F>
  bool Visit(const Vec2& lo, const Vec2& hi, F&& visit) const
  {
    const int x0 = this->CellX(lo.x()), x1 = this->CellX(hi.x());
    const int y0 = this->CellY(lo.y()), y1 = this->CellY(hi.y());
    const std::uint32_t stamp = this->NextStamp();
    for (int y = y0; y <= y1; ++y)
    {
      for (int x = x0; x <= x1; ++x)
      {
        for (Index s : this->Cells[static_cast<std::size_t>(y) * this->NX + x])
        {
          if (this->Stamps[s] != stamp)
          {
            this->Stamps[s] = stamp;
            if (visit(s))
            {
              return true;
            }
          }
        }
      }
    }
    return false;
  }

private:
  int CellX(double x) const;
  int CellY(double y) const;
  std::uint32_t NextStamp() const;
  void Insert(Index s, const std::array<int, 4>& range);
  void Remove(Index s);

  double X0 = 0.0, Y0 = 0.0, H = 1.0, InvH = 1.0;
  int NX = 1, NY = 1;
  std::vector<std::vector<Index>> Cells;
  std::vector<std::array<int, 4>> SegmentCells; // x0, y0, x1, y1 per segment
  mutable std::vector<std::uint32_t> Stamps;
  mutable std::uint32_t Stamp = 0;
};
}

#endif
