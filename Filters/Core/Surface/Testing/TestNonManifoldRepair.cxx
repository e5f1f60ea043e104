// SPDX-License-Identifier: BSD-3-Clause
// Non-manifold repair: fins are removed, walls touching along an edge or at a vertex are split
// apart, and the result validates as closed, manifold and outward oriented; a mesh broken
// beyond isolated defects is refused.
#include "SurfaceTestUtils.h"
#include "../../Common/Testing/tubemapTestSupport.h"
#include "tubemapMeshValidation.h"
#include "tubemapNonManifoldRepair.h"
#include "tubemapConstants.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <set>
#include <string>

using namespace tubemap;
using namespace tubemap::surface_test;

namespace
{
// Checks the repair's counters named in `expected` (testsupport::ExpectCounts), e.g.
// "NonManifoldEdges=1 FinsRemoved=1".
void ExpectCounts(const NonManifoldRepair& r, const std::string& expected)
{
  testsupport::ExpectCounts({ { "NonManifoldEdges", r.NonManifoldEdges },
    { "NonManifoldVertices", r.NonManifoldVertices },
    { "LoneNonManifoldVertices", r.LoneNonManifoldVertices }, { "FinsRemoved", r.FinsRemoved },
    { "FinTrianglesRemoved", r.FinTrianglesRemoved }, { "EdgesSplit", r.EdgesSplit },
    { "VerticesSplit", r.VerticesSplit }, { "VerticesAdded", r.VerticesAdded },
    { "PointsRemoved", r.PointsRemoved } }, expected);
}

// The repaired mesh is closed, edge- and vertex-manifold, consistently and outward oriented,
// with `components` components of total genus `genus`, and nothing for validation to clean.
void ExpectClosedManifold(const TriMesh& m, Index components, Index genus)
{
  const MeshReport r = ValidateMesh(m).Report;
  EXPECT_EQ(r.BoundaryEdges, 0) << FormatMeshReport(r);
  EXPECT_EQ(r.NonManifoldEdges, 0);
  EXPECT_EQ(r.NonManifoldVertices, 0);
  EXPECT_TRUE(r.Orientable);
  EXPECT_EQ(r.InconsistentEdges, 0) << "consistently oriented";
  EXPECT_EQ(r.FlippedTriangles, 0) << "outward oriented";
  EXPECT_GT(r.SignedVolume, 0.0);
  EXPECT_EQ(r.Components, components);
  EXPECT_EQ(r.Genus, genus);
  EXPECT_EQ(r.MergedPoints + r.UnreferencedPoints + r.ZeroAreaTriangles + r.DuplicateTriangles, 0);
  if (components == 1 && genus == 0)
  {
    EXPECT_EQ(DescribeMeshProblems(r), "");
  }
}

std::vector<Voxel> Block(int x0, int x1, int y0, int y1, int z0, int z1)
{
  std::vector<Voxel> v;
  for (int x = x0; x < x1; ++x)
  {
    for (int y = y0; y < y1; ++y)
    {
      for (int z = z0; z < z1; ++z)
      {
        v.push_back({ x, y, z });
      }
    }
  }
  return v;
}

std::set<std::array<Index, 3>> FaceSet(const TriMesh& m)
{
  std::set<std::array<Index, 3>> s;
  for (const Triangle& t : m.Triangles)
  {
    std::array<Index, 3> k = t;
    std::sort(k.begin(), k.end());
    s.insert(k);
  }
  return s;
}

// Smallest distance between a point of `a` and a point of `b`.
double Gap(const TriMesh& m, const std::vector<Index>& a, const std::vector<Index>& b)
{
  double best = 1e300;
  for (Index i : a)
  {
    for (Index j : b)
    {
      best = std::min(best, (m.Points[i] - m.Points[j]).norm());
    }
  }
  return best;
}

// Point ids of the faces whose centroid satisfies `inside`.
template <class F>
std::vector<Index> PointsOfFaces(const TriMesh& m, F inside)
{
  std::set<Index> ids;
  for (const Triangle& t : m.Triangles)
  {
    if (inside((m.Points[t[0]] + m.Points[t[1]] + m.Points[t[2]]) / 3.0))
    {
      ids.insert(t.begin(), t.end());
    }
  }
  return { ids.begin(), ids.end() };
}

// A torus whose tube shrinks to one point P = (R, 0, 0) at u = 0 (a sphere with two points
// glued together: P is a bow-tie vertex with two cone fans).
TriMesh PinchedTorus(double R, double r, int nu, int nv)
{
  TriMesh m;
  m.Points.emplace_back(R, 0.0, 0.0);
  auto id = [&](int i, int j) -> Index {
    return (i % nu) == 0 ? 0 : 1 + static_cast<Index>((i % nu) - 1) * nv + (j % nv);
  };
  for (int i = 1; i < nu; ++i)
  {
    const double u = 2.0 * Pi * i / nu, ri = r * std::sin(0.5 * u);
    for (int j = 0; j < nv; ++j)
    {
      const double v = 2.0 * Pi * j / nv;
      m.Points.emplace_back(
        (R + ri * std::cos(v)) * std::cos(u), (R + ri * std::cos(v)) * std::sin(u), ri * std::sin(v));
    }
  }
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      const Index a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if (i + 1 != nu) // at i = nu - 1, b = c = P
      {
        m.Triangles.push_back({ a, b, c });
      }
      if (i != 0) // at i = 0, a = d = P
      {
        m.Triangles.push_back({ a, c, d });
      }
    }
  }
  return m;
}
}

