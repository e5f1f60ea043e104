// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapSurfaceToTarget.h"

#include "tubemapDiskTopology.h"
#include "tubemapFoldRepair.h"
#include "tubemapFoldUntangling.h"
#include "tubemapHarmonicMap.h"
#include "tubemapPlanarTriangleLocator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <thread>

namespace tubemap
{
namespace
{
double Now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
    .count();
}

ProgressCallback Part(const ProgressCallback& cb, double from, double to)
{
  if (!cb)
  {
    return nullptr;
  }
  return [cb, from, to](double f) { return cb(from + (to - from) * f); };
}

// Moves a flow's rectangle positions out of its statistics (kept once, beside them) and takes
// its modulus: the same for phi1 and phi2.
void TakeRectangle(RicciFlowResult& flow, Polyline2& positions, double& modulus)
{
  positions = std::move(flow.UV);
  flow.UV.clear();
  modulus = flow.Modulus;
}

// Triangles of f that are not folded but have at most relativeArea x the mean |area| (0 when
// relativeArea <= 0).
Index CountDegenerateTriangles(const std::vector<Triangle>& triangles, const Polyline2& pos,
  int orientationSign, double relativeArea)
{
  if (!(relativeArea > 0.0) || triangles.empty())
  {
    return 0;
  }
  double mean = 0.0;
  for (const Triangle& t : triangles)
  {
    mean += std::abs(SignedArea(pos, t));
  }
  mean /= static_cast<double>(triangles.size());
  Index n = 0;
  for (const Triangle& t : triangles)
  {
    const double a = orientationSign * SignedArea(pos, t);
    n += (a > 0.0 && a <= relativeArea * mean) ? 1 : 0;
  }
  return n;
}

// Proper crossing of segments ab and cd (touching at an end point does not count).
bool SegmentsCross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d)
{
  const auto orient = [](const Vec2& p, const Vec2& q, const Vec2& r) {
    const double v = (q - p).x() * (r - p).y() - (q - p).y() * (r - p).x();
    return (v > 0.0) - (v < 0.0);
  };
  const int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  return o1 * o2 < 0 && o3 * o4 < 0;
}

// Ears (a boundary vertex whose only triangle is its two loop neighbours and itself) folded by
// the polygon's turn: no map with this boundary can unfold them, so the ear vertex leaves the
// polygon (SurfaceToTargetMap::EarVerticesMoved). Returns how many were moved.
Index MoveFoldedEarVertices(const std::vector<Triangle>& triangles,
  const std::vector<Index>& loop, int orientationSign, Polyline2& pos)
{
  const Index nb = static_cast<Index>(loop.size());
  if (nb < 4)
  {
    return 0;
  }
  std::vector<Index> faceCount(pos.size(), 0), lastFace(pos.size(), -1);
  for (std::size_t f = 0; f < triangles.size(); ++f)
  {
    for (Index v : triangles[f])
    {
      ++faceCount[v];
      lastFace[v] = static_cast<Index>(f);
    }
  }
  Index moved = 0;
  for (Index k = 0; k < nb; ++k)
  {
    const Index v = loop[k], a = loop[(k + nb - 1) % nb], c = loop[(k + 1) % nb];
    if (faceCount[v] != 1)
    {
      continue;
    }
    const Triangle& t = triangles[lastFace[v]];
    const bool ear = std::count(t.begin(), t.end(), a) == 1 && std::count(t.begin(), t.end(), c) == 1;
    if (!ear || orientationSign * SignedArea(pos, t) > 0.0)
    {
      continue;
    }
    const Vec2 pa = pos[a], pc = pos[c];
    const Vec2 d = pc - pa;
    const double len = d.norm();
    if (!(len > 0.0))
    {
      continue;
    }
    const Vec2 normal(-d.y() / len, d.x() / len);
    const Vec2 old = pos[v];
    bool done = false;
    for (const double side : { 1.0, -1.0 })
    {
      pos[v] = 0.5 * (pa + pc) + side * 0.1 * len * normal;
      if (!(orientationSign * SignedArea(pos, t) > 0.0))
      {
        continue;
      }
      bool crosses = false;
      for (Index j = 0; j < nb && !crosses; ++j)
      {
        const Index p = loop[j], q = loop[(j + 1) % nb];
        if (p == v || q == v)
        {
          continue;
        }
        crosses = (p != a && q != a && SegmentsCross(pos[a], pos[v], pos[p], pos[q])) ||
          (p != c && q != c && SegmentsCross(pos[v], pos[c], pos[p], pos[q]));
      }
      if (!crosses)
      {
        done = true;
        break;
      }
    }
    if (done)
    {
      ++moved;
    }
    else
    {
      pos[v] = old;
    }
  }
  return moved;
}

