// SPDX-License-Identifier: BSD-3-Clause
// Topology repair: handles are removed along their shortest non-separating cycle; genus-0
// input is returned unchanged.
#include "SurfaceTestUtils.h"
#include "tubemapMeshValidation.h"
#include "tubemapTopologyRepair.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

using namespace tubemap;
using namespace tubemap::surface_test;

namespace
{
void ExpectCleanGenusZero(const TriMesh& m)
{
  const MeshValidation v = ValidateMesh(m);
  const MeshReport& r = v.Report;
  EXPECT_EQ(r.Genus, 0) << FormatMeshReport(r);
  EXPECT_EQ(r.BoundaryLoops, 0);
  EXPECT_EQ(r.NonManifoldEdges, 0);
  EXPECT_EQ(r.NonManifoldVertices, 0);
  EXPECT_EQ(r.InconsistentEdges, 0);
  EXPECT_EQ(r.FlippedTriangles, 0) << "repair keeps the outward orientation";
  EXPECT_EQ(r.Components, 1);
  EXPECT_EQ(r.MergedPoints + r.ZeroAreaTriangles + r.RepeatedIndexTriangles, 0);
  EXPECT_EQ(DescribeMeshProblems(r), "");
}
}

TEST(SurfaceRepair, GenusZeroInputIsBitwiseUntouched)
{
  Polyline3 axis;
  for (int i = 0; i <= 30; ++i)
  {
    axis.emplace_back(std::sin(0.1 * i), 0.0, 2.0 * i);
  }
  const TriMesh tube = MakeTube(axis, [](double s) { return 5.0 + std::sin(0.2 * s); });
  const TopologyRepair r = RepairTopology(tube);
  EXPECT_FALSE(r.Changed);
  EXPECT_EQ(r.GenusBefore, 0);
  EXPECT_EQ(r.GenusAfter, 0);
  EXPECT_TRUE(r.Handles.empty());
  ASSERT_EQ(r.Mesh.Points.size(), tube.Points.size());
  EXPECT_EQ(std::memcmp(r.Mesh.Points.data(), tube.Points.data(), tube.Points.size() * sizeof(Vec3)),
    0);
  EXPECT_EQ(r.Mesh.Triangles, tube.Triangles);
}

TEST(SurfaceRepair, TorusIsCutAlongItsMeridian)
{
  const double R = 3.0, r = 1.0;
  const int nu = 48, nv = 24;
  const TriMesh torus = MakeTorus(R, r, nu, nv);
  // The shortest non-separating cycle is a meridian: a regular nv-gon of radius r.
  const double meridian = 2.0 * nv * r * std::sin(M_PI / nv);
  double length = 0.0;
  Index roots = 0;
  const std::vector<Index> cycle = ShortestNonSeparatingCycle(torus, &length, &roots);
  EXPECT_NEAR(length, meridian, 1e-9);
  EXPECT_EQ(cycle.size(), static_cast<std::size_t>(nv));
  EXPECT_GT(roots, 0);

  const TopologyRepair rep = RepairTopology(torus);
  EXPECT_TRUE(rep.Changed);
  EXPECT_EQ(rep.GenusBefore, 1);
  EXPECT_EQ(rep.GenusAfter, 0);
  ASSERT_EQ(rep.Handles.size(), 1u);
  const HandleRepair& h = rep.Handles[0];
  EXPECT_NEAR(h.LoopLength, meridian, 1e-9);
  EXPECT_EQ(h.LoopVertices, nv);
  EXPECT_EQ(h.FacesRemoved, 0);
  EXPECT_GT(h.FacesAdded, 2 * (nv - 2) - 1);
  EXPECT_EQ(h.VerticesMoved, 2 * nv);
  // The faces touching a meridian: two strips of 2 nv triangles each, a small part of the torus.
  const double torusArea = 4.0 * M_PI * M_PI * R * r;
  EXPECT_GT(h.AreaModified, 0.0);
  EXPECT_LT(h.AreaModified, 0.1 * torusArea);
  // Each cap is about a disk of the minor radius.
  EXPECT_NEAR(h.CapArea, 2.0 * M_PI * r * r, 0.25 * 2.0 * M_PI * r * r);
  EXPECT_NEAR(h.AreaAffected, h.AreaModified + h.CapArea, 1e-12);
  // Old vertices keep their ids; nothing far from the cut moved.
  ASSERT_GE(rep.Mesh.Points.size(), torus.Points.size());
  std::vector<char> onLoop(torus.Points.size(), 0);
  for (Index v : h.Loop)
  {
    onLoop[v] = 1;
  }
  for (std::size_t v = 0; v < torus.Points.size(); ++v)
  {
    if (!onLoop[v])
    {
      ASSERT_EQ(rep.Mesh.Points[v], torus.Points[v]);
    }
  }
  ExpectCleanGenusZero(rep.Mesh);
  const MeshReport after = ValidateMesh(rep.Mesh).Report;
  EXPECT_EQ(after.EulerCharacteristic, 2);
  EXPECT_GT(after.SignedVolume, 0.0);
}