TEST(NonManifoldRepair, MeshWithoutDefectsIsReturnedUnchanged)
{
  const TriMesh box = MakeVoxelSurface(Block(0, 2, 0, 2, 0, 3), 2);
  const NonManifoldRepair r = RepairNonManifold(box);
  EXPECT_FALSE(r.Changed);
  EXPECT_EQ(r.NonManifoldEdges + r.NonManifoldVertices, 0);
  ASSERT_EQ(r.Mesh.Points.size(), box.Points.size());
  EXPECT_EQ(std::memcmp(r.Mesh.Points.data(), box.Points.data(), box.Points.size() * sizeof(Vec3)), 0);
  EXPECT_EQ(r.Mesh.Triangles, box.Triangles);
}

TEST(NonManifoldRepair, FinTriangleIsRemoved)
{
  const TriMesh box = MakeVoxelSurface(Block(0, 2, 0, 2, 0, 2), 2);
  const Triangle t = box.Triangles[5];
  // A fin on one of its edges, apex off the surface: one edge with three faces, like the
  // real colon decimated to 8k faces.
  TriMesh m = box;
  m.Points.push_back(0.5 * (box.Points[t[0]] + box.Points[t[1]]) + Vec3(0.3, -0.4, 0.5));
  m.Triangles.push_back({ t[0], t[1], static_cast<Index>(box.Points.size()) });
  const MeshReport before = ValidateMesh(m).Report;
  EXPECT_EQ(before.NonManifoldEdges, 1);
  ASSERT_TRUE(NeedsNonManifoldRepair(before));

  const NonManifoldRepair r = RepairNonManifold(m);
  EXPECT_TRUE(r.Changed);
  EXPECT_EQ(r.NonManifoldVertices, before.NonManifoldVertices);
  ExpectCounts(r, "NonManifoldEdges=1 LoneNonManifoldVertices=0 FinsRemoved=1 "
                  "FinTrianglesRemoved=1 PointsRemoved=1 EdgesSplit=0 VerticesSplit=0");
  ExpectClosedManifold(r.Mesh, 1, 0);
  // Exactly the box again (its points are first, so ids are kept).
  ASSERT_EQ(r.Mesh.Points.size(), box.Points.size());
  EXPECT_EQ(FaceSet(r.Mesh), FaceSet(box));
  EXPECT_EQ(FormatNonManifoldRepair(r).rfind("1 non-manifold edge, ", 0), 0u) << FormatNonManifoldRepair(r);
}

