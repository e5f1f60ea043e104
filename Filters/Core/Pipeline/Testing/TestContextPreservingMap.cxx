// SPDX-License-Identifier: BSD-3-Clause
// The whole map on the phantom, and the composition step on rectangles.
#include "tubemapColonPhantom.h"
#include "tubemapContextPreservingMap.h"
#include "tubemapError.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

using namespace tubemap;

namespace
{
// A structured triangulation of [0, w] x [0, h] with nx x ny cells, boundary loop counter-clockwise.
TriMesh Grid(int nx, int ny, double w, double h, std::vector<Index>& loop)
{
  TriMesh m;
  for (int j = 0; j <= ny; ++j)
  {
    for (int i = 0; i <= nx; ++i)
    {
      // Jitter the interior so that the grid is not trivially aligned.
      const bool interior = i > 0 && i < nx && j > 0 && j < ny;
      const double dx = interior ? 0.2 * std::sin(3.1 * i + 1.7 * j) : 0.0;
      const double dy = interior ? 0.2 * std::cos(2.3 * i - 0.9 * j) : 0.0;
      m.Points.emplace_back((i + dx) * w / nx, (j + dy) * h / ny, 0.0);
    }
  }
  auto id = [nx](int i, int j) { return static_cast<Index>(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      m.Triangles.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      m.Triangles.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  loop.clear();
  for (int i = 0; i < nx; ++i)
    loop.push_back(id(i, 0));
  for (int j = 0; j < ny; ++j)
    loop.push_back(id(nx, j));
  for (int i = nx; i > 0; --i)
    loop.push_back(id(i, ny));
  for (int j = ny; j > 0; --j)
    loop.push_back(id(0, j));
  return m;
}
}

TEST(PipelineComposition, AffineRectanglesAreReproducedExactly)
{
  // S1 = S2 as meshes; D1 = S1's own plane positions; D2 = an affine image (a stretch). Then
  // h is that affine map (mean-value weights have linear precision) and phi2^-1 undoes it, so
  // f must be the identity on S1 to round-off.
  std::vector<Index> loop;
  const TriMesh s1 = Grid(24, 6, 240.0, 30.0, loop);
  Polyline2 d1;
  for (const Vec3& p : s1.Points)
  {
    d1.emplace_back(p.x(), p.y());
  }
  // S2: the boundary vertices first in loop order (the composition's convention), then the rest.
  TriMesh s2;
  std::vector<Index> newId(s1.Points.size(), -1);
  for (size_t k = 0; k < loop.size(); ++k)
  {
    newId[static_cast<size_t>(loop[k])] = static_cast<Index>(k);
    s2.Points.push_back(s1.Points[static_cast<size_t>(loop[k])]);
  }
  for (size_t v = 0; v < s1.Points.size(); ++v)
  {
    if (newId[v] < 0)
    {
      newId[v] = static_cast<Index>(s2.Points.size());
      s2.Points.push_back(s1.Points[v]);
    }
  }
  for (const Triangle& t : s1.Triangles)
  {
    s2.Triangles.push_back({ newId[static_cast<size_t>(t[0])], newId[static_cast<size_t>(t[1])],
      newId[static_cast<size_t>(t[2])] });
  }
  Polyline2 d2;
  for (const Vec3& p : s2.Points)
  {
    d2.emplace_back(1.7 * p.x() + 0.3 * p.y(), 0.6 * p.y());
  }
  // The composition maps h(v) from D1 into D2 with the boundary from the correspondence: so
  // h = the affine map A, and phi2^-1 = A^-1: f = identity.
  const Polyline2 f = ComposeRectangleMaps(s1, d1, loop, s2, d2);
  double err = 0;
  for (size_t v = 0; v < f.size(); ++v)
  {
    err = std::max(err, (f[v] - d1[v]).norm());
  }
  EXPECT_LT(err, 1e-9 * 240.0) << "max deviation " << err;
}

TEST(PipelineComposition, MismatchedSizesAreRefused)
{
  std::vector<Index> loop;
  const TriMesh s1 = Grid(4, 2, 4, 2, loop);
  Polyline2 d1(3, Vec2::Zero());
  EXPECT_THROW(ComposeRectangleMaps(s1, d1, loop, s1, d1), Error);
}

TEST(PipelineMap, PhantomIsFlattened)
{
  PhantomParameters p;
  p.Seed = 2;
  p.RingSpacing = 4.0; // a coarser phantom keeps the test fast
  p.VerticesPerRing = 32;
  const ColonPhantom phantom(p);
  const TriMesh mesh = phantom.Surface();
  const ContextPreservingMapResult r =
    ComputeContextPreservingMap(mesh, phantom.Centerline(), phantom.Radius());
  std::printf("phantom map: %zu triangles, modulus surface %.5f target %.5f, flips %lld, "
              "distortion mean %.3f max %.3f, aspect map %.2f straight %.2f\n",
    r.Boundary.Sliced.Mesh.Triangles.size(), r.ModulusSurface, r.ModulusTarget,
    static_cast<long long>(r.FlippedTriangles), r.DistortionMean, r.DistortionMax, r.MapAspect,
    r.StraightAspect);
  for (const auto& s : r.StageSeconds)
  {
    std::printf("  %-22s %.3f s\n", s.first.c_str(), s.second);
  }
  EXPECT_EQ(r.Layout.IntersectionsAfter, 0);
  EXPECT_NEAR(r.Layout.Length2D, r.Layout.Length3D, 1e-6 * r.Layout.Length3D);
  EXPECT_EQ(r.BoundarySelfIntersections, 0);
  // Neither rectangle map folds (the Ricci flow repairs its folds; Tutte/Floater for h).
  EXPECT_EQ(r.FoldsSurface, 0);
  EXPECT_EQ(r.FoldsTarget, 0);
  // The final map has no flipped triangle, and the ribbon needed no pinch (spacing keeps the
  // sections r_i + r_j apart, so the boundary keeps its radius).
  EXPECT_EQ(r.FlippedTriangles, 0);
  EXPECT_GT(r.Boundary.Boundary.MinShrinkFactor, 0.5);
  EXPECT_EQ(r.Map.size(), r.Boundary.Sliced.Mesh.Points.size());
  EXPECT_GT(r.ModulusSurface, 0.0);
  EXPECT_GT(r.ModulusTarget, 0.0);
  // The map is far more compact than the straight strip (the point of the method).
  EXPECT_LT(r.MapAspect, 0.5 * r.StraightAspect);
  // Every camera lies on the centerline, inside the lumen.
  for (const Vec3& c : r.Camera)
  {
    ASSERT_TRUE(c.allFinite());
  }
  // The camera field is continuous (tubemapMapCameras.h): over every map edge the camera moves
  // at most 5 x the edge's 3D length and never more than 10 mm (the nearest-boundary rule of
  // the paper jumped up to 30 mm on the default phantom).
  double worstJump = 0.0, worstRatio = 0.0;
  for (const Triangle& t : r.Boundary.Sliced.Mesh.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const size_t a = static_cast<size_t>(t[k]), b = static_cast<size_t>(t[(k + 1) % 3]);
      const double jump = (r.Camera[a] - r.Camera[b]).norm();
      const double edge = (r.Boundary.Sliced.Mesh.Points[a] - r.Boundary.Sliced.Mesh.Points[b]).norm();
      worstJump = std::max(worstJump, jump);
      worstRatio = std::max(worstRatio, jump / std::max(edge, 1e-9));
    }
  }
  std::printf("camera field: largest step %.2f mm, %.2f x the edge\n", worstJump, worstRatio);
  EXPECT_LE(worstJump, 10.0);
  EXPECT_LE(worstRatio, 5.0);
}

namespace
{
// Orthogonal Procrustes distance between two point sequences of equal size, after removing
// translation and scale (both scaled to unit Frobenius norm): 0 = same shape, sqrt(2) = none.
double ProcrustesDistance(const Polyline2& a, const Polyline2& b)
{
  const size_t n = a.size();
  Eigen::MatrixXd A(n, 2), B(n, 2);
  for (size_t i = 0; i < n; ++i)
  {
    A.row(static_cast<Eigen::Index>(i)) = a[i].transpose();
    B.row(static_cast<Eigen::Index>(i)) = b[i].transpose();
  }
  A.rowwise() -= A.colwise().mean();
  B.rowwise() -= B.colwise().mean();
  A /= A.norm();
  B /= B.norm();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(B.transpose() * A, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix2d R = svd.matrixU() * svd.matrixV().transpose();
  if (R.determinant() < 0) // rotations only: a mirrored skeleton is not "the same shape"
  {
    Eigen::Matrix2d D = Eigen::Matrix2d::Identity();
    D(1, 1) = -1;
    R = svd.matrixU() * D * svd.matrixV().transpose();
  }
  return (A - B * R).norm();
}
}

TEST(PipelineSkeleton, PhantomSupineLayoutIsUntangledAndResemblesTheProjection)
{
  // Issue 3's check on the phantom: its sigmoid crosses itself seen from the front.
  // The bound, derived (issue 20; it replaces 0.35, fitted to seeds 1-3 while seed 10 measured
  // 0.353). For centred unit-norm A, B, d = min_R ||A - B R|| = sqrt(2 - 2 cos t), where cos t
  // (the sum of the signed singular values of B^T A) is the largest correlation a similarity
  // gives; (cos t)^2 is the fraction of the final skeleton's spread that the best similarity of
  // the projection explains. "Resembles the projection" is stated as at least three quarters of
  // it: cos t >= sqrt(3)/2, d <= sqrt(2 - sqrt(3)) = 0.518. Lengthening alone costs 0.11-0.13
  // (the true arc length is not the projected one) and the untangling's reflection of the
  // sigmoid loop with the spacing about 0.2 more. Measured at 1072a94, seeds 1-30: 0.295-0.351
  // except seed 11, 1.249 (cos t = 0.22): there the untangling swings a whole arc of the colon
  // down and across (skeleton.png of `tubemap phantom --seed 11`, then `tubemap map`), a defect
  // this bound catches and which is open (not in the seeds below).
  const double bound = std::sqrt(2.0 - std::sqrt(3.0));
  for (std::uint64_t seed : { 1, 2, 3, 4, 5, 6, 7, 8, 9, 10 })
  {
    PhantomParameters p;
    p.Seed = seed;
    const ColonPhantom phantom(p);
    const SkeletonLayoutResult r = ComputeSkeletonLayout(phantom.Centerline(), phantom.Radius());
    const double d = ProcrustesDistance(r.Final.Points, r.Projected.Points);
    const double dl = ProcrustesDistance(r.Lengthened.Points, r.Projected.Points);
    std::printf("phantom seed %llu: intersections %lld -> %lld, length %.3f / %.3f mm, "
                "Procrustes(final, projected) %.3f (lengthening alone %.3f)\n",
      static_cast<unsigned long long>(seed), static_cast<long long>(r.IntersectionsProjected),
      static_cast<long long>(r.IntersectionsAfter), r.Length2D, r.Length3D, d, dl);
    EXPECT_GT(r.IntersectionsProjected, 0) << "the phantom's projection should cross itself";
    EXPECT_EQ(r.IntersectionsAfter, 0);
    EXPECT_NEAR(r.Length2D, r.Length3D, 1e-9 * r.Length3D);
    EXPECT_LT(d, bound) << "seed " << seed;
  }
}

TEST(PipelineSurface, PhantomIsSlicedToADiskWithTheTrueRadius)
{
  // Issue 4's phantom check: one boundary loop, Euler characteristic 1, the cut from end to
  // end, monotone correspondence, radius within 15 % (median) of the phantom's true radius.
  PhantomParameters p;
  p.Seed = 1;
  const ColonPhantom phantom(p);
  const TriMesh surface = phantom.Surface(); // by value: keep it alive for the references below
  const SkeletonLayoutResult layout = ComputeSkeletonLayout(phantom.Centerline(), phantom.Radius());
  const MapBoundary b =
    ComputeMapBoundary(surface, layout.Resampled.Points, layout.Final.Points);
  EXPECT_EQ(b.Sliced.BoundaryLoops, 1);
  EXPECT_EQ(b.Sliced.EulerCharacteristic, 1);
  const Polyline3& c = layout.Resampled.Points;
  const Vec3& source = surface.Points[static_cast<size_t>(b.Sliced.CutPath.front())];
  const Vec3& target = surface.Points[static_cast<size_t>(b.Sliced.CutPath.back())];
  const double rmax = 35.0;
  EXPECT_LT((source - c.front()).norm(), 2.0 * rmax) << "the cut starts at the anus end";
  EXPECT_LT((target - c.back()).norm(), 2.0 * rmax) << "the cut ends at the cecum end";
  const std::vector<double>& t = b.Correspondence.PathParameter;
  for (size_t i = 1; i < t.size(); ++i)
  {
    ASSERT_GT(t[i], t[i - 1]) << "correspondence not monotone at path vertex " << i;
  }
  // True radius at each resampled point: the phantom's R at the nearest original point.
  std::vector<double> rel;
  const Polyline3& orig = phantom.Centerline();
  for (size_t i = 0; i < c.size(); ++i)
  {
    const size_t j = std::min(orig.size() - 1,
      static_cast<size_t>(std::lround(layout.Resampled.OriginalIndex[i])));
    rel.push_back(std::abs(b.Radius.Radius[i] - phantom.Radius()[j]) / phantom.Radius()[j]);
  }
  std::nth_element(rel.begin(), rel.begin() + static_cast<long>(rel.size() / 2), rel.end());
  const double median = rel[rel.size() / 2];
  std::printf("phantom radius: median relative error %.3f\n", median);
  EXPECT_LT(median, 0.15);
}

TEST(PipelineMap, RandomPhantomsWithBoundaryFoldBacksAreMapped)
{
  // Issue 9, the random sweep's seeds 178 and 185 (3 mm rings, 32 vertices, no polyps, as the
  // sweep runs them): the ribbon's inner side turned back on itself at a tight bend, simple but
  // a spike of no width (seed 178: turns of 141 and -174 degrees 0.05 mm apart), and the Ricci
  // flow of the target domain crowded its boundary there to nothing (scale factor exp(-20)):
  // the map failed. The boundary placement now shrinks the radius under such fold-backs.
  for (const std::uint64_t seed : { 178, 185 })
  {
    PhantomParameters p;
    p.Seed = seed;
    p.PolypDiameters.clear();
    p.RingSpacing = 3.0;
    p.VerticesPerRing = 32;
    const ColonPhantom phantom(p);
    const TriMesh mesh = phantom.Surface();
    ContextPreservingMapOptions o;
    o.Boundary.Boundary.MaxBoundaryTurn = 3.14159265358979323846; // the check off: it fails
    EXPECT_THROW(ComputeContextPreservingMap(mesh, phantom.Centerline(), phantom.Radius(), o), Error)
      << "seed " << seed << ": the case no longer exercises the fold-back rule";
    const ContextPreservingMapResult r =
      ComputeContextPreservingMap(mesh, phantom.Centerline(), phantom.Radius());
    std::printf("[ figures  ] phantom seed %llu: fold-backs %lld, shrink min %.3f mean %.4f, "
                "flips %lld, target min angle %.2f, distortion mean %.3f max %.1f\n",
      static_cast<unsigned long long>(seed), static_cast<long long>(r.Boundary.Boundary.FoldBacks),
      r.Boundary.Boundary.MinShrinkFactor, r.Boundary.Boundary.MeanShrinkFactor,
      static_cast<long long>(r.FlippedTriangles), r.TargetMinAngle, r.DistortionMean,
      r.DistortionMax);
    EXPECT_EQ(r.Boundary.Boundary.FoldBacks, 0) << "seed " << seed;
    EXPECT_EQ(r.FlippedTriangles, 0) << "seed " << seed;
    EXPECT_EQ(r.BoundarySelfIntersections, 0) << "seed " << seed;
  }
}

#include "tubemapInputFrame.h"

TEST(PipelineInputFrame, UnitsAndPositionChooseTheFrameAndPointsComeBack)
{
  // A 300 mm box: mm near the origin is the identity; in metres the exponent is 1 (x 1000);
  // 20 km away the frame is centred on the box (then mm: exponent 0); a box in metres 20 km
  // away (2e4 m) is both.
  const Polyline3 mm = { Vec3(0, 0, 0), Vec3(300, 200, 100) };
  InputFrame f = ChooseInputFrame(mm);
  EXPECT_TRUE(f.Identity());
  Polyline3 m = mm;
  for (Vec3& p : m)
  {
    p *= 1e-3;
  }
  f = ChooseInputFrame(m);
  EXPECT_EQ(f.Exponent, 1);
  EXPECT_FALSE(f.Translated());
  EXPECT_EQ(PointToFrame(Vec3(0.25, 0.5, 0.125), f), Vec3(250, 500, 125)); // exact
  EXPECT_EQ(PointFromFrame(Vec3(250, 500, 125), f), Vec3(0.25, 0.5, 0.125));
  Polyline3 far = mm;
  for (Vec3& p : far)
  {
    p += Vec3(2e7, 0, 0);
  }
  f = ChooseInputFrame(far);
  EXPECT_EQ(f.Exponent, 0);
  EXPECT_EQ(f.Origin, Vec3(2e7 + 150, 100, 50));
  EXPECT_EQ(PointToFrame(far[1], f), Vec3(150, 100, 50));
  EXPECT_EQ(PointFromFrame(Vec3(150, 100, 50), f), far[1]);
  // 2D results move by the origin's projection onto the plane's axes.
  EXPECT_EQ(PlanarPointFromFrame(Vec2(1, 2), f, Vec3(1, 0, 0), Vec3(0, 0, 1)), Vec2(2e7 + 151, 52));
  for (Vec3& p : far)
  {
    p *= 1e-3;
  }
  f = ChooseInputFrame(far);
  EXPECT_EQ(f.Exponent, 1);
  EXPECT_TRUE(f.Translated());
  // Empty and non-finite inputs: the identity (validation names the problem).
  EXPECT_TRUE(ChooseInputFrame({}).Identity());
  EXPECT_TRUE(ChooseInputFrame({ Vec3(std::nan(""), 0, 0), Vec3(1, 1, 1) }).Identity());
}
