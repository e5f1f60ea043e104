// SPDX-License-Identifier: BSD-3-Clause
// Quadric decimation keeps closed surfaces closed, manifold, oriented and of the same genus,
// reaches the target and stays on the shape.
#include "tubemapMeshDecimation.h"

#include "tubemapMeshValidation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace tubemap;

namespace
{
TriMesh Torus(int n, int m, double R, double r, const Vec3& centre = Vec3::Zero())
{
  TriMesh t;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j)
    {
      const double a = 2 * M_PI * i / n, b = 2 * M_PI * j / m;
      t.Points.emplace_back(centre + Vec3((R + r * std::cos(b)) * std::cos(a),
                                       (R + r * std::cos(b)) * std::sin(a), r * std::sin(b)));
    }
  auto id = [&](int i, int j) { return static_cast<Index>(((i + n) % n) * m + (j + m) % m); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j)
    {
      t.Triangles.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      t.Triangles.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  return t;
}

TriMesh Icosphere(int levels, double radius)
{
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  TriMesh s;
  for (const Vec3& p : { Vec3(-1, g, 0), Vec3(1, g, 0), Vec3(-1, -g, 0), Vec3(1, -g, 0),
         Vec3(0, -1, g), Vec3(0, 1, g), Vec3(0, -1, -g), Vec3(0, 1, -g), Vec3(g, 0, -1),
         Vec3(g, 0, 1), Vec3(-g, 0, -1), Vec3(-g, 0, 1) })
  {
    s.Points.push_back(radius * p.normalized());
  }
  s.Triangles = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 }, { 0, 10, 11 }, { 1, 5, 9 },
    { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 }, { 3, 4, 2 }, { 3, 2, 6 },
    { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 }, { 8, 6, 7 }, { 9, 8, 1 } };
  for (int l = 0; l < levels; ++l)
  {
    std::map<std::pair<Index, Index>, Index> mid;
    auto midpoint = [&](Index a, Index b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = mid.find(key);
      if (it != mid.end())
      {
        return it->second;
      }
      const Index id = static_cast<Index>(s.Points.size());
      s.Points.push_back(radius * (s.Points[static_cast<size_t>(a)] + s.Points[static_cast<size_t>(b)]).normalized());
      mid[key] = id;
      return id;
    };
    std::vector<Triangle> next;
    for (const Triangle& t : s.Triangles)
    {
      const Index a = midpoint(t[0], t[1]), b = midpoint(t[1], t[2]), c = midpoint(t[2], t[0]);
      next.push_back({ t[0], a, c });
      next.push_back({ t[1], b, a });
      next.push_back({ t[2], c, b });
      next.push_back({ a, b, c });
    }
    s.Triangles = next;
  }
  return s;
}

double WorstQuality(const TriMesh& m)
{
  double worst = 1.0;
  for (const Triangle& t : m.Triangles)
  {
    const Vec3 a = m.Points[static_cast<size_t>(t[0])], b = m.Points[static_cast<size_t>(t[1])],
               c = m.Points[static_cast<size_t>(t[2])];
    worst = std::min(worst, 2.0 * std::sqrt(3.0) * (b - a).cross(c - a).norm() /
        ((b - a).squaredNorm() + (c - b).squaredNorm() + (a - c).squaredNorm()));
  }
  return worst;
}

void ExpectClosedOrientedGenus(const TriMesh& mesh, Index genus, double volume)
{
  const MeshValidation v = ValidateMesh(mesh);
  EXPECT_EQ(v.Report.BoundaryEdges, 0);
  EXPECT_EQ(v.Report.NonManifoldEdges, 0);
  EXPECT_EQ(v.Report.NonManifoldVertices, 0);
  EXPECT_EQ(v.Report.InconsistentEdges, 0) << "no face flipped its orientation";
  EXPECT_EQ(v.Report.FlippedTriangles, 0) << "still outward";
  EXPECT_EQ(v.Report.Components, 1);
  EXPECT_EQ(v.Report.Genus, genus);
  EXPECT_NEAR(v.Report.SignedVolume, volume, 0.03 * volume);
}
}

