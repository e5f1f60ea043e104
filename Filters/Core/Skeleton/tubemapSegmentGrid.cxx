// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapSegmentGrid.h"

#include "tubemapError.h"

#include <algorithm>
#include <cmath>

namespace tubemap
{
void SegmentGrid::Build(const Polyline2& points, bool closed, double cellSize, double margin)
{
  const Index n = static_cast<Index>(points.size());
  const Index m = n < 2 ? 0 : (closed ? n : n - 1);
  double xmin = 0.0, xmax = 0.0, ymin = 0.0, ymax = 0.0;
  double total = 0.0;
  Index counted = 0;
  bool first = true;
  for (const Vec2& p : points)
  {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
    {
      throw Error("segment grid: polyline has a non-finite coordinate");
    }
    if (first)
    {
      xmin = xmax = p.x();
      ymin = ymax = p.y();
      first = false;
    }
    xmin = std::min(xmin, p.x());
    xmax = std::max(xmax, p.x());
    ymin = std::min(ymin, p.y());
    ymax = std::max(ymax, p.y());
  }
  for (Index s = 0; s < m; ++s)
  {
    const double l = (points[(s + 1) % n] - points[s]).norm();
    if (l > 0.0)
    {
      total += l;
      ++counted;
    }
  }
  margin = std::isfinite(margin) ? std::max(0.0, margin) : 0.0;
  xmin -= margin;
  ymin -= margin;
  xmax += margin;
  ymax += margin;
  const double w = xmax - xmin, h = ymax - ymin;
  double cell = cellSize > 0.0 && std::isfinite(cellSize) ? cellSize
                                                          : (counted > 0 ? total / counted : 0.0);
  const double mm = static_cast<double>(std::max<Index>(m, 1));
  // Bound the number of cells: w*h/cell^2 <= 2m and max(w,h)/cell <= 4m+1.
  cell = std::max({ cell, std::sqrt(w * h / (2.0 * mm)), std::max(w, h) / (4.0 * mm + 1.0) });
  if (!(cell > 0.0) || !std::isfinite(cell))
  {
    cell = 1.0;
  }
  this->X0 = xmin;
  this->Y0 = ymin;
  this->H = cell;
  this->InvH = 1.0 / cell;
  this->NX = static_cast<int>(std::min(w / cell, 4.0 * mm + 2.0)) + 1;
  this->NY = static_cast<int>(std::min(h / cell, 4.0 * mm + 2.0)) + 1;
  this->Cells.assign(static_cast<std::size_t>(this->NX) * this->NY, {});
  this->SegmentCells.assign(static_cast<std::size_t>(m), { 0, 0, -1, -1 });
  this->Stamps.assign(static_cast<std::size_t>(m), 0);
  this->Stamp = 0;
  for (Index s = 0; s < m; ++s)
  {
    const Vec2& a = points[s];
    const Vec2& b = points[(s + 1) % n];
    this->Insert(s,
      { this->CellX(std::min(a.x(), b.x())), this->CellY(std::min(a.y(), b.y())),
        this->CellX(std::max(a.x(), b.x())), this->CellY(std::max(a.y(), b.y())) });
  }
}

namespace
{
// The cell of coordinate v (in cell units from the grid's origin) among n, clamped to
// [0, n - 1]; NaN gives 0.
int ClampedCell(double v, int n)
{
  if (!(v > 0.0))
  {
    return 0;
  }
  if (v >= n - 1)
  {
    return n - 1;
  }
  return static_cast<int>(v);
}
}

int SegmentGrid::CellX(double x) const
{
  return ClampedCell((x - this->X0) * this->InvH, this->NX);
}

int SegmentGrid::CellY(double y) const
{
  return ClampedCell((y - this->Y0) * this->InvH, this->NY);
}

std::uint32_t SegmentGrid::NextStamp() const
{
  if (++this->Stamp == 0)
  {
    std::fill(this->Stamps.begin(), this->Stamps.end(), 0);
    this->Stamp = 1;
  }
  return this->Stamp;
}

void SegmentGrid::Insert(Index s, const std::array<int, 4>& range)
{
  this->SegmentCells[s] = range;
  for (int y = range[1]; y <= range[3]; ++y)
  {
    for (int x = range[0]; x <= range[2]; ++x)
    {
      this->Cells[static_cast<std::size_t>(y) * this->NX + x].push_back(s);
    }
  }
}

void SegmentGrid::Remove(Index s)
{
  const std::array<int, 4> range = this->SegmentCells[s];
  for (int y = range[1]; y <= range[3]; ++y)
  {
    for (int x = range[0]; x <= range[2]; ++x)
    {
      auto& cell = this->Cells[static_cast<std::size_t>(y) * this->NX + x];
      auto it = std::find(cell.begin(), cell.end(), s);
      if (it != cell.end())
      {
        *it = cell.back();
        cell.pop_back();
      }
    }
  }
  this->SegmentCells[s] = { 0, 0, -1, -1 };
}

void SegmentGrid::MovePoint(Polyline2& points, Index k, const Vec2& q)
{
  const Index n = static_cast<Index>(points.size());
  points[k] = q;
  if (k > 0)
  {
    this->Update(k - 1, points[k - 1], points[k]);
  }
  if (k + 1 < n)
  {
    this->Update(k, points[k], points[k + 1]);
  }
}

void SegmentGrid::Update(Index s, const Vec2& a, const Vec2& b)
{
  if (s < 0 || s >= this->SegmentCount())
  {
    throw Error("segment grid: segment index out of range");
  }
  const std::array<int, 4> range = { this->CellX(std::min(a.x(), b.x())),
    this->CellY(std::min(a.y(), b.y())), this->CellX(std::max(a.x(), b.x())),
    this->CellY(std::max(a.y(), b.y())) };
  if (range == this->SegmentCells[s])
  {
    return;
  }
  this->Remove(s);
  this->Insert(s, range);
}
}
