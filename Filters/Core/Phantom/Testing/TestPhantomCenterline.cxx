// SPDX-License-Identifier: BSD-3-Clause
// The phantom's centerline: determinism, length and radius ranges, anatomy, the curvature and
// separation guarantees, the sigmoid's frontal self-crossing, the rotation-minimizing frame.
#include "tubemapColonPhantom.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace tubemap;

namespace
{
PhantomParameters Seeded(std::uint64_t seed)
{
  PhantomParameters p;
  p.Seed = seed;
  return p;
}

double PolylineLength(const Polyline3& p)
{
  double l = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i)
  {
    l += (p[i] - p[i - 1]).norm();
  }
  return l;
}

bool BitwiseEqual(const Polyline3& a, const Polyline3& b)
{
  return a.size() == b.size() &&
    std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

// Arc-length indices of a named part on the 1 mm centerline.
void SegmentRange(const ColonPhantom& ph, const std::string& name, std::size_t& i0, std::size_t& i1)
{
  const PhantomSegment& s = ph.CenterlineModel().Segment(name);
  const auto& arc = ph.CenterlineArcLength();
  i0 = static_cast<std::size_t>(std::lower_bound(arc.begin(), arc.end(), s.Begin) - arc.begin());
  i1 = static_cast<std::size_t>(std::upper_bound(arc.begin(), arc.end(), s.End) - arc.begin());
  i1 = std::min(i1, arc.size() - 1);
}

bool SegmentsCross2D(const Vec2& p0, const Vec2& p1, const Vec2& q0, const Vec2& q1)
{
  auto cross = [](const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); };
  const double d1 = cross(p1 - p0, q0 - p0), d2 = cross(p1 - p0, q1 - p0);
  const double d3 = cross(q1 - q0, p0 - q0), d4 = cross(q1 - q0, p1 - q0);
  return d1 * d2 < 0.0 && d3 * d4 < 0.0;
}
}

TEST(PhantomCenterline, DeterministicForSeed)
{
  PhantomParameters p;
  p.Seed = 7;
  const ColonPhantom a(p), b(p);
  EXPECT_TRUE(BitwiseEqual(a.Centerline(), b.Centerline()));
  ASSERT_EQ(a.Radius().size(), b.Radius().size());
  EXPECT_EQ(0, std::memcmp(a.Radius().data(), b.Radius().data(), a.Radius().size() * sizeof(double)));
  EXPECT_EQ(a.Length(), b.Length());

  p.Seed = 8;
  const ColonPhantom c(p);
  EXPECT_FALSE(BitwiseEqual(a.Centerline(), c.Centerline()));
  EXPECT_NE(a.Length(), c.Length());
}

TEST(PhantomCenterline, PolypsDoNotChangeTheCenterlineOrFolds)
{
  PhantomParameters p;
  p.Seed = 3;
  PhantomParameters q = p;
  q.PolypDiameters.clear();
  const ColonPhantom a(p), b(q);
  EXPECT_TRUE(BitwiseEqual(a.Centerline(), b.Centerline()));
  ASSERT_EQ(a.Folds().size(), b.Folds().size());
  for (std::size_t k = 0; k < a.Folds().size(); ++k)
  {
    EXPECT_EQ(a.Folds()[k].ArcLength, b.Folds()[k].ArcLength);
    EXPECT_EQ(a.Folds()[k].Depth, b.Folds()[k].Depth);
  }
  EXPECT_EQ(3u, a.Polyps().size());
  EXPECT_TRUE(b.Polyps().empty());
}

TEST(PhantomCenterline, LengthRadiusAndSpacing)
{
  for (std::uint64_t seed = 1; seed <= 40; ++seed)
  {
    const ColonPhantom ph(Seeded(seed));
    SCOPED_TRACE("seed " + std::to_string(seed));
    EXPECT_GE(ph.Length(), 1200.0);
    EXPECT_LE(ph.Length(), 1600.0);
    const double polyline = PolylineLength(ph.Centerline());
    // 1 mm chords of a smooth curve: shorter than the arc by h^3 kappa^2 / 24 each.
    EXPECT_LE(polyline, ph.Length());
    EXPECT_LT(ph.Length() - polyline, 2e-5 * ph.Length());
    const auto& pts = ph.Centerline();
    const double spacing = ph.Length() / std::round(ph.Length());
    for (std::size_t i = 1; i < pts.size(); ++i)
    {
      ASSERT_NEAR((pts[i] - pts[i - 1]).norm(), spacing, 1e-3);
    }
    EXPECT_NEAR(spacing, 1.0, 5e-4);
    for (double r : ph.Radius())
    {
      ASSERT_GE(r, 12.0);
      ASSERT_LE(r, 35.0);
    }
    ASSERT_EQ(pts.size(), ph.Radius().size());
    ASSERT_EQ(pts.size(), ph.CenterlineArcLength().size());
  }
}