TEST(SurfaceRepair, HandlePlatesOfGenusTwoAndThree)
{
  for (int g = 2; g <= 3; ++g)
  {
    const TriMesh plate = MakeHandlePlate(g, 3);
    const TopologyRepair rep = RepairTopology(plate);
    EXPECT_EQ(rep.GenusBefore, g);
    EXPECT_EQ(rep.GenusAfter, 0);
    ASSERT_EQ(rep.Handles.size(), static_cast<std::size_t>(g));
    EXPECT_NEAR(rep.Handles[0].LoopLength, 4.0, 1e-9);
    for (const HandleRepair& h : rep.Handles)
    {
      // A one-voxel bar or hole: the shortest loop around it has length 4 (later loops may be
      // a little shorter: the first cut pulled its rim vertices into the neighbouring walls).
      EXPECT_LE(h.LoopLength, 4.0 + 1e-9);
      EXPECT_GT(h.LoopLength, 3.0);
      EXPECT_GT(h.FacesAdded, 0);
      EXPECT_GT(h.AreaAffected, 0.0);
    }
    ExpectCleanGenusZero(rep.Mesh);
  }
}

TEST(SurfaceRepair, MetresGiveTheSameRepairUpToScale)
{
  const TriMesh torus = MakeTorus(30.0, 10.0, 48, 24);
  const TopologyRepair mm = RepairTopology(torus);
  const TopologyRepair m = RepairTopology(Scaled(torus, 1.0 / 1024.0));
  ASSERT_EQ(mm.Handles.size(), 1u);
  ASSERT_EQ(m.Handles.size(), 1u);
  EXPECT_EQ(mm.Handles[0].Loop, m.Handles[0].Loop);
  EXPECT_NEAR(m.Handles[0].LoopLength * 1024.0, mm.Handles[0].LoopLength, 1e-9);
  EXPECT_NEAR(m.Handles[0].AreaAffected * 1024.0 * 1024.0, mm.Handles[0].AreaAffected, 1e-6);
  ASSERT_EQ(m.Mesh.Points.size(), mm.Mesh.Points.size());
  for (std::size_t v = 0; v < m.Mesh.Points.size(); ++v)
  {
    ASSERT_LT((m.Mesh.Points[v] * 1024.0 - mm.Mesh.Points[v]).norm(), 1e-9);
  }
  EXPECT_EQ(m.Mesh.Triangles, mm.Mesh.Triangles);
  const TopologyRepair metres = RepairTopology(Scaled(torus, 1e-3));
  EXPECT_NEAR(metres.Handles[0].LoopLength * 1e3, mm.Handles[0].LoopLength, 1e-9);
}

TEST(SurfaceRepair, RefusesBadInput)
{
  TriMesh open = MakeTorus(3.0, 1.0, 20, 10);
  open.Triangles.pop_back();
  EXPECT_THROW(RepairTopology(open), Error);
  TriMesh two = MakeTetrahedron();
  AppendMesh(two, MakeTetrahedron(Vec3(3, 0, 0)));
  try
  {
    RepairTopology(two);
    FAIL();
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("2 components"), std::string::npos) << e.what();
  }
  EXPECT_THROW(RepairTopology(TriMesh{}), Error);
  TopologyRepairOptions few;
  few.MaxHandles = 1;
  EXPECT_THROW(RepairTopology(MakeHandlePlate(2), few), Error);
  EXPECT_THROW(ShortestNonSeparatingCycle(MakeTetrahedron()), Error);
}

TEST(SurfaceRepair, ProgressCanAbort)
{
  const TriMesh torus = MakeTorus(3.0, 1.0, 40, 20);
  EXPECT_THROW(RepairTopology(torus, {}, [](double f) { return f < 0.5; }), Aborted);
}

TEST(SurfaceRepair, RotatedRescaledAndPerturbedTorusGetsTheSameCycle)
{
  // Issue 9: the torus's 48 meridians are all equally short; round-off used to pick one (a
  // rotated or rescaled colon had its handle capped elsewhere and its map moved by 0.025 of the
  // extent). With quantised edge lengths the search picks the same cycle, vertex for vertex.
  const TriMesh torus = MakeTorus(3.0, 1.0, 48, 24);
  const std::vector<Index> base = ShortestNonSeparatingCycle(torus);
  ASSERT_EQ(base.size(), 24u);
  const Eigen::Matrix3d rot =
    Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 7; ++k)
  {
    TriMesh m = torus;
    for (Vec3& p : m.Points)
    {
      if (k == 0)
      {
        p = rot * p;
      }
      else if (k == 1)
      {
        p *= 1000.0;
      }
      else if (k == 2)
      {
        p *= 0.001;
      }
      else if (k == 3)
      {
        p += Vec3(1e3, -2e3, 5e2);
      }
      else
      {
        p = p.cwiseProduct(Vec3(1.0 + 1e-13 * u(rng), 1.0 + 1e-13 * u(rng), 1.0 + 1e-13 * u(rng)));
      }
    }
    EXPECT_EQ(ShortestNonSeparatingCycle(m), base) << "copy " << k;
  }
}
