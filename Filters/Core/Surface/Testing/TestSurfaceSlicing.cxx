// SPDX-License-Identifier: BSD-3-Clause
// Slicing, skeletal correspondence and radius on generated tubes with known geometry.
#include "SurfaceTestUtils.h"
#include "tubemapMapBoundary.h"
#include "tubemapMeshValidation.h"
#include "tubemapPolygonSimplicity.h"
#include "tubemapPredicates2D.h"
#include "tubemapSurfaceHalfEdges.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <set>

using namespace tubemap;
using namespace tubemap::surface_test;

namespace
{
const TubeCase& GentleTube()
{
  static const TubeCase c = MakeArcTube(150.0, 200.0, [](double) { return 10.0; });
  return c;
}

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// The median relative error of the radius against the tube's true radius (where it has one).
double MedianRelativeRadiusError(const SkeletonRadius& r, const TubeCase& tube)
{
  std::vector<double> rel;
  for (std::size_t j = 0; j < r.Radius.size(); ++j)
  {
    if (!std::isnan(tube.TrueRadius[j]))
    {
      rel.push_back(std::abs(r.Radius[j] - tube.TrueRadius[j]) / tube.TrueRadius[j]);
    }
  }
  return Median(rel);
}

// Nearest fractional index on a polyline (by projection onto each segment).
double ProjectOnPolyline(const Polyline3& line, const Vec3& p)
{
  double best = 1e300, bestT = 0.0;
  for (std::size_t k = 0; k + 1 < line.size(); ++k)
  {
    const Vec3 d = line[k + 1] - line[k];
    const double a = std::clamp((p - line[k]).dot(d) / d.squaredNorm(), 0.0, 1.0);
    const double dist = (line[k] + a * d - p).norm();
    if (dist < best)
    {
      best = dist;
      bestT = static_cast<double>(k) + a;
    }
  }
  return bestT;
}
}