// Reference shape of each surface triangle for the untangling (tubemapFoldUntangling.h): its D1
// edges mapped by the (orientation preserving) affine piece of phi2^-1 o h at its D1 centroid,
// i.e. the shape the composed map asks for. Where that shape is unusable (the centroid is not
// located, or phi1 crushed the triangle to below 1e-8 of the typical area ratio, as it does to a
// thin protrusion of the surface) the triangle's own 3D shape stands in, scaled by the map's
// median linear scale: a patch holding one unusable shape could not be optimised at all.
std::vector<Eigen::Matrix2d> UntanglingReferenceShapes(const TriMesh& surface,
  const Polyline2& d1, const std::vector<Triangle>& targetTriangles, const Polyline2& d2Deformed,
  const Polyline2& s2Positions, const PlanarTriangleLocator& locator, int orientationSign)
{
  const Index nf = static_cast<Index>(surface.Triangles.size());
  std::vector<Eigen::Matrix2d> reference(nf);
  std::vector<Eigen::Matrix2d> own(nf); // the 3D shape, isometric, with the expected orientation
  std::vector<double> scale2;           // det(reference) / det(own) where both are usable
  scale2.reserve(nf);
  for (Index f = 0; f < nf; ++f)
  {
    const Triangle& t = surface.Triangles[f];
    const Vec3 e1 = surface.Points[t[1]] - surface.Points[t[0]];
    const Vec3 e2 = surface.Points[t[2]] - surface.Points[t[0]];
    const double l1 = e1.norm();
    Eigen::Matrix2d S = Eigen::Matrix2d::Zero();
    if (l1 > 0.0)
    {
      S(0, 0) = l1;
      S(0, 1) = e1.dot(e2) / l1;
      S(1, 1) = e1.cross(e2).norm() / l1;
    }
    S.row(0) *= orientationSign < 0 ? -1.0 : 1.0;
    own[f] = S;

    const Vec2 c = (d1[t[0]] + d1[t[1]] + d1[t[2]]) / 3.0;
    const PlanarTriangleLocator::Hit hit = locator.Locate(c);
    if (hit.Triangle < 0)
    {
      reference[f] = Eigen::Matrix2d::Constant(std::nan(""));
      continue;
    }
    Eigen::Matrix2d E;
    E.col(0) = d1[t[1]] - d1[t[0]];
    E.col(1) = d1[t[2]] - d1[t[0]];
    const Triangle& u = targetTriangles[hit.Triangle];
    Eigen::Matrix2d P, Q;
    P.col(0) = d2Deformed[u[1]] - d2Deformed[u[0]];
    P.col(1) = d2Deformed[u[2]] - d2Deformed[u[0]];
    Q.col(0) = s2Positions[u[1]] - s2Positions[u[0]];
    Q.col(1) = s2Positions[u[2]] - s2Positions[u[0]];
    reference[f] = Q * P.inverse() * E;
    const double dr = orientationSign * reference[f].determinant();
    const double ds = orientationSign * S.determinant();
    if (std::isfinite(dr) && dr > 0.0 && ds > 0.0)
    {
      scale2.push_back(dr / ds);
    }
  }
  double median = 1.0;
  if (!scale2.empty())
  {
    std::nth_element(scale2.begin(), scale2.begin() + scale2.size() / 2, scale2.end());
    median = scale2[scale2.size() / 2];
  }
  const double s = std::sqrt(median);
  for (Index f = 0; f < nf; ++f)
  {
    const double dr = orientationSign * reference[f].determinant();
    const double ds = orientationSign * own[f].determinant();
    const bool usable = reference[f].allFinite() && dr > 1e-8 * median * ds;
    if (!usable && ds > 0.0)
    {
      reference[f] = s * own[f];
    }
  }
  return reference;
}

