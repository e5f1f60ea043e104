// SPDX-License-Identifier: BSD-3-Clause
// Invalid phantom parameters are refused with a tubemap::Error that names the problem.
#include "tubemapColonPhantom.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

using namespace tubemap;

namespace
{
void ExpectError(const std::function<void(PhantomParameters&)>& change, const std::string& what)
{
  PhantomParameters p;
  change(p);
  try
  {
    const ColonPhantom ph(p);
    ADD_FAILURE() << "no error; expected one mentioning '" << what << "'";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos)
      << "message '" << e.what() << "' does not mention '" << what << "'";
  }
}
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();
}

TEST(PhantomParameters, DefaultsAreValid)
{
  EXPECT_NO_THROW(ValidatePhantomParameters(PhantomParameters()));
  const ColonPhantom ph;
  EXPECT_EQ(1u, ph.Parameters().Seed);
  EXPECT_EQ(3u, ph.Polyps().size());
  EXPECT_DOUBLE_EQ(4.0, ph.Polyps()[0].Diameter);
  EXPECT_DOUBLE_EQ(6.0, ph.Polyps()[1].Diameter);
  EXPECT_DOUBLE_EQ(10.0, ph.Polyps()[2].Diameter);
}

TEST(PhantomParameters, ResolutionErrors)
{
  ExpectError([](PhantomParameters& p) { p.RingSpacing = -2.0; }, "RingSpacing");
  ExpectError([](PhantomParameters& p) { p.RingSpacing = 0.0; }, "RingSpacing");
  ExpectError([](PhantomParameters& p) { p.RingSpacing = kNaN; }, "RingSpacing");
  ExpectError([](PhantomParameters& p) { p.RingSpacing = kInf; }, "RingSpacing");
  ExpectError([](PhantomParameters& p) { p.VerticesPerRing = 0; }, "VerticesPerRing");
  ExpectError([](PhantomParameters& p) { p.VerticesPerRing = -48; }, "VerticesPerRing");
  ExpectError([](PhantomParameters& p) { p.VerticesPerRing = 5000; }, "VerticesPerRing");
  const ColonPhantom ph;
  EXPECT_THROW(ph.SurfaceWithAttributes(-1.0, 48), Error);
  EXPECT_THROW(ph.SurfaceWithAttributes(kNaN, 48), Error);
  EXPECT_THROW(ph.SurfaceWithAttributes(2.0, 0), Error);
  EXPECT_THROW(ph.SurfaceWithAttributes(2.0, 7), Error);
  EXPECT_THROW(ph.SurfaceWithAttributes(1e-5, 48), Error);   // too many rings
  EXPECT_THROW(ph.SurfaceWithAttributes(0.1, 4096), Error);   // too many triangles
}

TEST(PhantomParameters, PolypErrors)
{
  ExpectError([](PhantomParameters& p) { p.PolypDiameters = { 4.0, 0.0 }; }, "polyp 1 diameter");
  ExpectError([](PhantomParameters& p) { p.PolypDiameters = { -3.0 }; }, "not positive");
  ExpectError([](PhantomParameters& p) { p.PolypDiameters = { 13.0 }; }, "larger than");
  ExpectError([](PhantomParameters& p) { p.PolypDiameters = { 40.0 }; }, "radius");
  ExpectError([](PhantomParameters& p) { p.PolypDiameters = { kNaN }; }, "not a finite number");
  ExpectError([](PhantomParameters& p) { p.PolypDiameters = std::vector<double>(33, 4.0); }, "at most 32");
  // 32 polyps of 12 mm need 34 mm each: they do not fit into a 1.2 m colon.
  ExpectError(
    [](PhantomParameters& p) {
      p.Length = 1200.0;
      p.PolypDiameters = std::vector<double>(32, 12.0);
    },
    "cannot place polyp");
  // Largest allowed: 12 mm.
  PhantomParameters p;
  p.PolypDiameters = { 12.0, 0.5 };
  EXPECT_NO_THROW(ColonPhantom{ p });
}

TEST(PhantomParameters, OtherErrors)
{
  ExpectError([](PhantomParameters& p) { p.Length = 1000.0; }, "Length");
  ExpectError([](PhantomParameters& p) { p.Length = kNaN; }, "Length");
  ExpectError([](PhantomParameters& p) { p.Length = -1400.0; }, "Length");
  ExpectError([](PhantomParameters& p) { p.WallThickness = kNaN; }, "WallThickness");
  ExpectError([](PhantomParameters& p) { p.WallThickness = -1.0; }, "WallThickness");
  ExpectError([](PhantomParameters& p) { p.ControlPointJitter = -1.0; }, "ControlPointJitter");
  ExpectError([](PhantomParameters& p) { p.RadiusJitter = kInf; }, "RadiusJitter");
  ExpectError([](PhantomParameters& p) { p.FoldDepth = 0.5; }, "FoldDepth");
  ExpectError([](PhantomParameters& p) { p.FoldHalfWidth = kNaN; }, "FoldHalfWidth");
  ExpectError([](PhantomParameters& p) { p.FoldSpacingMin = 12.0; }, "overlap");
  ExpectError([](PhantomParameters& p) { p.FoldSpacingMax = 20.0; }, "FoldSpacingMax");
  ExpectError([](PhantomParameters& p) { p.PartialVolumeSigma = 0.0; }, "PartialVolumeSigma");
  ExpectError([](PhantomParameters& p) { p.SurfaceHU = 100.0; }, "SurfaceHU");
  ExpectError([](PhantomParameters& p) { p.AirHU = kNaN; }, "AirHU");
  ExpectError([](PhantomParameters& p) { p.Threads = -1; }, "Threads");
  // Folds can be switched off.
  PhantomParameters p;
  p.HaustralFolds = false;
  EXPECT_TRUE(ColonPhantom(p).Folds().empty());
  p.HaustralFolds = true;
  p.FoldDepth = 0.0;
  EXPECT_TRUE(ColonPhantom(p).Folds().empty());
}