TEST(SurfaceSlicing, TubeBecomesADisk)
{
  const TubeCase& tube = GentleTube();
  const TriMesh& mesh = tube.Mesh;
  const SlicedSurface s = SliceSurface(mesh, tube.Centerline);
  const Index nv = static_cast<Index>(mesh.Points.size());
  const Index n = static_cast<Index>(s.CutPath.size());
  EXPECT_EQ(s.BoundaryLoops, 1);
  EXPECT_EQ(s.EulerCharacteristic, 1);
  EXPECT_EQ(static_cast<Index>(s.Mesh.Points.size()), nv + n);
  EXPECT_EQ(s.Mesh.Triangles.size() + 2, mesh.Triangles.size());
  EXPECT_EQ(static_cast<Index>(s.BoundaryLoop.size()), 2 * n + 4);
  // Independent check of the topology of the result (without merging the duplicates back).
  MeshValidationOptions keep;
  keep.MergeDuplicatePoints = false;
  const MeshReport r = ValidateMesh(s.Mesh, keep).Report;
  EXPECT_EQ(r.BoundaryLoops, 1);
  EXPECT_EQ(r.EulerCharacteristic, 1);
  EXPECT_EQ(r.Components, 1);
  EXPECT_EQ(r.NonManifoldEdges + r.NonManifoldVertices + r.InconsistentEdges, 0);
  EXPECT_EQ(r.FlippedTriangles, 0);
  EXPECT_EQ(r.Genus, 0);

  // The cut runs from end to end: MakeTube's first vertex is the start apex, its last the end
  // apex, and the centerline starts and ends inside the caps near them.
  EXPECT_EQ(s.CutPath.front(), 0);
  EXPECT_EQ(s.CutPath.back(), nv - 1);
  for (Index i = 0; i + 1 < n; ++i)
  {
    bool adjacent = false;
    for (const Triangle& t : mesh.Triangles)
    {
      const bool a = std::count(t.begin(), t.end(), s.CutPath[i]) > 0;
      const bool b = std::count(t.begin(), t.end(), s.CutPath[i + 1]) > 0;
      adjacent = adjacent || (a && b);
    }
    ASSERT_TRUE(adjacent) << "path vertices " << i << " and " << i + 1 << " share no edge";
  }
  // A geodesic from apex to apex along a tube of length 200 and radius 10 on an arc of
  // radius 150: between the inner side's length (200 (1 - 10/150)) + two quarter circles of
  // the caps and the outer side's.
  const double quarter = 0.5 * M_PI * 10.0;
  EXPECT_GT(s.CutLength, 200.0 * (1.0 - 10.0 / 150.0) + 2.0 * quarter - 1.0);
  EXPECT_LT(s.CutLength, 200.0 * (1.0 + 10.0 / 150.0) + 2.0 * quarter + 1.0);

  // Corners and labels.
  EXPECT_EQ(s.Corners[0], s.CutPath.front());
  EXPECT_EQ(s.Corners[1], s.CutPath.back());
  EXPECT_EQ(s.Corners[2], nv + n - 1);
  EXPECT_EQ(s.Corners[3], nv);
  const std::vector<Index>& loop = s.BoundaryLoop;
  EXPECT_EQ(loop[0], s.Corners[0]);
  EXPECT_EQ(loop[n - 1], s.Corners[1]);
  EXPECT_EQ(loop[n + 2], s.Corners[2]);
  EXPECT_EQ(loop[2 * n + 1], s.Corners[3]);
  Index corners = 0;
  for (std::size_t v = 0; v < s.Mesh.Points.size(); ++v)
  {
    if (s.CornerId[v] >= 0)
    {
      ++corners;
      EXPECT_EQ(s.Corners[s.CornerId[v]], static_cast<Index>(v));
    }
    EXPECT_EQ(s.SideLabel[v], static_cast<Index>(v) >= nv ? 1 : 0);
    EXPECT_EQ(s.Mesh.Points[v], mesh.Points[s.OriginalVertexId[v]]);
  }
  EXPECT_EQ(corners, 4);

  // The loop is counter-clockwise seen from outside: each loop edge is a half-edge of a face.
  std::set<std::pair<Index, Index>> halfEdges;
  for (const Triangle& t : s.Mesh.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      halfEdges.insert({ t[k], t[(k + 1) % 3] });
    }
  }
  for (std::size_t k = 0; k < loop.size(); ++k)
  {
    ASSERT_TRUE(halfEdges.count({ loop[k], loop[(k + 1) % loop.size()] })) << k;
  }

  // Re-gluing the duplicates gives back the closed mesh minus the two removed faces.
  std::multiset<std::array<Index, 3>> glued, expected;
  for (const Triangle& t : s.Mesh.Triangles)
  {
    glued.insert({ s.OriginalVertexId[t[0]], s.OriginalVertexId[t[1]], s.OriginalVertexId[t[2]] });
  }
  for (std::size_t f = 0; f < mesh.Triangles.size(); ++f)
  {
    if (static_cast<Index>(f) != s.RemovedFaces[0] && static_cast<Index>(f) != s.RemovedFaces[1])
    {
      expected.insert(mesh.Triangles[f]);
    }
  }
  EXPECT_TRUE(glued == expected);

  // Sides follow the geometry: at every interior path vertex, faces using the duplicate lie to
  // the right of the path direction (outward normal up), faces using the original to the left.
  for (Index i = 1; i + 1 < n; ++i)
  {
    const Index p = s.CutPath[i];
    const Vec3 dir = (mesh.Points[s.CutPath[i + 1]] - mesh.Points[s.CutPath[i - 1]]).normalized();
    Vec3 normal = Vec3::Zero();
    for (const Triangle& t : mesh.Triangles)
    {
      if (std::count(t.begin(), t.end(), p))
      {
        normal += (mesh.Points[t[1]] - mesh.Points[t[0]]).cross(mesh.Points[t[2]] - mesh.Points[t[0]]);
      }
    }
    const Vec3 right = dir.cross(normal.normalized());
    for (const Triangle& t : s.Mesh.Triangles)
    {
      const bool orig = std::count(t.begin(), t.end(), p) > 0;
      const bool dup = std::count(t.begin(), t.end(), nv + i) > 0;
      if (!orig && !dup)
      {
        continue;
      }
      const Vec3 c = (s.Mesh.Points[t[0]] + s.Mesh.Points[t[1]] + s.Mesh.Points[t[2]]) / 3.0;
      const double side = (c - mesh.Points[p]).dot(right);
      if (dup)
      {
        EXPECT_GT(side, 0.0) << "duplicate face on the left at path vertex " << i;
      }
      else
      {
        EXPECT_LT(side, 0.0) << "original face on the right at path vertex " << i;
      }
    }
  }
}