// The target triangulation's boundary loop must hold the polygon vertices 0 .. n-1 in order,
// starting with 0, and between them only the listed boundary Steiner points, each on the edge
// it sits between. (TriangulateTargetPolygon guarantees it; checked because the composition's
// boundary correspondence depends on it.)
void CheckTargetBoundaryLoop(const TargetTriangulation& t, Index n)
{
  const std::vector<Index>& loop = t.BoundaryLoop;
  const Index nv = static_cast<Index>(t.Mesh.Points.size());
  std::vector<Index> edgeOf(nv, -1);
  std::vector<double> parameterOf(nv, 0.0);
  for (const TargetTriangulation::BoundarySteiner& b : t.BoundarySteinerPoints)
  {
    if (b.Vertex < n || b.Vertex >= nv || b.Edge < 0 || b.Edge >= n ||
      !(b.Parameter > 0.0 && b.Parameter < 1.0))
    {
      throw Error("composition: target boundary Steiner point " + std::to_string(b.Vertex) +
        " has an invalid vertex, edge or parameter");
    }
    edgeOf[b.Vertex] = b.Edge;
    parameterOf[b.Vertex] = b.Parameter;
  }
  auto refuse = [&](const std::string& why) {
    throw Error("composition: the target triangulation's boundary loop does not run through "
      "the polygon vertices in order with only their edges' boundary Steiner points between "
      "them (" + why + ")");
  };
  if (loop.size() != static_cast<std::size_t>(n) + t.BoundarySteinerPoints.size())
  {
    refuse("it has " + std::to_string(loop.size()) + " vertices for " + std::to_string(n) +
      " polygon vertices and " + std::to_string(t.BoundarySteinerPoints.size()) +
      " boundary Steiner points");
  }
  Index next = 0;     // next polygon vertex expected
  double lastT = 0.0; // parameter of the previous Steiner point on the current edge
  for (std::size_t j = 0; j < loop.size(); ++j)
  {
    const Index v = loop[j];
    if (next < n && v == next)
    {
      ++next;
      lastT = 0.0;
    }
    else if (v < 0 || v >= nv || edgeOf[v] != next - 1 || !(parameterOf[v] > lastT))
    {
      refuse("vertex " + std::to_string(v) + " at position " + std::to_string(j) +
        " after polygon vertex " + std::to_string(next - 1) +
        (v >= n && v < nv ? " is a Steiner point of edge " + std::to_string(edgeOf[v]) +
            " at parameter " + std::to_string(parameterOf[v]) : std::string()));
    }
    else
    {
      lastT = parameterOf[v];
    }
  }
  if (next != n)
  {
    refuse("it holds " + std::to_string(next) + " of the " + std::to_string(n) +
      " polygon vertices in order");
  }
}
}

TargetTriangulation TriangulateTargetDomain(const Polyline2& targetPolygon,
  const SurfaceToTargetOptions& options, const ProgressCallback& progress)
{
  const Index nb = static_cast<Index>(targetPolygon.size());
  TargetTriangulationOptions topt = options.Triangulation;
  if (topt.MaxEdgeLength == 0.0 && options.TargetEdgeFactor > 0.0 && nb > 0)
  {
    double perimeter = 0.0;
    for (Index k = 0; k < nb; ++k)
    {
      perimeter += (targetPolygon[(k + 1) % nb] - targetPolygon[k]).norm();
    }
    topt.MaxEdgeLength = options.TargetEdgeFactor * perimeter / nb;
  }
  return TriangulateTargetPolygon(targetPolygon, topt, progress);
}

std::vector<Index> TargetCornerPositions(
  const std::vector<Index>& boundaryLoop, const std::vector<Index>& corners)
{
  return CornerPositionsInLoop(boundaryLoop, corners, "surface");
}

RicciFlowResult RicciFlowOfTarget(const TargetTriangulation& target, Index polygonVertices,
  const std::vector<Index>& cornerPositions, const RicciFlowOptions& options,
  const ProgressCallback& progress)
{
  // The target mesh's boundary loop: polygon vertices and, with SplitBoundary, the boundary
  // Steiner points between them. The corners stay polygon vertices (ids cornerPositions); a
  // Steiner point is an ordinary boundary vertex of phi2 (curvature 0: it lies on a straight
  // side).
  CheckTargetBoundaryLoop(target, polygonVertices);
  RicciFlowOptions flow2 = options;
  if (flow2.Name == "surface")
  {
    flow2.Name = "target mesh";
  }
  return RicciFlowToRectangle(target.Mesh, target.BoundaryLoop, cornerPositions, flow2, progress);
}