TEST(NonManifoldRepair, FlapOfTwoTrianglesAndFinToAnExistingVertexAreRemoved)
{
  const TriMesh box = MakeVoxelSurface(Block(0, 2, 0, 2, 0, 2), 2);
  TriMesh m = box;
  // A flap of two triangles on one edge.
  const Triangle t = box.Triangles[3];
  const Index p = static_cast<Index>(m.Points.size()), q = p + 1;
  m.Points.push_back(box.Points[t[0]] + Vec3(-0.5, -0.5, 0.7));
  m.Points.push_back(box.Points[t[1]] + Vec3(-0.5, -0.5, 0.7));
  m.Triangles.push_back({ t[0], t[1], p });
  m.Triangles.push_back({ t[1], q, p });
  // A fin from an edge far away to an existing vertex of the box (its apex is then a
  // non-manifold vertex too, as in the decimated colon).
  const Triangle u = box.Triangles[box.Triangles.size() - 2];
  Index apex = -1;
  for (Index v = 0; v < static_cast<Index>(box.Points.size()) && apex < 0; ++v)
  {
    if ((box.Points[v] - box.Points[u[0]]).norm() > 1.5 && (box.Points[v] - box.Points[t[0]]).norm() > 1.0)
    {
      apex = v;
    }
  }
  ASSERT_GE(apex, 0);
  m.Triangles.push_back({ u[0], u[1], apex });

  const NonManifoldRepair r = RepairNonManifold(m);
  EXPECT_EQ(r.NonManifoldEdges, 2);
  EXPECT_GE(r.NonManifoldVertices, 5); // the ends of both edges and the apex
  ExpectCounts(r, "LoneNonManifoldVertices=1 FinsRemoved=2 "
    "FinTrianglesRemoved=3 PointsRemoved=2 VerticesSplit=0");
  ExpectClosedManifold(r.Mesh, 1, 0);
  EXPECT_EQ(FaceSet(r.Mesh), FaceSet(box));
}

TEST(NonManifoldRepair, TwoTubesTouchingAlongAnEdgeAreSplitApart)
{
  // Tube A (2 x 2 x 20 voxels) and tube B (2 x 2 x 3) touch along the line x = y = 2,
  // z in [0, 3]: three edges with four faces each, four non-manifold vertices.
  std::vector<Voxel> voxels = Block(0, 2, 0, 2, 0, 20);
  const std::vector<Voxel> b = Block(2, 4, 2, 4, 0, 3);
  voxels.insert(voxels.end(), b.begin(), b.end());
  const TriMesh touching = MakeVoxelSurface(voxels, 1);
  // Also with tube B's faces reversed: the pairing must not depend on the input orientation.
  TriMesh reversed = touching;
  for (Triangle& t : reversed.Triangles)
  {
    const Vec3 c = (reversed.Points[t[0]] + reversed.Points[t[1]] + reversed.Points[t[2]]) / 3.0;
    if (c.x() >= 2.0 && c.y() >= 2.0)
    {
      std::swap(t[1], t[2]);
    }
  }
  for (const TriMesh* m : { &touching, static_cast<const TriMesh*>(&reversed) })
  {
    const MeshReport before = ValidateMesh(*m).Report;
    EXPECT_EQ(before.NonManifoldEdges, 3);
    EXPECT_EQ(before.NonManifoldVertices, 4);
    const NonManifoldRepair r = RepairNonManifold(*m);
    EXPECT_TRUE(r.Changed);
    ExpectCounts(r, "NonManifoldEdges=3 NonManifoldVertices=4 LoneNonManifoldVertices=0 "
      "FinTrianglesRemoved=0 EdgesSplit=3 VerticesSplit=4 VerticesAdded=4");
    EXPECT_EQ(r.Mesh.Points.size(), m->Points.size() + 4);
    EXPECT_EQ(r.Mesh.Triangles.size(), m->Triangles.size());
    // Two separate closed tubes, no longer touching.
    ExpectClosedManifold(r.Mesh, 2, 0);
    const auto inA = [](const Vec3& c) { return c.x() < 2.0 || c.y() < 2.0; };
    const double gap = Gap(r.Mesh, PointsOfFaces(r.Mesh, inA),
      PointsOfFaces(r.Mesh, [&](const Vec3& c) { return !inA(c); }));
    EXPECT_GT(gap, 0.1) << "the copies moved into their own tubes";
  }
}

TEST(NonManifoldRepair, TubeTouchingItselfAlongAnEdgeIsOpenedNotFused)
{
  // A loop of voxels in the plane whose last voxel (1, 1) touches the first (0, 0) along the
  // edge line x = y = 1 (two voxels high: two edges with four faces). Splitting the two walls
  // apart gives a genus-0 tube; pairing the faces the other way would fuse the lumens (genus 1).
  const int path[][2] = { { 0, 0 }, { 0, -1 }, { 0, -2 }, { 0, -3 }, { 1, -3 }, { 2, -3 },
    { 3, -3 }, { 3, -2 }, { 3, -1 }, { 3, 0 }, { 3, 1 }, { 2, 1 }, { 1, 1 } };
  std::vector<Voxel> voxels;
  for (const auto& p : path)
  {
    for (int z = 0; z < 2; ++z)
    {
      voxels.push_back({ p[0], p[1], z });
    }
  }
  const TriMesh m = MakeVoxelSurface(voxels, 1);
  const NonManifoldRepair r = RepairNonManifold(m);
  ExpectCounts(r, "NonManifoldEdges=2 NonManifoldVertices=3 "
    "EdgesSplit=2 VerticesSplit=3 VerticesAdded=3");
  ExpectClosedManifold(r.Mesh, 1, 0);
}