TEST(PhantomCenterline, ExplicitLength)
{
  PhantomParameters p;
  p.Length = 1234.5;
  const ColonPhantom ph(p);
  EXPECT_NEAR(ph.Length(), 1234.5, 1e-6);
  p.Length = 1600.0;
  EXPECT_NEAR(ColonPhantom(p).Length(), 1600.0, 1e-6);
  p.Length = 1200.0;
  EXPECT_NEAR(ColonPhantom(p).Length(), 1200.0, 1e-6);
}

TEST(PhantomCenterline, EverySeedBuilds)
{
  // The generator shrinks the jitter when a guarantee fails; the unjittered layout always passes.
  for (std::uint64_t seed = 1; seed <= 150; ++seed)
  {
    PhantomParameters p;
    p.Seed = seed;
    p.PolypDiameters.clear();
    EXPECT_NO_THROW({
      const PhantomCenterline c(p);
      EXPECT_GE(c.MinimumCurvatureRatio(), 1.03);
      EXPECT_GE(c.MinimumSeparationSlack(), 0.0);
      EXPECT_GE(c.SigmoidCrossings(), 1);
    }) << "seed " << seed;
  }
  for (double length : { 1200.0, 1400.0, 1600.0 })
  {
    PhantomParameters p;
    p.Length = length;
    p.ControlPointJitter = 0.0;
    const PhantomCenterline c(p);
    EXPECT_EQ(0, c.Attempt()) << length;
  }
}

TEST(PhantomCenterline, AnatomyInPatientCoordinates)
{
  for (std::uint64_t seed : { 1, 2, 5, 11 })
  {
    const ColonPhantom ph(Seeded(seed));
    SCOPED_TRACE("seed " + std::to_string(seed));
    const auto& pts = ph.Centerline();
    ASSERT_EQ(8u, ph.Segments().size());
    const char* names[] = { "rectum", "sigmoid", "descending", "splenic flexure", "transverse",
      "hepatic flexure", "ascending", "cecum" };
    for (int k = 0; k < 8; ++k)
    {
      EXPECT_EQ(names[k], ph.Segments()[k].Name);
      EXPECT_LT(ph.Segments()[k].Begin, ph.Segments()[k].End);
      if (k > 0)
      {
        EXPECT_EQ(ph.Segments()[k - 1].End, ph.Segments()[k].Begin);
      }
    }
    EXPECT_EQ(0.0, ph.Segments().front().Begin);
    EXPECT_EQ(ph.Length(), ph.Segments().back().End);

    double zmin = 1e300, zmax = -1e300;
    for (const Vec3& q : pts)
    {
      zmin = std::min(zmin, q.z());
      zmax = std::max(zmax, q.z());
    }
    auto mean = [&](const std::string& name) {
      std::size_t i0, i1;
      SegmentRange(ph, name, i0, i1);
      Vec3 m = Vec3::Zero();
      for (std::size_t i = i0; i <= i1; ++i)
      {
        m += pts[i];
      }
      return Vec3(m / static_cast<double>(i1 - i0 + 1));
    };
    auto meanRadius = [&](const std::string& name) {
      std::size_t i0, i1;
      SegmentRange(ph, name, i0, i1);
      double m = 0.0;
      for (std::size_t i = i0; i <= i1; ++i)
      {
        m += ph.Radius()[i];
      }
      return m / static_cast<double>(i1 - i0 + 1);
    };
    std::size_t i0, i1;
    // Rectum: ~15 cm, going up, posterior, near the midline, radius ~20-25.
    SegmentRange(ph, "rectum", i0, i1);
    EXPECT_GT(pts[i1].z() - pts[i0].z(), 100.0);
    EXPECT_GT(mean("rectum").y(), 20.0);
    EXPECT_LT(std::abs(mean("rectum").x()), 20.0);
    EXPECT_GT(ph.Segments()[0].End, 120.0);
    EXPECT_LT(ph.Segments()[0].End, 190.0);
    EXPECT_GE(meanRadius("rectum"), 20.0);
    EXPECT_LE(meanRadius("rectum"), 25.0);
    // Sigmoid: narrow.
    EXPECT_GE(meanRadius("sigmoid"), 12.0);
    EXPECT_LE(meanRadius("sigmoid"), 15.5);
    // Descending: on the patient's left (+x), going up, radius ~15-18.
    SegmentRange(ph, "descending", i0, i1);
    EXPECT_GT(mean("descending").x(), 60.0);
    EXPECT_GT(pts[i1].z() - pts[i0].z(), 80.0);
    EXPECT_GE(meanRadius("descending"), 14.5);
    EXPECT_LE(meanRadius("descending"), 18.0);
    // Splenic flexure: high on the left.
    EXPECT_GT(mean("splenic flexure").x(), 40.0);
    EXPECT_GT(mean("splenic flexure").z(), zmin + 0.75 * (zmax - zmin));
    // Transverse: from left to right, anterior (-y), sagging below its ends.
    SegmentRange(ph, "transverse", i0, i1);
    EXPECT_GT(pts[i0].x(), 20.0);
    EXPECT_LT(pts[i1].x(), -20.0);
    EXPECT_LT(mean("transverse").y(), -30.0);
    double sag = 1e300;
    for (std::size_t i = i0; i <= i1; ++i)
    {
      sag = std::min(sag, pts[i].z());
    }
    EXPECT_LT(sag, std::min(pts[i0].z(), pts[i1].z()) - 50.0);
    EXPECT_GE(meanRadius("transverse"), 20.0);
    EXPECT_LE(meanRadius("transverse"), 25.0);
    // Hepatic flexure: right (-x), high.
    EXPECT_LT(mean("hepatic flexure").x(), -60.0);
    EXPECT_GT(mean("hepatic flexure").z(), zmin + 0.6 * (zmax - zmin));
    // Ascending: right, going down, radius ~25.
    SegmentRange(ph, "ascending", i0, i1);
    EXPECT_LT(mean("ascending").x(), -80.0);
    EXPECT_LT(pts[i1].z() - pts[i0].z(), -60.0);
    EXPECT_GE(meanRadius("ascending"), 24.0);
    EXPECT_LE(meanRadius("ascending"), 28.0);
    // Cecum: the blind end, bottom right, the widest part.
    EXPECT_LT(pts.back().x(), -60.0);
    EXPECT_LT(pts.back().z(), mean("hepatic flexure").z() - 100.0);
    EXPECT_GE(ph.Radius().back(), 30.0);
    EXPECT_LE(ph.Radius().back(), 35.0);
  }
}