DeformedTarget DeformTargetOntoRectangle(const TargetTriangulation& target,
  const Polyline2& targetRectangle, int targetOrientationSign,
  const Polyline2& surfaceBoundaryRectangle, const SparseSolverFactory& solver)
{
  // h^-1: D2 -> D2' inside D1's rectangle (mean-value weights on D2, Dirichlet boundary from
  // the correspondence).
  const Index nb = static_cast<Index>(surfaceBoundaryRectangle.size());
  const Index n2 = static_cast<Index>(target.Mesh.Points.size());
  if (static_cast<Index>(targetRectangle.size()) != n2 || nb > n2)
  {
    throw Error("harmonic map: the target has " + std::to_string(n2) + " vertices, " +
      std::to_string(targetRectangle.size()) + " rectangle positions and " + std::to_string(nb) +
      " boundary positions of the surface; they do not match");
  }
  std::vector<char> fixed(n2, 0);
  Polyline2 fixedPos(n2, Vec2::Zero());
  for (Index k = 0; k < nb; ++k)
  {
    fixed[k] = 1;
    fixedPos[k] = surfaceBoundaryRectangle[k];
  }
  // A boundary Steiner point at parameter t of polygon edge k goes to the same parameter of the
  // D1 segment between the images of its edge's ends. Both ends lie on one side of D1's
  // rectangle (a corner is a polygon vertex, so no polygon edge has one in its interior; phi1
  // puts each side's vertices exactly on it), so the point lies on that side: the rectangle
  // stays a convex boundary, in order, and Floater's theorem still makes h a bijection. The
  // coordinate that is constant along the side is copied, not interpolated, so the point is on
  // the side exactly (no round-off dent).
  for (const TargetTriangulation::BoundarySteiner& b : target.BoundarySteinerPoints)
  {
    if (b.Edge < 0 || b.Edge >= nb || b.Vertex < nb || b.Vertex >= n2)
    {
      throw Error("harmonic map: boundary Steiner point " + std::to_string(b.Vertex) +
        " names edge " + std::to_string(b.Edge) + " outside the " + std::to_string(nb) +
        "-vertex polygon");
    }
    const Index k = b.Edge, k1 = (b.Edge + 1) % nb;
    const Vec2& a = surfaceBoundaryRectangle[k];
    const Vec2& c = surfaceBoundaryRectangle[k1];
    if (a.x() != c.x() && a.y() != c.y())
    {
      // Unreachable while phi1 snaps its sides; refuse rather than cut a corner of D1.
      throw Error("composition: boundary Steiner point " + std::to_string(b.Vertex) +
        " splits target polygon edge " + std::to_string(k) + ", whose surface boundary "
        "vertices (loop positions " + std::to_string(k) + " and " + std::to_string(k1) +
        ") do not lie on one side of the rectangle D1");
    }
    Vec2 p = (1.0 - b.Parameter) * a + b.Parameter * c;
    for (int axis = 0; axis < 2; ++axis)
    {
      if (a[axis] == c[axis])
      {
        p[axis] = a[axis];
      }
    }
    fixed[b.Vertex] = 1;
    fixedPos[b.Vertex] = p;
  }
  DeformedTarget d;
  d.Positions =
    MeanValueHarmonicMap(target.Mesh.Triangles, targetRectangle, fixed, fixedPos, solver);
  const int s2 = targetOrientationSign;
  d.Folds = CountFoldedTriangles(target.Mesh.Triangles, d.Positions, s2);
  if (d.Folds > 0)
  {
    // Floater's theorem excludes this up to round-off; repair rather than locate in a fold.
    RepairFoldsLocally(target.Mesh.Triangles, d.Positions, fixed, s2);
    d.Folds = CountFoldedTriangles(target.Mesh.Triangles, d.Positions, s2);
  }
  return d;
}

