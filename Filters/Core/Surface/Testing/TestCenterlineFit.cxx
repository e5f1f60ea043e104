// SPDX-License-Identifier: BSD-3-Clause
// The centerline-belongs-to-the-surface check: a tube's own centerline passes; one in other
// units, mirrored (RAS against LPS), of another body, leaving through the wall, covering part of
// the tube or given out of order is refused with a message naming that.
#include "SurfaceTestUtils.h"
#include "tubemapCenterlineFit.h"
#include "tubemapMeshValidation.h"
#include "tubemapTopologyRepair.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

using namespace tubemap;
using namespace tubemap::surface_test;

namespace
{
// A bent tube (bend radius 60 mm, axis 200 mm, radius 12 mm) away from the origin, so that
// mirroring in x and y moves it elsewhere.
TubeCase Tube()
{
  TubeCase t = MakeArcTube(60.0, 200.0, [](double) { return 12.0; }, 32, 1.0);
  const Vec3 offset(140.0, 90.0, 30.0);
  for (Vec3& p : t.Mesh.Points)
  {
    p += offset;
  }
  for (Vec3& p : t.Centerline)
  {
    p += offset;
  }
  return t;
}

bool Contains(const std::string& s, const std::string& part)
{
  return s.find(part) != std::string::npos;
}

// Points with index in [a, b) of the input, for "covers only part of the tube".
Polyline3 Slice(const Polyline3& c, double a, double b)
{
  const size_t i0 = static_cast<size_t>(a * c.size()), i1 = static_cast<size_t>(b * c.size());
  return Polyline3(c.begin() + static_cast<long>(i0), c.begin() + static_cast<long>(i1));
}
}

TEST(CenterlineFit, OwnCenterlineFits)
{
  const TubeCase t = Tube();
  const CenterlineFit f = CheckCenterlineFit(t.Mesh, t.Centerline);
  EXPECT_EQ(f.Problem, "");
  EXPECT_DOUBLE_EQ(f.InsideFraction, 1.0);
  EXPECT_EQ(f.OutsideLength, 0.0);
  EXPECT_NEAR(f.TypicalRadius, 12.0, 1.5); // nearest vertex: within one edge of the wall
  EXPECT_GT(f.Coverage, 0.97);
  EXPECT_LT(f.SegmentToNeighbour, 1.5);
  EXPECT_EQ(f.TrimStart + f.TrimEnd, 0.0);
  EXPECT_EQ(CheckCenterlineUnits(t.Mesh, t.Centerline), "");

  // Reversed, with consecutive duplicates, jittered by +-2 mm, offset by half the radius: fits.
  Polyline3 rev(t.Centerline.rbegin(), t.Centerline.rend());
  EXPECT_EQ(CheckCenterlineFit(t.Mesh, rev).Problem, "");
  Polyline3 dup;
  for (const Vec3& p : t.Centerline)
  {
    dup.push_back(p);
    dup.push_back(p);
  }
  EXPECT_EQ(CheckCenterlineFit(t.Mesh, dup).Problem, "");
  std::mt19937_64 rng(7);
  Polyline3 jit = t.Centerline, off = t.Centerline;
  for (Vec3& p : jit)
  {
    p += Vec3(Uniform(rng) - 0.5, Uniform(rng) - 0.5, Uniform(rng) - 0.5) * 4.0;
  }
  for (Vec3& p : off)
  {
    p.z() += 6.0;
  }
  EXPECT_EQ(CheckCenterlineFit(t.Mesh, jit).Problem, "");
  EXPECT_EQ(CheckCenterlineFit(t.Mesh, off).Problem, "");
  // Sparse (every 10th point) and dense (0.2 mm) resamplings.
  EXPECT_EQ(CheckCenterlineFit(t.Mesh, ResampleByArcLength(t.Centerline, 22)).Problem, "");
  EXPECT_EQ(CheckCenterlineFit(t.Mesh, ResampleByArcLength(t.Centerline, 1100)).Problem, "");
}

