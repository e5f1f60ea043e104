// SPDX-License-Identifier: BSD-3-Clause
// The chain on 1000 seeded random tangled curves: zero self-intersections at the end, within
// the documented iteration bound, less than 2 % length lost by the untangling corrections, and
// the final length equal to the 3D length (after the chain's length restoration).
#include "tubemapLengthen.h"
#include "tubemapProjection.h"
#include "tubemapResample.h"
#include "tubemapSkeletonLayout.h"

#include "SkeletonTestUtils.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

using namespace tubemap;

namespace
{
struct Case
{
  int Seed = 0;
  Index Points = 0;
  Index Projected = 0;
  Index Before = 0;
  Index Iterations = 0;
  Index Bound = 0;
  Index Fallbacks = 0;
  double Untangle = 0.0; // relative length change of the untangling step
  double Change = 0.0;   // relative length change of the chain before the final restore
  double Unbend = 1.0;
  double Clearance = 0.0;
};

// Draws a random smooth space curve whose supine projection crosses itself 3..40 times.
Polyline3 TangledCurve(skeltest::Random& rng, Index& projectedCrossings)
{
  while (true)
  {
    const int modes = rng.Int(4, 30);
    const double length = rng.Uniform(100.0, 400.0);
    Polyline3 c = skeltest::RandomSmoothCurve(rng, modes, length, 800);
    const Skeleton3 s = Resample(MakeSkeleton3(c), 1.0);
    projectedCrossings = CountSelfIntersections(ProjectPoints(s.Points, SupineViewPlane()));
    if (projectedCrossings >= 3 && projectedCrossings <= 40)
    {
      return c;
    }
  }
}
}

TEST(SkeletonUntangle, ThousandRandomTangledCurves)
{
  const int count = 1000;
  skeltest::Random rng(20110101);
  std::vector<Case> cases;
  Index abutments = 0, loops = 0, crossings = 0, stalls = 0, fallbackCurves = 0, unbent = 0;
  double stage[6] = {}; // seconds: resample, project, lengthen, untangle, smooth, space
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < count; ++i)
  {
    Case c;
    c.Seed = i;
    const Polyline3 curve = TangledCurve(rng, c.Projected);
    // A radius of 1.5-4 mm so that spacing has work to do too.
    const double r = rng.Uniform(1.5, 4.0);
    const std::vector<double> radius(curve.size(), r);
    SkeletonLayoutOptions o;
    o.KeepStages = false;
    const SkeletonLayoutResult res = ComputeSkeletonLayout(curve, radius, o);
    c.Points = static_cast<Index>(res.Final.Points.size());
    c.Before = res.IntersectionsBefore;
    c.Iterations = res.Iterations;
    c.Bound = res.Untangling.IterationBound;
    c.Fallbacks = res.Fallbacks;
    c.Change = res.LengthChangeBeforeRestore;
    c.Untangle = (res.Untangling.LengthAfter - res.Untangling.LengthBefore) / res.Untangling.LengthBefore;
    c.Unbend = res.Untangling.UnbendFactor;
    c.Clearance = res.MinClearance;
    abutments += res.Untangling.Abutments;
    loops += res.Untangling.Loops;
    crossings += res.Untangling.Crossings;
    stalls += res.Untangling.Stalls;
    fallbackCurves += res.Fallbacks > 0 ? 1 : 0;
    unbent += res.Untangling.UnbendFactor < 1.0 ? 1 : 0;
    stage[0] += res.SecondsResample;
    stage[1] += res.SecondsProject;
    stage[2] += res.SecondsLengthen;
    stage[3] += res.SecondsUntangle;
    stage[4] += res.SecondsSmooth;
    stage[5] += res.SecondsSpace;
    ASSERT_EQ(res.IntersectionsAfter, 0) << "curve " << i;
    ASSERT_EQ(res.Untangling.FinalIntersections, 0) << "curve " << i;
    ASSERT_LE(res.Iterations, res.Untangling.IterationBound) << "curve " << i;
    // The default operation budget (5000 n + 1e8) is far from reached on these curves.
    ASSERT_LT(res.Untangling.Operations, 100000000 / 10) << "curve " << i;
    ASSERT_LT(std::abs(c.Untangle), 0.02) << "curve " << i;
    ASSERT_LT(std::abs(res.LengthChangeBeforeRestore), 0.5) << "curve " << i; // sanity only
    ASSERT_LT(std::abs(res.Length2D - res.Length3D) / res.Length3D, 1e-9) << "curve " << i;
    cases.push_back(c);
  }
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  auto by = [&](auto key) {
    return *std::max_element(cases.begin(), cases.end(),
      [&](const Case& a, const Case& b) { return key(a) < key(b); });
  };
  auto print = [](const char* what, const Case& c) {
    std::printf("  worst %-12s curve %4d: %4lld points, %2lld projected / %3lld lengthened "
                "intersections, %4lld iterations (bound %lld), %lld fallbacks, unbend %.1f, "
                "untangling length change %+.3f %%, chain before restore %+.3f %%, clearance %.3f\n",
      what, c.Seed, static_cast<long long>(c.Points), static_cast<long long>(c.Projected),
      static_cast<long long>(c.Before), static_cast<long long>(c.Iterations),
      static_cast<long long>(c.Bound), static_cast<long long>(c.Fallbacks), c.Unbend,
      100.0 * c.Untangle, 100.0 * c.Change, c.Clearance);
  };
  std::printf("%d tangled curves in %.2f s: corrections %lld abutments, %lld loops, %lld "
              "crossings; %lld stalls; %lld curves used the fallback, %lld the last resort\n",
    count, seconds, static_cast<long long>(abutments), static_cast<long long>(loops),
    static_cast<long long>(crossings), static_cast<long long>(stalls),
    static_cast<long long>(fallbackCurves), static_cast<long long>(unbent));
  // Where the time goes (wall seconds per stage, summed over the curves).
  std::printf("  stages: resample %.2f s, project %.2f s, lengthen %.2f s, untangle %.2f s, "
              "smooth %.2f s, space %.2f s\n",
    stage[0], stage[1], stage[2], stage[3], stage[4], stage[5]);
  print("untangling", by([](const Case& c) { return std::abs(c.Untangle); }));
  print("chain length", by([](const Case& c) { return std::abs(c.Change); }));
  print("iterations", by([](const Case& c) { return static_cast<double>(c.Iterations); }));
  print("fallbacks", by([](const Case& c) { return static_cast<double>(c.Fallbacks); }));
  print("intersect.", by([](const Case& c) { return static_cast<double>(c.Before); }));
  // All three types occurred.
  EXPECT_GT(abutments, 0);
  EXPECT_GT(loops, 0);
  EXPECT_GT(crossings, 0);
  // The last resort is meant never to be needed on curves like these.
  EXPECT_EQ(unbent, 0);
}

