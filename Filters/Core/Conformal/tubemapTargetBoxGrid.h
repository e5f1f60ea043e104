// SPDX-License-Identifier: BSD-3-Clause
// Internal to the target triangulation (tubemapTargetTriangulation.h): a uniform grid of cells
// over a bounding box holding the items whose boxes meet each cell (cell lists in CSR form, built
// once): the polygon's vertices for ear clipping, its edges' diametral boxes for the
// encroachment tests, the feature vertices' exemption discs.
#ifndef tubemapTargetBoxGrid_h
#define tubemapTargetBoxGrid_h

#include "tubemapTypes.h"

#include <algorithm>
#include <vector>

namespace tubemap
{
namespace target
{
class BoxGrid
{
public:
  void Init(const Vec2& lo, const Vec2& hi, double cell, Index expectedItems)
  {
    this->Lo = lo;
    const Vec2 ext = (hi - lo).cwiseMax(Vec2(1e-300, 1e-300));
    // Keep the cell count near the item count for long thin domains.
    double h = cell > 0 ? cell : std::max(ext.x(), ext.y());
    const double maxCells = std::max<double>(16.0, 4.0 * expectedItems);
    while ((ext.x() / h + 1) * (ext.y() / h + 1) > maxCells)
    {
      h *= 1.5;
    }
    this->H = h;
    this->Nx = static_cast<int>(ext.x() / h) + 1;
    this->Ny = static_cast<int>(ext.y() / h) + 1;
    this->Count.assign(static_cast<std::size_t>(this->Nx) * this->Ny + 1, 0);
  }
  int CellX(double x) const
  {
    return std::clamp(static_cast<int>((x - this->Lo.x()) / this->H), 0, this->Nx - 1);
  }
  int CellY(double y) const
  {
    return std::clamp(static_cast<int>((y - this->Lo.y()) / this->H), 0, this->Ny - 1);
  }
  // Two passes: Count() for every item box, then Finish(), then Fill() for every item box.
  template <class F>
  void ForCells(const Vec2& lo, const Vec2& hi, F&& f) const
  {
    const int x0 = this->CellX(lo.x()), x1 = this->CellX(hi.x());
    const int y0 = this->CellY(lo.y()), y1 = this->CellY(hi.y());
    for (int y = y0; y <= y1; ++y)
    {
      for (int x = x0; x <= x1; ++x)
      {
        f(static_cast<std::size_t>(y) * this->Nx + x);
      }
    }
  }
  void CountBox(const Vec2& lo, const Vec2& hi)
  {
    this->ForCells(lo, hi, [this](std::size_t c) { ++this->Count[c + 1]; });
  }
  void Finish()
  {
    for (std::size_t c = 1; c < this->Count.size(); ++c)
    {
      this->Count[c] += this->Count[c - 1];
    }
    this->Items.resize(this->Count.back());
    this->Fill.assign(this->Count.begin(), this->Count.end() - 1);
  }
  void FillBox(const Vec2& lo, const Vec2& hi, Index item)
  {
    this->ForCells(lo, hi, [this, item](std::size_t c) { this->Items[this->Fill[c]++] = item; });
  }
  template <class F>
  void Query(const Vec2& lo, const Vec2& hi, F&& f) const
  {
    this->ForCells(lo, hi, [this, &f](std::size_t c) {
      for (Index k = this->Count[c]; k < this->Count[c + 1]; ++k)
      {
        f(this->Items[k]);
      }
    });
  }

private:
  Vec2 Lo;
  double H = 1;
  int Nx = 1, Ny = 1;
  std::vector<Index> Count, Fill, Items;
};
}
}

#endif