TEST(CenterlineFit, UnitsAreNamed)
{
  const TubeCase t = Tube();
  Polyline3 inMetres = t.Centerline;
  for (Vec3& p : inMetres)
  {
    p /= 1000.0;
  }
  const std::string m = CheckCenterlineUnits(t.Mesh, inMetres);
  EXPECT_TRUE(Contains(m, "factor of 1000") && Contains(m, "different units")) << m;
  EXPECT_TRUE(Contains(CheckCenterlineUnits(Scaled(t.Mesh, 0.001), t.Centerline), "factor of 1000"));
  // A mesh in cm with its centerline in mm: named. A centerline 10 times smaller than its mesh
  // may be a short one: left to the coverage check.
  EXPECT_TRUE(Contains(CheckCenterlineUnits(Scaled(t.Mesh, 0.1), t.Centerline), "factor of 10"));
  Polyline3 inCm = t.Centerline;
  for (Vec3& p : inCm)
  {
    p /= 10.0;
  }
  EXPECT_EQ(CheckCenterlineUnits(t.Mesh, inCm), "");
  EXPECT_FALSE(CheckCenterlineFit(t.Mesh, inCm).Problem.empty());
}

// A radius array in other units than the points (a mesh and centerline scaled to metres, the
// Radius array left in mm): the spacing and the ribbon would use radii 1000 times the tube's and
// fold the map (found by the coverage work: exit 4, 108 flipped triangles). The bound's reason:
// an inscribed radius lies between about half the wall distance and the wall distance.
TEST(CenterlineFit, RadiusInOtherUnitsIsRefused)
{
  const TubeCase t = Tube(); // radius 12 mm
  EXPECT_EQ(CheckRadiusUnits(std::vector<double>(t.Centerline.size(), 12.0), 12.0), "");
  EXPECT_EQ(CheckRadiusUnits(std::vector<double>(t.Centerline.size(), 6.0), 12.0), "");
  EXPECT_EQ(CheckRadiusUnits({}, 12.0), "");
  const std::string m = CheckRadiusUnits(std::vector<double>(t.Centerline.size(), 12000.0), 12.0);
  EXPECT_TRUE(Contains(m, "factor of 1000") && Contains(m, "mm against m")) << m;
  const std::string cm = CheckRadiusUnits(std::vector<double>(t.Centerline.size(), 1.2), 12.0);
  EXPECT_TRUE(Contains(cm, "factor of 10")) << cm;
  EXPECT_TRUE(Contains(CheckRadiusUnits(std::vector<double>(t.Centerline.size(), 70.0), 12.0),
    "does not describe this tube"));
  // Non-positive and non-finite entries do not count (validation names them elsewhere).
  std::vector<double> mixed(t.Centerline.size(), 12.0);
  mixed[0] = -1.0;
  mixed[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(CheckRadiusUnits(mixed, 12.0), "");
  // The pipeline step throws it.
  try
  {
    FitCenterlineToSurface(t.Mesh, t.Centerline, std::vector<double>(t.Centerline.size(), 12000.0));
    ADD_FAILURE() << "a radius 1000 times the tube's was accepted";
  }
  catch (const Error& e)
  {
    EXPECT_TRUE(Contains(e.what(), "centerline: its radius array")) << e.what();
  }
}

TEST(CenterlineFit, MirroredFrameIsNamed)
{
  const TubeCase t = Tube();
  Polyline3 lps = t.Centerline;
  for (Vec3& p : lps)
  {
    p = Vec3(-p.x(), -p.y(), p.z());
  }
  const CenterlineFit f = CheckCenterlineFit(t.Mesh, lps);
  EXPECT_TRUE(f.FitsMirrored);
  EXPECT_TRUE(Contains(f.Problem, "RAS against LPS")) << f.Problem;
  EXPECT_GT(f.OutsideFraction, 0.9);
}

TEST(CenterlineFit, AnotherBodyIsRefused)
{
  // The centerline of a differently bent tube placed over this one: mostly outside.
  const TubeCase t = Tube();
  TubeCase other = MakeArcTube(-1.0, 200.0, [](double) { return 12.0; });
  for (Vec3& p : other.Centerline)
  {
    p = Vec3(p.y() + 140.0, p.x() + 90.0, p.z() + 30.0);
  }
  const CenterlineFit f = CheckCenterlineFit(t.Mesh, other.Centerline);
  EXPECT_FALSE(f.Problem.empty());
  EXPECT_TRUE(Contains(f.Problem, "outside the surface")) << f.Problem;
}

TEST(CenterlineFit, LeavingThroughTheWallIsRefused)
{
  const TubeCase t = Tube();
  Polyline3 drift = t.Centerline;
  const size_t n = drift.size();
  for (size_t i = n / 2; i < n; ++i)
  {
    drift[i].z() += 0.4 * static_cast<double>(i - n / 2); // up to 40 mm: out through the wall
  }
  const CenterlineFit f = CheckCenterlineFit(t.Mesh, drift);
  EXPECT_TRUE(Contains(f.Problem, "outside the surface")) << f.Problem;
  EXPECT_GT(f.OutsideFrom, 100.0); // the second half
  // Three points cutting across the bend through the walls.
  const Polyline3 chord = { t.Centerline.front(), t.Centerline[n / 2] + Vec3(0, 0, 40),
    t.Centerline.back() };
  EXPECT_TRUE(Contains(CheckCenterlineFit(t.Mesh, chord).Problem, "outside the surface"));
  // 30 mm past both ends.
  Polyline3 longer = t.Centerline;
  const Vec3 d0 = (longer[0] - longer[5]).normalized(), d1 = (longer[n - 1] - longer[n - 6]).normalized();
  longer.insert(longer.begin(), longer[0] + 30.0 * d0);
  longer.push_back(longer.back() + 30.0 * d1);
  // 30 mm past both ends: the tails outside (30 mm less the 8.4 mm from the last point to the
  // cap's tip, less the tolerance) are trimmed, not refused.
  const CenterlineFit g = CheckCenterlineFit(t.Mesh, longer);
  EXPECT_EQ(g.Problem, "");
  EXPECT_GT(g.TrimStart, 15.0);
  EXPECT_LT(g.TrimStart, 24.0);
  EXPECT_GT(g.TrimEnd, 15.0);
  EXPECT_LT(g.TrimEnd, 24.0);
  std::vector<double> rad;
  const Polyline3 kept = TrimCenterline(longer, rad, g.TrimStart, g.Length - g.TrimEnd);
  EXPECT_EQ(CheckCenterlineFit(t.Mesh, kept).TrimStart, 0.0);
  EXPECT_EQ(CheckCenterlineFit(t.Mesh, kept).Problem, "");
  // 120 mm past one end (more than a quarter of the length) is refused.
  Polyline3 far = t.Centerline;
  for (int k = 1; k <= 120; ++k)
  {
    far.push_back(t.Centerline.back() + static_cast<double>(k) * d1);
  }
  EXPECT_TRUE(Contains(CheckCenterlineFit(t.Mesh, far).Problem, "past the tube's end"));
}

TEST(CenterlineFit, PartialCoverageIsRefused)
{
  const TubeCase t = Tube();
  const CenterlineFit f = CheckCenterlineFit(t.Mesh, Slice(t.Centerline, 0.3, 0.7));
  EXPECT_TRUE(Contains(f.Problem, "covers only")) << f.Problem;
  EXPECT_LT(f.Coverage, 0.5);
  // 30 % of the arc (65 mm) is missing at each end; in the bend its straight extent is less.
  EXPECT_GT(f.OverhangStart, 35.0);
  EXPECT_GT(f.OverhangEnd, 35.0);
  // 90 % still passes.
  EXPECT_EQ(CheckCenterlineFit(t.Mesh, Slice(t.Centerline, 0.05, 0.95)).Problem, "");
}

TEST(CenterlineFit, OutOfOrderIsRefused)
{
  const TubeCase t = Tube();
  Polyline3 shuffled = t.Centerline;
  std::mt19937_64 rng(3);
  std::shuffle(shuffled.begin(), shuffled.end(), rng);
  const CenterlineFit f = CheckCenterlineFit(t.Mesh, shuffled);
  EXPECT_TRUE(Contains(f.Problem, "not in order")) << f.Problem;
}

TEST(CenterlineFit, RealColonMidlineFits)
{
  const std::string path = DataFile("gca-colon/large_intestine_100k.vtk");
  const std::string midlinePath = DataFile("gca-colon/large_intestine_path.json");
  if (path.empty() || midlinePath.empty())
  {
    GTEST_SKIP() << "shared data gca-colon is absent";
  }
  const TopologyRepair rep = RepairTopology(ValidateMesh(ReadLegacyVtkTriangles(path)).Mesh);
  const Polyline3 midline = ReadMidlinePoints(midlinePath);
  const CenterlineFit f = CheckCenterlineFit(rep.Mesh, midline);
  EXPECT_EQ(f.Problem, "");
  EXPECT_GT(f.InsideFraction, 0.97);
  EXPECT_GT(f.Coverage, 0.9);
  // The midline of the colon moved by 60 mm is another body's.
  Polyline3 moved = midline;
  for (Vec3& p : moved)
  {
    p.x() += 60.0;
  }
  EXPECT_TRUE(Contains(CheckCenterlineFit(rep.Mesh, moved).Problem, "outside the surface"));
}

TEST(CenterlineFit, RetracedEndsAreTrimmedBackToTheTurn)
{
  // A cusp: the last 40 points (40 mm) walked back the way they came, jittered by +-1 mm; and
  // the same at the start. The retraced part is trimmed at the turn, within a few mm.
  const TubeCase t = Tube();
  const Polyline3& c = t.Centerline;
  std::mt19937_64 rng(9);
  auto jitter = [&](Vec3 p) {
    return Vec3(p + Vec3(Uniform(rng) - 0.5, Uniform(rng) - 0.5, Uniform(rng) - 0.5) * 2.0);
  };
  Polyline3 end = c, start;
  for (size_t k = 2; k <= 41; ++k)
  {
    end.push_back(jitter(c[c.size() - k]));
  }
  for (size_t k = 41; k >= 1; --k)
  {
    start.push_back(jitter(c[k]));
  }
  start.insert(start.end(), c.begin(), c.end());
  // The walked-back parts' own arc lengths (the jitter lengthens them).
  auto arc = [](const Polyline3& p, size_t from, size_t to) {
    double l = 0.0;
    for (size_t i = from + 1; i <= to; ++i)
    {
      l += (p[i] - p[i - 1]).norm();
    }
    return l;
  };
  const double backEnd = arc(end, c.size() - 1, end.size() - 1);
  const double backStart = arc(start, 0, 41);
  const CenterlineFit e = CheckCenterlineFit(t.Mesh, end);
  EXPECT_EQ(e.Problem, "");
  EXPECT_NEAR(e.RetracedEnd, backEnd, 3.0);
  EXPECT_DOUBLE_EQ(e.TrimEnd, e.RetracedEnd);
  EXPECT_EQ(e.RetracedStart, 0.0);
  const CenterlineFit b = CheckCenterlineFit(t.Mesh, start);
  EXPECT_EQ(b.Problem, "");
  EXPECT_NEAR(b.RetracedStart, backStart, 3.0);
  EXPECT_EQ(b.RetracedEnd, 0.0);
  // Walking back over more than a quarter of the length is refused.
  Polyline3 most = c;
  for (size_t k = 2; k <= 150; ++k)
  {
    most.push_back(c[c.size() - k]);
  }
  EXPECT_TRUE(Contains(CheckCenterlineFit(t.Mesh, most).Problem, "turns back on itself"));
}

TEST(CenterlineFit, RoughCenterlinesAreSmoothedSmoothOnesKept)
{
  // The tube's own centerline, and the real colon's midline, are left exactly as they are.
  const TubeCase t = Tube();
  Polyline3 clean = t.Centerline;
  EXPECT_EQ(SmoothRoughCenterline(clean).Passes, 0);
  EXPECT_EQ(clean, t.Centerline);
  const std::string midlinePath = DataFile("gca-colon/large_intestine_path.json");
  if (!midlinePath.empty())
  {
    const Polyline3 midline = ReadMidlinePoints(midlinePath);
    Polyline3 m = midline;
    EXPECT_EQ(SmoothRoughCenterline(m).Passes, 0);
    EXPECT_EQ(m, midline);
  }
  // Jittered by +-2 mm per point (1 mm apart): the zigzag more than doubles the length; the
  // smoothed line is within 3 % of the true length and within 1 mm of the true curve on average.
  std::mt19937_64 rng(21);
  Polyline3 rough = t.Centerline;
  for (Vec3& p : rough)
  {
    p += Vec3(Uniform(rng) - 0.5, Uniform(rng) - 0.5, Uniform(rng) - 0.5) * 4.0;
  }
  double trueLength = 0.0;
  for (size_t i = 1; i < t.Centerline.size(); ++i)
  {
    trueLength += (t.Centerline[i] - t.Centerline[i - 1]).norm();
  }
  const CenterlineSmoothing s = SmoothRoughCenterline(rough);
  EXPECT_GT(s.Passes, 0);
  EXPECT_GT(s.LengthBefore, 1.8 * trueLength);
  EXPECT_NEAR(s.LengthAfter / trueLength, 1.0, 0.03);
  double mean = 0.0;
  for (size_t i = 0; i < rough.size(); ++i)
  {
    mean += (rough[i] - t.Centerline[i]).norm() / static_cast<double>(rough.size());
  }
  EXPECT_LT(mean, 1.0);
}

// The pipeline's centerline step (FitCenterlineToSurface, what the one-step map and
// vtkTubeMapCenterlineFit run): a centerline that fits comes back unchanged (Changed false,
// the same points and radius); tails past both ends are trimmed with the radius alike and the
// result fits without a trim; a problem throws "centerline: ..." naming it; a centerline in
// other units is refused only when the units are checked.
TEST(CenterlineFit, PipelineStepTrimsKeepsOrRefuses)
{
  const TubeCase t = Tube();
  const std::vector<double> radius(t.Centerline.size(), 12.0);
  const FittedCenterline same = FitCenterlineToSurface(t.Mesh, t.Centerline, radius);
  EXPECT_FALSE(same.Changed);
  EXPECT_EQ(same.Points, t.Centerline);
  EXPECT_EQ(same.Radius, radius);

  Polyline3 longer = t.Centerline;
  const size_t n = longer.size();
  const Vec3 d0 = (longer[0] - longer[5]).normalized(), d1 = (longer[n - 1] - longer[n - 6]).normalized();
  longer.insert(longer.begin(), longer[0] + 30.0 * d0);
  longer.push_back(longer.back() + 30.0 * d1);
  std::vector<double> longRadius(longer.size(), 12.0);
  const FittedCenterline trimmed = FitCenterlineToSurface(t.Mesh, longer, longRadius);
  EXPECT_TRUE(trimmed.Changed);
  EXPECT_GT(trimmed.Fit.TrimStart, 15.0);
  EXPECT_EQ(trimmed.Radius.size(), trimmed.Points.size());
  EXPECT_EQ(CheckCenterlineFit(t.Mesh, trimmed.Points).TrimStart, 0.0);

  Polyline3 moved = t.Centerline;
  for (Vec3& p : moved)
  {
    p += Vec3(0, 0, 300);
  }
  try
  {
    FitCenterlineToSurface(t.Mesh, moved, radius);
    ADD_FAILURE() << "a centerline outside the surface was accepted";
  }
  catch (const Error& e)
  {
    EXPECT_TRUE(Contains(e.what(), "centerline: ")) << e.what();
    EXPECT_TRUE(Contains(e.what(), "outside")) << e.what();
  }
  Polyline3 metres = t.Centerline;
  for (Vec3& p : metres)
  {
    p *= 0.001;
  }
  EXPECT_THROW(FitCenterlineToSurface(t.Mesh, metres, radius, true), Error);
}
