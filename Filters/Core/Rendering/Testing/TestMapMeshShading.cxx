// SPDX-License-Identifier: BSD-3-Clause
// Normals and mean curvature of the 3D surface behind a flattened map.
#include "tubemapMapMeshShading.h"
#include "tubemapMapTestScene.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tubemap;

TEST(MapMeshShading, WeldJoinsTheTwoSidesOfTheCut)
{
  MapTestSceneOptions o;
  o.Length = 10.0;
  o.AxialSegments = 10;
  o.AngularSegments = 24;
  o.MakeVolume = false;
  const MapTestScene s = MakeMapTestScene(o);
  const std::vector<Index> rep = WeldPoints(s.Map.Position3D, s.Map.Map.Triangles);
  Index welded = 0;
  for (std::size_t i = 0; i < rep.size(); ++i)
    welded += rep[i] != Index(i);
  EXPECT_EQ(welded, 11); // theta = 2 pi joins theta = 0 on each of the 11 rings
  for (int i = 0; i <= 10; ++i)
    EXPECT_EQ(rep[i * 25 + 24], i * 25);
}

TEST(MapMeshShading, TubeNormalsAreRadialAndCurvatureIsMinusHalfOverR)
{
  MapTestSceneOptions o;
  o.Radius = 10.0;
  o.Length = 30.0;
  o.AxialSegments = 30;
  o.AngularSegments = 96;
  o.MakeVolume = false;
  const MapTestScene s = MakeMapTestScene(o);
  const Polyline3 n = MapVertexNormals(s.Map.Position3D, s.Map.Map.Triangles);
  const std::vector<double> h = MapMeanCurvature(s.Map.Position3D, s.Map.CameraPosition, s.Map.Map.Triangles);
  for (std::size_t i = 0; i < n.size(); ++i)
  {
    Vec3 radial = s.Map.Position3D[i] - s.Map.CameraPosition[i];
    radial.normalize();
    EXPECT_GT(std::abs(n[i].dot(radial)), 0.999) << i;
    EXPECT_NEAR(h[i], -1.0 / (2.0 * o.Radius), 0.02 / o.Radius) << i; // seam and ends included
  }
}
