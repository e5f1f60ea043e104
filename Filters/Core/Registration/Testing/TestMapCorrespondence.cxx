// SPDX-License-Identifier: BSD-3-Clause
// tubemapMapCorrespondence.h: CorrespondMapVertices on a phantom pair against its true
// correspondence, both ways; CarryMapPoint on a two-triangle map whose correspondence is given
// (barycentric interpolation, an invalid corner, the other map's cut). On real maps of `tubemap
// map`: Testing/Python/test_register_maps.py.
#include "tubemapColonPhantom.h"
#include "tubemapMapCorrespondence.h"

#include <gtest/gtest.h>

#include <algorithm>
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

TEST(MapCorrespondence, PhantomVerticesLandOnTheirTruePronePlaceAndBack)
{
  // The prone wall as the "other map" (its 3D triangles; the 2D positions only matter for
  // map -> 3D, which this does not use: the 3D x, y stand in).
  PhantomParameters parameters;
  parameters.Seed = 2;
  const ColonPhantom supine(parameters);
  const ColonPhantom prone = supine.Prone();
  const PhantomSurface ss = supine.SurfaceWithAttributes();
  const TriMesh pm = prone.Surface();
  auto navigation = [](const TriMesh& m) {
    Polyline2 uv;
    for (const Vec3& p : m.Points)
    {
      uv.push_back(p.head<2>());
    }
    return MapNavigation(uv, m.Points, m.Points, m.Triangles);
  };
  const MapNavigation proneMap = navigation(pm);
  const MapNavigation supineMap = navigation(ss.Mesh);
  const SupineProneRegistration reg(supine.Centerline(), ss.Mesh.Points, prone.Centerline(), pm.Points);
  const Polyline3 body(ss.Mesh.Points.begin(), ss.Mesh.Points.begin() + ss.BodyVertexCount);
  MapCorrespondenceOptions one;
  one.Threads = 1;
  const MapCorrespondence c = CorrespondMapVertices(reg, RegistrationDirection::SupineToProne, body, proneMap);
  const MapCorrespondence c1 = CorrespondMapVertices(reg, RegistrationDirection::SupineToProne, body, proneMap, one);
  EXPECT_TRUE(c.Position3D == c1.Position3D && c.Valid == c1.Valid) << "threads change the result";
  const Polyline3 truth = prone.CorrespondingSurfacePoints(ss);
  double mean = 0.0;
  for (std::size_t i = 0; i < body.size(); ++i)
  {
    mean += c.Valid[i] ? (c.Position3D[i] - truth[i]).norm() : 0.0;
  }
  mean /= std::max(1.0, c.ValidFraction() * static_cast<double>(body.size()));
  // Prone -> supine, of the prone wall's own vertices, and each back: the inverse undoes it.
  const MapCorrespondence back = CorrespondMapVertices(reg, RegistrationDirection::ProneToSupine, pm.Points, supineMap);
  double worst = 0.0;
  for (std::size_t i = 0; i < pm.Points.size(); i += 17)
  {
    if (back.Valid[i])
    {
      worst = std::max(worst, (reg.Predict(back.Position3D[i]) - pm.Points[i]).norm());
    }
  }
  std::printf("supine -> prone: %.4f valid, mean error %.2f mm vs the truth; prone -> supine: %.4f "
              "valid, there and back worst %.2f mm\n", c.ValidFraction(), mean, back.ValidFraction(), worst);
  EXPECT_GT(c.ValidFraction(), 0.95);
  EXPECT_GT(back.ValidFraction(), 0.95);
  EXPECT_LT(mean, 3.0); // the registration's own dense error (test_register_filter: < 3 mm)
  EXPECT_LT(worst, 5.0);
  // Validity is the distance to the other wall: nothing is exactly on it at 0 mm; a negative
  // bound is refused.
  MapCorrespondenceOptions none;
  none.MaxWallDistance = 0.0;
  EXPECT_LT(CorrespondMapVertices(reg, RegistrationDirection::SupineToProne, body, proneMap, none).ValidFraction(), 0.05);
  none.MaxWallDistance = -1.0;
  EXPECT_THROW(CorrespondMapVertices(reg, RegistrationDirection::SupineToProne, body, proneMap, none), Error);
}