TEST(NonManifoldRepair, TwoClosedSurfacesSharingAVertexAreSeparated)
{
  std::vector<Voxel> voxels = { { 0, 0, 0 }, { 1, 1, 1 } };
  const TriMesh m = MakeVoxelSurface(voxels, 3);
  const MeshReport before = ValidateMesh(m).Report;
  EXPECT_EQ(before.NonManifoldEdges, 0);
  EXPECT_EQ(before.NonManifoldVertices, 1);
  const NonManifoldRepair r = RepairNonManifold(m);
  ExpectCounts(r, "NonManifoldEdges=0 NonManifoldVertices=1 "
    "LoneNonManifoldVertices=1 VerticesSplit=1 VerticesAdded=1");
  EXPECT_EQ(r.Mesh.Points.size(), m.Points.size() + 1);
  ExpectClosedManifold(r.Mesh, 2, 0);
  const auto low = [](const Vec3& c) { return c.sum() < 3.0; }; // the cube at the origin
  EXPECT_GT(Gap(r.Mesh, PointsOfFaces(r.Mesh, low),
              PointsOfFaces(r.Mesh, [&](const Vec3& c) { return !low(c); })),
    0.01);
}

TEST(NonManifoldRepair, BowTieVertexOfOneSurfaceIsSplit)
{
  const TriMesh m = PinchedTorus(10.0, 3.0, 36, 16);
  const MeshReport before = ValidateMesh(m).Report;
  EXPECT_EQ(before.NonManifoldEdges, 0);
  EXPECT_EQ(before.NonManifoldVertices, 1);
  EXPECT_EQ(before.BoundaryEdges, 0);
  const NonManifoldRepair r = RepairNonManifold(m);
  ExpectCounts(r, "NonManifoldVertices=1 LoneNonManifoldVertices=1 "
    "VerticesSplit=1 VerticesAdded=1");
  ExpectClosedManifold(r.Mesh, 1, 0); // the glued sphere, unglued
  // The two apexes moved apart, each into its own cone.
  const Vec3& p0 = r.Mesh.Points[0];
  const Vec3& p1 = r.Mesh.Points.back();
  EXPECT_GT((p0 - p1).norm(), 0.1);
  EXPECT_LT(std::abs(p0.z()) + std::abs(p1.z()), 1e-9);
}

TEST(NonManifoldRepair, EdgeWithThreeFacesThatIsNoFinIsRefused)
{
  // A closed box with an inner membrane across it: every rim edge of the membrane has three
  // faces and no sheet is open, so there is nothing to remove or pair.
  TriMesh m = MakeVoxelSurface(Block(0, 2, 0, 2, 0, 4), 1);
  auto vertex = [&](double x, double y) {
    for (Index v = 0; v < static_cast<Index>(m.Points.size()); ++v)
    {
      if ((m.Points[v] - Vec3(x, y, 2.0)).norm() < 1e-12)
      {
        return v;
      }
    }
    m.Points.emplace_back(x, y, 2.0); // the membrane's centre
    return static_cast<Index>(m.Points.size()) - 1;
  };
  for (int i = 0; i < 2; ++i)
  {
    for (int j = 0; j < 2; ++j)
    {
      const Index a = vertex(i, j), b = vertex(i + 1, j), c = vertex(i + 1, j + 1), d = vertex(i, j + 1);
      m.Triangles.push_back({ a, b, c });
      m.Triangles.push_back({ a, c, d });
    }
  }
  const MeshReport before = ValidateMesh(m).Report;
  EXPECT_EQ(before.NonManifoldEdges, 8);
  NonManifoldRepairOptions lenient;
  lenient.MaxDefectFraction = 1.0;
  try
  {
    RepairNonManifold(m, lenient);
    ADD_FAILURE() << "a membrane was accepted";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("has 3 faces and is not a dangling fin"), std::string::npos)
      << e.what();
  }
  // With the default limits it is refused already for its number of defects.
  try
  {
    RepairNonManifold(m);
    ADD_FAILURE() << "8 non-manifold edges on 130 were accepted";
  }
  catch (const Error& e)
  {
    EXPECT_EQ(std::string(e.what()).rfind("non-manifold edges: 8 of ", 0), 0u) << e.what();
  }
}

