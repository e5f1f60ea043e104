// SPDX-License-Identifier: BSD-3-Clause
// Not a test: the wall coverage of the real 100k-face colon (../shared/data/gca-colon) from
// 1,500 fly-through cameras (750 per direction along its midline), issue 23's target <= 5 s on
// 2 cores; then the default 1 mm spacing. Prints the figures and one JSON line.
//   tubemapCoverageBenchmark [threads]   (default 2)
#include "tubemapError.h"
#include "tubemapFlyThrough.h"
#include "tubemapLegacyVtkTriangles.h"
#include "tubemapMidlineJSON.h"
#include "tubemapWallCoverage.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace tubemap;
using namespace tubemap::reading;
using tubemap::test_support::ReadLegacyVtkTriangles;

int main(int argc, char** argv)
{
  const int threads = argc > 1 ? std::atoi(argv[1]) : 2;
  const std::string dir = std::string(TUBEMAP_DATA_DIR) + "/gca-colon";
  TriMesh wall;
  if (!ReadLegacyVtkTriangles(dir + "/large_intestine_100k.vtk", wall))
  {
    std::printf("SKIP: the real 100k colon is absent (%s)\n", dir.c_str());
    return 0;
  }
  const Midline midline = ReadMidlineJSON(dir + "/large_intestine_path.json");
  double length = 0;
  for (size_t i = 1; i < midline.Points.size(); ++i)
  {
    length += (midline.Points[i] - midline.Points[i - 1]).norm();
  }
  std::printf("colon: %zu faces, midline %.0f mm, %d threads\n", wall.Triangles.size(), length, threads);
  for (double step : { length / 749.0, 1.0 })
  {
    FlyThroughOptions fo;
    fo.StepMM = step;
    const auto t0 = std::chrono::steady_clock::now();
    const FlyThrough f = ComputeFlyThrough(midline.Points, &wall, fo);
    const double tFly = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    CoverageOptions co;
    co.Threads = threads;
    const CoverageResult r = ComputeWallCoverage(wall, f.Antegrade, f.Retrograde, co);
    const size_t cams = f.Antegrade.Frames.size() + f.Retrograde.Frames.size();
    std::printf("step %.3f mm: %zu cameras (%zu trimmed), fly-through %.2f s, coverage %.2f s "
                "(%lld rays): antegrade %.1f %%, retrograde %.1f %%, either %.1f %%, %zu patches\n",
      step, cams, static_cast<size_t>(f.Antegrade.TrimmedFrames + f.Retrograde.TrimmedFrames), tFly,
      r.Seconds, static_cast<long long>(r.RaysCast), 100 * r.FractionAntegrade,
      100 * r.FractionRetrograde, 100 * r.FractionEither, r.Patches.size());
    std::printf("{\"faces\": %zu, \"cameras\": %zu, \"threads\": %d, \"flythrough_s\": %.3f, "
                "\"coverage_s\": %.3f, \"rays\": %lld, \"coverage_antegrade\": %.4f, "
                "\"coverage_retrograde\": %.4f, \"coverage_both\": %.4f}\n",
      wall.Triangles.size(), cams, threads, tFly, r.Seconds, static_cast<long long>(r.RaysCast),
      r.FractionAntegrade, r.FractionRetrograde, r.FractionEither);
  }
  return 0;
}
