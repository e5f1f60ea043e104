// SPDX-License-Identifier: BSD-3-Clause
// Mesh validation: every problem is counted, cleaned where it can be, and named in the error.
#include "SurfaceTestUtils.h"
#include "../../Common/Testing/tubemapTestSupport.h"
#include "tubemapMeshValidation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace tubemap;
using namespace tubemap::surface_test;

namespace
{
TriMesh StraightTube()
{
  Polyline3 axis;
  for (int i = 0; i <= 40; ++i)
  {
    axis.emplace_back(0.0, 0.0, 2.0 * i);
  }
  return MakeTube(axis, [](double) { return 10.0; }, 24, 4);
}

bool SameMesh(const TriMesh& a, const TriMesh& b)
{
  if (a.Points.size() != b.Points.size() || a.Triangles != b.Triangles)
  {
    return false;
  }
  for (std::size_t i = 0; i < a.Points.size(); ++i)
  {
    if (a.Points[i] != b.Points[i])
    {
      return false;
    }
  }
  return true;
}
}

TEST(SurfaceValidation, CleanClosedTubeIsUntouched)
{
  const TriMesh tube = StraightTube();
  const MeshValidation v = ValidateMesh(tube);
  const MeshReport& r = v.Report;
  EXPECT_TRUE(SameMesh(v.Mesh, tube));
  EXPECT_EQ(r.MergedPoints + r.ZeroAreaTriangles + r.RepeatedIndexTriangles + r.FlippedTriangles +
      r.UnreferencedPoints + r.DuplicateTriangles,
    0);
  testsupport::ExpectCounts(ReportCounts(r),
    "BoundaryLoops=0 NonManifoldEdges=0 NonManifoldVertices=0 "
    "Components=1 EulerCharacteristic=2 Genus=0");
  EXPECT_EQ(r.Edges * 2, r.Triangles * 3);
  EXPECT_GT(r.SignedVolume, 0.0);
  // The volume of a 24-gon prism of length 80 plus two caps: within 5 % of the true cylinder
  // + sphere (pi r^2 L + 4/3 pi r^3) for this resolution.
  const double exact = M_PI * 100.0 * 80.0 + 4.0 / 3.0 * M_PI * 1000.0;
  EXPECT_NEAR(r.SignedVolume, exact, 0.05 * exact);
  EXPECT_EQ(DescribeMeshProblems(r), "");
  for (std::size_t i = 0; i < v.PointMap.size(); ++i)
  {
    ASSERT_EQ(v.PointMap[i], static_cast<Index>(i));
  }
}

TEST(SurfaceValidation, OpenMeshCountsLoops)
{
  TriMesh tube = StraightTube();
  // Remove three faces far apart: three holes.
  const std::size_t nf = tube.Triangles.size();
  for (std::size_t k : { nf - 1, nf / 2, std::size_t(5) })
  {
    tube.Triangles.erase(tube.Triangles.begin() + static_cast<std::ptrdiff_t>(k));
  }
  const MeshReport r = ValidateMesh(tube).Report;
  testsupport::ExpectCounts(ReportCounts(r),
    "BoundaryLoops=3 BoundaryEdges=9 "
    "EulerCharacteristic=-1");
  EXPECT_EQ(r.Genus, 0); // a sphere with three holes
  EXPECT_EQ(DescribeMeshProblems(r), "open boundary with 3 loops (9 boundary edges)");
  try
  {
    RequireUsableMesh(r);
    FAIL() << "no error";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("open boundary with 3 loops"), std::string::npos);
  }
}

TEST(SurfaceValidation, TwoComponents)
{
  TriMesh m = MakeTetrahedron();
  AppendMesh(m, MakeTetrahedron(Vec3(5, 0, 0)));
  const MeshReport r = ValidateMesh(m).Report;
  testsupport::ExpectCounts(ReportCounts(r), "Components=2 EulerCharacteristic=4 Genus=0");
  EXPECT_EQ(DescribeMeshProblems(r), "2 components");
}

TEST(SurfaceValidation, NonManifoldEdge)
{
  TriMesh m = MakeTetrahedron();
  // A fin on edge (0, 1): a third face on that edge.
  m.Points.emplace_back(0.5, -1.0, -1.0);
  m.Triangles.push_back({ 0, 1, 4 });
  const MeshReport r = ValidateMesh(m).Report;
  EXPECT_EQ(r.NonManifoldEdges, 1);
  EXPECT_EQ(r.Genus, -1);
  EXPECT_EQ(DescribeMeshProblems(r), "non-manifold edges: 1");
}

