// SPDX-License-Identifier: BSD-3-Clause
// The map rasterizer: every pixel centre inside the map is covered exactly once.
#include "tubemapConstants.h"
#include "tubemapError.h"
#include "tubemapMapRasterizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace tubemap;

namespace
{
// Coverage count per pixel of the whole image.
std::vector<int> Coverage(const MapRasterizer& r)
{
  const MapImageGeometry& g = r.Geometry();
  std::vector<int> count(static_cast<std::size_t>(g.NumberOfPixels()), 0);
  std::vector<MapPixelSample> row;
  for (int j = 0; j < g.Height; ++j)
  {
    r.RasterizeRow(j, row);
    for (const MapPixelSample& s : row)
    {
      ++count[static_cast<std::size_t>(j) * g.Width + s.X];
      EXPECT_GE(s.B[0], 0.0);
      EXPECT_GE(s.B[1], 0.0);
      EXPECT_GE(s.B[2], 0.0);
      EXPECT_NEAR(s.B[0] + s.B[1] + s.B[2], 1.0, 1e-12);
    }
  }
  return count;
}

// A grid mesh of nx x ny cells of `cell` pixels, corners on pixel centres, diagonals alternating
// (so many edges pass exactly through pixel centres).
TriMesh GridOnPixelCentres(int nx, int ny, int cell, bool clockwise)
{
  TriMesh m;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i)
      m.Points.emplace_back(i * cell, j * cell, 0.0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
    {
      const Index a = j * (nx + 1) + i, b = a + 1, c = a + nx + 2, d = a + nx + 1;
      if ((i + j) % 2)
      {
        m.Triangles.push_back({ a, b, c });
        m.Triangles.push_back({ a, c, d });
      }
      else
      {
        m.Triangles.push_back({ a, b, d });
        m.Triangles.push_back({ b, c, d });
      }
      if (clockwise)
      {
        std::swap(m.Triangles[m.Triangles.size() - 1][1], m.Triangles[m.Triangles.size() - 1][2]);
        std::swap(m.Triangles[m.Triangles.size() - 2][1], m.Triangles[m.Triangles.size() - 2][2]);
      }
    }
  return m;
}

bool InsidePolygon(const Polyline2& poly, const Vec2& p)
{
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
  {
    if ((poly[i][1] > p[1]) != (poly[j][1] > p[1]) &&
      p[0] < (poly[j][0] - poly[i][0]) * (p[1] - poly[i][1]) / (poly[j][1] - poly[i][1]) + poly[i][0])
    {
      in = !in;
    }
  }
  return in;
}

double DistanceToPolygon(const Polyline2& poly, const Vec2& p)
{
  double best = 1e300;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
  {
    const Vec2 a = poly[j], b = poly[i];
    const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * (b - a) - p).norm());
  }
  return best;
}
}

TEST(MapRasterizer, GridOnPixelCentresCoversHalfOpenBoxExactlyOnce)
{
  for (bool cw : { false, true })
  {
    const TriMesh m = GridOnPixelCentres(7, 5, 4, cw);
    MapImageGeometry g;
    g.Origin = Vec2(-3.0, -2.0);
    g.Spacing = 1.0;
    g.Width = 40;
    g.Height = 30;
    const MapRasterizer r(m, g);
    EXPECT_EQ(r.FrontOrientation(), cw ? -1 : 1);
    EXPECT_EQ(r.SkippedTriangles(), 0);
    const std::vector<int> count = Coverage(r);
    int wrong = 0;
    for (int j = 0; j < g.Height; ++j)
      for (int i = 0; i < g.Width; ++i)
      {
        const Vec2 c = g.PixelCentre(i, j);
        // Left / bottom edges in, right / top edges out.
        const int expected = (c[0] >= 0 && c[0] < 28 && c[1] >= 0 && c[1] < 20) ? 1 : 0;
        wrong += count[static_cast<std::size_t>(j) * g.Width + i] != expected;
      }
    EXPECT_EQ(wrong, 0) << (cw ? "clockwise" : "counter-clockwise");
  }
}

