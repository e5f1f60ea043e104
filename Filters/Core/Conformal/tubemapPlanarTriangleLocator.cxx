// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapPlanarTriangleLocator.h"

#include "tubemapError.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tubemap
{
namespace
{
// Closest point to p on segment [a, b].
Vec2 ClosestOnSegment(const Vec2& p, const Vec2& a, const Vec2& b)
{
  const Vec2 e = b - a;
  const double l2 = e.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - a).dot(e) / l2, 0.0, 1.0) : 0.0;
  return a + t * e;
}
}

PlanarTriangleLocator::PlanarTriangleLocator(
  const Polyline2& points, const std::vector<Triangle>& triangles)
  : Points(points)
  , Triangles(triangles)
{
  if (triangles.empty() || points.empty())
  {
    throw Error("point location: the mesh has no triangles");
  }
  Vec2 lo(std::numeric_limits<double>::max(), std::numeric_limits<double>::max());
  Vec2 hi = -lo;
  double area = 0.0;
  const Index np = static_cast<Index>(points.size());
  for (const Triangle& t : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (t[k] < 0 || t[k] >= np)
      {
        throw Error("point location: a triangle index is out of range");
      }
      if (!points[t[k]].allFinite())
      {
        throw Error("point location: a vertex has a non-finite position");
      }
      lo = lo.cwiseMin(points[t[k]]);
      hi = hi.cwiseMax(points[t[k]]);
    }
    const Vec2 e1 = points[t[1]] - points[t[0]], e2 = points[t[2]] - points[t[0]];
    area += 0.5 * std::abs(e1.x() * e2.y() - e1.y() * e2.x());
  }
  const Vec2 ext = (hi - lo).cwiseMax(Vec2(1e-300, 1e-300));
  // About two triangles per cell.
  this->Cell = std::sqrt(std::max(2.0 * area / triangles.size(), 1e-300));
  while ((ext.x() / this->Cell + 1) * (ext.y() / this->Cell + 1) > 4.0 * triangles.size() + 16)
  {
    this->Cell *= 1.5;
  }
  this->Lo = lo;
  this->Nx = static_cast<int>(ext.x() / this->Cell) + 1;
  this->Ny = static_cast<int>(ext.y() / this->Cell) + 1;
  this->Start.assign(static_cast<std::size_t>(this->Nx) * this->Ny + 1, 0);
  auto cellRange = [this](const Triangle& t, int& x0, int& x1, int& y0, int& y1) {
    Vec2 a = this->Points[t[0]], b = a;
    for (int k = 1; k < 3; ++k)
    {
      a = a.cwiseMin(this->Points[t[k]]);
      b = b.cwiseMax(this->Points[t[k]]);
    }
    x0 = std::clamp(static_cast<int>((a.x() - this->Lo.x()) / this->Cell), 0, this->Nx - 1);
    x1 = std::clamp(static_cast<int>((b.x() - this->Lo.x()) / this->Cell), 0, this->Nx - 1);
    y0 = std::clamp(static_cast<int>((a.y() - this->Lo.y()) / this->Cell), 0, this->Ny - 1);
    y1 = std::clamp(static_cast<int>((b.y() - this->Lo.y()) / this->Cell), 0, this->Ny - 1);
  };
  for (const Triangle& t : triangles)
  {
    int x0, x1, y0, y1;
    cellRange(t, x0, x1, y0, y1);
    for (int y = y0; y <= y1; ++y)
    {
      for (int x = x0; x <= x1; ++x)
      {
        ++this->Start[static_cast<std::size_t>(y) * this->Nx + x + 1];
      }
    }
  }
  for (std::size_t c = 1; c < this->Start.size(); ++c)
  {
    this->Start[c] += this->Start[c - 1];
  }
  this->Items.resize(this->Start.back());
  std::vector<Index> fill(this->Start.begin(), this->Start.end() - 1);
  for (std::size_t f = 0; f < triangles.size(); ++f)
  {
    int x0, x1, y0, y1;
    cellRange(triangles[f], x0, x1, y0, y1);
    for (int y = y0; y <= y1; ++y)
    {
      for (int x = x0; x <= x1; ++x)
      {
        this->Items[fill[static_cast<std::size_t>(y) * this->Nx + x]++] = static_cast<Index>(f);
      }
    }
  }
}

