// SPDX-License-Identifier: BSD-3-Clause
// Long-edge refinement: needles of a decimated tube are bisected until no edge is longer than the
// bound; the surface (its point set, area, closedness, genus, orientation) is unchanged, and a
// mesh without long edges comes back bit for bit.
#include "SurfaceTestUtils.h"
#include "tubemapLongEdgeRefinement.h"
#include "tubemapMeshValidation.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tubemap;
using namespace tubemap::surface_test;

namespace
{
double Area(const TriMesh& m)
{
  double a = 0.0;
  for (const Triangle& t : m.Triangles)
  {
    a += 0.5 * (m.Points[t[1]] - m.Points[t[0]]).cross(m.Points[t[2]] - m.Points[t[0]]).norm();
  }
  return a;
}

Vec3 VectorArea(const TriMesh& m, const Triangle& t)
{
  return (m.Points[t[1]] - m.Points[t[0]]).cross(m.Points[t[2]] - m.Points[t[0]]);
}

double Longest(const TriMesh& m)
{
  double l = 0.0;
  for (const Triangle& t : m.Triangles)
  {
    for (int i = 0; i < 3; ++i)
    {
      l = std::max(l, (m.Points[t[i]] - m.Points[t[(i + 1) % 3]]).norm());
    }
  }
  return l;
}

// A closed tube whose rings are 0.5 apart except a stretch where consecutive rings are joined by
// triangles 12 long (what vtkDecimatePro leaves on a cylinder): rings at z = 0, 0.5, ... 10, then
// 22, 22.5, ... 30; capped by the helper.
TriMesh NeedleTube()
{
  Polyline3 axis;
  for (double z = 0.0; z <= 10.0 + 1e-9; z += 0.5)
  {
    axis.emplace_back(0.0, 0.0, z);
  }
  for (double z = 22.0; z <= 30.0 + 1e-9; z += 0.5)
  {
    axis.emplace_back(0.0, 0.0, z);
  }
  return MakeTube(axis, [](double) { return 3.0; }, 24);
}
}

TEST(SurfaceLongEdgeRefinement, NeedlesAreSplitAndTheSurfaceIsKept)
{
  const TriMesh in = NeedleTube();
  const MeshValidation v0 = ValidateMesh(in);
  ASSERT_EQ(v0.Report.BoundaryLoops, 0);
  ASSERT_GT(Longest(in), 11.0);
  const LongEdgeRefinement r = RefineLongEdges(in);
  EXPECT_TRUE(r.Changed);
  EXPECT_GT(r.EdgesSplit, 0);
  EXPECT_GT(r.LongEdgesBefore, 0);
  EXPECT_LE(r.LongestAfter, r.Threshold);
  EXPECT_LE(Longest(r.Mesh), r.Threshold);
  EXPECT_NEAR(r.LongestBefore, Longest(in), 1e-12);
  // Input vertices first and unchanged; two triangles and one vertex per split.
  for (std::size_t i = 0; i < in.Points.size(); ++i)
  {
    EXPECT_EQ(r.Mesh.Points[i], in.Points[i]);
  }
  EXPECT_EQ(r.Mesh.Points.size(), in.Points.size() + static_cast<std::size_t>(r.EdgesSplit));
  EXPECT_EQ(r.Mesh.Triangles.size(), in.Triangles.size() + 2 * static_cast<std::size_t>(r.EdgesSplit));
  // Same surface: same area (midpoints lie on the triangles), still closed, genus 0, consistently
  // and outwardly oriented; every new vertex lies on the old surface (here: the tube or a cap).
  EXPECT_NEAR(Area(r.Mesh), Area(in), 1e-9 * Area(in));
  const MeshValidation v = ValidateMesh(r.Mesh);
  EXPECT_EQ(v.Report.BoundaryLoops, 0);
  EXPECT_EQ(v.Report.NonManifoldEdges, 0);
  EXPECT_EQ(v.Report.Genus, 0);
  EXPECT_EQ(v.Report.InconsistentEdges, 0);
  EXPECT_EQ(v.Report.FlippedTriangles, 0);
  EXPECT_EQ(v.Report.ZeroAreaTriangles, 0);
  Vec3 s0 = Vec3::Zero(), s1 = Vec3::Zero();
  for (const Triangle& t : in.Triangles)
  {
    s0 += VectorArea(in, t);
  }
  for (const Triangle& t : r.Mesh.Triangles)
  {
    s1 += VectorArea(r.Mesh, t);
  }
  EXPECT_LT((s1 - s0).norm(), 1e-9 * Area(in)); // a closed surface's vector area is 0 either way
}

TEST(SurfaceLongEdgeRefinement, UniformMeshIsReturnedBitForBit)
{
  Polyline3 axis;
  for (int i = 0; i <= 40; ++i)
  {
    axis.emplace_back(0.0, 0.0, 0.5 * i);
  }
  const TriMesh in = MakeTube(axis, [](double) { return 3.0; }, 24);
  const LongEdgeRefinement r = RefineLongEdges(in);
  EXPECT_FALSE(r.Changed);
  EXPECT_EQ(r.EdgesSplit, 0);
  ASSERT_EQ(r.Mesh.Points.size(), in.Points.size());
  ASSERT_EQ(r.Mesh.Triangles, in.Triangles);
  for (std::size_t i = 0; i < in.Points.size(); ++i)
  {
    EXPECT_EQ(r.Mesh.Points[i], in.Points[i]);
  }
}

TEST(SurfaceLongEdgeRefinement, BadInputIsRefused)
{
  TriMesh m = NeedleTube();
  LongEdgeRefinementOptions o;
  o.MaxEdgeFactor = 1.0;
  EXPECT_THROW(RefineLongEdges(m, o), Error);
  m.Points[3].x() = std::nan("");
  EXPECT_THROW(RefineLongEdges(m), Error);
  TriMesh k = NeedleTube();
  k.Triangles[0][1] = static_cast<Index>(k.Points.size());
  EXPECT_THROW(RefineLongEdges(k), Error);
}