TEST(NonManifoldRepair, ManyNonManifoldEdgesAreRefused)
{
  Polyline3 axis;
  for (int i = 0; i <= 60; ++i)
  {
    axis.emplace_back(0.0, 0.0, 1.0 * i);
  }
  const TriMesh tube = MakeTube(axis, [](double) { return 5.0; }, 32, 6);
  const Index edges = ValidateMesh(tube).Report.Edges;
  TriMesh m = tube;
  // 40 fins on faces far apart: within the 1 % of the edges but above the absolute limit 32.
  ASSERT_GT(static_cast<Index>(tube.Triangles.size()), 40 * 50);
  for (int k = 0; k < 40; ++k)
  {
    const Triangle t = tube.Triangles[static_cast<std::size_t>(k) * 50];
    m.Points.push_back(0.5 * (tube.Points[t[0]] + tube.Points[t[1]]) + Vec3(0.0, 0.0, 0.3));
    m.Triangles.push_back({ t[0], t[1], static_cast<Index>(m.Points.size()) - 1 });
  }
  EXPECT_GE(NonManifoldDefectLimit(edges), 32);
  EXPECT_EQ(NonManifoldDefectLimit(edges), 32);
  try
  {
    RepairNonManifold(m);
    ADD_FAILURE() << "40 non-manifold edges were accepted";
  }
  catch (const Error& e)
  {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("non-manifold edges: 40 of ", 0), 0u) << what;
    EXPECT_NE(what.find("at most 32"), std::string::npos) << what;
  }
  // 30 of them are repaired (each fin removed), giving the tube back.
  m.Points.resize(tube.Points.size() + 30);
  m.Triangles.resize(tube.Triangles.size() + 30);
  const NonManifoldRepair r = RepairNonManifold(m);
  EXPECT_EQ(r.NonManifoldEdges, 30);
  EXPECT_EQ(r.FinTrianglesRemoved, 30);
  EXPECT_EQ(FaceSet(r.Mesh), FaceSet(tube));
  ExpectClosedManifold(r.Mesh, 1, 0);
}

TEST(NonManifoldRepair, OnlyNonManifoldProblemsAskForTheRepair)
{
  MeshReport r;
  r.InputPoints = r.InputTriangles = r.Triangles = 10;
  EXPECT_FALSE(NeedsNonManifoldRepair(r));
  r.NonManifoldEdges = 1;
  EXPECT_TRUE(NeedsNonManifoldRepair(r));
  r.NonFinitePoints = 1; // refused for its NaN first
  EXPECT_FALSE(NeedsNonManifoldRepair(r));
  EXPECT_EQ(NonManifoldDefectLimit(50), 1);
  EXPECT_EQ(NonManifoldDefectLimit(1000), 10);
  EXPECT_EQ(NonManifoldDefectLimit(100000), 32);
}