TEST(MapRasterizer, IrregularCurvedMapHasNoHolesAndNoOverlaps)
{
  // An annulus sector (a bent map), jittered interior vertices, at an awkward scale.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.35, 0.35);
  const int nr = 9, na = 40;
  TriMesh m;
  for (int j = 0; j <= na; ++j)
    for (int i = 0; i <= nr; ++i)
    {
      double fr = i, fa = j;
      if (i > 0 && i < nr && j > 0 && j < na)
      {
        fr += jitter(rng);
        fa += jitter(rng);
      }
      const double r = 20.0 + 1.3 * fr, a = 0.1 + 2.6 * fa / na;
      m.Points.emplace_back(r * std::cos(a), r * std::sin(a), 0.0);
    }
  for (int j = 0; j < na; ++j)
    for (int i = 0; i < nr; ++i)
    {
      const Index a = j * (nr + 1) + i, b = a + 1, c = a + nr + 2, d = a + nr + 1;
      m.Triangles.push_back({ a, b, c });
      m.Triangles.push_back({ a, c, d });
    }
  Polyline2 boundary; // the outline, for the point-in-polygon reference
  for (int i = 0; i <= nr; ++i) boundary.push_back(m.Points[i].head<2>());
  for (int j = 1; j <= na; ++j) boundary.push_back(m.Points[j * (nr + 1) + nr].head<2>());
  for (int i = nr - 1; i >= 0; --i) boundary.push_back(m.Points[na * (nr + 1) + i].head<2>());
  for (int j = na - 1; j >= 1; --j) boundary.push_back(m.Points[j * (nr + 1)].head<2>());
  for (double mmPerPixel : { 0.0731, 0.29, 0.917 })
  {
    const MapImageGeometry g = ComputeMapImageGeometry(m, mmPerPixel, 0, 3);
    const MapRasterizer r(m, g);
    const std::vector<int> count = Coverage(r);
    int holes = 0, overlaps = 0, outside = 0;
    for (int j = 0; j < g.Height; ++j)
      for (int i = 0; i < g.Width; ++i)
      {
        const Vec2 c = g.PixelCentre(i, j);
        const int n = count[static_cast<std::size_t>(j) * g.Width + i];
        overlaps += n > 1;
        if (DistanceToPolygon(boundary, c) < 1e-2 * g.Spacing)
          continue; // on the outline: either way is right
        const bool in = InsidePolygon(boundary, c);
        holes += in && n == 0;
        outside += !in && n > 0;
      }
    EXPECT_EQ(holes, 0) << mmPerPixel;
    EXPECT_EQ(overlaps, 0) << mmPerPixel;
    EXPECT_EQ(outside, 0) << mmPerPixel;
  }
}

TEST(MapRasterizer, FoldedTrianglesAreSkippedWithoutHoles)
{
  // A fan around a centre vertex pushed outside its ring: some triangles flip.
  TriMesh m;
  m.Points.emplace_back(0.0, 0.0, 0.0);
  const int n = 12;
  for (int k = 0; k < n; ++k)
    m.Points.emplace_back(10.0 * std::cos(2 * Pi * k / n), 10.0 * std::sin(2 * Pi * k / n), 0.0);
  for (int k = 0; k < n; ++k)
    m.Triangles.push_back({ 0, 1 + k, 1 + (k + 1) % n });
  m.Points[0] = Vec3(0.0, 0.0, 0.0);
  MapImageGeometry g = ComputeMapImageGeometry(m, 0.25, 0, 2);
  std::vector<int> flat = Coverage(MapRasterizer(m, g));
  m.Points[0] = Vec3(11.0, 1.0, 0.0); // outside the ring: folds
  const MapRasterizer folded(m, g);
  EXPECT_GT(folded.SkippedTriangles(), 0);
  std::vector<int> count = Coverage(folded);
  int holes = 0;
  for (std::size_t i = 0; i < count.size(); ++i)
  {
    // Inside the 12-gon (the region the flat fan covers), the folded map still covers.
    holes += flat[i] == 1 && count[i] == 0;
  }
  EXPECT_EQ(holes, 0);
}

TEST(MapRasterizer, ImageGeometryFollowsTheLongerSide)
{
  TriMesh m;
  m.Points = { Vec3(0, 0, 0), Vec3(100, 0, 0), Vec3(100, 40, 0), Vec3(0, 40, 0) };
  m.Triangles = { { 0, 1, 2 }, { 0, 2, 3 } };
  const MapImageGeometry g = ComputeMapImageGeometry(m);
  EXPECT_EQ(g.Width, 2048);
  EXPECT_NEAR(g.Spacing, 100.0 / (2048 - 1 - 4), 1e-12);
  EXPECT_NEAR(g.PixelCentre(2, 2)[0], 0.0, 1e-9);
  EXPECT_NEAR(g.PixelCentre(2045, 0)[0], 100.0, 1e-9);
  EXPECT_GE(g.PixelCentre(0, g.Height - 1 - 2)[1], 40.0 - 1e-9);
  const MapImageGeometry h = ComputeMapImageGeometry(m, 0.5, 0, 0);
  EXPECT_EQ(h.Width, 201);
  EXPECT_EQ(h.Height, 81);
}

TEST(MapRasterizer, RefusesBadMaps)
{
  auto message = [](const TriMesh& m, double scale) -> std::string {
    try
    {
      ComputeMapImageGeometry(m, scale);
    }
    catch (const Error& e)
    {
      return e.what();
    }
    return "";
  };
  TriMesh m;
  EXPECT_NE(message(m, 0).find("no triangles"), std::string::npos);
  m.Points = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0) };
  m.Triangles = { { 0, 1, 3 } };
  EXPECT_NE(message(m, 0).find("refers to point 3"), std::string::npos);
  m.Triangles = { { 0, 1, 2 } };
  m.Points[1][0] = std::nan("");
  EXPECT_NE(message(m, 0).find("non-finite"), std::string::npos);
  m.Points[1] = Vec3(2, 0, 0);
  m.Points[2] = Vec3(1, 0, 0);
  EXPECT_NE(message(m, 0).find("degenerate"), std::string::npos);
  m.Points[2] = Vec3(1, 1, 0);
  EXPECT_NE(message(m, 1e-6).find("pixels at"), std::string::npos);
  EXPECT_NE(message(m, -1.0).find("must be positive"), std::string::npos);
}