TEST(PhantomCenterline, CurvatureRadiusAtLeast1_2TimesTheRadius)
{
  for (std::uint64_t seed = 1; seed <= 10; ++seed)
  {
    const ColonPhantom ph(Seeded(seed));
    const auto& pts = ph.Centerline();
    double worst = 1e300;
    for (std::size_t i = 1; i + 1 < pts.size(); ++i)
    {
      // Circumradius of three consecutive 1 mm points.
      const Vec3 a = pts[i - 1] - pts[i], b = pts[i + 1] - pts[i];
      const double cross = a.cross(b).norm();
      const double rc = cross > 0.0 ? a.norm() * b.norm() * (a - b).norm() / (2.0 * cross) : 1e300;
      worst = std::min(worst, rc / ph.Radius()[i]);
    }
    EXPECT_GE(worst, 1.2) << "seed " << seed;
  }
}

TEST(PhantomCenterline, NonNeighbouringPartsStayApart)
{
  // Brute force over all pairs of 1 mm points: |p_i - p_j| >= R_i + R_j + 2 T + margin for points
  // more than 2 (R_i + R_j) apart along the curve.
  for (std::uint64_t seed = 1; seed <= 8; ++seed)
  {
    const ColonPhantom ph(Seeded(seed));
    const auto& pts = ph.Centerline();
    const auto& r = ph.Radius();
    const auto& s = ph.CenterlineArcLength();
    const double t = PhantomParameters().WallThickness;
    double worst = 1e300;
    for (std::size_t i = 0; i < pts.size(); ++i)
    {
      for (std::size_t j = i + 1; j < pts.size(); ++j)
      {
        if (s[j] - s[i] <= 2.0 * (r[i] + r[j]))
        {
          continue;
        }
        worst = std::min(worst, (pts[i] - pts[j]).norm() -
            (r[i] + r[j] + 2.0 * t + PhantomCenterline::SeparationMargin));
      }
    }
    EXPECT_GE(worst, 0.0) << "seed " << seed;
  }
}

