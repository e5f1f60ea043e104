// SPDX-License-Identifier: BSD-3-Clause
// Times the skeleton layout chain on the real colon midline and on a 10,000-point tangled
// random curve, and prints one JSON line with the figures.
//   tubemapSkeletonBenchmark [path/to/large_intestine_path.json]
#include "tubemapMidlineJSON.h"
#include "tubemapSkeletonLayout.h"

#include "SkeletonTestUtils.h"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <string>

using namespace tubemap;

namespace
{
double Seconds(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Best of `repeats` runs: wall time, and the process CPU time of that run (the chain is
// single-threaded, so CPU time is the time it would take on an idle core; wall time grows
// when the machine is shared).
double CpuSeconds = 0.0;
SkeletonLayoutResult Time(const Polyline3& c, const std::vector<double>& r,
  const SkeletonLayoutOptions& o, int repeats, double& best)
{
  SkeletonLayoutResult res;
  best = 1e300;
  for (int i = 0; i < repeats; ++i)
  {
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    res = ComputeSkeletonLayout(c, r, o);
    const double s = Seconds(t0);
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    if (s < best)
    {
      best = s;
      CpuSeconds = cpu;
    }
  }
  return res;
}

void Print(const char* name, const SkeletonLayoutResult& r, double s)
{
  std::printf("%-26s %6zu points  %7.4f s wall  %7.4f s cpu  intersections %lld (projected %lld) "
              "-> %lld, %lld iterations, %lld fallbacks, length change before restore %+.3f %%, "
              "clearance %.3f\n    steps (wall s): resample %.4f project %.4f lengthen %.4f "
              "untangle %.4f smooth %.4f space %.4f\n",
    name, r.Final.Points.size(), s, CpuSeconds, static_cast<long long>(r.IntersectionsBefore),
    static_cast<long long>(r.IntersectionsProjected), static_cast<long long>(r.IntersectionsAfter),
    static_cast<long long>(r.Iterations), static_cast<long long>(r.Fallbacks),
    100.0 * r.LengthChangeBeforeRestore, r.MinClearance, r.SecondsResample, r.SecondsProject,
    r.SecondsLengthen, r.SecondsUntangle, r.SecondsSmooth, r.SecondsSpace);
}

std::string Json(const char* name, const SkeletonLayoutResult& r, double s)
{
  char buf[512];
  std::snprintf(buf, sizeof(buf),
    "\"%s\": {\"points\": %zu, \"seconds\": %.5f, \"cpu_seconds\": %.5f, \"length3d\": %.4f, \"length2d\": %.4f, "
    "\"intersections_projected\": %lld, \"intersections_before\": %lld, "
    "\"intersections_after\": %lld, \"iterations\": %lld, \"fallbacks\": %lld, "
    "\"length_change_before_restore\": %.6f, \"min_clearance\": %.4f}",
    name, r.Final.Points.size(), s, CpuSeconds, r.Length3D, r.Length2D,
    static_cast<long long>(r.IntersectionsProjected), static_cast<long long>(r.IntersectionsBefore),
    static_cast<long long>(r.IntersectionsAfter), static_cast<long long>(r.Iterations),
    static_cast<long long>(r.Fallbacks), r.LengthChangeBeforeRestore, r.MinClearance);
  return buf;
}
}

int main(int argc, char** argv)
{
  try
  {
    std::string json = "{";
    const std::string path =
      argc > 1 ? argv[1] : skeltest::DataFile("gca-colon/large_intestine_path.json");
    SkeletonLayoutOptions o;
    o.KeepStages = false;
    if (std::ifstream(path))
    {
      const Midline m = ReadMidlineJSON(path);
      double s = 0.0;
      const auto r0 = Time(m.Points, {}, o, 5, s);
      Print("colon supine (no radius)", r0, s);
      json += Json("colon_supine", r0, s) + ", ";
      const std::vector<double> radius(m.Points.size(), 8.0);
      const auto r1 = Time(m.Points, radius, o, 5, s);
      Print("colon supine (r = 8 mm)", r1, s);
      json += Json("colon_supine_r8", r1, s) + ", ";
      SkeletonLayoutOptions a = o;
      a.View = ViewMode::Automatic;
      const auto r2 = Time(m.Points, radius, a, 1, s);
      Print("colon automatic view", r2, s);
      std::printf("  automatic view direction (%.3f, %.3f, %.3f), %lld evaluations, projected "
                  "intersections %lld, overlap %.1f mm\n",
        r2.ViewDirection.x(), r2.ViewDirection.y(), r2.ViewDirection.z(),
        static_cast<long long>(r2.AutoViewEvaluations),
        static_cast<long long>(r2.AutoViewScore.Intersections), r2.AutoViewScore.Overlap);
      json += Json("colon_automatic", r2, s) + ", ";
    }
    else
    {
      std::printf("real midline not found (%s); skipped\n", path.c_str());
    }
    skeltest::Random rng(424242);
    // 10 m of random smooth curve (300 Fourier modes): about 170 self-intersections in the
    // supine projection, 266 after lengthening.
    const Polyline3 big = skeltest::RandomSmoothCurve(rng, 300, 10000.0, 30000);
    double s = 0.0;
    const std::vector<double> radius(big.size(), 3.0);
    const auto r3 = Time(big, radius, o, 2, s);
    Print("10k tangled (r = 3 mm)", r3, s);
    json += Json("tangled_10k_r3", r3, s) + ", ";
    const auto r4 = Time(big, {}, o, 2, s);
    Print("10k tangled (no radius)", r4, s);
    json += Json("tangled_10k", r4, s);
    json += "}";
    std::printf("%s\n", json.c_str());
    return 0;
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