bool PlanarTriangleLocator::Barycentric(Index t, const Vec2& p, Eigen::Vector3d& w) const
{
  const Triangle& tri = this->Triangles[t];
  const Vec2& a = this->Points[tri[0]];
  const Vec2& b = this->Points[tri[1]];
  const Vec2& c = this->Points[tri[2]];
  auto cross = [](const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); };
  const double area = cross(b - a, c - a);
  if (area == 0.0 || !std::isfinite(area))
  {
    return false;
  }
  w[0] = cross(b - p, c - p) / area;
  w[1] = cross(c - p, a - p) / area;
  w[2] = 1.0 - w[0] - w[1];
  return true;
}

PlanarTriangleLocator::Hit PlanarTriangleLocator::Locate(const Vec2& p) const
{
  Hit best;
  double bestScore = -std::numeric_limits<double>::infinity();
  const int cx = std::clamp(static_cast<int>((p.x() - this->Lo.x()) / this->Cell), 0, this->Nx - 1);
  const int cy = std::clamp(static_cast<int>((p.y() - this->Lo.y()) / this->Cell), 0, this->Ny - 1);
  auto scanCell = [&](int x, int y) {
    const std::size_t c = static_cast<std::size_t>(y) * this->Nx + x;
    for (Index k = this->Start[c]; k < this->Start[c + 1]; ++k)
    {
      Eigen::Vector3d w;
      if (!this->Barycentric(this->Items[k], p, w))
      {
        continue;
      }
      const double score = w.minCoeff();
      if (score > bestScore)
      {
        bestScore = score;
        best.Triangle = this->Items[k];
        best.Barycentric = w;
      }
    }
  };
  scanCell(cx, cy);
  if (bestScore >= -1e-12)
  {
    best.Barycentric = best.Barycentric.cwiseMax(0.0);
    best.Barycentric /= best.Barycentric.sum();
    return best;
  }
  // Outside (or in a cell whose triangles do not cover p): nearest triangle in growing rings.
  double bestDist = std::numeric_limits<double>::infinity();
  Hit nearest;
  const int maxRing = std::max(this->Nx, this->Ny);
  for (int ring = 0; ring <= maxRing; ++ring)
  {
    for (int y = cy - ring; y <= cy + ring; ++y)
    {
      for (int x = cx - ring; x <= cx + ring; ++x)
      {
        if (x < 0 || y < 0 || x >= this->Nx || y >= this->Ny ||
          (std::abs(x - cx) != ring && std::abs(y - cy) != ring))
        {
          continue;
        }
        const std::size_t c = static_cast<std::size_t>(y) * this->Nx + x;
        for (Index k = this->Start[c]; k < this->Start[c + 1]; ++k)
        {
          const Index t = this->Items[k];
          Eigen::Vector3d w;
          if (!this->Barycentric(t, p, w))
          {
            continue;
          }
          if (w.minCoeff() >= -1e-12)
          {
            nearest.Triangle = t;
            nearest.Barycentric = w.cwiseMax(0.0) / w.cwiseMax(0.0).sum();
            nearest.Outside = 0.0;
            return nearest;
          }
          const Triangle& tri = this->Triangles[t];
          double d = std::numeric_limits<double>::infinity();
          Vec2 q = p;
          for (int e = 0; e < 3; ++e)
          {
            const Vec2 s = ClosestOnSegment(p, this->Points[tri[e]], this->Points[tri[(e + 1) % 3]]);
            const double de = (s - p).norm();
            if (de < d)
            {
              d = de;
              q = s;
            }
          }
          if (d < bestDist)
          {
            bestDist = d;
            nearest.Triangle = t;
            Eigen::Vector3d wq;
            this->Barycentric(t, q, wq);
            wq = wq.cwiseMax(0.0);
            nearest.Barycentric = wq / wq.sum();
            nearest.Outside = d;
          }
        }
      }
    }
    // Anything farther than the rings searched so far cannot be closer.
    if (nearest.Triangle >= 0 && bestDist <= ring * this->Cell)
    {
      break;
    }
  }
  return nearest;
}
}