namespace
{
// The lengthened supine skeleton of a random tangled curve.
Skeleton2 LengthenedTangle(std::uint64_t seed, Index& crossings)
{
  skeltest::Random rng(seed);
  const Polyline3 c = TangledCurve(rng, crossings);
  const Skeleton3 s = Resample(MakeSkeleton3(c), 1.0);
  return Lengthen(s, Project(s, SupineViewPlane()));
}

// Calls check(seed, skeleton) on the lengthened tangles of seeds 1..40, the set of the option
// tests; stops at the first fatal failure, so that a call wrapped in ASSERT_NO_FATAL_FAILURE
// ends the test there as an ASSERT in a plain loop would.
template <class Check>
void ForFortyTangles(Check&& check)
{
  for (std::uint64_t seed = 1; seed <= 40; ++seed)
  {
    Index crossings = 0;
    check(seed, LengthenedTangle(seed, crossings));
    if (::testing::Test::HasFatalFailure())
    {
      return;
    }
  }
}
}

TEST(SkeletonUntangle, ForcedStallsUseTheFallbackAndStillFinish)
{
  // StallRepeats = 0: every repeated intersection set counts as a stall, so the fallback's
  // lateral/uphill path is exercised on every curve.
  Index stalls = 0;
  UntangleOptions o;
  o.StallRepeats = 0;
  o.StallWindow = 1;
  ASSERT_NO_FATAL_FAILURE(ForFortyTangles([&](std::uint64_t seed, const Skeleton2& in) {
    UntangleReport rep;
    const Skeleton2 out = Untangle(in, o, &rep);
    ASSERT_EQ(rep.FinalIntersections, 0) << "seed " << seed;
    ASSERT_EQ(CountSelfIntersections(out.Points), 0) << "seed " << seed;
    ASSERT_LE(rep.Iterations, rep.IterationBound);
    stalls += rep.Stalls;
  }));
  EXPECT_GT(stalls, 0);
}