TEST(NonManifoldRepair, RandomFinsAndGluedVerticesAreUndone)
{
  // A bent tube with k fins on random edges and m pairs of far-apart vertices glued into one
  // (bow-ties whose second fan is stretched across the tube), all defects far apart: the repair
  // must give back a closed genus-0 tube with the counts of what was done.
  Polyline3 axis;
  for (int i = 0; i <= 40; ++i)
  {
    axis.emplace_back(20.0 * std::sin(0.05 * i), 0.0, 1.0 * i);
  }
  const TriMesh tube = MakeTube(axis, [](double s) { return 4.0 + 0.5 * std::sin(0.3 * s); }, 24, 4);
  std::mt19937_64 rng(15);
  for (int trial = 0; trial < 40; ++trial)
  {
    const int k = static_cast<int>(Uniform(rng) * 4), m = 1 + static_cast<int>(Uniform(rng) * 3);
    std::vector<Index> chosen; // every vertex involved, kept 6 mm apart
    auto farFromChosen = [&](Index v) {
      return std::all_of(chosen.begin(), chosen.end(),
        [&](Index c) { return (tube.Points[c] - tube.Points[v]).norm() > 6.0; });
    };
    auto randomVertex = [&]() {
      for (;;)
      {
        const Index v = static_cast<Index>(Uniform(rng) * tube.Points.size());
        if (farFromChosen(v))
        {
          return v;
        }
      }
    };
    TriMesh mesh = tube;
    for (int i = 0; i < k; ++i)
    {
      Triangle t;
      do
      {
        t = tube.Triangles[static_cast<std::size_t>(Uniform(rng) * tube.Triangles.size())];
      } while (!farFromChosen(t[0]) || !farFromChosen(t[1]));
      chosen.push_back(t[0]);
      chosen.push_back(t[1]);
      mesh.Points.push_back(0.5 * (tube.Points[t[0]] + tube.Points[t[1]]) + Vec3(0.0, 2.0, 0.0));
      mesh.Triangles.push_back({ t[0], t[1], static_cast<Index>(mesh.Points.size()) - 1 });
    }
    for (int i = 0; i < m; ++i)
    {
      const Index a = randomVertex();
      chosen.push_back(a);
      const Index b = randomVertex();
      chosen.push_back(b);
      for (Triangle& t : mesh.Triangles)
      {
        std::replace(t.begin(), t.end(), b, a);
      }
    }
    const MeshValidation v = ValidateMesh(mesh);
    ASSERT_TRUE(NeedsNonManifoldRepair(v.Report)) << trial;
    const NonManifoldRepair r = RepairNonManifold(v.Mesh);
    EXPECT_EQ(r.NonManifoldEdges, k) << trial;
    EXPECT_EQ(r.LoneNonManifoldVertices, m) << trial;
    EXPECT_EQ(r.NonManifoldVertices, 2 * k + m) << trial;
    EXPECT_EQ(r.FinTrianglesRemoved, k) << trial;
    EXPECT_EQ(r.PointsRemoved, k) << trial;
    EXPECT_EQ(r.VerticesSplit, m) << trial;
    EXPECT_EQ(r.VerticesAdded, m) << trial;
    ExpectClosedManifold(r.Mesh, 1, 0);
  }
}

TEST(NonManifoldRepair, CubeTouchingARingAlongALoopOfEdges)
{
  // A ring of 8 voxels around an empty centre, and a cube one layer up over the hole: the
  // cube's bottom rim (4 edges) touches the ring's inner top rim, each edge with four faces.
  // Cutting along that loop leaves two sheets of the cube (its bottom face, the rest) whose
  // borders are the loop itself, so their orientation cannot come from a volume: the input's
  // is kept, and the pairing separates the cube from the ring.
  std::vector<Voxel> voxels;
  for (int x = 0; x < 3; ++x)
  {
    for (int y = 0; y < 3; ++y)
    {
      if (x != 1 || y != 1)
      {
        voxels.push_back({ x, y, 0 });
      }
    }
  }
  voxels.push_back({ 1, 1, 1 });
  const TriMesh m = MakeVoxelSurface(voxels, 2);
  NonManifoldRepairOptions lenient; // 8 of 448 edges is more than 1 %
  lenient.MaxDefectFraction = 1.0;
  const NonManifoldRepair r = RepairNonManifold(m, lenient);
  EXPECT_EQ(r.NonManifoldEdges, 8); // 4 unit edges, 2 segments each
  EXPECT_EQ(r.EdgesSplit, 8);
  EXPECT_EQ(r.VerticesSplit, 8);
  ExpectClosedManifold(r.Mesh, 2, 1); // the ring (genus 1) and the cube
}

TEST(NonManifoldRepair, ManyBowTiesAreRefused)
{
  // Three cubes in a diagonal row: two vertex contacts on a mesh with 216 edges (limit 2) are
  // repaired; a fourth cube makes it three, which is refused.
  std::vector<Voxel> voxels = { { 0, 0, 0 }, { 1, 1, 1 }, { 2, 2, 2 } };
  const NonManifoldRepair r = RepairNonManifold(MakeVoxelSurface(voxels, 2));
  EXPECT_EQ(r.LoneNonManifoldVertices, 2);
  EXPECT_EQ(r.VerticesSplit, 2);
  ExpectClosedManifold(r.Mesh, 3, 0);
  voxels.push_back({ 3, 3, 3 });
  try
  {
    RepairNonManifold(MakeVoxelSurface(voxels, 2));
    ADD_FAILURE() << "3 bow-ties on 288 edges were accepted";
  }
  catch (const Error& e)
  {
    EXPECT_EQ(std::string(e.what()).rfind("non-manifold vertices: 3 away from non-manifold edges (at most 2", 0), 0u)
      << e.what();
  }
}
