// SPDX-License-Identifier: BSD-3-Clause
// FindMapDefects: a clean map has none; a flipped, a collapsed or an unmapped triangle, and the
// counts the stages verified, are each listed with their kind, count and skeleton range.
#include "tubemapError.h"
#include "tubemapMapDefects.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace tubemap;

namespace
{
// A strip of 2 x n triangles over [0, n] x [0, 1], counter-clockwise; skeleton parameter = 10 x.
struct Strip
{
  TriMesh Mesh;
  Polyline2 Map;
  std::vector<double> Arc;
};

Strip MakeStrip(int n)
{
  Strip s;
  for (int i = 0; i <= n; ++i)
  {
    for (int j = 0; j < 2; ++j)
    {
      s.Mesh.Points.emplace_back(i, j, 0.0);
      s.Map.emplace_back(i, j);
      s.Arc.push_back(10.0 * i);
    }
  }
  for (int i = 0; i < n; ++i)
  {
    const Index a = 2 * i, b = 2 * i + 2, c = 2 * i + 3, d = 2 * i + 1;
    s.Mesh.Triangles.push_back({ a, b, c });
    s.Mesh.Triangles.push_back({ a, c, d });
  }
  return s;
}

MapDefectInput Input(const Strip& s)
{
  MapDefectInput in;
  in.Surface = &s.Mesh;
  in.Map = &s.Map;
  in.SkeletonParameter = &s.Arc;
  return in;
}

const MapDefect* Find(const std::vector<MapDefect>& d, const std::string& kind)
{
  for (const MapDefect& x : d)
  {
    if (x.Kind == kind)
    {
      return &x;
    }
  }
  return nullptr;
}
}

TEST(MapDefects, CleanMapHasNone)
{
  const Strip s = MakeStrip(20);
  EXPECT_TRUE(FindMapDefects(Input(s)).empty());
  // Clockwise overall is as valid as counter-clockwise.
  Strip m = s;
  for (Vec2& p : m.Map)
  {
    p.x() = -p.x();
  }
  EXPECT_TRUE(FindMapDefects(Input(m)).empty());
}

TEST(MapDefects, FlippedCollapsedAndUnmappedAreListedWithTheirRange)
{
  Strip s = MakeStrip(20);
  s.Map[2 * 5 + 1].y() = -1.0; // vertex (5, 1) pushed below: folds the triangles around it
  s.Map[2 * 12] = s.Map[2 * 12 + 2] = Vec2(12.5, 0.0); // (12, 0) onto (13, 0): collapses
  s.Map[2 * 17 + 1] = Vec2(std::numeric_limits<double>::quiet_NaN(), 0.0);
  const std::vector<MapDefect> d = FindMapDefects(Input(s));
  const MapDefect* f = Find(d, "flipped_triangles");
  ASSERT_NE(f, nullptr);
  EXPECT_GE(f->Count, 2);
  EXPECT_GE(f->ArcFrom, 40.0);
  EXPECT_LE(f->ArcTo, 60.0);
  EXPECT_NE(f->Message.find("between skeleton arc length"), std::string::npos) << f->Message;
  const MapDefect* z = Find(d, "zero_area_triangles");
  ASSERT_NE(z, nullptr);
  EXPECT_EQ(z->Count, 1); // (12,0),(13,0) coincide in one triangle only
  EXPECT_GE(z->ArcFrom, 120.0);
  EXPECT_LE(z->ArcTo, 130.0);
  const MapDefect* u = Find(d, "unmapped_vertices");
  ASSERT_NE(u, nullptr);
  EXPECT_EQ(u->Count, 1);
  EXPECT_DOUBLE_EQ(u->ArcFrom, 170.0);
  EXPECT_NE(DescribeMapDefects(d).find("; "), std::string::npos);
}

TEST(MapDefects, ASliverIn3DIsNoDefectButACollapsedTriangleIs)
{
  // Flying edges leaves 3D slivers of 1e-9 mm^2 (the S tube of test_render_smooth_wall); a map
  // that keeps their tiny area shows the wall as it is. Crushed means relative to the 3D area.
  Strip s = MakeStrip(20);
  // Move vertex (8, 1) to within 1e-9 of (8, 0) in 3D and in the map, proportionally.
  s.Mesh.Points[2 * 8 + 1] = Vec3(8.0, 1e-9, 0.0);
  s.Map[2 * 8 + 1] = Vec2(8.0, 1e-9);
  s.Mesh.Points[2 * 9 + 1] = Vec3(9.0, 1e-9, 0.0);
  s.Map[2 * 9 + 1] = Vec2(9.0, 1e-9);
  EXPECT_TRUE(FindMapDefects(Input(s)).empty()) << DescribeMapDefects(FindMapDefects(Input(s)));
  // The same 2D triangles over full-size 3D triangles are crushed.
  Strip c = MakeStrip(20);
  c.Map[2 * 8 + 1] = Vec2(8.0, 1e-9);
  c.Map[2 * 9 + 1] = Vec2(9.0, 1e-9);
  const std::vector<MapDefect> d = FindMapDefects(Input(c));
  const MapDefect* z = Find(d, "zero_area_triangles");
  ASSERT_NE(z, nullptr);
  // Both triangles of the square (8, 0)-(9, 1e-9), and the one on each side with an edge between
  // (k, 0) and (k, 1e-9).
  EXPECT_EQ(z->Count, 4);
}

TEST(MapDefects, StageCountsAreDefects)
{
  const Strip s = MakeStrip(4);
  MapDefectInput in = Input(s);
  in.SkeletonSelfIntersections = 2;
  in.BoundarySelfIntersections = 1;
  in.RectangleFolds = 3;
  in.TargetFolds = 4;
  const std::vector<MapDefect> d = FindMapDefects(in);
  ASSERT_EQ(d.size(), 4u);
  EXPECT_EQ(Find(d, "skeleton_self_intersections")->Count, 2);
  EXPECT_EQ(Find(d, "boundary_self_intersections")->Count, 1);
  EXPECT_EQ(Find(d, "rectangle_folds")->Count, 3);
  EXPECT_EQ(Find(d, "target_folds")->Count, 4);
  EXPECT_LT(Find(d, "target_folds")->ArcFrom, 0.0); // not local
}

TEST(MapDefects, MismatchedInputThrows)
{
  Strip s = MakeStrip(3);
  s.Map.pop_back();
  EXPECT_THROW(FindMapDefects(Input(s)), Error);
}
