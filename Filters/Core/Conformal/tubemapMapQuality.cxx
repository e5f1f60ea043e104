// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapMapQuality.h"

#include "tubemapError.h"

#include <cmath>
#include <limits>

namespace tubemap
{
MapQuality ComputeMapQuality(const TriMesh& surface, const Polyline2& map, int orientationSign)
{
  const std::size_t nf = surface.Triangles.size();
  if (map.size() != surface.Points.size())
  {
    throw Error("map quality: " + std::to_string(map.size()) + " map positions for " +
      std::to_string(surface.Points.size()) + " surface vertices");
  }
  MapQuality q;
  q.Distortion.assign(nf, std::numeric_limits<double>::quiet_NaN());
  q.LogAreaRatio.assign(nf, std::numeric_limits<double>::quiet_NaN());
  std::vector<double> area3(nf), area2(nf);
  double total3 = 0, total2 = 0, signedTotal = 0;
  const Index np = static_cast<Index>(map.size());
  for (std::size_t f = 0; f < nf; ++f)
  {
    const Triangle& t = surface.Triangles[f];
    for (int k = 0; k < 3; ++k)
    {
      if (t[k] < 0 || t[k] >= np)
      {
        throw Error("map quality: triangle " + std::to_string(f) + " has an index out of range");
      }
    }
    area3[f] = 0.5 * (surface.Points[t[1]] - surface.Points[t[0]])
                       .cross(surface.Points[t[2]] - surface.Points[t[0]])
                       .norm();
    const Vec2 e1 = map[t[1]] - map[t[0]], e2 = map[t[2]] - map[t[0]];
    area2[f] = 0.5 * (e1.x() * e2.y() - e1.y() * e2.x());
    total3 += area3[f];
    signedTotal += area2[f];
  }
  const int sign = orientationSign != 0 ? (orientationSign > 0 ? 1 : -1) : (signedTotal >= 0 ? 1 : -1);
  for (std::size_t f = 0; f < nf; ++f)
  {
    total2 += std::abs(area2[f]);
  }
  double weight = 0, sumDist = 0, sumLog = 0, sumMu = 0;
  for (std::size_t f = 0; f < nf; ++f)
  {
    const Triangle& t = surface.Triangles[f];
    const bool flipped = !(sign * area2[f] > 0.0);
    if (flipped)
    {
      ++q.FlippedTriangles;
    }
    if (!(area3[f] > 0.0))
    {
      ++q.DegenerateSurfaceTriangles;
      continue;
    }
    // Local orthonormal frame of the 3D triangle: P0 at the origin, P1 on the x axis.
    const Vec3 d1 = surface.Points[t[1]] - surface.Points[t[0]];
    const Vec3 d2 = surface.Points[t[2]] - surface.Points[t[0]];
    const Vec3 ex = d1.normalized();
    const Vec3 ey = (d2 - d2.dot(ex) * ex).normalized();
    Eigen::Matrix2d S; // columns: the 3D edges in the local frame
    S << d1.norm(), d2.dot(ex), 0.0, d2.dot(ey);
    Eigen::Matrix2d M; // columns: the 2D image edges
    M.col(0) = map[t[1]] - map[t[0]];
    M.col(1) = map[t[2]] - map[t[0]];
    const Eigen::Matrix2d J = M * S.inverse();
    // Singular values of a 2x2 matrix in closed form.
    const double a = J(0, 0), b = J(0, 1), c = J(1, 0), d = J(1, 1);
    const double s1 = 0.5 * std::hypot(a + d, c - b);
    const double s2 = 0.5 * std::hypot(a - d, c + b);
    const double sigmaMax = s1 + s2, sigmaMin = std::abs(s1 - s2);
    q.Distortion[f] = sigmaMin > 0 ? sigmaMax / sigmaMin : std::numeric_limits<double>::infinity();
    const double ratio = (std::abs(area2[f]) / total2) / (area3[f] / total3);
    q.LogAreaRatio[f] = ratio > 0 ? std::log(ratio) : -std::numeric_limits<double>::infinity();
    if (!flipped)
    {
      weight += area3[f];
      sumDist += area3[f] * q.Distortion[f];
      // |mu| = (K - 1) / (K + 1) = (sigma1 - sigma2) / (sigma1 + sigma2), for the expected
      // orientation (an unflipped triangle); 1 for a degenerate image.
      sumMu += area3[f] * (sigmaMax > 0 ? (sigmaMax - sigmaMin) / (sigmaMax + sigmaMin) : 1.0);
      sumLog += area3[f] * std::abs(q.LogAreaRatio[f]);
      q.MaxDistortion = std::max(q.MaxDistortion, q.Distortion[f]);
    }
  }
  if (weight > 0)
  {
    q.MeanDistortion = sumDist / weight;
    q.MeanAbsLogAreaRatio = sumLog / weight;
    q.MeanAbsBeltrami = sumMu / weight;
  }
  return q;
}
}
