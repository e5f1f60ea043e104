// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapPhantomSurface.h"
#include "tubemapConstants.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tubemap
{
namespace
{
// Zips ring A (nA vertices from firstA, angles 2 pi i / nA) to ring B (nB vertices from firstB),
// A before B along the tangent; emits nA + nB outward triangles. Angles are compared exactly
// in integers: (i + 1) / nA <= (j + 1) / nB.
void Zip(Index firstA, Index nA, Index firstB, Index nB, std::vector<Triangle>& tris)
{
  Index i = 0, j = 0;
  while (i < nA || j < nB)
  {
    const bool advanceA = (j == nB) || (i < nA && (i + 1) * nB <= (j + 1) * nA);
    if (advanceA)
    {
      tris.push_back({ firstA + i % nA, firstA + (i + 1) % nA, firstB + j % nB });
      ++i;
    }
    else
    {
      tris.push_back({ firstA + i % nA, firstB + (j + 1) % nB, firstB + j % nB });
      ++j;
    }
  }
}
}

PhantomSurface BuildPhantomSurface(const PhantomCenterline& centerline, const PhantomWall& wall,
  double ringSpacing, int verticesPerRing, const ProgressCallback& progress)
{
  if (!std::isfinite(ringSpacing) || ringSpacing <= 0.0)
  {
    std::ostringstream msg;
    msg << "phantom surface: ring spacing " << ringSpacing << " mm is not a positive number";
    throw Error(msg.str());
  }
  if (verticesPerRing < 8 || verticesPerRing > 4096)
  {
    throw Error("phantom surface: " + std::to_string(verticesPerRing) +
      " vertices per ring is outside [8, 4096]");
  }
  const double length = centerline.Length();
  const Index intervals = std::max<Index>(1, static_cast<Index>(std::llround(length / ringSpacing)));
  if (intervals > 200000)
  {
    throw Error("phantom surface: ring spacing " + std::to_string(ringSpacing) +
      " mm gives more than 200000 rings");
  }
  if (2 * intervals * static_cast<Index>(verticesPerRing) > 100000000)
  {
    std::ostringstream msg;
    msg << "phantom surface: ring spacing " << ringSpacing << " mm and " << verticesPerRing
        << " vertices per ring give more than 100 million triangles";
    throw Error(msg.str());
  }
  const Index rings = intervals + 1;
  const Index V = verticesPerRing;
  const double ds = length / static_cast<double>(intervals);

  PhantomSurface out;
  out.RingCount = rings;
  out.VerticesPerRing = V;
  out.BodyVertexCount = rings * V;

  std::vector<double> cosT(V), sinT(V), theta(V);
  for (Index j = 0; j < V; ++j)
  {
    theta[j] = 2.0 * Pi * static_cast<double>(j) / static_cast<double>(V);
    cosT[j] = std::cos(theta[j]);
    sinT[j] = std::sin(theta[j]);
  }

  // Cap layout (same for both ends apart from the radius).
  struct CapRing
  {
    double Rho;
    double Z;
    Index Count;
  };
  auto capLayout = [&](double R) {
    std::vector<CapRing> caps;
    const Index M = std::max<Index>(2, static_cast<Index>(std::llround(0.5 * Pi * R / ds)));
    const double meridian = 0.5 * Pi * R / static_cast<double>(M);
    Index count = V;
    for (Index m = 1; m < M; ++m)
    {
      const double phi = 0.5 * Pi * static_cast<double>(m) / static_cast<double>(M);
      const double rho = R * std::cos(phi);
      while (count % 2 == 0 && count / 2 >= 6 &&
        2.0 * Pi * rho / static_cast<double>(count / 2) <= 1.5 * meridian)
      {
        count /= 2;
      }
      caps.push_back({ rho, R * std::sin(phi), count });
    }
    return caps;
  };
  const double r0 = centerline.RadiusAt(0.0);
  const double r1 = centerline.RadiusAt(length);
  const std::vector<CapRing> cap0 = capLayout(r0);
  const std::vector<CapRing> cap1 = capLayout(r1);
  Index capVertices = 2;
  for (const CapRing& c : cap0)
  {
    capVertices += c.Count;
  }
  for (const CapRing& c : cap1)
  {
    capVertices += c.Count;
  }
  const Index total = out.BodyVertexCount + capVertices;
  out.Mesh.Points.resize(total);
  out.VertexPolypId.assign(total, -1);
  out.VertexArcLength.resize(total);
  out.VertexAngle.resize(total);

  // Body vertices.
  const Index progressStride = std::max<Index>(1, rings / 50);
  for (Index k = 0; k < rings; ++k)
  {
    if (k % progressStride == 0)
    {
      ReportProgress(progress, 0.9 * static_cast<double>(k) / static_cast<double>(rings));
    }
    const double s = k + 1 == rings ? length : static_cast<double>(k) * ds;
    const PhantomFrame f = centerline.FrameAt(s);
    for (Index j = 0; j < V; ++j)
    {
      const PhantomWallSample w = wall.Evaluate(s, cosT[j], sinT[j]);
      const Index id = k * V + j;
      out.Mesh.Points[id] = f.Origin + w.Radius * (cosT[j] * f.Normal + sinT[j] * f.Binormal);
      out.VertexPolypId[id] = w.PolypId;
      out.VertexArcLength[id] = s;
      out.VertexAngle[id] = theta[j];
    }
  }

  // Cap vertices: anus cap (towards -T from s = 0), then the cecum cap (towards +T from Length).
  Index next = out.BodyVertexCount;
  std::vector<Index> cap0First, cap1First;
  Index apex0 = -1, apex1 = -1;
  for (int end = 0; end < 2; ++end)
  {
    const std::vector<CapRing>& caps = end == 0 ? cap0 : cap1;
    const PhantomFrame f = centerline.FrameAt(end == 0 ? 0.0 : length);
    const double sign = end == 0 ? -1.0 : 1.0;
    const double R = end == 0 ? r0 : r1;
    std::vector<Index>& first = end == 0 ? cap0First : cap1First;
    for (const CapRing& c : caps)
    {
      first.push_back(next);
      for (Index j = 0; j < c.Count; ++j)
      {
        const double t = 2.0 * Pi * static_cast<double>(j) / static_cast<double>(c.Count);
        out.Mesh.Points[next] = f.Origin + sign * c.Z * f.Tangent +
          c.Rho * (std::cos(t) * f.Normal + std::sin(t) * f.Binormal);
        out.VertexArcLength[next] = end == 0 ? -c.Z : length + c.Z;
        out.VertexAngle[next] = t;
        ++next;
      }
    }
    out.Mesh.Points[next] = f.Origin + sign * R * f.Tangent;
    out.VertexArcLength[next] = end == 0 ? -R : length + R;
    out.VertexAngle[next] = 0.0;
    (end == 0 ? apex0 : apex1) = next;
    ++next;
  }

  // Triangles.
  auto& tris = out.Mesh.Triangles;
  tris.reserve(static_cast<std::size_t>(2 * intervals * V + 2 * capVertices + 4 * V));
  // Anus cap, from the apex outwards (+T direction).
  {
    const Index m = static_cast<Index>(cap0.size());
    const Index a = cap0First[m - 1];
    const Index n = cap0[m - 1].Count;
    for (Index j = 0; j < n; ++j)
    {
      tris.push_back({ apex0, a + (j + 1) % n, a + j });
    }
    for (Index q = m - 1; q >= 1; --q)
    {
      Zip(cap0First[q], cap0[q].Count, cap0First[q - 1], cap0[q - 1].Count, tris);
    }
    Zip(cap0First[0], cap0[0].Count, 0, V, tris);
  }
  for (Index k = 0; k + 1 < rings; ++k)
  {
    Zip(k * V, V, (k + 1) * V, V, tris);
  }
  // Cecum cap, from the last body ring to the apex.
  {
    const Index m = static_cast<Index>(cap1.size());
    Zip((rings - 1) * V, V, cap1First[0], cap1[0].Count, tris);
    for (Index q = 0; q + 1 < m; ++q)
    {
      Zip(cap1First[q], cap1[q].Count, cap1First[q + 1], cap1[q + 1].Count, tris);
    }
    const Index a = cap1First[m - 1];
    const Index n = cap1[m - 1].Count;
    for (Index j = 0; j < n; ++j)
    {
      tris.push_back({ a + j, a + (j + 1) % n, apex1 });
    }
  }
  ReportProgress(progress, 1.0);
  return out;
}
}