TEST(SurfaceSlicing, FarthestVertexTarget)
{
  const TubeCase& tube = GentleTube();
  SlicingOptions o;
  o.Target = SlicingOptions::TargetRule::FarthestFromSource;
  const SlicedSurface s = SliceSurface(tube.Mesh, tube.Centerline, o);
  EXPECT_EQ(s.EulerCharacteristic, 1);
  // The farthest vertex from the start apex is on the far cap.
  const Vec3 far = tube.Mesh.Points[s.CutPath.back()];
  EXPECT_LT((far - tube.Mesh.Points.back()).norm(), 10.0 * std::sqrt(2.0) + 1e-9);
}

TEST(SurfaceSlicing, ReversedCenterlineStillWorks)
{
  const TubeCase& tube = GentleTube();
  Polyline3 reversed(tube.Centerline.rbegin(), tube.Centerline.rend());
  const SlicedSurface a = SliceSurface(tube.Mesh, tube.Centerline);
  const SlicedSurface b = SliceSurface(tube.Mesh, reversed);
  EXPECT_EQ(b.EulerCharacteristic, 1);
  EXPECT_EQ(b.CutPath.front(), a.CutPath.back());
  EXPECT_EQ(b.CutPath.back(), a.CutPath.front());
  EXPECT_NEAR(b.CutLength, a.CutLength, 1e-9 * a.CutLength);
}

TEST(SurfaceSlicing, MetresGiveTheSameCut)
{
  const TubeCase& tube = GentleTube();
  Polyline3 metres = tube.Centerline;
  for (Vec3& p : metres)
  {
    p *= 1e-3;
  }
  const SlicedSurface a = SliceSurface(tube.Mesh, tube.Centerline);
  const SlicedSurface b = SliceSurface(Scaled(tube.Mesh, 1e-3), metres);
  EXPECT_EQ(a.CutPath, b.CutPath);
  EXPECT_EQ(a.BoundaryLoop, b.BoundaryLoop);
  EXPECT_EQ(a.RemovedFaces, b.RemovedFaces);
  EXPECT_NEAR(b.CutLength, 1e-3 * a.CutLength, 1e-12 * a.CutLength);
}

