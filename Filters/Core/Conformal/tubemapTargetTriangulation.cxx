// SPDX-License-Identifier: BSD-3-Clause
// The steps of TriangulateTargetPolygon: check the polygon, triangulate it (ear clipping, then
// Lawson flips to the constrained Delaunay triangulation: tubemapTargetTriangulator), refine
// (tubemapTargetRefinement, with boundary splitting in tubemapTargetBoundarySplitting.cxx),
// then the mesh and its figures.
#include "tubemapTargetTriangulation.h"

#include "tubemapSelfIntersections.h"
#include "tubemapTargetBoxGrid.h"
#include "tubemapTargetRefinement.h"
#include "tubemapTargetTriangulator.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

namespace tubemap
{
namespace
{
using namespace target;

// What the checks learn about the polygon.
struct PolygonFacts
{
  Vec2 Lo, Hi;          // bounding box
  double Area2 = 0.0;   // twice the signed area
  double MeanEdge = 0.0;
};

// Throws tubemap::Error naming the first problem of the options or the polygon: too few points,
// non-finite or out-of-range coordinates, repeated points, not simple, zero area.
PolygonFacts CheckPolygon(const Polyline2& polygon, const TargetTriangulationOptions& options)
{
  const Index n = static_cast<Index>(polygon.size());
  if (n < 3)
  {
    throw Error("target polygon has " + std::to_string(n) + " points; at least 3 are needed");
  }
  if (!(options.MinAngleDegrees >= 0.0 && options.MinAngleDegrees <= 34.0) ||
    !(options.MaxEdgeLength >= 0.0) || options.MaxSteinerPoints < 0)
  {
    throw Error("target triangulation: MinAngleDegrees must be in [0, 34], MaxEdgeLength >= 0 "
                "and MaxSteinerPoints >= 0");
  }
  if (options.SplitBoundary &&
    !(options.MinBoundarySplitFraction > 0.0 && options.MinBoundarySplitFraction <= 0.5))
  {
    throw Error("target triangulation: MinBoundarySplitFraction must be in (0, 0.5]");
  }
  if (!(options.FeatureAngleDegrees >= 0.0 && options.FeatureAngleDegrees <= 180.0) ||
    !(options.FeatureEdgeRatio >= 1.0) || !(options.FeatureNeckFactor >= 0.0 && options.FeatureNeckFactor < 1e3))
  {
    throw Error("target triangulation: FeatureAngleDegrees must be in [0, 180], FeatureEdgeRatio "
                ">= 1 and FeatureNeckFactor in [0, 1000)");
  }
  Vec2 lo(std::numeric_limits<double>::max(), std::numeric_limits<double>::max());
  Vec2 hi = -lo;
  for (Index i = 0; i < n; ++i)
  {
    const Vec2& p = polygon[i];
    if (!p.allFinite())
    {
      throw Error("target polygon point " + std::to_string(i) + " has a non-finite coordinate");
    }
    for (int k = 0; k < 2; ++k)
    {
      const double a = std::abs(p[k]);
      if (a != 0.0 && (a < 1e-70 || a > 1e70))
      {
        throw Error("target polygon point " + std::to_string(i) +
          " has a coordinate outside 1e-70 .. 1e70 in magnitude (the exact predicates need it)");
      }
    }
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  // Repeated points.
  {
    std::vector<Index> order(n);
    for (Index i = 0; i < n; ++i)
    {
      order[i] = i;
    }
    std::sort(order.begin(), order.end(), [&](Index a, Index b) {
      return polygon[a].x() < polygon[b].x() ||
        (polygon[a].x() == polygon[b].x() && polygon[a].y() < polygon[b].y());
    });
    for (Index i = 1; i < n; ++i)
    {
      if (polygon[order[i]] == polygon[order[i - 1]])
      {
        throw Error("target polygon points " + std::to_string(std::min(order[i], order[i - 1])) +
          " and " + std::to_string(std::max(order[i], order[i - 1])) + " coincide");
      }
    }
  }
  double area2 = 0.0, perimeter = 0.0;
  for (Index i = 0; i < n; ++i)
  {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % n];
    area2 += a.x() * b.y() - a.y() * b.x();
    perimeter += (b - a).norm();
  }
  const double meanEdge = perimeter / n;

  // Simplicity (exact; the first meeting pair in (lower, higher) segment order is named).
  {
    const std::vector<SelfIntersection> meets = FindSelfIntersections(polygon, true);
    if (!meets.empty())
    {
      const Index i = meets.front().SegmentA, bad = meets.front().SegmentB;
      std::ostringstream msg;
      msg << "target polygon is not simple: edge " << i << "-" << (i + 1) % n << " meets edge "
          << bad << "-" << (bad + 1) % n;
      throw Error(msg.str());
    }
  }
  if (area2 == 0.0)
  {
    throw Error("target polygon has zero area");
  }
  PolygonFacts facts;
  facts.Lo = lo;
  facts.Hi = hi;
  facts.Area2 = area2;
  facts.MeanEdge = meanEdge;
  return facts;
}

// The mesh, the boundary loop and the angle figures of the refined triangulation.
void WriteMesh(const Triangulator& tr, const Refinement& refine, Index n,
  const TargetTriangulationOptions& options, TargetTriangulation& result)
{
  result.BoundaryLoop.reserve(n + result.BoundarySteinerPoints.size());
  for (Index i = 0; i < n; ++i)
  {
    result.BoundaryLoop.push_back(i);
    if (options.SplitBoundary)
    {
      for (std::size_t j = 1; j + 1 < refine.Sub[i].size(); ++j)
      {
        result.BoundaryLoop.push_back(refine.Sub[i][j].V);
      }
    }
  }
  result.BoundaryVertexCount = n;
  result.SteinerPoints = static_cast<Index>(tr.P.size()) - n;
  result.Flips = tr.Flips;
  result.Mesh.Points.resize(tr.P.size());
  for (std::size_t i = 0; i < tr.P.size(); ++i)
  {
    result.Mesh.Points[i] = Vec3(tr.P[i].x(), tr.P[i].y(), 0.0);
  }
  result.Mesh.Triangles.resize(tr.T.size());
  double minAll = Pi, minInterior = Pi;
  Index bad = 0;
  for (std::size_t t = 0; t < tr.T.size(); ++t)
  {
    const Tri& A = tr.T[t];
    result.Mesh.Triangles[t] = { A.V[0], A.V[1], A.V[2] };
    const double ang = MinAngle(tr.P[A.V[0]], tr.P[A.V[1]], tr.P[A.V[2]]);
    minAll = std::min(minAll, ang);
    if (A.V[0] >= n && A.V[1] >= n && A.V[2] >= n)
    {
      minInterior = std::min(minInterior, ang);
    }
    if (ang < refine.MinAngleBound)
    {
      ++bad;
    }
  }
  result.MinAngleDegrees = minAll * 180.0 / Pi;
  result.MinInteriorAngleDegrees = minInterior * 180.0 / Pi;
  result.BadTriangles = bad;
}

// Input features (see the header): sharp corners, abrupt changes of boundary edge length and
// necks; triangles with a vertex within 2 H_f of a feature vertex f are exempt from the bound.
void MarkFeatures(const Polyline2& polygon, const PolygonFacts& facts, const Triangulator& tr,
  const Refinement& refine, const TargetTriangulationOptions& options, TargetTriangulation& result)
{
  const Index n = static_cast<Index>(polygon.size());
  const double area2 = facts.Area2, meanEdge = facts.MeanEdge;
  const Vec2 &lo = facts.Lo, &hi = facts.Hi;
  const double sharp = options.FeatureAngleDegrees * Pi / 180.0;
  std::vector<double> radius(n, 0.0);
  for (Index i = 0; i < n; ++i)
  {
    const Index ip = (i + n - 1) % n, in = (i + 1) % n;
    const double l0 = refine.BoundaryLength[ip], l1 = refine.BoundaryLength[i];
    // Interior angle at i (the interior is on the left of the counter-clockwise polygon).
    Vec2 e0 = polygon[ip] - polygon[i], e1 = polygon[in] - polygon[i];
    if (area2 < 0)
    {
      std::swap(e0, e1);
    }
    double interior = std::atan2(e1.x() * e0.y() - e1.y() * e0.x(), e1.dot(e0));
    if (interior < 0)
    {
      interior += 2 * Pi;
    }
    bool feature = interior < sharp || std::max(l0, l1) > options.FeatureEdgeRatio * std::min(l0, l1);
    if (!feature)
    {
      // Neck: a boundary edge not touching i or its neighbours closer than NeckFactor x H_i.
      const double r = options.FeatureNeckFactor * refine.VertexH[i];
      const Vec2& q = polygon[i];
      refine.BoundaryGrid.Query(q - Vec2(r, r), q + Vec2(r, r), [&](Index j) {
        if (feature || j == i || j == ip || j == in || (j + 1) % n == ip)
        {
          return;
        }
        const Vec2& a = polygon[j];
        const Vec2 ab = polygon[(j + 1) % n] - a;
        const double s = std::clamp((q - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
        feature = (a + s * ab - q).norm() < r;
      });
    }
    if (feature)
    {
      radius[i] = 2.0 * refine.VertexH[i];
      result.FeatureVertices.push_back(i);
    }
  }
  std::vector<char> exemptVertex(tr.P.size(), 0);
  if (!result.FeatureVertices.empty())
  {
    BoxGrid fg;
    fg.Init(lo, hi, 2.0 * meanEdge, static_cast<Index>(result.FeatureVertices.size()));
    for (Index f : result.FeatureVertices)
    {
      const Vec2 r(radius[f], radius[f]);
      fg.CountBox(polygon[f] - r, polygon[f] + r);
    }
    fg.Finish();
    for (Index f : result.FeatureVertices)
    {
      const Vec2 r(radius[f], radius[f]);
      fg.FillBox(polygon[f] - r, polygon[f] + r, f);
    }
    for (std::size_t v = 0; v < tr.P.size(); ++v)
    {
      const Vec2& q = tr.P[v];
      fg.Query(q, q, [&](Index f) {
        if ((tr.P[v] - polygon[f]).norm() <= radius[f])
        {
          exemptVertex[v] = 1;
        }
      });
    }
  }
  double minAway = Pi;
  for (const Tri& A : tr.T)
  {
    if (exemptVertex[A.V[0]] || exemptVertex[A.V[1]] || exemptVertex[A.V[2]])
    {
      ++result.ExemptTriangles;
      continue;
    }
    const double ang = MinAngle(tr.P[A.V[0]], tr.P[A.V[1]], tr.P[A.V[2]]);
    minAway = std::min(minAway, ang);
    if (ang < refine.MinAngleBound)
    {
      ++result.BadTrianglesAwayFromFeatures;
    }
  }
  result.MinAngleAwayFromFeaturesDegrees = minAway * 180.0 / Pi;
}
}

TargetTriangulation TriangulateTargetPolygon(
  const Polyline2& polygon, const TargetTriangulationOptions& options, const ProgressCallback& progress)
{
  const auto tStart = std::chrono::steady_clock::now();
  TargetTriangulation result;
  const Index n = static_cast<Index>(polygon.size());
  const PolygonFacts facts = CheckPolygon(polygon, options);
  result.PolygonOrientation = facts.Area2 > 0 ? 1 : -1;
  ReportProgress(progress, 0.05);

  Triangulator tr;
  tr.P = polygon;
  tr.NBoundary = n;
  const std::vector<std::array<int, 3>> ears =
    ClipEars(polygon, facts.Area2, facts.Lo, facts.Hi, facts.MeanEdge);
  ReportProgress(progress, 0.15);
  ConnectEars(tr, ears, n);
  FlipToDelaunay(tr, n);
  ReportProgress(progress, 0.3);

  Refinement refine(polygon, options, facts.Area2, facts.Lo, facts.Hi, facts.MeanEdge, tr, result);
  refine.Run(progress);

  WriteMesh(tr, refine, n, options, result);
  MarkFeatures(polygon, facts, tr, refine, options, result);
  result.Seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - tStart).count();
  ReportProgress(progress, 1.0);
  return result;
}
}