SurfaceComposition ComposeSurfaceMap(const TriMesh& surface,
  const std::vector<Index>& boundaryLoop, const Polyline2& targetPolygon,
  const Polyline2& surfaceRectangle, const TriMesh& targetMesh, const Polyline2& deformedTarget,
  int orientationSign, const SurfaceToTargetOptions& options)
{
  StageMemoryMeter memory;
  SurfaceComposition r;
  const Index nb = static_cast<Index>(boundaryLoop.size());
  const Index n1 = static_cast<Index>(surface.Points.size());
  const Index n2 = static_cast<Index>(targetMesh.Points.size());
  if (static_cast<Index>(targetPolygon.size()) != nb ||
    static_cast<Index>(surfaceRectangle.size()) != n1 ||
    static_cast<Index>(deformedTarget.size()) != n2)
  {
    throw Error("composition: " + std::to_string(n1) + " surface vertices with " +
      std::to_string(surfaceRectangle.size()) + " rectangle positions, " + std::to_string(nb) +
      " boundary vertices with " + std::to_string(targetPolygon.size()) + " polygon vertices, " +
      std::to_string(n2) + " target vertices with " + std::to_string(deformedTarget.size()) +
      " deformed positions; each pair must match");
  }
  // phi2^-1 o h at every surface vertex's D1 position.
  double t0 = Now();
  r.Positions.assign(n1, Vec2::Zero());
  std::vector<char> onBoundary(n1, 0);
  for (Index k = 0; k < nb; ++k)
  {
    if (boundaryLoop[k] < 0 || boundaryLoop[k] >= n1)
    {
      throw Error("composition: boundary loop vertex " + std::to_string(boundaryLoop[k]) +
        " is not a surface vertex");
    }
    onBoundary[boundaryLoop[k]] = 1;
    r.Positions[boundaryLoop[k]] = targetPolygon[k];
  }
  Polyline2 s2Positions(n2);
  for (Index i = 0; i < n2; ++i)
  {
    s2Positions[i] = targetMesh.Points[i].head<2>();
  }
  {
    const PlanarTriangleLocator locator(deformedTarget, targetMesh.Triangles);
    for (Index v = 0; v < n1; ++v)
    {
      if (onBoundary[v])
      {
        continue;
      }
      const PlanarTriangleLocator::Hit hit = locator.Locate(surfaceRectangle[v]);
      if (hit.Triangle < 0)
      {
        throw Error("composition: surface vertex " + std::to_string(v) +
          " could not be located in the deformed target mesh");
      }
      if (hit.Outside > 0.0)
      {
        ++r.PointsOutside;
        r.MaxOutsideDistance = std::max(r.MaxOutsideDistance, hit.Outside);
      }
      const Triangle& t = targetMesh.Triangles[hit.Triangle];
      r.Positions[v] = hit.Barycentric[0] * s2Positions[t[0]] +
        hit.Barycentric[1] * s2Positions[t[1]] + hit.Barycentric[2] * s2Positions[t[2]];
    }
  }
  r.LocateSeconds = Now() - t0;
  r.LocateMemory = memory.Lap();
  if (options.RepairFolds)
  {
    r.EarVerticesMoved =
      MoveFoldedEarVertices(surface.Triangles, boundaryLoop, orientationSign, r.Positions);
  }

  // Folds of the surface's own triangles in f.
  t0 = Now();
  r.OrientationSign = orientationSign;
  r.FoldedTrianglesBeforeRepair = CountFoldedTriangles(surface.Triangles, r.Positions, r.OrientationSign);
  r.FoldedTriangles = r.FoldedTrianglesBeforeRepair;
  r.FoldedAfterLocalRepair = r.FoldedTriangles;
  if (r.FoldedTriangles > 0 && options.RepairFolds)
  {
    // The kernel repair is cheap and, where it removes every fold, exact (a fold-free map with
    // this simple fixed boundary is a bijection onto the polygon). Where it fails, its Laplacian
    // steps may have pushed vertices out of a non-convex polygon (66 interior vertices outside it
    // on the TotalSegmentator CT), from where no untangling brings them back: the untangling
    // then starts again from the composition's own positions, which all lie inside.
    const Polyline2 composed = r.Positions;
    const FoldRepairResult rep =
      RepairFoldsLocally(surface.Triangles, r.Positions, onBoundary, r.OrientationSign);
    r.FoldedAfterLocalRepair = rep.FoldedAfter;
    if (rep.FoldedAfter == 0)
    {
      r.FoldedTriangles = 0;
      r.RepairedVertices = rep.MovedVertices;
    }
    else
    {
      r.Positions = composed;
    }
  }
  r.DegenerateTrianglesBeforeRepair = CountDegenerateTriangles(surface.Triangles, r.Positions,
    r.OrientationSign, options.Untangling.DegenerateRelativeArea);
  r.DegenerateTriangles = r.DegenerateTrianglesBeforeRepair;
  if ((r.FoldedTriangles > 0 || r.DegenerateTriangles > 0) && options.RepairFolds)
  {
    // The kernel repair cannot move a vertex whose star has no kernel (a tangle several
    // vertices deep, typically in a pinched neck of the polygon), nor inflate a region that phi1
    // crushed to nothing: untangle growing patches.
    const PlanarTriangleLocator locator(deformedTarget, targetMesh.Triangles);
    const std::vector<Eigen::Matrix2d> reference = UntanglingReferenceShapes(surface,
      surfaceRectangle, targetMesh.Triangles, deformedTarget, s2Positions, locator,
      r.OrientationSign);
    const FoldUntangleResult un = UntangleFolds(surface.Triangles, r.Positions, onBoundary,
      r.OrientationSign, reference, options.Untangling);
    r.FoldedTriangles = un.FoldedAfter;
    r.DegenerateTriangles = un.DegenerateAfter;
    // The count above is only the gate (against the mean area); the untangling's own count is
    // against each triangle's reference shape (tubemapFoldUntangling.h), so a sliver that is one
    // in 3D is no work.
    r.DegenerateTrianglesBeforeRepair = un.DegenerateBefore;
    r.UntanglingPatches = un.Patches;
    r.UntanglingRings = un.LargestRings;
    r.RepairedVertices += un.MovedVertices;
  }
  r.RepairSeconds = Now() - t0;
  r.RepairMemory = memory.Lap();
  if (r.FoldedTriangles > 0)
  {
    std::vector<char> folded;
    CountFoldedTriangles(surface.Triangles, r.Positions, r.OrientationSign, &folded);
    for (std::size_t f = 0; f < folded.size(); ++f)
    {
      const Triangle& t = surface.Triangles[f];
      if (folded[f] && onBoundary[t[0]] && onBoundary[t[1]] && onBoundary[t[2]])
      {
        ++r.FoldedBoundaryTriangles;
      }
    }
  }
  if (r.FoldedTriangles > 0 && options.ThrowOnFolds)
  {
    std::string msg = "composition: " + std::to_string(r.FoldedTriangles) +
      " surface triangle(s) remain folded in the map after repair (" +
      std::to_string(r.FoldedTrianglesBeforeRepair) + " before)";
    if (r.FoldedBoundaryTriangles > 0)
    {
      msg += "; " + std::to_string(r.FoldedBoundaryTriangles) +
        " of them have all three vertices on the target polygon, which orients them the wrong "
        "way, so no straight-line map with this boundary exists (the polygon turns too sharply "
        "there)";
    }
    throw Error(msg);
  }

  t0 = Now();
  r.Quality = ComputeMapQuality(surface, r.Positions, r.OrientationSign);
  r.QualitySeconds = Now() - t0;
  r.QualityMemory = memory.Lap();
  return r;
}