TEST(PhantomCenterline, SigmoidCrossesItselfInTheFrontalProjectionOnly)
{
  for (std::uint64_t seed = 1; seed <= 10; ++seed)
  {
    const ColonPhantom ph(Seeded(seed));
    const auto& pts = ph.Centerline();
    std::size_t i0, i1;
    SegmentRange(ph, "sigmoid", i0, i1);
    int crossings = 0;
    for (std::size_t i = i0; i < i1; ++i)
    {
      for (std::size_t j = i + 2; j < i1; ++j)
      {
        const Vec2 a(pts[i].x(), pts[i].z()), b(pts[i + 1].x(), pts[i + 1].z());
        const Vec2 c(pts[j].x(), pts[j].z()), d(pts[j + 1].x(), pts[j + 1].z());
        if (!SegmentsCross2D(a, b, c, d))
        {
          continue;
        }
        ++crossings;
        // Where the projections cross, the tubes pass one behind the other: >= 2 radii apart
        // in y, and the walls clear each other in 3D.
        const double ri = ph.Radius()[i], rj = ph.Radius()[j];
        EXPECT_GE(std::abs(pts[i].y() - pts[j].y()), ri + rj);
        EXPECT_GE((pts[i] - pts[j]).norm(), ri + rj + 2.0 * PhantomParameters().WallThickness);
      }
    }
    EXPECT_GE(crossings, 1) << "seed " << seed;
  }
}

TEST(PhantomCenterline, RotationMinimizingFrame)
{
  const ColonPhantom ph;
  const PhantomCenterline& c = ph.CenterlineModel();
  const auto& T = c.SampleTangents();
  const auto& N = c.SampleNormals();
  double worstOrtho = 0.0, worstTwist = 0.0;
  for (Index i = 0; i < c.SampleCount(); ++i)
  {
    worstOrtho = std::max(worstOrtho, std::abs(T[i].dot(N[i])));
    worstOrtho = std::max(worstOrtho, std::abs(T[i].norm() - 1.0) + std::abs(N[i].norm() - 1.0));
    if (i + 1 < c.SampleCount())
    {
      // No rotation about the tangent: the normal's change has no binormal component (to
      // second order in the step).
      const Vec3 b = T[i].cross(N[i]);
      worstTwist = std::max(worstTwist, std::abs(N[i + 1].dot(b)));
    }
  }
  EXPECT_LT(worstOrtho, 1e-12);
  EXPECT_LT(worstTwist, 1e-3);
  // Frame 0's normal points to the patient's front as far as the tangent allows.
  EXPECT_LT(N[0].y(), 0.0);
  // FrameAt interpolates and is orthonormal, right-handed.
  for (double s : { 0.0, 0.25, 100.3, 777.77, ph.Length() })
  {
    const PhantomFrame f = c.FrameAt(s);
    EXPECT_NEAR(f.Tangent.cross(f.Normal).dot(f.Binormal), 1.0, 1e-12);
    EXPECT_NEAR(f.Tangent.dot(f.Normal), 0.0, 1e-12);
  }
  EXPECT_TRUE(c.FrameAt(0.0).Origin.isApprox(ph.Centerline().front(), 1e-12));
  EXPECT_LT((c.FrameAt(ph.Length()).Origin - ph.Centerline().back()).norm(), 1e-9);
}

TEST(PhantomCenterline, RadiusIsSmooth)
{
  const ColonPhantom ph;
  const PhantomCenterline& c = ph.CenterlineModel();
  double worstSlope = 0.0;
  for (double s = 0.0; s <= ph.Length(); s += 0.5)
  {
    double d = 0.0;
    c.RadiusAt(s, &d);
    worstSlope = std::max(worstSlope, std::abs(d));
    // The derivative matches a finite difference.
    const double h = 1e-4;
    if (s > h && s < ph.Length() - h)
    {
      EXPECT_NEAR(d, (c.RadiusAt(s + h) - c.RadiusAt(s - h)) / (2.0 * h), 1e-5);
    }
  }
  EXPECT_LT(worstSlope, 0.5);
  double d0 = 1.0, d1 = 1.0;
  c.RadiusAt(0.0, &d0);
  c.RadiusAt(ph.Length(), &d1);
  EXPECT_EQ(0.0, d0); // flat at both ends: the hemispherical caps join smoothly
  EXPECT_EQ(0.0, d1);
}
