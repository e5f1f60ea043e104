// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapContextPreservingMap.h"

#include "tubemapStageMemory.h"

#include "tubemapBoundarySlide.h"
#include "tubemapHarmonicMap.h"
#include "tubemapInputFrame.h"
#include "tubemapMapCameras.h"
#include "tubemapMeshPreparation.h"
#include "tubemapPolygonSimplicity.h"
#include "tubemapRibbonWidth.h"
#include "tubemapRicciFlow.h"
#include "tubemapSurfaceToTarget.h"

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace tubemap
{
namespace
{
double Now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double Cross(const Vec2& a, const Vec2& b, const Vec2& c)
{
  return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}

// A uniform grid over triangles (by bounding box) for point location in the plane.
class TriangleGrid
{
public:
  TriangleGrid(const Polyline2& pos, const std::vector<Triangle>& tris)
    : Pos(pos)
    , Tris(tris)
  {
    Lo = Vec2::Constant(std::numeric_limits<double>::max());
    Vec2 hi = -Lo;
    for (const Vec2& p : pos)
    {
      Lo = Lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const double area = std::max(1e-300, (hi - Lo).prod());
    const double cells = std::max(1.0, static_cast<double>(tris.size()));
    H = std::sqrt(area / cells) * 1.5;
    if (!(H > 0) || !std::isfinite(H))
    {
      H = std::max(1e-12, (hi - Lo).maxCoeff());
    }
    NX = std::max<long long>(1, static_cast<long long>((hi.x() - Lo.x()) / H) + 1);
    NY = std::max<long long>(1, static_cast<long long>((hi.y() - Lo.y()) / H) + 1);
    Cells.assign(static_cast<size_t>(NX * NY), {});
    for (size_t t = 0; t < tris.size(); ++t)
    {
      Vec2 a = pos[static_cast<size_t>(tris[t][0])], b = pos[static_cast<size_t>(tris[t][1])],
           c = pos[static_cast<size_t>(tris[t][2])];
      const Vec2 lo = a.cwiseMin(b).cwiseMin(c), hi2 = a.cwiseMax(b).cwiseMax(c);
      long long x0, y0, x1, y1;
      CellOf(lo, x0, y0);
      CellOf(hi2, x1, y1);
      for (long long y = y0; y <= y1; ++y)
      {
        for (long long x = x0; x <= x1; ++x)
        {
          Cells[static_cast<size_t>(y * NX + x)].push_back(static_cast<Index>(t));
        }
      }
    }
  }

  // The triangle containing q (or, within round-off outside all, the one whose smallest
  // barycentric coordinate is largest), with q's barycentric coordinates.
  Index Locate(const Vec2& q, Eigen::Vector3d& bary) const
  {
    long long cx, cy;
    CellOf(q, cx, cy);
    Index best = -1;
    double bestMin = -std::numeric_limits<double>::max();
    for (int ring = 0; ring <= 2 && (best < 0 || bestMin < -1e-9); ++ring)
    {
      for (long long y = cy - ring; y <= cy + ring; ++y)
      {
        for (long long x = cx - ring; x <= cx + ring; ++x)
        {
          if (x < 0 || y < 0 || x >= NX || y >= NY ||
            (std::max(std::llabs(x - cx), std::llabs(y - cy)) != ring))
          {
            continue;
          }
          for (Index t : Cells[static_cast<size_t>(y * NX + x)])
          {
            const Triangle& tri = Tris[static_cast<size_t>(t)];
            const Vec2& a = Pos[static_cast<size_t>(tri[0])];
            const Vec2& b = Pos[static_cast<size_t>(tri[1])];
            const Vec2& c = Pos[static_cast<size_t>(tri[2])];
            const double area = Cross(a, b, c);
            if (area == 0.0)
            {
              continue;
            }
            Eigen::Vector3d w(Cross(q, b, c) / area, Cross(a, q, c) / area, Cross(a, b, q) / area);
            const double m = w.minCoeff();
            if (m > bestMin)
            {
              bestMin = m;
              best = t;
              bary = w;
            }
          }
        }
      }
    }
    return best;
  }

private:
  void CellOf(const Vec2& p, long long& x, long long& y) const
  {
    x = std::min(NX - 1, std::max<long long>(0, static_cast<long long>((p.x() - Lo.x()) / H)));
    y = std::min(NY - 1, std::max<long long>(0, static_cast<long long>((p.y() - Lo.y()) / H)));
  }

  const Polyline2& Pos;
  const std::vector<Triangle>& Tris;
  Vec2 Lo;
  double H = 1;
  long long NX = 1, NY = 1;
  std::vector<std::vector<Index>> Cells;
};

void BoundingBoxAspect(const Polyline2& p, double& aspect)
{
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::max()), hi = -lo;
  for (const Vec2& q : p)
  {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  const Vec2 d = hi - lo;
  aspect = d.minCoeff() > 0 ? d.maxCoeff() / d.minCoeff() : 0.0;
}
}

Polyline2 ComposeRectangleMaps(const TriMesh& s1, const Polyline2& d1,
  const std::vector<Index>& s1Loop, const TriMesh& s2, const Polyline2& d2,
  const ProgressCallback& progress)
{
  const size_t n1 = s1.Points.size();
  if (d1.size() != n1 || d2.size() != s2.Points.size() || s1Loop.size() > d2.size())
  {
    throw Error("composition: positions do not match the meshes");
  }
  // h: D1 -> D2', Dirichlet on the boundary from the correspondence.
  std::vector<char> fixed(n1, 0);
  Polyline2 fixedPos(n1, Vec2::Zero());
  for (size_t k = 0; k < s1Loop.size(); ++k)
  {
    const size_t v = static_cast<size_t>(s1Loop[k]);
    fixed[v] = 1;
    fixedPos[v] = d2[k];
  }
  const Polyline2 h = MeanValueHarmonicMap(s1.Triangles, d1, fixed, fixedPos);
  ReportProgress(progress, 0.5);

  // phi2^-1: locate each h(v) in S2's image D2' and interpolate S2's plane positions.
  const TriangleGrid grid(d2, s2.Triangles);
  Polyline2 out(n1);
  for (size_t v = 0; v < n1; ++v)
  {
    if (fixed[v])
    {
      continue;
    }
    Eigen::Vector3d w;
    const Index t = grid.Locate(h[v], w);
    if (t < 0)
    {
      throw Error("composition: a vertex of the surface maps outside the target domain");
    }
    // Clamp round-off outside the triangle back onto it.
    for (int i = 0; i < 3; ++i)
    {
      w[i] = std::max(0.0, w[i]);
    }
    w /= w.sum();
    const Triangle& tri = s2.Triangles[static_cast<size_t>(t)];
    Vec2 p = Vec2::Zero();
    for (int i = 0; i < 3; ++i)
    {
      const Vec3& q = s2.Points[static_cast<size_t>(tri[static_cast<size_t>(i)])];
      p += w[i] * Vec2(q.x(), q.y());
    }
    out[v] = p;
  }
  for (size_t k = 0; k < s1Loop.size(); ++k)
  {
    const Vec3& q = s2.Points[k];
    out[static_cast<size_t>(s1Loop[k])] = Vec2(q.x(), q.y());
  }
  ReportProgress(progress, 1.0);
  return out;
}

namespace
{
ContextPreservingMapResult ComputeInMillimetres(TriMesh mesh, const Polyline3& centerline,
  const std::vector<double>& radius, const ContextPreservingMapOptions& options,
  const ProgressCallback& progress);

// The unit scaling and the local frame are tubemapInputFrame.h's (the step filters
// vtkTubeMapInputFrame and vtkTubeMapOutputFrame run the same functions).
void ScalePoints(Polyline3& p, int f)
{
  for (Vec3& x : p)
  {
    x = Vec3(ScaleBy(x.x(), f), ScaleBy(x.y(), f), ScaleBy(x.z(), f));
  }
}
void ScalePoints(Polyline2& p, int f)
{
  for (Vec2& x : p)
  {
    x = Vec2(ScaleBy(x.x(), f), ScaleBy(x.y(), f));
  }
}
void ScaleValues(std::vector<double>& v, int f)
{
  for (double& x : v)
  {
    x = ScaleBy(x, f);
  }
}
void ScaleSkeleton(Skeleton2& s, int f)
{
  ScalePoints(s.Points, f);
  ScaleValues(s.Radius, f);
  ScaleValues(s.ArcLength, f);
}

// Lengths (and areas) of the result back from mm to the input's units (f = -exponent).
void ScaleResult(ContextPreservingMapResult& r, int f)
{
  ScalePoints(r.Repair.Mesh.Points, f);
  ScalePoints(r.NonManifold.Mesh.Points, f);
  for (HandleRepair& h : r.Repair.Handles)
  {
    h.LoopLength = ScaleBy(h.LoopLength, f);
    h.AreaModified = ScaleBy(h.AreaModified, 2 * f);
    h.CapArea = ScaleBy(h.CapArea, 2 * f);
    h.AreaAffected = ScaleBy(h.AreaAffected, 2 * f);
  }
  CenterlineFit& fit = r.Fit;
  for (double* x : { &fit.Length, &fit.OutsideLength, &fit.MaxOutsideDistance, &fit.TypicalRadius,
         &fit.OverhangStart, &fit.OverhangEnd, &fit.TrimStart, &fit.TrimEnd, &fit.RetracedStart,
         &fit.RetracedEnd })
  {
    *x = ScaleBy(*x, f);
  }
  for (double* x : { &r.Smoothing.LengthBefore, &r.Smoothing.LengthAfter })
  {
    *x = ScaleBy(*x, f);
  }
  for (double* x : { &fit.OutsideFrom, &fit.OutsideTo })
  {
    *x = *x < 0.0 ? *x : ScaleBy(*x, f);
  }
  SkeletonLayoutResult& l = r.Layout;
  ScalePoints(l.Resampled.Points, f);
  ScaleValues(l.Resampled.Radius, f);
  ScaleValues(l.Resampled.ArcLength, f);
  for (Skeleton2* s : { &l.Projected, &l.Lengthened, &l.Untangled, &l.Smoothed, &l.Spaced, &l.Final })
  {
    ScaleSkeleton(*s, f);
  }
  for (double* x : { &l.LengthInput, &l.Length3D, &l.LengthProjected, &l.LengthLengthened,
         &l.LengthBeforeRestore, &l.Length2D })
  {
    *x = ScaleBy(*x, f);
  }
  MapBoundary& b = r.Boundary;
  ScalePoints(b.Sliced.Mesh.Points, f);
  b.Sliced.CutLength = ScaleBy(b.Sliced.CutLength, f);
  ScaleValues(b.Correspondence.PathArcLength, f);
  ScaleValues(b.Correspondence.VertexArcLength, f);
  b.Correspondence.SkeletonLength = ScaleBy(b.Correspondence.SkeletonLength, f);
  ScaleValues(b.Radius.Radius, f);
  ScalePoints(b.Boundary.Points, f);
  ScaleValues(b.Boundary.InputRadius, f);
  ScaleValues(b.Boundary.Radius, f);
  ScalePoints(b.Boundary.PlacementSkeleton, f);
  b.Boundary.MaxSkeletonDisplacement = ScaleBy(b.Boundary.MaxSkeletonDisplacement, f);
  b.Boundary.SignedArea = ScaleBy(b.Boundary.SignedArea, 2 * f);
  ScalePoints(r.Map, f);
  ScalePoints(r.Rectangle, f);
  ScalePoints(r.Straight, f);
  ScalePoints(r.Camera, f);
  ScaleValues(r.SkeletonParameter, f);
  ScalePoints(r.Target.Points, f);
}
}

namespace
{
// Every length is brought to mm (MillimetreExponent), the map computed, and scaled back.
// The mesh is taken by value and scaled in place (no second copy).
ContextPreservingMapResult ComputeScaled(TriMesh mesh, const Polyline3& centerline,
  const std::vector<double>& radius, const ContextPreservingMapOptions& options,
  const ProgressCallback& progress)
{
  const int k = MillimetreExponent(mesh.Points);
  if (k == 0)
  {
    return ComputeInMillimetres(std::move(mesh), centerline, radius, options, progress);
  }
  ScalePoints(mesh.Points, k);
  Polyline3 c = centerline;
  ScalePoints(c, k);
  std::vector<double> rad = radius;
  ScaleValues(rad, k);
  ContextPreservingMapResult r = ComputeInMillimetres(std::move(mesh), c, rad, options, progress);
  ScaleResult(r, -k);
  r.UnitScale = ScaleBy(1.0, k);
  return r;
}

void TranslateResult(ContextPreservingMapResult& r, const Vec3& c)
{
  for (Polyline3* p : { &r.Repair.Mesh.Points, &r.Layout.Resampled.Points,
         &r.Boundary.Sliced.Mesh.Points, &r.Camera })
  {
    for (Vec3& x : *p)
    {
      x += c;
    }
  }
  // 2D results are projections (Right . p, Up . p) and move with the projected origin.
  const Vec2 d(r.Layout.Plane.Right.dot(c), r.Layout.Plane.Up.dot(c));
  SkeletonLayoutResult& l = r.Layout;
  for (Polyline2* p : { &l.Projected.Points, &l.Lengthened.Points, &l.Untangled.Points,
         &l.Smoothed.Points, &l.Spaced.Points, &l.Final.Points, &r.Boundary.Boundary.Points,
         &r.Boundary.Boundary.PlacementSkeleton, &r.Map })
  {
    for (Vec2& x : *p)
    {
      x += d;
    }
  }
  for (Vec3& x : r.Target.Points)
  {
    x += Vec3(d.x(), d.y(), 0.0);
  }
}
}

ContextPreservingMapResult ComputeContextPreservingMap(const TriMesh& mesh,
  const Polyline3& centerline, const std::vector<double>& radius,
  const ContextPreservingMapOptions& options, const ProgressCallback& progress)
{
  return ComputeContextPreservingMap(TriMesh(mesh), centerline, radius, options, progress);
}

ContextPreservingMapResult ComputeContextPreservingMap(TriMesh&& mesh,
  const Polyline3& centerline, const std::vector<double>& radius,
  const ContextPreservingMapOptions& options, const ProgressCallback& progress)
{
  // Refused before any work (the layout and the placement would refuse it only later).
  CheckRibbonWidthFactor(options.RibbonWidthFactor, "map options");
  if (!(std::isfinite(options.BoundarySlideRadii) && options.BoundarySlideRadii >= 0.0))
  {
    throw Error("map options: boundary slide must be finite and >= 0 local radii, got " +
      std::to_string(options.BoundarySlideRadii));
  }
  // Before the mesh is brought to mm: a centerline in other units than its mesh would otherwise
  // be scaled by the mesh's factor and sent on, 1000 times too large or too small.
  if (options.CheckCenterline)
  {
    const std::string units = CheckCenterlineUnits(mesh, centerline);
    if (!units.empty())
    {
      throw Error("centerline: " + units);
    }
  }
  const InputFrame frame = ChooseInputFrame(mesh.Points);
  if (!options.Layout.Placed.empty() && !frame.Identity())
  {
    // The placed skeleton is in the caller's map frame, which the scaling or the local frame
    // would move: refused rather than placed wrongly.
    throw Error("placed skeleton: the mesh must be in mm and within 10 m of the origin");
  }
  if (frame.Translated())
  {
    const Vec3& centre = frame.Origin;
    for (Vec3& p : mesh.Points)
    {
      p -= centre;
    }
    Polyline3 c = centerline;
    for (Vec3& p : c)
    {
      p -= centre;
    }
    ContextPreservingMapResult r = ComputeScaled(std::move(mesh), c, radius, options, progress);
    TranslateResult(r, centre);
    r.FrameOrigin = centre;
    return r;
  }
  return ComputeScaled(std::move(mesh), centerline, radius, options, progress);
}

namespace
{
ContextPreservingMapResult ComputeInMillimetres(TriMesh mesh,
  const Polyline3& inputCenterline, const std::vector<double>& inputRadius,
  const ContextPreservingMapOptions& options, const ProgressCallback& progress)
{
  // Copies: the centerline check may trim end tails that lie outside the surface.
  Polyline3 centerline = inputCenterline;
  std::vector<double> radius = inputRadius;
  ContextPreservingMapResult r;
  double t0 = Now();
  StageMemoryMeter memory;
  auto stage = [&](const char* name) {
    const double t = Now();
    r.StageSeconds.emplace_back(name, t - t0);
    r.StageMiB.emplace_back(name, memory.Lap());
    t0 = t;
  };
  auto part = [&](double a, double b) -> ProgressCallback {
    if (!progress)
    {
      return {};
    }
    return [=](double f) { return progress(a + (b - a) * f); };
  };

  // Mesh preparation. Isolated non-manifold edges and vertices (decimators leave them) are
  // repaired like handles; r.Input stays the report of the input as given.
  PreparedMesh prepared = ValidateAndRepairNonManifold(mesh, options.Repair, {}, part(0.0, 0.03));
  mesh = TriMesh(); // the validated copy replaces the input from here on
  r.Input = prepared.Input;
  r.NonManifold = std::move(prepared.NonManifold);
  MeshValidation& validation = prepared.Validation;
  const std::string problems = DescribeMeshProblems(validation.Report, !options.Repair);
  if (!problems.empty())
  {
    const std::string after = r.NonManifold.Changed
      ? " after the non-manifold repair (" + FormatNonManifoldRepair(r.NonManifold) + ")"
      : "";
    throw Error("input mesh: " + problems + after);
  }
  stage("validation");
  // Moved, not copied: the validated mesh is not used again (one copy less of a large mesh
  // held through the Ricci flows).
  TriMesh closed = std::move(validation.Mesh);
  if (options.Repair)
  {
    r.Repair = RepairTopology(closed, {}, part(0.03, 0.08));
    if (r.Repair.Changed)
    {
      closed = r.Repair.Mesh;
    }
  }
  else
  {
    r.Repair.GenusBefore = r.Repair.GenusAfter = r.Input.Genus;
  }
  if (options.RefineEdgesLongerThan > 0.0)
  {
    LongEdgeRefinementOptions ro;
    ro.MaxEdgeFactor = options.RefineEdgesLongerThan;
    r.Refinement = RefineLongEdges(closed, ro);
    if (r.Refinement.Changed)
    {
      closed = std::move(r.Refinement.Mesh);
    }
    r.Refinement.Mesh = TriMesh(); // the result keeps the figures, not a second copy
  }
  stage("repair");

  // Does the centerline belong to this surface (inside it, end to end, in order)? Every later
  // stage assumes so, and fails late, misleadingly or not at all when it does not.
  if (options.CheckCenterline)
  {
    // (The units were checked on the input, before the scaling to mm.)
    FittedCenterline fitted = FitCenterlineToSurface(closed, centerline, radius, false);
    r.Fit = fitted.Fit;
    r.Smoothing = fitted.Smoothing;
    centerline = std::move(fitted.Points);
    radius = std::move(fitted.Radius);
    stage("centerline_fit");
  }

  // The spacing step of the layout (3.4) keeps sections r_i + r_j apart, so it needs the radius
  // before the 2D skeleton exists. A centerline without one (a midline JSON) gets the radius of
  // section 4.3 measured on the surface along its own points (slice, correspondence, radius).
  std::vector<double> layoutRadius = radius;
  if (layoutRadius.empty())
  {
    layoutRadius = MeasureCenterlineRadius(closed, centerline, options.Boundary);
    r.RadiusMeasuredForLayout = true;
    stage("radius");
  }

  // Skeleton layout (section 3); its spacing makes room for the ribbon's width.
  SkeletonLayoutOptions layoutOptions = options.Layout;
  layoutOptions.Spacing.RibbonWidthFactor = options.RibbonWidthFactor;
  r.Layout = ComputeSkeletonLayout(centerline, layoutRadius, layoutOptions, part(0.08, 0.15));
  stage("skeleton");

  // Slicing and boundary placement (section 4).
  MapBoundaryOptions boundaryOptions = options.Boundary;
  boundaryOptions.Boundary.RibbonWidthFactor = options.RibbonWidthFactor;
  r.Boundary = ComputeMapBoundary(
    closed, r.Layout.Resampled.Points, r.Layout.Final.Points, boundaryOptions, part(0.15, 0.25));
  closed = TriMesh(); // the sliced mesh replaces it from here on: freed before the flows
  const SlicedSurface& s1 = r.Boundary.Sliced;
  const std::vector<Index>& loop = s1.BoundaryLoop;
  const std::vector<Index> corners1(s1.Corners.begin(), s1.Corners.end());

  // Sections 5.1-5.2: phi1, the constrained Delaunay S2, phi2, h and f = phi2^-1 o h o phi1,
  // as the conformal part composes them (S2's mesh deformed onto D1, the paper's D2').
  SurfaceToTargetOptions so;
  so.Triangulation.MinAngleDegrees = options.TargetMinAngleDegrees;
  so.ThrowOnFolds = false; // folds are counted and reported, never hidden
  // Each stage's resident memory (--stage-memory) is measured with the stages one after the
  // other: beside phi1 the target's figures would be unknown.
  so.ConcurrentTarget = options.ConcurrentTarget && !StageMemoryMeter::IsEnabled();
  so.SurfaceFlow.Solver = SymmetricSolverFactory(options.Solver);
  so.TargetFlow.Solver = so.SurfaceFlow.Solver;
  r.Solver = options.Solver == "default" ? DefaultSymmetricSolverName() : options.Solver;

  // The boundary matched to the surface's conformal coordinate (ours, issue 21,
  // tubemapBoundarySlide.h): phi1 and the first polygon's phi2 give the ribbon's width factor;
  // the widened or narrowed polygon's phi2 gives each cut-path vertex the skeleton position its
  // own coordinate asks for, within the bound; the polygon is placed again there (the
  // correspondence, the radius and the cameras keep the paper's).
  if (options.BoundarySlideRadii > 0.0)
  {
    const RicciFlowResult phi1 = RicciFlowToRectangle(s1.Mesh, loop, corners1, so.SurfaceFlow);
    const Index n = static_cast<Index>(loop.size());
    std::vector<double> c1(loop.size()), c2(loop.size());
    for (Index i = 0; i < n; ++i)
    {
      c1[i] = phi1.UV[loop[i]].x() / phi1.Width;
    }
    const std::vector<Index> targetCorners = TargetCornerPositions(loop, corners1);
    auto targetCoordinate = [&]() {
      const TargetTriangulation s2 = TriangulateTargetDomain(r.Boundary.Boundary.Points, so);
      const RicciFlowResult phi2 = RicciFlowOfTarget(s2, n, targetCorners, so.TargetFlow);
      for (Index i = 0; i < n; ++i)
      {
        c2[i] = phi2.UV[i].x() / phi2.Width;
      }
    };
    const Polyline3& centre = r.Layout.Resampled.Points;
    std::vector<double> arc(centre.size(), 0.0);
    for (std::size_t j = 1; j < centre.size(); ++j)
    {
      arc[j] = arc[j - 1] + (centre[j] - centre[j - 1]).norm();
    }
    const std::vector<double>& radius = r.Boundary.Radius.Radius;
    BoundaryLoopInput in = MakeBoundaryLoopInput(s1, r.Boundary.Correspondence);
    targetCoordinate();
    std::vector<double> width = ConformalWidthFactor(in, c1, c2, arc, radius);
    for (std::size_t j = 0; j < width.size(); ++j)
    {
      width[j] *= radius[j];
    }
    // A placement that fails (the slid cut-path vertices too sparse to follow a tight bend, seen
    // on a random phantom) falls back to the last polygon that did not, and says so
    // (Slide.Fallback: 1 the slide dropped, 2 the width factor too: the paper's polygon).
    r.Slide.Fallback = 2;
    try
    {
      r.Boundary.Boundary = PlaceBoundary(r.Layout.Final.Points, width, in, boundaryOptions.Boundary);
      r.Slide.Fallback = 1;
      targetCoordinate();
      BoundarySlideOptions sl;
      sl.MaxSlideRadii = options.BoundarySlideRadii;
      BoundarySlide slide = SlideBoundaryParameters(in, c1, c2, arc, radius, sl);
      in.Parameter = slide.Parameter;
      r.Boundary.Boundary = PlaceBoundary(r.Layout.Final.Points, width, in, boundaryOptions.Boundary);
      r.Slide = std::move(slide);
    }
    catch (const Error&)
    {
      if (r.Slide.Fallback == 2)
      {
        width = radius;
      }
    }
    if (r.Slide.Fallback != 2)
    {
      for (std::size_t j = 0; j < width.size(); ++j)
      {
        r.Slide.MinWidthFactor = std::min(r.Slide.MinWidthFactor, width[j] / radius[j]);
        r.Slide.MaxWidthFactor = std::max(r.Slide.MaxWidthFactor, width[j] / radius[j]);
      }
    }
  }
  r.BoundarySelfIntersections =
    FindPolygonSelfIntersections(r.Boundary.Boundary.Points).Count;
  stage("boundary");
  const SurfaceToTargetMap f = MapSurfaceToTarget(
    s1.Mesh, loop, corners1, r.Boundary.Boundary.Points, so, part(0.25, 0.92));
  r.Map = f.Positions;
  r.Rectangle = f.RectanglePositions;
  r.ModulusSurface = f.SurfaceModulus;
  r.ModulusTarget = f.TargetModulus;
  r.RicciIterationsSurface = f.SurfaceFlow.Iterations;
  r.RicciResidualSurface = f.SurfaceFlow.CurvatureResidual;
  r.RicciIterationsTarget = f.TargetFlow.Iterations;
  r.RicciResidualTarget = f.TargetFlow.CurvatureResidual;
  r.FoldsSurface = f.SurfaceFlow.FoldedTriangles;
  r.FoldsRepairedSurface = f.SurfaceFlow.FoldedTrianglesBeforeRepair;
  r.FoldsTarget = f.DeformedTargetFolds;
  r.FoldsRepairedTarget = f.FoldedTrianglesBeforeRepair;
  r.Target = f.Target.Mesh;
  r.TargetMinAngle = f.Target.MinAngleDegrees;
  r.StageSeconds.emplace_back("ricci_surface", f.Seconds.SurfaceFlow);
  r.StageSeconds.emplace_back("triangulation", f.Seconds.Triangulation);
  r.StageSeconds.emplace_back("ricci_target", f.Seconds.TargetFlow);
  r.StageSeconds.emplace_back("harmonic_composition", f.Seconds.Harmonic + f.Seconds.Locate + f.Seconds.Repair);
  r.StageMiB.emplace_back("ricci_surface", f.Memory.SurfaceFlow);
  r.StageMiB.emplace_back("triangulation", f.Memory.Triangulation);
  r.StageMiB.emplace_back("ricci_target", f.Memory.TargetFlow);
  StageMemory composition = f.Memory.Harmonic;
  for (const StageMemory& m : { f.Memory.Locate, f.Memory.Repair })
  {
    // One peak over the three sub-stages; unknown if any is.
    composition.PeakMiB = (composition.PeakMiB < 0.0 || m.PeakMiB < 0.0)
      ? -1.0 : std::max(composition.PeakMiB, m.PeakMiB);
  }
  r.StageMiB.emplace_back("harmonic_composition", composition);
  t0 = Now();
  memory.Lap(); // the conformal part's memory is in its sub-stages above
  // Cameras (section 5.3) and the straight strip of Figure 12.
  const MapCameraStep cams = ComputeMapCameraStep(r.Rectangle, f.SurfaceFlow.Width,
    f.SurfaceFlow.Height, loop, r.Boundary.Correspondence.VertexArcLength,
    r.Layout.Resampled.Points, r.Boundary.Radius.Radius);
  r.Camera = cams.Cameras.Camera;
  r.SkeletonParameter = cams.Cameras.SkeletonParameter;
  r.Straight = cams.Straight;

  // Quality metrics on S1's triangles (the conformal part's definitions).
  r.Distortion = f.Quality.Distortion;
  r.LogAreaRatio = f.Quality.LogAreaRatio;
  r.FlippedTriangles = f.Quality.FlippedTriangles;
  r.DistortionMean = f.Quality.MeanDistortion;
  r.DistortionMax = f.Quality.MaxDistortion;
  r.MeanAbsBeltrami = f.Quality.MeanAbsBeltrami;
  BoundingBoxAspect(r.Map, r.MapAspect);
  BoundingBoxAspect(r.Straight, r.StraightAspect);

  // Never report a defective map as plain success: what is left is listed, located on the
  // skeleton, and the callers say so (the CLI's exit code 4, the filter's warning).
  MapDefectInput di;
  di.Surface = &s1.Mesh;
  di.Map = &r.Map;
  di.SkeletonParameter = &r.SkeletonParameter;
  di.SkeletonSelfIntersections = r.Layout.IntersectionsAfter;
  di.BoundarySelfIntersections = r.BoundarySelfIntersections;
  di.RectangleFolds = r.FoldsSurface;
  di.TargetFolds = r.FoldsTarget;
  r.Defects = FindMapDefects(di);
  r.Valid = r.Defects.empty();
  stage("metrics");
  ReportProgress(progress, 1.0);
  return r;
}
}
}
