// SPDX-License-Identifier: BSD-3-Clause
// Supine-prone registration (issue 22) on phantom pairs whose true correspondence is known
// (ColonPhantom::Prone): tube coordinates, accuracy of the predicted polyp positions and of the
// dense wall correspondence, the confidence rule on scans of two different colons, bad input.
#include "tubemapColonPhantom.h"
#include "tubemapConstants.h"
#include "tubemapMedian.h"
#include "tubemapSupineProneRegistration.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace tubemap;

namespace
{
ColonPhantom Supine(std::uint64_t seed)
{
  PhantomParameters p;
  p.Seed = seed;
  return ColonPhantom(p);
}

double Percentile(std::vector<double> v, double q)
{
  std::sort(v.begin(), v.end());
  const double x = q * static_cast<double>(v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(x);
  const std::size_t j = std::min(i + 1, v.size() - 1);
  return v[i] + (x - static_cast<double>(i)) * (v[j] - v[i]);
}

struct PairResult
{
  std::vector<double> PolypErrors;
  double DenseMean = 0.0;
  double DenseP95 = 0.0;
  RegistrationQuality Quality;
  double Seconds = 0.0;
};

PairResult RegisterPair(const ColonPhantom& supine, const ColonPhantom& prone, bool dense)
{
  const PhantomSurface ss = supine.SurfaceWithAttributes();
  const TriMesh pm = prone.Surface();
  SupineProneRegistration reg(supine.Centerline(), ss.Mesh.Points, prone.Centerline(), pm.Points);
  PairResult out;
  out.Quality = reg.Quality();
  out.Seconds = reg.Seconds();
  for (std::size_t k = 0; k < supine.Polyps().size(); ++k)
  {
    out.PolypErrors.push_back(
      (reg.Predict(supine.Polyps()[k].Center) - prone.Polyps()[k].Center).norm());
  }
  if (dense && prone.IsProne())
  {
    const Polyline3 truth = prone.CorrespondingSurfacePoints(ss);
    std::vector<double> e;
    for (Index i = 0; i < ss.BodyVertexCount; i += 7)
    {
      e.push_back((reg.Predict(ss.Mesh.Points[i]) - truth[i]).norm());
    }
    double m = 0.0;
    for (double x : e)
    {
      m += x;
    }
    out.DenseMean = m / static_cast<double>(e.size());
    out.DenseP95 = Percentile(e, 0.95);
  }
  return out;
}
}

TEST(TubeCoordinates, ProjectsThePhantomWallOntoItsArcAndAngle)
{
  const ColonPhantom ph = Supine(1);
  const TubeCoordinates tube(ph.Centerline());
  EXPECT_NEAR(ph.Length(), tube.Length(), 0.05);
  const PhantomSurface s = ph.SurfaceWithAttributes();
  double worstArc = 0.0, worstAngle = 0.0, worstBack = 0.0;
  for (Index i = 0; i < s.BodyVertexCount; i += 11)
  {
    const TubePoint t = tube.Project(s.Mesh.Points[i]);
    worstArc = std::max(worstArc, std::abs(t.Arc - s.VertexArcLength[i]));
    double d = t.Angle - s.VertexAngle[i];
    d -= 2.0 * Pi * std::round(d / (2.0 * Pi));
    worstAngle = std::max(worstAngle, std::abs(d));
    if (s.VertexArcLength[i] > 2.0 && s.VertexArcLength[i] < ph.Length() - 2.0)
    {
      // (At the ends the point may lie beyond the polyline's end plane.)
      worstBack = std::max(worstBack, (tube.Point(t.Arc, t.Angle, t.Distance) - s.Mesh.Points[i]).norm());
    }
  }
  // The wall is a graph over the normal planes: its projection is its own arc length (up to
  // the ring's tilt on folds and bends) and its angle (the same frame convention).
  EXPECT_LT(worstArc, 2.0);
  EXPECT_LT(worstAngle, 3.0 * Pi / 180.0);
  EXPECT_LT(worstBack, 1e-4);
}

TEST(SupineProneRegistration, PolypAccuracyOnPhantomPairs)
{
  std::vector<double> all;
  for (std::uint64_t seed : { 1, 2, 3 })
  {
    const ColonPhantom supine = Supine(seed);
    const PairResult r = RegisterPair(supine, supine.Prone(), true);
    std::printf("seed %d: polyp errors", static_cast<int>(seed));
    for (double e : r.PolypErrors)
    {
      std::printf(" %.2f", e);
      all.push_back(e);
    }
    std::printf(" mm; dense mean %.2f p95 %.2f mm; profile corr %.3f angular corr %.3f "
                "fold + radius cost %.3f offset travel %.0f deg; %.2f s\n",
      r.DenseMean, r.DenseP95, r.Quality.ProfileCorrelation, r.Quality.AngularCorrelation,
      r.Quality.FoldCost + r.Quality.RadiusCost, r.Quality.OffsetTravel, r.Seconds);
    EXPECT_FALSE(r.Quality.LowConfidence) << r.Quality.Reason;
  }
  const double median = Percentile(all, 0.5);
  const double p95 = Percentile(all, 0.95);
  std::printf("polyp error over %zu polyps: median %.2f mm, p95 %.2f mm (issue 22 target: "
              "median <= 5, p95 <= 15)\n", all.size(), median, p95);
  EXPECT_LE(median, 5.0);
  EXPECT_LE(p95, 15.0);
}

TEST(SupineProneRegistration, DifferentColonsAreLowConfidence)
{
  for (auto pair : { std::make_pair(1, 2), std::make_pair(3, 4), std::make_pair(5, 6) })
  {
    const ColonPhantom a = Supine(static_cast<std::uint64_t>(pair.first));
    const ColonPhantom b = Supine(static_cast<std::uint64_t>(pair.second)).Prone();
    const PairResult r = RegisterPair(a, b, false);
    std::printf("seeds %d / %d: profile corr %.3f angular corr %.3f fold + radius cost %.3f "
                "offset travel %.0f deg: %s\n",
      pair.first, pair.second, r.Quality.ProfileCorrelation, r.Quality.AngularCorrelation,
      r.Quality.FoldCost + r.Quality.RadiusCost, r.Quality.OffsetTravel, r.Quality.Reason.c_str());
    EXPECT_TRUE(r.Quality.LowConfidence);
    // The offset criterion on its own (CT-extracted walls of two colons can pass the cost):
    // an unrelated wall drags the offset about (one colon: 39-69 degrees on these surfaces).
    EXPECT_GT(r.Quality.OffsetTravel, RegistrationQuality::MaximumOffsetTravel);
  }
}

TEST(SupineProneRegistration, AReversedProneCenterlineIsTurnedRound)
{
  const ColonPhantom supine = Supine(2);
  const ColonPhantom prone = supine.Prone();
  const PhantomSurface ss = supine.SurfaceWithAttributes();
  const TriMesh pm = prone.Surface();
  const Polyline3 forward = prone.Centerline();
  const Polyline3 backward(forward.rbegin(), forward.rend());
  const SupineProneRegistration a(supine.Centerline(), ss.Mesh.Points, forward, pm.Points);
  const SupineProneRegistration b(supine.Centerline(), ss.Mesh.Points, backward, pm.Points);
  EXPECT_FALSE(a.Quality().ProneReversed);
  EXPECT_TRUE(b.Quality().ProneReversed);
  EXPECT_FALSE(b.Quality().LowConfidence) << b.Quality().Reason;
  for (std::size_t k = 0; k < supine.Polyps().size(); ++k)
  {
    EXPECT_LT((b.Predict(supine.Polyps()[k].Center) - prone.Polyps()[k].Center).norm(), 5.0);
    // The inverse works on the turned-round prone axis too.
    EXPECT_LT((b.PredictSupine(prone.Polyps()[k].Center) - supine.Polyps()[k].Center).norm(), 5.0);
  }
}

TEST(SupineProneRegistration, AFoldlessTubeIsLowConfidence)
{
  // Another organ: a smooth straight tube of the colon's length and typical radius (no folds,
  // no flexures) against the colon's prone scan.
  const ColonPhantom prone = Supine(1).Prone();
  const TriMesh pm = prone.Surface();
  Polyline3 axis, wall;
  const double length = prone.Length();
  for (int i = 0; i <= static_cast<int>(length); ++i)
  {
    axis.push_back(Vec3(0, 0, i));
    for (int j = 0; j < 48; ++j)
    {
      const double a = 2.0 * Pi * j / 48.0;
      wall.push_back(Vec3(20.0 * std::cos(a), 20.0 * std::sin(a), i));
    }
  }
  SupineProneRegistration reg(axis, wall, prone.Centerline(), pm.Points);
  std::printf("tube / colon: fold + radius cost %.3f, angular corr %.3f: %s\n",
    reg.Quality().FoldCost + reg.Quality().RadiusCost, reg.Quality().AngularCorrelation,
    reg.Quality().Reason.c_str());
  EXPECT_TRUE(reg.Quality().LowConfidence);
}

TEST(SupineProneRegistration, BadInputThrows)
{
  const ColonPhantom ph = Supine(1);
  const TriMesh m = ph.Surface();
  Polyline3 two{ Vec3(0, 0, 0), Vec3(1, 0, 0) };
  EXPECT_THROW(SupineProneRegistration(two, m.Points, ph.Centerline(), m.Points), Error);
  // A wall far from the centerline's extent (shifted 5 m): nothing projects inside.
  Polyline3 far = m.Points;
  for (Vec3& p : far)
  {
    p += Vec3(0, 0, 5000);
  }
  EXPECT_THROW(SupineProneRegistration(ph.Centerline(), m.Points, ph.Centerline(), far), Error);
  Polyline3 nan = ph.Centerline();
  nan[5].x() = std::nan("");
  EXPECT_THROW(SupineProneRegistration(nan, m.Points, ph.Centerline(), m.Points), Error);
}

TEST(SupineProneRegistration, PredictSupineInvertsPredict)
{
  // Prone -> supine is the same match undone (S^-1, -delta), so a supine wall point carried to
  // the prone scan and back returns where it started, up to the projection onto the centerline
  // (the carried point lies in the normal plane of the interpolated frame, the projection takes
  // the polyline's nearest point: a fraction of a mm at most).
  const ColonPhantom supine = Supine(3);
  const ColonPhantom prone = supine.Prone();
  const PhantomSurface ss = supine.SurfaceWithAttributes();
  const TriMesh pm = prone.Surface();
  const SupineProneRegistration reg(supine.Centerline(), ss.Mesh.Points, prone.Centerline(), pm.Points);
  std::vector<double> back, arcs;
  for (Index i = 0; i < ss.BodyVertexCount; i += 13)
  {
    const Vec3& p = ss.Mesh.Points[static_cast<std::size_t>(i)];
    back.push_back((reg.PredictSupine(reg.Predict(p)) - p).norm());
  }
  for (double s = 0.0; s <= reg.SupineTube().Length(); s += 5.0)
  {
    arcs.push_back(std::abs(reg.SupineArc(reg.ProneArc(s)) - s));
  }
  // The other way against the ground truth: each prone polyp to the supine scan.
  std::vector<double> polyps;
  for (std::size_t k = 0; k < supine.Polyps().size(); ++k)
  {
    polyps.push_back((reg.PredictSupine(prone.Polyps()[k].Center) - supine.Polyps()[k].Center).norm());
  }
  std::printf("supine -> prone -> supine: median %.3f mm, p95 %.3f mm, max %.2f mm over %zu "
              "wall points; S^-1(S(s)) - s max %.3f mm; prone polyps -> supine: median %.2f, "
              "max %.2f mm\n", Percentile(back, 0.5), Percentile(back, 0.95),
    *std::max_element(back.begin(), back.end()), back.size(),
    *std::max_element(arcs.begin(), arcs.end()), Percentile(polyps, 0.5),
    *std::max_element(polyps.begin(), polyps.end()));
  // Measured (seed 3): median and p95 0.000 mm, max 0.45 mm.
  EXPECT_LT(Percentile(back, 0.5), 0.1);
  EXPECT_LT(Percentile(back, 0.95), 1.0);
  EXPECT_LT(*std::max_element(arcs.begin(), arcs.end()), 1.0);
  EXPECT_LE(Percentile(polyps, 0.5), 5.0);
  EXPECT_LE(Percentile(polyps, 0.95), 15.0);
}