TEST(SurfaceValidation, NonManifoldVertex)
{
  // Two tetrahedra sharing only vertex 0.
  TriMesh m = MakeTetrahedron();
  TriMesh b = MakeTetrahedron(Vec3::Zero(), -1.0);
  AppendMesh(m, b);
  const MeshValidation v = ValidateMesh(m); // merges the two copies of the origin
  const MeshReport& r = v.Report;
  testsupport::ExpectCounts(ReportCounts(r),
    "MergedPoints=1 NonManifoldEdges=0 "
    "NonManifoldVertices=1 Components=1");
  EXPECT_EQ(DescribeMeshProblems(r), "non-manifold vertices: 1");
}

TEST(SurfaceValidation, NaNCoordinates)
{
  TriMesh m = StraightTube();
  m.Points[7].y() = std::numeric_limits<double>::quiet_NaN();
  m.Points[9].x() = std::numeric_limits<double>::infinity();
  const MeshReport r = ValidateMesh(m).Report;
  EXPECT_EQ(r.NonFinitePoints, 2);
  EXPECT_GT(r.NonFiniteTriangles, 0);
  EXPECT_EQ(DescribeMeshProblems(r), "mesh has NaN coordinates (2 points)");
}

TEST(SurfaceValidation, EmptyMesh)
{
  const MeshReport r = ValidateMesh(TriMesh{}).Report;
  EXPECT_EQ(DescribeMeshProblems(r), "mesh is empty (0 points, 0 triangles)");
  TriMesh pointsOnly;
  pointsOnly.Points.emplace_back(1, 2, 3);
  EXPECT_EQ(DescribeMeshProblems(ValidateMesh(pointsOnly).Report),
    "mesh is empty (1 point, 0 triangles)");
}

TEST(SurfaceValidation, InvalidIndex)
{
  TriMesh m = MakeTetrahedron();
  m.Triangles.push_back({ 0, 1, 99 });
  m.Triangles.push_back({ -1, 1, 2 });
  const MeshReport r = ValidateMesh(m).Report;
  EXPECT_EQ(r.InvalidIndexTriangles, 2);
  EXPECT_EQ(DescribeMeshProblems(r), "mesh has 2 triangles with an invalid point index");
}

TEST(SurfaceValidation, DuplicatePointsAreMerged)
{
  // Triangle soup: every triangle has its own three points, slightly jittered far below the
  // tolerance (1e-7 x diagonal).
  const TriMesh tube = StraightTube();
  TriMesh soup;
  for (const Triangle& t : tube.Triangles)
  {
    const Index base = static_cast<Index>(soup.Points.size());
    for (int k = 0; k < 3; ++k)
    {
      soup.Points.push_back(tube.Points[t[k]] + Vec3(1e-9 * k, -1e-9 * k, 0.0));
    }
    soup.Triangles.push_back({ base, base + 1, base + 2 });
  }
  const MeshValidation v = ValidateMesh(soup);
  EXPECT_EQ(v.Report.MergedPoints,
    static_cast<Index>(soup.Points.size()) - static_cast<Index>(tube.Points.size()));
  EXPECT_EQ(v.Report.Points, static_cast<Index>(tube.Points.size()));
  EXPECT_EQ(v.Report.Genus, 0);
  EXPECT_EQ(v.Report.BoundaryLoops, 0);
  EXPECT_EQ(DescribeMeshProblems(v.Report), "");
  // Without merging the soup is all boundary.
  MeshValidationOptions noMerge;
  noMerge.MergeDuplicatePoints = false;
  const MeshReport r = ValidateMesh(soup, noMerge).Report;
  EXPECT_EQ(r.BoundaryLoops, static_cast<Index>(tube.Triangles.size()));
  EXPECT_EQ(r.Components, static_cast<Index>(tube.Triangles.size()));
}

TEST(SurfaceValidation, DegenerateTrianglesAreDropped)
{
  TriMesh m = StraightTube();
  const Index a = m.Triangles[0][0], b = m.Triangles[0][1];
  m.Points.push_back(0.5 * (m.Points[a] + m.Points[b])); // on the edge: zero area
  const Index mid = static_cast<Index>(m.Points.size()) - 1;
  m.Triangles.push_back({ a, mid, b });
  m.Triangles.push_back({ a, a, b });               // repeated index
  m.Triangles.push_back(m.Triangles[3]);            // exact duplicate
  const MeshValidation v = ValidateMesh(m);
  EXPECT_EQ(v.Report.ZeroAreaTriangles, 1);
  EXPECT_EQ(v.Report.RepeatedIndexTriangles, 1);
  EXPECT_EQ(v.Report.DuplicateTriangles, 1);
  EXPECT_EQ(v.Report.UnreferencedPoints, 1);
  EXPECT_EQ(v.PointMap[mid], -1);
  EXPECT_EQ(DescribeMeshProblems(v.Report), "");
  EXPECT_TRUE(SameMesh(v.Mesh, StraightTube()));
}

