// SPDX-License-Identifier: BSD-3-Clause
// Not a test: lays out 1000 seeded random 3D trees (2-12 segments, tortuous random walks, a
// random view), checks each with the brute-force checker of TreeTestUtils.h, prints figures
// and one JSON line. Exit status 1 when any tree fails a check.
//   tubemapTreeBenchmark [trees] [clearance_mm] [max_steps_per_segment (50)]
#include "TreeTestUtils.h"
#include "tubemapProjection.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>

using namespace tubemap;

int main(int argc, char** argv)
{
  const int trees = argc > 1 ? std::atoi(argv[1]) : 1000;
  const double clearance = argc > 2 ? std::atof(argv[2]) : 0.0;
  const int maxSteps = argc > 3 ? std::atoi(argv[3]) : 50;
  skeltest::Random rng(2025);
  long long failures = 0, fans = 0, rotated = 0, straightened = 0, untangledSegments = 0;
  long long points = 0, segments = 0, lengthenedIntersections = 0, globalUnbent = 0;
  double cpuLayout = 0.0, cpuCheck = 0.0, worstLength = 0.0, angleChange = 0.0;
  double angleChange3D = 0.0, minClearance = 1e300;
  long long angles = 0, budgetHits = 0, work = 0;
  std::vector<double> changes; // |after - before| per junction angle, degrees
  // Time per tree against its point count, in 4 bins.
  const int bins[] = { 100 * maxSteps / 50, 200 * maxSteps / 50, 400 * maxSteps / 50, 1 << 30 };
  double binTime[4] = { 0, 0, 0, 0 };
  int binCount[4] = { 0, 0, 0, 0 };
  for (int i = 0; i < trees; ++i)
  {
    const treetest::RandomTree r = treetest::MakeRandomTree(rng, rng.Int(2, 12), 10, maxSteps);
    const CenterlineTree t =
      BuildCenterlineTree(treetest::GraphPolylines(rng, r), treetest::GraphOptions());
    TreeLayoutOptions o;
    o.View = ViewPlaneFromDirection(treetest::RandomUnit(rng));
    o.Clearance = clearance;
    TreeLayoutReport rep;
    const std::clock_t c0 = std::clock();
    const TreeLayout l = ComputeTreeLayout(t, o, &rep);
    const double dt = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    cpuLayout += dt;
    const std::clock_t c1 = std::clock();
    const treetest::LayoutCheck c = treetest::CheckLayout(t, l);
    cpuCheck += static_cast<double>(std::clock() - c1) / CLOCKS_PER_SEC;
    long long n = 0;
    for (const auto& s : t.Segments)
    {
      n += static_cast<long long>(s.Points.size());
    }
    int b = 0;
    while (n > bins[b])
    {
      ++b;
    }
    binTime[b] += dt;
    ++binCount[b];
    points += n;
    segments += static_cast<long long>(t.Segments.size());
    const bool topology = t.Segments.size() == r.Segments.size() && c.Disconnected == 0;
    const bool bad = c.Intersections > 0 || !(c.WorstLengthError <= 1e-9) || !topology ||
      (!rep.Fan && clearance > 0.0 && c.MinClearance < clearance);
    if (bad)
    {
      ++failures;
      std::printf("tree %d FAILED: %lld intersections, length error %.3g, topology %d\n", i,
        c.Intersections, c.WorstLengthError, topology ? 1 : 0);
    }
    fans += rep.Fan ? 1 : 0;
    budgetHits += rep.HitWorkBudget ? 1 : 0;
    work = std::max<long long>(work, rep.PlacementWork);
    globalUnbent += !rep.Fan && rep.GlobalUnbend < 1.0 ? 1 : 0;
    rotated += rep.Rotated;
    straightened += rep.Straightened;
    untangledSegments += rep.SegmentsUntangled;
    lengthenedIntersections += rep.LengthenedIntersections;
    worstLength = std::max(worstLength, c.WorstLengthError);
    if (!rep.Fan)
    {
      minClearance = std::min(minClearance, c.MinClearance);
    }
    for (const TreeJunctionAngle& a : rep.Angles)
    {
      angleChange += std::abs(a.Angle2DAfter - a.Angle2DBefore);
      changes.push_back(std::abs(a.Angle2DAfter - a.Angle2DBefore) * 180.0 / 3.141592653589793);
      angleChange3D += std::abs(a.Angle2DAfter - a.Angle3D);
      ++angles;
    }
  }
  const double deg = 180.0 / 3.14159265358979323846;
  std::sort(changes.begin(), changes.end());
  const double median = changes.empty() ? 0.0 : changes[changes.size() / 2];
  const double unchanged = changes.empty() ? 0.0
    : static_cast<double>(std::lower_bound(changes.begin(), changes.end(), 1.0) - changes.begin()) /
      changes.size();
  std::printf("%d random trees (%lld segments, %lld points), clearance %g mm\n", trees, segments,
    points, clearance);
  std::printf("  failures (intersections, length, topology, clearance): %lld\n", failures);
  std::printf("  layout CPU %.3f s (%.2f ms per tree), brute-force check CPU %.3f s\n", cpuLayout,
    1e3 * cpuLayout / trees, cpuCheck);
  for (int b = 0; b < 4; ++b)
  {
    std::printf("  trees with <= %d points: %d, %.2f ms per tree\n", b < 3 ? bins[b] : -1,
      binCount[b], binCount[b] ? 1e3 * binTime[b] / binCount[b] : 0.0);
  }
  std::printf("  work budget reached %lld times, most placement work %lld edge pairs\n",
    budgetHits, work);
  std::printf("  fan fallback %lld, global unbend < 1 %lld, rotated segments %lld, locally "
              "unbent %lld, self-untangled segments %lld\n",
    fans, globalUnbent, rotated, straightened, untangledSegments);
  std::printf("  crossing edge pairs after lengthening %lld; worst relative length error %.3g\n",
    lengthenedIntersections, worstLength);
  std::printf("  junction angle change: mean %.2f deg, median %.2f deg, %.1f %% below 1 deg "
              "(mean vs 3D %.2f deg) over %lld angles\n",
    angleChange / std::max(1LL, angles) * deg, median, 100.0 * unchanged,
    angleChange3D / std::max(1LL, angles) * deg, angles);
  std::printf("{\"benchmark\": \"tree_layout\", \"trees\": %d, \"segments\": %lld, "
              "\"points\": %lld, "
              "\"clearance_mm\": %g, \"failures\": %lld, \"fan_fallbacks\": %lld, "
              "\"work_budget_hits\": %lld, \"max_placement_work\": %lld, "
              "\"global_unbend\": %lld, \"rotated\": %lld, \"locally_unbent\": %lld, "
              "\"self_untangled\": %lld, \"lengthened_crossings\": %lld, "
              "\"layout_cpu_s\": %.4f, \"ms_per_tree\": %.4f, \"ms_per_tree_by_points\": "
              "[%.4f, %.4f, %.4f, %.4f], \"trees_by_points\": [%d, %d, %d, %d], "
              "\"mean_angle_change_deg\": %.4f, \"median_angle_change_deg\": %.4f, "
              "\"angles_below_1deg\": %.4f, \"mean_angle_change_vs_3d_deg\": %.4f, "
              "\"worst_length_error\": %.3g, \"min_clearance_mm\": %.4g}\n",
    trees, segments, points, clearance, failures, fans, budgetHits, work, globalUnbent, rotated, straightened,
    untangledSegments, lengthenedIntersections, cpuLayout, 1e3 * cpuLayout / trees,
    binCount[0] ? 1e3 * binTime[0] / binCount[0] : 0.0,
    binCount[1] ? 1e3 * binTime[1] / binCount[1] : 0.0,
    binCount[2] ? 1e3 * binTime[2] / binCount[2] : 0.0,
    binCount[3] ? 1e3 * binTime[3] / binCount[3] : 0.0, binCount[0], binCount[1], binCount[2],
    binCount[3], angleChange / std::max(1LL, angles) * deg, median, unchanged,
    angleChange3D / std::max(1LL, angles) * deg, worstLength, minClearance);
  return failures > 0 ? 1 : 0;
}