TEST(SurfaceSlicing, BadInput)
{
  const TubeCase& tube = GentleTube();
  auto expectError = [](const std::function<void()>& f, const std::string& part) {
    try
    {
      f();
      ADD_FAILURE() << "no error (expected \"" << part << "\")";
    }
    catch (const Error& e)
    {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  // Open mesh.
  TriMesh open = tube.Mesh;
  open.Triangles.erase(open.Triangles.begin() + 100);
  expectError([&] { SliceSurface(open, tube.Centerline); }, "not closed");
  // Two components.
  TriMesh two = tube.Mesh;
  AppendMesh(two, MakeTetrahedron(Vec3(500, 0, 0)));
  expectError([&] { SliceSurface(two, tube.Centerline); }, "2 components");
  // Non-manifold edge (a fin).
  TriMesh fin = tube.Mesh;
  fin.Points.emplace_back(0, 0, 100);
  fin.Triangles.push_back({ fin.Triangles[50][0], fin.Triangles[50][1],
    static_cast<Index>(fin.Points.size()) - 1 });
  expectError([&] { SliceSurface(fin, tube.Centerline); }, "more than two faces");
  // Empty mesh.
  expectError([&] { SliceSurface(TriMesh{}, tube.Centerline); }, "mesh is empty");
  // Genus 1.
  const TriMesh torus = MakeTorus(30, 10, 40, 20);
  expectError([&] { SliceSurface(torus, tube.Centerline); }, "genus 1");
  // Inward orientation.
  TriMesh inward = tube.Mesh;
  for (Triangle& t : inward.Triangles)
  {
    std::swap(t[1], t[2]);
  }
  expectError([&] { SliceSurface(inward, tube.Centerline); }, "oriented inward");
  // A centerline far outside the surface (another frame).
  Polyline3 far = tube.Centerline;
  for (Vec3& p : far)
  {
    p += Vec3(1000, 0, 0);
  }
  expectError([&] { SliceSurface(tube.Mesh, far); }, "from the surface");
  // Degenerate centerlines.
  expectError([&] { SliceSurface(tube.Mesh, Polyline3{ Vec3(0, 0, 0) }); }, "at least 2");
  Polyline3 nan = tube.Centerline;
  nan[3].x() = std::nan("");
  expectError([&] { SliceSurface(tube.Mesh, nan); }, "not finite");
  // Two centerline points at one surface vertex.
  const Vec3 at = tube.Mesh.Points[500];
  Polyline3 dot{ at, at + Vec3(1e-3, 0, 0) };
  expectError([&] { SliceSurface(tube.Mesh, dot); }, "both centerline ends");
}

TEST(SurfaceCorrespondence, MonotoneAndAccurateOnATube)
{
  const TubeCase& tube = GentleTube();
  const SlicedSurface s = SliceSurface(tube.Mesh, tube.Centerline);
  const SkeletalCorrespondence c = ComputeSkeletalCorrespondence(s, tube.Centerline);
  const std::size_t n = s.CutPath.size();
  const double last = static_cast<double>(tube.Centerline.size() - 1);
  ASSERT_EQ(c.PathParameter.size(), n);
  EXPECT_EQ(c.PathParameter.front(), 0.0);
  EXPECT_EQ(c.PathParameter.back(), last);
  for (std::size_t i = 1; i < n; ++i)
  {
    ASSERT_GT(c.PathParameter[i], c.PathParameter[i - 1]) << i;
    ASSERT_GT(c.PathArcLength[i], c.PathArcLength[i - 1]) << i;
  }
  // Duplicates share their original's parameter; hole vertices get the end values; interior
  // vertices have none.
  for (std::size_t i = 0; i < n; ++i)
  {
    EXPECT_EQ(c.VertexParameter[s.CutPath[i]], c.PathParameter[i]);
    EXPECT_EQ(c.VertexParameter[s.CutPathDuplicate[i]], c.PathParameter[i]);
  }
  const std::vector<Index>& loop = s.BoundaryLoop;
  EXPECT_EQ(c.VertexParameter[loop[n]], last);
  EXPECT_EQ(c.VertexParameter[loop[n + 1]], last);
  EXPECT_EQ(c.VertexParameter[loop[2 * n + 2]], 0.0);
  EXPECT_EQ(c.VertexParameter[loop[2 * n + 3]], 0.0);
  std::set<Index> onLoop(loop.begin(), loop.end());
  for (std::size_t v = 0; v < s.Mesh.Points.size(); ++v)
  {
    EXPECT_EQ(std::isnan(c.VertexParameter[v]), onLoop.count(static_cast<Index>(v)) == 0);
  }
  EXPECT_NEAR(c.VertexArcLength[loop[n]], c.SkeletonLength, 1e-9);
  // Accuracy: along the tube (not the caps) the parameter is within a few mm of the
  // projection of the vertex onto the centerline.
  std::vector<double> err;
  for (std::size_t i = 0; i < n; ++i)
  {
    const Vec3& p = s.Mesh.Points[s.CutPath[i]];
    const double t = ProjectOnPolyline(tube.Centerline, p);
    const double sTrue = tube.S.front() + (tube.S.back() - tube.S.front()) * t / last;
    if (sTrue > 10.0 && sTrue < tube.Length - 10.0)
    {
      err.push_back(std::abs(c.PathArcLength[i] - (sTrue - tube.S.front())));
    }
  }
  ASSERT_GT(err.size(), 20u);
  EXPECT_LT(Median(err), 2.0);
  EXPECT_LT(*std::max_element(err.begin(), err.end()), 8.0);
}

namespace
{
// Both radius estimators on the sliced tube: one radius per centerline point, sampled, with a
// median relative error below slabTol (slab median) and cutTol (the paper's cut path).
void ExpectRadiusWithin(const TubeCase& tube, double slabTol, double cutTol)
{
  const SlicedSurface s = SliceSurface(tube.Mesh, tube.Centerline);
  const SkeletalCorrespondence c = ComputeSkeletalCorrespondence(s, tube.Centerline);
  for (auto method : { RadiusOptions::Estimator::SlabMedian, RadiusOptions::Estimator::PaperCutPath })
  {
    RadiusOptions o;
    o.Method = method;
    const SkeletonRadius r = ComputeSkeletonRadius(s, c, tube.Centerline, o);
    ASSERT_EQ(r.Radius.size(), tube.Centerline.size());
    const double tol = method == RadiusOptions::Estimator::SlabMedian ? slabTol : cutTol;
    EXPECT_LT(MedianRelativeRadiusError(r, tube), tol) << "method " << static_cast<int>(method);
    EXPECT_GT(r.SampledPoints, 0);
  }
}
}

TEST(SurfaceRadius, ConstantTube)
{
  ExpectRadiusWithin(GentleTube(), 0.02, 0.15);
}

TEST(SurfaceRadius, VaryingTube)
{
  auto radius = [](double s) { return 10.0 + 3.0 * std::sin(2.0 * M_PI * s / 80.0); };
  ExpectRadiusWithin(MakeArcTube(120.0, 240.0, radius, 40), 0.05, 0.15);
}

TEST(SurfaceMapBoundary, TubePipeline)
{
  const TubeCase& tube = GentleTube();
  const MapBoundary b = ComputeMapBoundary(tube.Mesh, tube.Centerline, tube.Skeleton);
  const BoundaryPolygon& p = b.Boundary;
  EXPECT_EQ(p.VertexIds, b.Sliced.BoundaryLoop);
  ASSERT_EQ(p.Points.size(), p.VertexIds.size());
  EXPECT_TRUE(IsSimplePolygon(p.Points));
  EXPECT_EQ(BruteForcePolygonIntersections(p.Points), 0);
  EXPECT_LT(p.SignedArea, 0.0) << "clockwise for SliceSurface's loop";
  // A ribbon of width 2 r along a skeleton of length L has area about 2 r L.
  const double length = b.Correspondence.SkeletonLength;
  EXPECT_NEAR(-p.SignedArea, 2.0 * 10.0 * length, 0.1 * 2.0 * 10.0 * length);
  // A gentle arc of radius 150 and a tube of radius 10 need no shrinking.
  EXPECT_EQ(p.MinShrinkFactor, 1.0);
  EXPECT_EQ(p.Passes, 0);
  // Side 0 lies to the left of the skeleton, side 1 to the right, at the radius.
  for (std::size_t i = 0; i < p.Points.size(); ++i)
  {
    const Index v = p.VertexIds[i];
    const double t = b.Correspondence.VertexParameter[v];
    if (b.Sliced.CornerId[v] >= 0 || t < 15.0 || t > tube.Skeleton.size() - 16.0)
    {
      continue;
    }
    const std::size_t k = static_cast<std::size_t>(t);
    const Vec2 dir = tube.Skeleton[k + 1] - tube.Skeleton[k];
    const Vec2 rel = p.Points[i] - tube.Skeleton[k];
    const double cross = dir.x() * rel.y() - dir.y() * rel.x();
    EXPECT_EQ(cross > 0.0, b.Sliced.SideLabel[v] == 0) << i;
  }
}

TEST(SurfaceMapBoundary, MetresGiveTheSameResultUpToScale)
{
  // Every tolerance is relative: scaling by a power of two (exact in floating point) gives the
  // same result to rounding; scaling by 1e-3 (mm -> m) rounds differently. That used to flip the
  // exact ties of the nearest-vertex search of the correspondence (skeleton points midway
  // between two rings of this regular tube: positions then agreed only to a ring spacing);
  // ties are now broken by index (issue 9), so both agree to round-off.
  const TubeCase& tube = GentleTube();
  const MapBoundary mm = ComputeMapBoundary(tube.Mesh, tube.Centerline, tube.Skeleton);
  for (double scale : { 1.0 / 1024.0, 1e-3 })
  {
    Polyline3 c3 = tube.Centerline;
    Polyline2 c2 = tube.Skeleton;
    for (Vec3& p : c3)
    {
      p *= scale;
    }
    for (Vec2& p : c2)
    {
      p *= scale;
    }
    const MapBoundary m = ComputeMapBoundary(Scaled(tube.Mesh, scale), c3, c2);
    // mm (the tube radius is 10): round-off, and the two grids the polygons are rounded to
    // (2^-24 of their size: identical for the power of two, not for 1e-3), on which the far
    // corner of each end edge moves by up to (hole vertices + 1) / 2 quanta.
    const double holeRun = 0.5 * static_cast<double>(mm.Sliced.BoundaryLoop.size() - 2 * mm.Sliced.CutPath.size());
    const double tol =
      0.5 * (holeRun + 1.0) * (mm.Boundary.GridQuantum + m.Boundary.GridQuantum / scale) + 1e-9;
    ASSERT_EQ(mm.Boundary.Points.size(), m.Boundary.Points.size());
    EXPECT_EQ(mm.Sliced.CutPath, m.Sliced.CutPath);
    EXPECT_EQ(mm.Sliced.BoundaryLoop, m.Sliced.BoundaryLoop);
    EXPECT_EQ(mm.Boundary.MinShrinkFactor, m.Boundary.MinShrinkFactor);
    for (std::size_t i = 0; i < m.Boundary.Points.size(); ++i)
    {
      ASSERT_LT((m.Boundary.Points[i] / scale - mm.Boundary.Points[i]).norm(), tol) << i;
    }
    for (std::size_t i = 0; i < m.Correspondence.PathParameter.size(); ++i)
    {
      ASSERT_NEAR(m.Correspondence.PathParameter[i], mm.Correspondence.PathParameter[i], 1e-9);
    }
    for (std::size_t j = 0; j < m.Radius.Radius.size(); ++j)
    {
      ASSERT_NEAR(m.Radius.Radius[j] / scale, mm.Radius.Radius[j], 1e-9);
    }
    EXPECT_NEAR(m.Boundary.SignedArea / (scale * scale), mm.Boundary.SignedArea,
      1e-3 * std::abs(mm.Boundary.SignedArea));
  }
}

TEST(SurfaceMapBoundary, ReversedCenterlineAndSkeleton)
{
  const TubeCase& tube = GentleTube();
  const Polyline3 c3(tube.Centerline.rbegin(), tube.Centerline.rend());
  const Polyline2 c2(tube.Skeleton.rbegin(), tube.Skeleton.rend());
  const MapBoundary f = ComputeMapBoundary(tube.Mesh, tube.Centerline, tube.Skeleton);
  const MapBoundary r = ComputeMapBoundary(tube.Mesh, c3, c2);
  EXPECT_TRUE(IsSimplePolygon(r.Boundary.Points));
  EXPECT_LT(r.Boundary.SignedArea, 0.0);
  const std::size_t m = f.Radius.Radius.size();
  for (std::size_t j = 0; j < m; ++j)
  {
    EXPECT_NEAR(r.Radius.Radius[m - 1 - j], f.Radius.Radius[j], 0.3) << j;
  }
  EXPECT_NEAR(r.Boundary.SignedArea, f.Boundary.SignedArea, 0.02 * std::abs(f.Boundary.SignedArea));
}

TEST(SurfaceMapBoundary, HairpinTubeShrinksWhereLegsMeet)
{
  // A U-turn in a plane tilted 60 degrees from the view: two straight legs 24 mm apart in 3D
  // (tube radius 10, so the tube itself is clean) joined by a half circle of radius 12. In the
  // 2D skeleton (the projection onto x, y) the legs are only 12 mm apart, so the ribbons
  // (20 mm wide each) must shrink where the legs meet.
  const Vec3 side(0.0, 0.5, std::sqrt(0.75));
  auto at = [&](double s) -> Vec3 {
    const double leg = 100.0, rr = 12.0;
    if (s < leg)
    {
      return Vec3(s, 0.0, 0.0);
    }
    if (s < leg + M_PI * rr)
    {
      const double a = (s - leg) / rr;
      return Vec3(leg + rr * std::sin(a), 0.0, 0.0) + rr * (1.0 - std::cos(a)) * side;
    }
    return Vec3(leg - (s - leg - M_PI * rr), 0.0, 0.0) + 2.0 * rr * side;
  };
  Polyline3 axis;
  const double total = 200.0 + M_PI * 12.0;
  for (int i = 0; i <= 170; ++i)
  {
    axis.push_back(at(total * i / 170.0));
  }
  const TriMesh mesh = MakeTube(axis, [](double) { return 10.0; }, 32, 6);
  Polyline3 centerline;
  Polyline2 skeleton;
  const int m = 240;
  for (int j = 0; j < m; ++j)
  {
    centerline.push_back(at(-7.0 + (total + 14.0) * j / (m - 1.0)));
    skeleton.emplace_back(centerline.back().x(), centerline.back().y());
  }
  ASSERT_EQ(ValidateMesh(mesh).Report.Genus, 0);
  const MapBoundary b = ComputeMapBoundary(mesh, centerline, skeleton);
  EXPECT_TRUE(IsSimplePolygon(b.Boundary.Points));
  EXPECT_EQ(BruteForcePolygonIntersections(b.Boundary.Points), 0);
  // Legs: 0.9 x 12 / 20 = 0.54 at most; the projected turn is tighter still.
  EXPECT_LT(b.Boundary.MinShrinkFactor, 0.55);
  EXPECT_GT(b.Boundary.MinShrinkFactor, 0.1);
  EXPECT_LT(b.Boundary.MeanShrinkFactor, 1.0);
  EXPECT_GT(b.Boundary.ShrunkPoints, 0);
  for (std::size_t i = 1; i < b.Correspondence.PathParameter.size(); ++i)
  {
    ASSERT_GT(b.Correspondence.PathParameter[i], b.Correspondence.PathParameter[i - 1]);
  }
  // The 3D radius is not affected by the layout.
  std::vector<double> r = b.Radius.Radius;
  std::sort(r.begin(), r.end());
  EXPECT_NEAR(r[r.size() / 2], 10.0, 0.3);
}

TEST(SurfaceMapBoundary, SizeMismatchIsRefused)
{
  const TubeCase& tube = GentleTube();
  Polyline2 shorter(tube.Skeleton.begin(), tube.Skeleton.end() - 1);
  EXPECT_THROW(ComputeMapBoundary(tube.Mesh, tube.Centerline, shorter), Error);
}

namespace
{
// A straight tube of 21 identical rings of 12 vertices, 6 mm apart, and a centerline at 1 mm
// steps along its axis from the first ring's centre, its last point moved towards vertex 1 of
// the last ring. Full of exact ties: the first point is equidistant from its ring's 12 vertices
// and the whole hemispherical cap, the cut path to the last ring's vertex 1 may take its one step around
// at any ring (paths of exactly equal length), and the skeleton points midway between two
// rings are equidistant from two path vertices.
constexpr double kPiRings = 3.14159265358979323846;

struct RegularRings
{
  TriMesh Mesh;
  Polyline3 Centerline;
};

RegularRings MakeRegularRings()
{
  RegularRings r;
  Polyline3 axis;
  for (int i = 0; i <= 20; ++i)
  {
    axis.emplace_back(6.0 * i, 0.0, 0.0);
  }
  const int around = 12, capRings = 4;
  r.Mesh = MakeTube(axis, [](double) { return 10.0; }, around, capRings);
  for (int x = 0; x <= 120; ++x)
  {
    r.Centerline.emplace_back(x, 0.0, 0.0);
  }
  // Ids: apex, capRings - 1 cap rings, then the axis rings (MakeTube).
  const Index lastRing = 1 + (capRings - 1 + 20) * around;
  r.Centerline.back() += 0.3 * (r.Mesh.Points[lastRing + 1] - axis.back());
  return r;
}

// The same mesh and centerline under x -> A x + t.
RegularRings Transformed(const RegularRings& in, const Eigen::Matrix3d& a, const Vec3& t)
{
  RegularRings r = in;
  for (Vec3& p : r.Mesh.Points)
  {
    p = a * p + t;
  }
  for (Vec3& p : r.Centerline)
  {
    p = a * p + t;
  }
  return r;
}
}

TEST(SurfaceSlicing, RegularRingsAreCutAlikeRotatedMovedRescaledAndPerturbed)
{
  // Issue 9: round-off used to decide the ties above, so a rotated or rescaled copy of the
  // input was cut along other vertices (the map then differed by 0.19 of its extent). Now the
  // end vertices and the shortest path depend on vertex ids only.
  const RegularRings base = MakeRegularRings();
  // The ties are there: vertices within 1e-9 of the nearest distance to the first point.
  {
    double best = 1e300;
    for (const Vec3& p : base.Mesh.Points)
    {
      best = std::min(best, (p - base.Centerline.front()).norm());
    }
    int ties = 0;
    for (const Vec3& p : base.Mesh.Points)
    {
      ties += (p - base.Centerline.front()).norm() <= best * (1.0 + 1e-9);
    }
    ASSERT_EQ(ties, 49); // the first ring, the hemispherical cap's 3 rings and its apex
  }
  const SlicedSurface s0 = SliceSurface(base.Mesh, base.Centerline);
  const SkeletalCorrespondence c0 = ComputeSkeletalCorrespondence(s0, base.Centerline);
  const SkeletonRadius r0 = ComputeSkeletonRadius(s0, c0, base.Centerline);
  EXPECT_EQ(s0.CutPath.front(), 0) << "the apex: the smallest id among the ties";
  const Eigen::Matrix3d rot =
    Eigen::AngleAxisd(40.0 * kPiRings / 180.0, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  std::vector<std::pair<std::string, RegularRings>> copies = {
    { "rotated", Transformed(base, rot, Vec3::Zero()) },
    { "moved", Transformed(base, Eigen::Matrix3d::Identity(), Vec3(1e3, -2e3, 5e2)) },
    { "x1000", Transformed(base, 1000.0 * Eigen::Matrix3d::Identity(), Vec3::Zero()) },
    { "x0.001", Transformed(base, 0.001 * Eigen::Matrix3d::Identity(), Vec3::Zero()) },
  };
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 5; ++k)
  {
    RegularRings noisy = base;
    for (Vec3& p : noisy.Mesh.Points)
    {
      p = p.cwiseProduct(Vec3(1.0 + 1e-13 * u(rng), 1.0 + 1e-13 * u(rng), 1.0 + 1e-13 * u(rng)));
    }
    copies.emplace_back("noise 1e-13, seed " + std::to_string(k), noisy);
  }
  for (const auto& [name, c] : copies)
  {
    const SlicedSurface s = SliceSurface(c.Mesh, c.Centerline);
    EXPECT_EQ(s.CutPath, s0.CutPath) << name;
    EXPECT_EQ(s.RemovedFaces, s0.RemovedFaces) << name;
    EXPECT_EQ(s.BoundaryLoop, s0.BoundaryLoop) << name;
    if (s.CutPath != s0.CutPath)
    {
      continue;
    }
    const SkeletalCorrespondence cc = ComputeSkeletalCorrespondence(s, c.Centerline);
    EXPECT_EQ(cc.PickedPathVertices, c0.PickedPathVertices) << name;
    for (std::size_t i = 0; i < cc.PathParameter.size(); ++i)
    {
      ASSERT_NEAR(cc.PathParameter[i], c0.PathParameter[i], 1e-9) << name << ", path vertex " << i;
    }
    const double scale = name == "x1000" ? 1000.0 : name == "x0.001" ? 0.001 : 1.0;
    const SkeletonRadius rc = ComputeSkeletonRadius(s, cc, c.Centerline);
    for (std::size_t j = 0; j < rc.Radius.size(); ++j)
    {
      ASSERT_NEAR(rc.Radius[j] / scale, r0.Radius[j], 1e-9) << name << ", point " << j;
    }
  }
}

TEST(SurfaceMapBoundary, StraightEndEdgesAreExactlyStraight)
{
  // Issue 9: the hole vertices lie on the straight edge closing each end of the ribbon. Placed
  // by interpolation they were collinear only to round-off, so the target triangulation's
  // exact predicates saw a tiny turn whose sign a rotated or rescaled input could flip (and
  // triangulated differently). They must be exactly collinear with the corners around them.
  const TubeCase& tube = GentleTube();
  for (double scale : { 1.0, 1e-3, 1e3 })
  {
    Polyline3 c3 = tube.Centerline;
    Polyline2 c2 = tube.Skeleton;
    for (Vec3& p : c3)
    {
      p *= scale;
    }
    for (Vec2& p : c2)
    {
      p = scale * Vec2(0.6 * p.x() - 0.8 * p.y(), 0.8 * p.x() + 0.6 * p.y()) + Vec2(7.0, -3.0);
    }
    const MapBoundary b = ComputeMapBoundary(Scaled(tube.Mesh, scale), c3, c2);
    const Polyline2& P = b.Boundary.Points;
    const std::size_t nl = P.size();
    const std::size_t n = b.Sliced.CutPath.size();
    ASSERT_EQ(nl, 2 * n + 4);
    // The target hole: loop positions n - 1 (corner 1) .. n + 2 (corner 2); the source hole:
    // 2 n + 1 (corner 3) .. 0 (corner 0).
    for (std::size_t first : { n - 1, 2 * n + 1 })
    {
      const Vec2& a = P[first];
      const Vec2& d = P[(first + 3) % nl];
      EXPECT_GT((d - a).norm(), 10.0 * scale) << "the end edge spans the ribbon";
      EXPECT_EQ(Orient2D(a, P[(first + 1) % nl], d), 0.0) << "scale " << scale;
      EXPECT_EQ(Orient2D(a, P[(first + 2) % nl], d), 0.0) << "scale " << scale;
      EXPECT_EQ(Orient2D(P[(first + 1) % nl], P[(first + 2) % nl], d), 0.0) << "scale " << scale;
    }
    EXPECT_TRUE(IsSimplePolygon(P));
  }
}
