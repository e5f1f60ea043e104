// SPDX-License-Identifier: BSD-3-Clause
// tubemap::CarryMapPoint (tubemapMapCorrespondence.h) on a two-triangle map whose
// correspondence is given: barycentric interpolation, an invalid corner, the other map's cut.
// (CorrespondMapVertices on phantom maps: Testing/Python/test_register_maps.py.)
#include "tubemapMapCorrespondence.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tubemap;

namespace
{
// The unit square as two triangles, in the map and (z = 0) in 3D.
struct Square
{
  Polyline2 UV{ Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1) };
  Polyline3 XYZ{ Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0) };
  std::vector<Triangle> Triangles{ { 0, 1, 2 }, { 0, 2, 3 } };
  MapNavigation Navigation{ UV, XYZ, XYZ, Triangles };
};

// Each vertex's counterpart: shifted by (10, 20) in the other map, (5, 5, 5) in 3D.
MapCorrespondence Shifted(const Square& s)
{
  MapCorrespondence c;
  for (std::size_t i = 0; i < s.UV.size(); ++i)
  {
    c.MapPosition.push_back(s.UV[i] + Vec2(10, 20));
    c.Position3D.push_back(s.XYZ[i] + Vec3(5, 5, 5));
    c.Valid.push_back(1);
  }
  return c;
}
}

TEST(MapCorrespondence, InterpolatesTheCornersCounterparts)
{
  const Square s;
  const MapCorrespondence c = Shifted(s);
  const MapToMapHit h = CarryMapPoint(s.Navigation.MapToSurface(Vec2(0.7, 0.2)), s.Triangles, c);
  ASSERT_TRUE(h.Valid);
  EXPECT_FALSE(h.AcrossCut);
  EXPECT_NEAR((h.OtherMap - Vec2(10.7, 20.2)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((h.OtherSurface - Vec3(5.7, 5.2, 5.0)).norm(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(c.ValidFraction(), 1.0);
}

TEST(MapCorrespondence, AnInvalidCornerOrAPointOffTheMapIsInvalid)
{
  const Square s;
  MapCorrespondence c = Shifted(s);
  c.Valid[3] = 0;
  // (0.2, 0.7) is in triangle (0, 2, 3), whose corner 3 has no counterpart; (0.7, 0.2) is not.
  EXPECT_FALSE(CarryMapPoint(s.Navigation.MapToSurface(Vec2(0.2, 0.7)), s.Triangles, c).Valid);
  EXPECT_TRUE(CarryMapPoint(s.Navigation.MapToSurface(Vec2(0.7, 0.2)), s.Triangles, c).Valid);
  const MapToMapHit off = CarryMapPoint(s.Navigation.MapToSurface(Vec2(5, 5)), s.Triangles, c);
  EXPECT_FALSE(off.Valid);
  EXPECT_TRUE(std::isnan(off.OtherMap.x()) && std::isnan(off.OtherSurface.z()));
  EXPECT_DOUBLE_EQ(c.ValidFraction(), 0.75);
  c.Valid.pop_back();
  EXPECT_THROW(CarryMapPoint(s.Navigation.MapToSurface(Vec2(0.2, 0.7)), s.Triangles, c), Error);
}

TEST(MapCorrespondence, ATriangleAcrossTheOtherMapsCutTakesItsHeaviestCorner)
{
  // Corner 1's counterpart is on the far side of the other map's cut (v + 150 mm, a
  // circumference) while its 3D point is next to the others'.
  const Square s;
  MapCorrespondence c = Shifted(s);
  c.MapPosition[1] += Vec2(0, 150);
  const MapToMapHit h = CarryMapPoint(s.Navigation.MapToSurface(Vec2(0.1, 0.05)), s.Triangles, c);
  ASSERT_TRUE(h.Valid);
  EXPECT_TRUE(h.AcrossCut);
  EXPECT_NEAR((h.OtherMap - c.MapPosition[0]).norm(), 0.0, 1e-12); // corner 0 weighs most
  EXPECT_NEAR((h.OtherSurface - Vec3(5.1, 5.05, 5.0)).norm(), 0.0, 1e-12);
  // The other triangle does not touch corner 1: interpolated as usual.
  EXPECT_FALSE(CarryMapPoint(s.Navigation.MapToSurface(Vec2(0.2, 0.7)), s.Triangles, c).AcrossCut);
}