TEST(MeshDecimation, SphereStaysASphere)
{
  const double R = 20.0;
  const TriMesh sphere = Icosphere(5, R); // 20480 faces
  DecimationOptions o;
  o.TargetFaces = 1000;
  DecimationReport r;
  const TriMesh out = DecimateMesh(sphere, o, &r);
  EXPECT_TRUE(r.ReachedTarget) << r.Summary();
  EXPECT_LE(static_cast<Index>(out.Triangles.size()), 1000);
  EXPECT_GE(static_cast<Index>(out.Triangles.size()), 998);
  ExpectClosedOrientedGenus(out, 0, 4.0 / 3.0 * M_PI * R * R * R);
  for (const Vec3& p : out.Points)
  {
    EXPECT_NEAR(p.norm(), R, 0.05 * R);
  }
  double worst = 1.0;
  for (const Triangle& t : out.Triangles)
  {
    const Vec3 a = out.Points[static_cast<size_t>(t[0])], b = out.Points[static_cast<size_t>(t[1])],
               c = out.Points[static_cast<size_t>(t[2])];
    const double q = 2.0 * std::sqrt(3.0) * (b - a).cross(c - a).norm() /
      ((b - a).squaredNorm() + (c - b).squaredNorm() + (a - c).squaredNorm());
    worst = std::min(worst, q);
  }
  EXPECT_GT(worst, o.MinTriangleQuality) << "no sliver was created";
}

TEST(MeshDecimation, TorusKeepsItsHandle)
{
  const double R = 30.0, r = 8.0;
  const TriMesh torus = Torus(160, 40, R, r); // 12800 faces
  DecimationOptions o;
  o.TargetFaces = 400;
  DecimationReport rep;
  const TriMesh out = DecimateMesh(torus, o, &rep);
  EXPECT_LE(static_cast<Index>(out.Triangles.size()), 400) << rep.Summary();
  ExpectClosedOrientedGenus(out, 1, 2.0 * M_PI * M_PI * R * r * r);
  // Far below any sensible target the handle is still kept: collapses stop instead.
  o.TargetFaces = 4;
  const TriMesh tiny = DecimateMesh(torus, o, &rep);
  EXPECT_FALSE(rep.ReachedTarget);
  const MeshValidation v = ValidateMesh(tiny);
  EXPECT_EQ(v.Report.Genus, 1);
  EXPECT_EQ(v.Report.BoundaryEdges, 0);
}

TEST(MeshDecimation, NeverMakesTheWorstTriangleWorse)
{
  // Long thin triangles (a torus cut 600 x 10): the worst quality may only improve, up to the
  // bound; a mesh of good triangles stays above the bound.
  const TriMesh slivers = Torus(600, 10, 30.0, 8.0);
  const double before = WorstQuality(slivers);
  ASSERT_LT(before, 0.4);
  DecimationOptions o;
  o.TargetFaces = 1500;
  DecimationReport r;
  const TriMesh out = DecimateMesh(slivers, o, &r);
  EXPECT_TRUE(r.ReachedTarget) << r.Summary();
  EXPECT_GE(WorstQuality(out), std::min(o.MinTriangleQuality, before) - 1e-12);
  EXPECT_GT(WorstQuality(out), before) << "the slivers were collapsed away";
  // Against the input's own volume (a 10-sided cross-section holds 6 % less than the circle).
  ExpectClosedOrientedGenus(out, 1, ValidateMesh(slivers).Report.SignedVolume);
}

TEST(MeshDecimation, LargestComponentAndRefusals)
{
  TriMesh two = Torus(40, 12, 30.0, 8.0);
  const TriMesh small = Torus(20, 8, 5.0, 2.0, Vec3(100.0, 0.0, 0.0));
  const Index offset = static_cast<Index>(two.Points.size());
  two.Points.insert(two.Points.end(), small.Points.begin(), small.Points.end());
  for (Triangle t : small.Triangles)
  {
    two.Triangles.push_back({ t[0] + offset, t[1] + offset, t[2] + offset });
  }
  Index pieces = 0;
  const TriMesh big = LargestComponent(two, &pieces);
  EXPECT_EQ(pieces, 2);
  EXPECT_EQ(big.Triangles.size(), 40u * 12u * 2u);
  EXPECT_EQ(big.Points.size(), 40u * 12u);

  DecimationOptions o;
  o.TargetFaces = 2;
  EXPECT_THROW(DecimateMesh(big, o), Error);
  TriMesh bad = big;
  bad.Triangles[0][1] = 1 << 30;
  o.TargetFaces = 100;
  EXPECT_THROW(DecimateMesh(bad, o), Error);
  bad = big;
  bad.Points[3][0] = std::nan("");
  EXPECT_THROW(DecimateMesh(bad, o), Error);
}