// The chain of the five steps above; nothing here computes geometry of its own.
SurfaceToTargetMap MapSurfaceToTarget(const TriMesh& surface, const std::vector<Index>& boundaryLoop,
  const std::vector<Index>& corners, const Polyline2& targetPolygon,
  const SurfaceToTargetOptions& options, const ProgressCallback& progress)
{
  const double tStart = Now();
  StageMemoryMeter memory;
  SurfaceToTargetMap r;
  const Index nb = static_cast<Index>(boundaryLoop.size());
  if (static_cast<Index>(targetPolygon.size()) != nb)
  {
    throw Error("boundary correspondence: the target polygon has " +
      std::to_string(targetPolygon.size()) + " vertices but the surface boundary loop has " +
      std::to_string(nb) + "; they must correspond one to one");
  }
  for (Index k = 0; k < nb; ++k)
  {
    if (!targetPolygon[k].allFinite())
    {
      throw Error("target polygon point " + std::to_string(k) + " has a non-finite coordinate");
    }
  }
  const std::vector<Index> cornerPos = TargetCornerPositions(boundaryLoop, corners);

  // 1. phi1: S1 -> D1.
  double t0 = Now();
  const auto surfaceFlow = [&](const ProgressCallback& part) {
    r.SurfaceFlow = RicciFlowToRectangle(surface, boundaryLoop, corners, options.SurfaceFlow, part);
    TakeRectangle(r.SurfaceFlow, r.RectanglePositions, r.SurfaceModulus);
    r.Seconds.SurfaceFlow = Now() - t0;
    r.Memory.SurfaceFlow = memory.Lap();
  };
  // 2. S2: constrained Delaunay triangulation of the polygon; 3. phi2: S2 -> D2, with the
  // corners at the loop positions of S1's corners. Their memory is measured when they run
  // alone (`meter`; otherwise unknown, -1: phi1's figures include it).
  const auto targetFlow = [&](const ProgressCallback& triangulation, const ProgressCallback& flow,
                            StageMemoryMeter* meter) {
    double t = Now();
    r.Target = TriangulateTargetDomain(targetPolygon, options, triangulation);
    r.Seconds.Triangulation = Now() - t;
    if (meter)
    {
      r.Memory.Triangulation = meter->Lap();
    }
    t = Now();
    r.TargetFlow = RicciFlowOfTarget(r.Target, nb, cornerPos, options.TargetFlow, flow);
    TakeRectangle(r.TargetFlow, r.TargetRectanglePositions, r.TargetModulus);
    r.Seconds.TargetFlow = Now() - t;
    if (meter)
    {
      r.Memory.TargetFlow = meter->Lap();
    }
  };
  if (options.ConcurrentTarget)
  {
    // The worker reports no progress (the callback is the caller's, for one thread). A failure
    // of phi1 is thrown first, as one after the other would.
    WithSingleThreadedBlas([&]() {
      std::exception_ptr failure;
      std::thread worker([&]() {
        try
        {
          targetFlow({}, {}, nullptr);
        }
        catch (...)
        {
          failure = std::current_exception();
        }
      });
      try
      {
        surfaceFlow(Part(progress, 0.0, 0.45));
      }
      catch (...)
      {
        worker.join();
        throw;
      }
      worker.join();
      if (failure)
      {
        std::rethrow_exception(failure);
      }
    });
    ReportProgress(progress, 0.75);
  }
  else
  {
    surfaceFlow(Part(progress, 0.0, 0.45));
    targetFlow(Part(progress, 0.45, 0.5), Part(progress, 0.5, 0.75), &memory);
  }

  // 4. h^-1: D2 -> D2'.
  t0 = Now();
  Polyline2 boundaryD1(nb);
  for (Index k = 0; k < nb; ++k)
  {
    boundaryD1[k] = r.RectanglePositions[boundaryLoop[k]];
  }
  DeformedTarget d = DeformTargetOntoRectangle(r.Target, r.TargetRectanglePositions,
    r.TargetFlow.OrientationSign, boundaryD1, options.HarmonicSolver);
  r.DeformedTargetPositions = std::move(d.Positions);
  r.DeformedTargetFolds = d.Folds;
  r.Seconds.Harmonic = Now() - t0;
  r.Memory.Harmonic = memory.Lap();
  ReportProgress(progress, 0.8);

  // 5. f = phi2^-1 o h o phi1, folds repaired, quality.
  SurfaceComposition c = ComposeSurfaceMap(surface, boundaryLoop, targetPolygon,
    r.RectanglePositions, r.Target.Mesh, r.DeformedTargetPositions,
    r.SurfaceFlow.OrientationSign * r.TargetFlow.OrientationSign, options);
  memory.Lap(); // the composition's memory is in its own sub-stages
  r.Positions = std::move(c.Positions);
  r.OrientationSign = c.OrientationSign;
  r.FoldedTrianglesBeforeRepair = c.FoldedTrianglesBeforeRepair;
  r.FoldedTriangles = c.FoldedTriangles;
  r.RepairedVertices = c.RepairedVertices;
  r.FoldedAfterLocalRepair = c.FoldedAfterLocalRepair;
  r.DegenerateTrianglesBeforeRepair = c.DegenerateTrianglesBeforeRepair;
  r.DegenerateTriangles = c.DegenerateTriangles;
  r.UntanglingPatches = c.UntanglingPatches;
  r.UntanglingRings = c.UntanglingRings;
  r.FoldedBoundaryTriangles = c.FoldedBoundaryTriangles;
  r.EarVerticesMoved = c.EarVerticesMoved;
  r.PointsOutside = c.PointsOutside;
  r.MaxOutsideDistance = c.MaxOutsideDistance;
  r.Quality = std::move(c.Quality);
  r.Seconds.Locate = c.LocateSeconds;
  r.Seconds.Repair = c.RepairSeconds;
  r.Seconds.Quality = c.QualitySeconds;
  r.Memory.Locate = c.LocateMemory;
  r.Memory.Repair = c.RepairMemory;
  r.Memory.Quality = c.QualityMemory;
  ReportProgress(progress, 0.9);
  r.Seconds.Total = Now() - tStart;
  ReportProgress(progress, 1.0);
  return r;
}
}