TEST(SurfaceValidation, InconsistentOrientationIsFixed)
{
  TriMesh m = StraightTube();
  Index flipped = 0;
  for (std::size_t f = 0; f < m.Triangles.size(); f += 3)
  {
    std::swap(m.Triangles[f][1], m.Triangles[f][2]);
    ++flipped;
  }
  const MeshValidation v = ValidateMesh(m);
  EXPECT_GT(v.Report.InconsistentEdges, 0);
  EXPECT_TRUE(v.Report.Orientable);
  EXPECT_EQ(v.Report.FlippedTriangles, flipped);
  EXPECT_GT(v.Report.SignedVolume, 0.0);
  EXPECT_TRUE(SameMesh(v.Mesh, StraightTube()));
  // Entirely inside out: everything flips back.
  TriMesh inverted = StraightTube();
  for (Triangle& t : inverted.Triangles)
  {
    std::swap(t[1], t[2]);
  }
  const MeshValidation w = ValidateMesh(inverted);
  EXPECT_EQ(w.Report.InconsistentEdges, 0);
  EXPECT_EQ(w.Report.FlippedTriangles, static_cast<Index>(inverted.Triangles.size()));
  EXPECT_GT(w.Report.SignedVolume, 0.0);
  // Reorient off: counted, not changed.
  MeshValidationOptions keep;
  keep.Reorient = false;
  const MeshValidation k = ValidateMesh(m, keep);
  EXPECT_EQ(k.Report.FlippedTriangles, 0);
  EXPECT_EQ(k.Mesh.Triangles, m.Triangles);
}

TEST(SurfaceValidation, MoebiusStripIsNotOrientable)
{
  TriMesh m;
  const int n = 24;
  for (int i = 0; i < n; ++i)
  {
    const double u = 2.0 * M_PI * i / n;
    for (int s = -1; s <= 1; s += 2)
    {
      const double w = 0.3 * s;
      m.Points.emplace_back((1 + w * std::cos(u / 2)) * std::cos(u),
        (1 + w * std::cos(u / 2)) * std::sin(u), w * std::sin(u / 2));
    }
  }
  for (int i = 0; i < n; ++i)
  {
    const Index a = 2 * i, b = 2 * i + 1;
    const bool last = i == n - 1;
    const Index c = last ? 1 : 2 * i + 2, d = last ? 0 : 2 * i + 3; // the half twist
    m.Triangles.push_back({ a, c, b });
    m.Triangles.push_back({ b, c, d });
  }
  const MeshReport r = ValidateMesh(m).Report;
  EXPECT_FALSE(r.Orientable);
  EXPECT_EQ(r.BoundaryLoops, 1);
  EXPECT_EQ(r.Genus, -1);
  EXPECT_EQ(DescribeMeshProblems(r), "open boundary with 1 loop (48 boundary edges)");
}

TEST(SurfaceValidation, GenusOfToriAndHandlePlates)
{
  const MeshReport t = ValidateMesh(MakeTorus(3.0, 1.0, 40, 20)).Report;
  EXPECT_EQ(t.EulerCharacteristic, 0);
  EXPECT_EQ(t.Genus, 1);
  EXPECT_EQ(t.BoundaryLoops, 0);
  EXPECT_EQ(DescribeMeshProblems(t), "genus 1 (repair it first)");
  EXPECT_EQ(DescribeMeshProblems(t, false), "");
  for (int g = 1; g <= 3; ++g)
  {
    const MeshValidation v = ValidateMesh(MakeHandlePlate(g));
    EXPECT_EQ(v.Report.Genus, g);
    EXPECT_EQ(v.Report.EulerCharacteristic, 2 - 2 * g);
    EXPECT_EQ(v.Report.NonManifoldEdges + v.Report.NonManifoldVertices, 0);
    EXPECT_EQ(v.Report.FlippedTriangles, 0) << "generator is outward oriented";
    EXPECT_EQ(DescribeMeshProblems(v.Report), "genus " + std::to_string(g) + " (repair it first)");
  }
}

TEST(SurfaceValidation, MetresAndMillimetresGiveTheSameCounts)
{
  TriMesh m = StraightTube();
  m.Triangles.push_back({ 0, 0, 1 });
  const MeshReport mm = ValidateMesh(m).Report;
  const MeshReport metre = ValidateMesh(Scaled(m, 1e-3)).Report;
  EXPECT_EQ(mm.MergedPoints, metre.MergedPoints);
  EXPECT_EQ(mm.RepeatedIndexTriangles, metre.RepeatedIndexTriangles);
  EXPECT_EQ(mm.Genus, metre.Genus);
  EXPECT_NEAR(metre.SignedVolume, mm.SignedVolume * 1e-9, 1e-12 * mm.SignedVolume);
  EXPECT_NEAR(metre.MergeDistance, mm.MergeDistance * 1e-3, 1e-15);
}