TEST(SkeletonUntangle, IterationBoundTriggersTheLastResort)
{
  // With a bound of one correction the last resort (unbending) must still end at zero
  // intersections, keep every segment length, and say that it was used.
  Index crossings = 0;
  const Skeleton2 in = LengthenedTangle(3, crossings);
  UntangleOptions o;
  o.MaxIterations = 1;
  o.RecoverySweeps = 0;
  UntangleReport rep;
  const Skeleton2 out = Untangle(in, o, &rep);
  EXPECT_GT(rep.InitialIntersections, 1);
  EXPECT_TRUE(rep.HitIterationBound);
  EXPECT_EQ(rep.IterationBound, 1);
  EXPECT_LT(rep.UnbendFactor, 1.0);
  EXPECT_EQ(rep.FinalIntersections, 0);
  EXPECT_EQ(CountSelfIntersections(out.Points), 0);
  EXPECT_EQ(out.OriginalIndex, in.OriginalIndex);
  // The straight last step (f = 0) never intersects; check it directly on a spiral.
  Polyline2 spiral;
  for (int i = 0; i < 500; ++i)
  {
    const double t = 0.05 * i;
    spiral.push_back(Vec2((1 + t) * std::cos(t), (1 + t) * std::sin(t)));
  }
  spiral.push_back(Vec2(0, 0)); // closes across every turn
  ASSERT_GT(CountSelfIntersections(spiral), 0);
  UntangleReport r2;
  Untangle(MakeSkeleton2(spiral), o, &r2);
  EXPECT_EQ(r2.FinalIntersections, 0);
}

TEST(SkeletonUntangle, PaperOnlyModeStopsAtTheBound)
{
  // Without the fallback only the paper's choice is applied; the loop ends at the bound or
  // when nothing is left, and reports what remains (never more iterations than the bound).
  Index remaining = 0, solved = 0;
  UntangleOptions o;
  o.Fallback = false;
  o.MaxIterations = 300;
  ASSERT_NO_FATAL_FAILURE(ForFortyTangles([&](std::uint64_t, const Skeleton2& in) {
    UntangleReport rep;
    const Skeleton2 out = Untangle(in, o, &rep);
    ASSERT_LE(rep.Iterations, 300);
    ASSERT_EQ(rep.FinalIntersections, CountSelfIntersections(out.Points));
    ASSERT_EQ(rep.FallbackCorrections, 0);
    ASSERT_EQ(rep.UnbendFactor, 1.0);
    remaining += rep.FinalIntersections > 0 ? 1 : 0;
    solved += rep.FinalIntersections == 0 ? 1 : 0;
  }));
  std::printf("paper-only untangling (bound 300): %lld of 40 curves solved, %lld left with "
              "intersections\n", static_cast<long long>(solved), static_cast<long long>(remaining));
  EXPECT_GT(solved, 0);
}

TEST(SkeletonUntangle, ProgressAndAbort)
{
  Index crossings = 0;
  const Skeleton2 in = LengthenedTangle(5, crossings);
  double last = -1.0;
  Untangle(in, {}, nullptr, [&](double f) {
    EXPECT_GE(f, last);
    last = f;
    return true;
  });
  EXPECT_EQ(last, 1.0);
  EXPECT_THROW(Untangle(in, {}, nullptr, [](double) { return false; }), Aborted);
}

