// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapMapRasterizer.h"

#include "tubemapError.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace tubemap
{
namespace
{
constexpr std::int64_t SubPixel = 256; // snapping grid: 1/256 pixel

void CheckTriangles(const TriMesh& map)
{
  if (map.Triangles.empty())
  {
    throw Error("the flattened map has no triangles");
  }
  const Index n = static_cast<Index>(map.Points.size());
  for (std::size_t t = 0; t < map.Triangles.size(); ++t)
  {
    for (Index v : map.Triangles[t])
    {
      if (v < 0 || v >= n)
      {
        std::ostringstream msg;
        msg << "map triangle " << t << " refers to point " << v << "; the map has " << n
            << " points";
        throw Error(msg.str());
      }
      if (!std::isfinite(map.Points[static_cast<std::size_t>(v)][0]) ||
        !std::isfinite(map.Points[static_cast<std::size_t>(v)][1]))
      {
        std::ostringstream msg;
        msg << "map point " << v << " has a non-finite (u, v) coordinate";
        throw Error(msg.str());
      }
    }
  }
}

std::int64_t FloorDiv(std::int64_t a, std::int64_t b)
{
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}
std::int64_t CeilDiv(std::int64_t a, std::int64_t b)
{
  return -FloorDiv(-a, b);
}
}

MapImageGeometry ComputeMapImageGeometry(
  const TriMesh& map, double mmPerPixel, int longerSidePixels, int marginPixels)
{
  CheckTriangles(map);
  if (!std::isfinite(mmPerPixel) || mmPerPixel < 0.0)
  {
    std::ostringstream msg;
    msg << "the map scale is " << mmPerPixel << " mm per pixel; it must be positive (or 0 for "
        << "automatic)";
    throw Error(msg.str());
  }
  if (marginPixels < 0 || marginPixels > 4096)
  {
    std::ostringstream msg;
    msg << "the image margin is " << marginPixels << " pixels; it must be in [0, 4096]";
    throw Error(msg.str());
  }
  double lo[2] = { std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity() };
  double hi[2] = { -lo[0], -lo[1] };
  for (const Triangle& t : map.Triangles)
  {
    for (Index v : t)
    {
      const Vec3& p = map.Points[static_cast<std::size_t>(v)];
      for (int a = 0; a < 2; ++a)
      {
        lo[a] = std::min(lo[a], p[a]);
        hi[a] = std::max(hi[a], p[a]);
      }
    }
  }
  const double ex = hi[0] - lo[0];
  const double ey = hi[1] - lo[1];
  if (!(ex > 0.0) || !(ey > 0.0))
  {
    std::ostringstream msg;
    msg << "the map's bounding box is degenerate (" << ex << " x " << ey
        << " mm); the flattened mesh must span an area in the (u, v) plane";
    throw Error(msg.str());
  }
  double s = mmPerPixel;
  if (s == 0.0)
  {
    const int inner = longerSidePixels - 1 - 2 * marginPixels;
    if (longerSidePixels > MaxImageSide || inner < 1)
    {
      std::ostringstream msg;
      msg << "the image's longer side is " << longerSidePixels << " pixels with a margin of "
          << marginPixels << "; it must be in [" << 2 + 2 * marginPixels << ", " << MaxImageSide
          << "]";
      throw Error(msg.str());
    }
    s = std::max(ex, ey) / inner;
  }
  MapImageGeometry g;
  g.Spacing = s;
  const double w = std::ceil(ex / s - 1e-9) + 1.0 + 2.0 * marginPixels;
  const double h = std::ceil(ey / s - 1e-9) + 1.0 + 2.0 * marginPixels;
  if (!(w <= MaxImageSide) || !(h <= MaxImageSide) || !(w * h <= double(MaxImagePixels)))
  {
    std::ostringstream msg;
    msg << "the map image would be " << w << " x " << h << " pixels at " << s
        << " mm per pixel; at most " << MaxImageSide << " per side and " << MaxImagePixels
        << " in all are allowed (use a coarser scale)";
    throw Error(msg.str());
  }
  g.Width = static_cast<int>(w);
  g.Height = static_cast<int>(h);
  g.Origin = Vec2(lo[0] - marginPixels * s, lo[1] - marginPixels * s);
  return g;
}

MapRasterizer::MapRasterizer(const TriMesh& map, const MapImageGeometry& geometry)
  : Geom(geometry)
  , Tris(map.Triangles)
{
  CheckTriangles(map);
  if (!(geometry.Spacing > 0.0) || !std::isfinite(geometry.Spacing) || geometry.Width < 1 ||
    geometry.Height < 1 || geometry.Width > MaxImageSide || geometry.Height > MaxImageSide ||
    !geometry.Origin.allFinite())
  {
    throw Error("invalid map image geometry (non-positive scale or size, or size over the limit)");
  }
  const std::size_t np = map.Points.size();
  this->SX.assign(np, 0);
  this->SY.assign(np, 0);
  this->PX.assign(np, 0.0);
  this->PY.assign(np, 0.0);
  // Snapped coordinates stay within +-2^30 units so that edge functions fit in 64 bits.
  const double limit = double(std::int64_t(1) << 22);
  for (const Triangle& t : this->Tris)
  {
    for (Index v : t)
    {
      const std::size_t i = static_cast<std::size_t>(v);
      const Vec2 p = geometry.ToPixel(map.Points[i].head<2>());
      if (!(std::abs(p[0]) < limit) || !(std::abs(p[1]) < limit))
      {
        throw Error("a map point lies more than 2^22 pixels outside the image");
      }
      this->PX[i] = p[0];
      this->PY[i] = p[1];
      this->SX[i] = std::llround(p[0] * SubPixel);
      this->SY[i] = std::llround(p[1] * SubPixel);
    }
  }
  double total = 0.0;
  for (const Triangle& t : this->Tris)
  {
    const std::size_t a = t[0], b = t[1], c = t[2];
    total += (this->PX[b] - this->PX[a]) * (this->PY[c] - this->PY[a]) -
      (this->PY[b] - this->PY[a]) * (this->PX[c] - this->PX[a]);
  }
  this->Front = total >= 0.0 ? 1 : -1;

  const std::size_t nt = this->Tris.size();
  this->RowMin.assign(nt, 1);
  this->RowMax.assign(nt, 0);
  const int nbands = (geometry.Height + this->BandRows - 1) / this->BandRows;
  std::vector<Index> count(static_cast<std::size_t>(nbands) + 1, 0);
  for (std::size_t t = 0; t < nt; ++t)
  {
    const std::size_t a = this->Tris[t][0], b = this->Tris[t][1], c = this->Tris[t][2];
    const std::int64_t area = (this->SX[b] - this->SX[a]) * (this->SY[c] - this->SY[a]) -
      (this->SY[b] - this->SY[a]) * (this->SX[c] - this->SX[a]);
    if (area * this->Front <= 0)
    {
      ++this->Skipped;
      continue;
    }
    const std::int64_t ymin = std::min({ this->SY[a], this->SY[b], this->SY[c] });
    const std::int64_t ymax = std::max({ this->SY[a], this->SY[b], this->SY[c] });
    const std::int64_t r0 = std::max<std::int64_t>(0, CeilDiv(ymin, SubPixel));
    const std::int64_t r1 = std::min<std::int64_t>(geometry.Height - 1, FloorDiv(ymax, SubPixel));
    if (r0 > r1)
    {
      continue;
    }
    this->RowMin[t] = static_cast<std::int32_t>(r0);
    this->RowMax[t] = static_cast<std::int32_t>(r1);
    for (std::int64_t band = r0 / this->BandRows; band <= r1 / this->BandRows; ++band)
    {
      ++count[static_cast<std::size_t>(band) + 1];
    }
  }
  for (int b = 0; b < nbands; ++b)
  {
    count[static_cast<std::size_t>(b) + 1] += count[static_cast<std::size_t>(b)];
  }
  this->BandStart = count;
  this->BandTris.assign(static_cast<std::size_t>(count.back()), 0);
  std::vector<Index> fill(count.begin(), count.end() - 1);
  for (std::size_t t = 0; t < nt; ++t)
  {
    if (this->RowMin[t] > this->RowMax[t])
    {
      continue;
    }
    for (int band = this->RowMin[t] / this->BandRows; band <= this->RowMax[t] / this->BandRows;
         ++band)
    {
      this->BandTris[static_cast<std::size_t>(fill[static_cast<std::size_t>(band)]++)] =
        static_cast<Index>(t);
    }
  }
}

void MapRasterizer::RasterizeRow(int row, std::vector<MapPixelSample>& out) const
{
  out.clear();
  if (row < 0 || row >= this->Geom.Height || this->BandStart.empty())
  {
    return;
  }
  const std::int64_t Y = static_cast<std::int64_t>(row) * SubPixel;
  const double y = row;
  const std::size_t band = static_cast<std::size_t>(row / this->BandRows);
  for (Index k = this->BandStart[band]; k < this->BandStart[band + 1]; ++k)
  {
    const std::size_t t = static_cast<std::size_t>(this->BandTris[static_cast<std::size_t>(k)]);
    if (row < this->RowMin[t] || row > this->RowMax[t])
    {
      continue;
    }
    // Vertices in counter-clockwise order (slot s of v[] is triangle corner slot[s]).
    int slot[3] = { 0, 1, 2 };
    if (this->Front < 0)
    {
      std::swap(slot[1], slot[2]);
    }
    std::size_t v[3];
    for (int s = 0; s < 3; ++s)
    {
      v[s] = static_cast<std::size_t>(this->Tris[t][slot[s]]);
    }
    // The scan line's x-range over the triangle, conservatively widened by a pixel.
    double xmin = std::numeric_limits<double>::infinity();
    double xmax = -xmin;
    for (int e = 0; e < 3; ++e)
    {
      const std::size_t a = v[e], b = v[(e + 1) % 3];
      const double ya = this->PY[a], yb = this->PY[b];
      const double lo = std::min(ya, yb) - 1e-3, hi = std::max(ya, yb) + 1e-3;
      if (y < lo || y > hi)
      {
        continue;
      }
      double x;
      if (std::abs(yb - ya) < 1e-12)
      {
        xmin = std::min({ xmin, this->PX[a], this->PX[b] });
        xmax = std::max({ xmax, this->PX[a], this->PX[b] });
        continue;
      }
      double f = (y - ya) / (yb - ya);
      f = std::min(1.0, std::max(0.0, f));
      x = this->PX[a] + f * (this->PX[b] - this->PX[a]);
      xmin = std::min(xmin, x);
      xmax = std::max(xmax, x);
    }
    if (!(xmin <= xmax))
    {
      continue;
    }
    const int i0 = std::max(0, static_cast<int>(std::floor(xmin)) - 1);
    const int i1 = std::min(this->Geom.Width - 1, static_cast<int>(std::ceil(xmax)) + 1);
    // Integer edge functions E(X) = dx * (Y - ay) - dy * (X - ax), and the tie rule.
    std::int64_t dx[3], dy[3], ax[3], ay[3];
    bool tie[3];
    for (int e = 0; e < 3; ++e)
    {
      const std::size_t a = v[e], b = v[(e + 1) % 3];
      dx[e] = this->SX[b] - this->SX[a];
      dy[e] = this->SY[b] - this->SY[a];
      ax[e] = this->SX[a];
      ay[e] = this->SY[a];
      tie[e] = dy[e] < 0 || (dy[e] == 0 && dx[e] > 0);
    }
    // Barycentrics from the exact (unsnapped) coordinates of the triangle in its own order.
    const std::size_t p0 = static_cast<std::size_t>(this->Tris[t][0]);
    const std::size_t p1 = static_cast<std::size_t>(this->Tris[t][1]);
    const std::size_t p2 = static_cast<std::size_t>(this->Tris[t][2]);
    double x0 = this->PX[p0], y0 = this->PY[p0], x1 = this->PX[p1], y1 = this->PY[p1],
           x2 = this->PX[p2], y2 = this->PY[p2];
    double area = (x1 - x0) * (y2 - y0) - (y1 - y0) * (x2 - x0);
    if (!(std::abs(area) > 1e-12))
    {
      // Exactly degenerate but not after snapping: use the snapped coordinates.
      const double inv = 1.0 / SubPixel;
      x0 = this->SX[p0] * inv, y0 = this->SY[p0] * inv, x1 = this->SX[p1] * inv;
      y1 = this->SY[p1] * inv, x2 = this->SX[p2] * inv, y2 = this->SY[p2] * inv;
      area = (x1 - x0) * (y2 - y0) - (y1 - y0) * (x2 - x0);
    }
    const double invArea = 1.0 / area;
    for (int i = i0; i <= i1; ++i)
    {
      const std::int64_t X = static_cast<std::int64_t>(i) * SubPixel;
      bool inside = true;
      for (int e = 0; e < 3 && inside; ++e)
      {
        const std::int64_t E = dx[e] * (Y - ay[e]) - dy[e] * (X - ax[e]);
        inside = E > 0 || (E == 0 && tie[e]);
      }
      if (!inside)
      {
        continue;
      }
      const double px = i;
      double b0 = ((x1 - px) * (y2 - y) - (y1 - y) * (x2 - px)) * invArea;
      double b1 = ((x2 - px) * (y0 - y) - (y2 - y) * (x0 - px)) * invArea;
      double b2 = 1.0 - b0 - b1;
      // A centre claimed through the snapped triangle may sit a hair outside the exact one.
      b0 = std::max(0.0, b0);
      b1 = std::max(0.0, b1);
      b2 = std::max(0.0, b2);
      const double sum = b0 + b1 + b2;
      MapPixelSample s;
      s.X = i;
      s.Triangle = static_cast<Index>(t);
      s.B[0] = b0 / sum;
      s.B[1] = b1 / sum;
      s.B[2] = b2 / sum;
      out.push_back(s);
    }
  }
}
}