TEST(SkeletonUntangle, AdversarialInputsEndWithoutIntersections)
{
  // Not skeletons anyone would draw, but the untangler must still end, quickly, with none.
  std::vector<std::pair<const char*, Polyline2>> inputs;
  Polyline2 line; // back and forth on one line: every segment overlaps every other
  for (int i = 0; i < 50; ++i)
  {
    line.push_back(Vec2(i % 2, 0));
  }
  inputs.push_back({ "back and forth", line });
  Polyline2 coil; // three exact turns of the same circle
  for (int i = 0; i < 300; ++i)
  {
    const double t = 6.283185307179586 * i / 100;
    coil.push_back(Vec2(10 * std::cos(t), 10 * std::sin(t)));
  }
  inputs.push_back({ "coil", coil });
  Polyline2 star; // every other point at the origin
  for (int i = 0; i < 100; ++i)
  {
    const double t = 2.4 * i;
    star.push_back(i % 2 ? Vec2(0, 0) : Vec2(10 * std::cos(t), 10 * std::sin(t)));
  }
  inputs.push_back({ "star", star });
  skeltest::Random rng(1);
  Polyline2 walk; // unit steps in random directions
  Vec2 q(0, 0);
  for (int i = 0; i < 500; ++i)
  {
    const double t = rng.Uniform(0, 6.283185307179586);
    q += Vec2(std::cos(t), std::sin(t));
    walk.push_back(q);
  }
  inputs.push_back({ "random walk", walk });
  for (const auto& [name, p] : inputs)
  {
    UntangleReport rep;
    const Skeleton2 out = Untangle(MakeSkeleton2(p), {}, &rep);
    EXPECT_GT(rep.InitialIntersections, 0) << name;
    EXPECT_EQ(rep.FinalIntersections, 0) << name;
    EXPECT_EQ(CountSelfIntersections(out.Points), 0) << name;
    std::printf("%-14s %4zu points: %5lld -> 0 intersections in %4lld corrections, unbend %.1f\n",
      name, p.size(), static_cast<long long>(rep.InitialIntersections),
      static_cast<long long>(rep.Iterations), rep.UnbendFactor);
  }
  // A tiny work budget ends in the last resort, still without intersections.
  UntangleOptions o;
  o.WorkBudget = 100;
  UntangleReport rep;
  const Skeleton2 out = Untangle(MakeSkeleton2(walk), o, &rep);
  EXPECT_TRUE(rep.HitIterationBound);
  EXPECT_LT(rep.UnbendFactor, 1.0);
  EXPECT_EQ(CountSelfIntersections(out.Points), 0);
}

TEST(SkeletonUntangle, StrictPaperOrderAlsoFinishes)
{
  // GuardPaperChoice = false: the paper's choice is applied even when it does not lower the
  // count, the fallback only at stalls. It also ends without intersections, in more
  // corrections than the default (which first looks for a correction that helps).
  Index strictIterations = 0, defaultIterations = 0;
  UntangleOptions strict;
  strict.GuardPaperChoice = false;
  ASSERT_NO_FATAL_FAILURE(ForFortyTangles([&](std::uint64_t seed, const Skeleton2& in) {
    UntangleReport a, b;
    Untangle(in, strict, &a);
    Untangle(in, {}, &b);
    ASSERT_EQ(a.FinalIntersections, 0) << "seed " << seed;
    ASSERT_LE(a.Iterations, a.IterationBound);
    strictIterations += a.Iterations;
    defaultIterations += b.Iterations;
  }));
  std::printf("40 curves: %lld corrections in the strict paper order, %lld with the guard\n",
    static_cast<long long>(strictIterations), static_cast<long long>(defaultIterations));
}

TEST(SkeletonUntangle, ShuffledPointsEndWithinTheOperationBudget)
{
  // A curve whose points are shuffled crosses itself O(n^2) times; the point-move budget alone
  // let it run for hours (issue 16). The operation budget stops it, the last resort leaves no
  // intersection, and the count of elementary steps stays within one iteration of the budget.
  skeltest::Random rng(11);
  Polyline2 p;
  for (int i = 0; i < 300; ++i)
  {
    const double t = 0.02 * i;
    p.push_back(Vec2(40.0 * std::cos(t), 40.0 * std::sin(2.0 * t)));
  }
  for (size_t i = p.size() - 1; i > 0; --i)
  {
    std::swap(p[i], p[static_cast<size_t>(rng.Int(0, static_cast<int>(i)))]);
  }
  ASSERT_GT(CountSelfIntersections(p), 5000);
  UntangleOptions o;
  o.OperationBudget = 20000000;
  o.RecoverySweeps = 0;
  UntangleReport rep;
  const auto t0 = std::chrono::steady_clock::now();
  const Skeleton2 out = Untangle(MakeSkeleton2(p), o, &rep);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_TRUE(rep.HitIterationBound);
  EXPECT_EQ(rep.FinalIntersections, 0);
  EXPECT_EQ(CountSelfIntersections(out.Points), 0);
  EXPECT_GT(rep.Operations, o.OperationBudget);
  EXPECT_LT(rep.Operations, 2 * o.OperationBudget);
  std::printf("shuffled 300 points: %lld intersections, %lld corrections, %lld operations, %.2f s\n",
    static_cast<long long>(rep.InitialIntersections), static_cast<long long>(rep.Iterations),
    static_cast<long long>(rep.Operations), seconds);
}
