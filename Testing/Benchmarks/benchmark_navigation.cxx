// SPDX-License-Identifier: BSD-3-Clause
// Speed of the navigation link (Filters/Core/Pipeline/tubemapMapNavigation.h): building its
// grids over a sliced mesh and its map, and many 3D -> map (nearest surface point) and map -> 3D
// queries. Replaces the CPU-time bound that the unit test MapNavigation.ManyQueriesAreFast
// used to assert (speed is measured by benchmarks, not by timed unit tests; the unit test
// MapNavigation.ManyQueriesOnALargeMeshAreRight keeps the correctness check).
//
//   benchmark_navigation [--rings N] [--ring-vertices N] [--queries N] [--repeats N]
//
// Mesh: a cylinder of radius 20 mm and length 1000 mm sliced along theta = 0 (ring-vertices x
// rings quads, 2 triangles each; default 400 x 250 = 200k triangles), map (R theta, z),
// camera on the axis. Queries: uniform points inside the tube, and their map positions.
// Prints the figures of each repeat (wall clock and process CPU time: the machine is shared,
// so CPU time is the steadier figure), then one JSON record with the medians.
#include "tubemapMapNavigation.h"
#include "../../Filters/Core/Pipeline/Testing/tubemapNavigationTestMeshes.h"
#include "tubemapConstants.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

using namespace tubemap;

namespace
{
using navigation_test::Cylinder;
using navigation_test::Lcg;
using navigation_test::MakeCylinder;

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

double LoadAverage()
{
  double l = -1.0;
  if (FILE* f = std::fopen("/proc/loadavg", "r"))
  {
    if (std::fscanf(f, "%lf", &l) != 1)
    {
      l = -1.0;
    }
    std::fclose(f);
  }
  return l;
}

long Positive(const char* name, const char* value)
{
  char* end = nullptr;
  const long v = std::strtol(value, &end, 10);
  if (!*value || *end || v <= 0)
  {
    std::fprintf(stderr, "benchmark_navigation: %s needs a positive integer, got '%s'\n", name, value);
    std::exit(2);
  }
  return v;
}
}

int main(int argc, char** argv)
{
  long rings = 250, ringVertices = 400, queries = 100000, repeats = 3;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (i + 1 < argc && a == "--rings")
    {
      rings = Positive("--rings", argv[++i]);
    }
    else if (i + 1 < argc && a == "--ring-vertices")
    {
      ringVertices = Positive("--ring-vertices", argv[++i]);
    }
    else if (i + 1 < argc && a == "--queries")
    {
      queries = Positive("--queries", argv[++i]);
    }
    else if (i + 1 < argc && a == "--repeats")
    {
      repeats = Positive("--repeats", argv[++i]);
    }
    else
    {
      std::fprintf(stderr,
        "usage: benchmark_navigation [--rings N] [--ring-vertices N] [--queries N] [--repeats N]\n");
      return 2;
    }
  }
  const double R = 20.0, H = 1000.0;
  const Cylinder c = MakeCylinder(static_cast<int>(ringVertices), static_cast<int>(rings), R, H);
  Lcg rnd;
  Polyline3 pts;
  Polyline2 mp;
  for (long i = 0; i < queries; ++i)
  {
    const double th = 2 * Pi * rnd(), z = H * rnd(), r = R * rnd();
    pts.emplace_back(r * std::cos(th), r * std::sin(th), z);
    mp.emplace_back(R * th, z);
  }
  using Clock = std::chrono::steady_clock;
  auto secs = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  };
  std::vector<double> build, nearest, mapq, cpu;
  long invalid = 0;
  for (long rep = 0; rep < repeats; ++rep)
  {
    const std::clock_t c0 = std::clock();
    const auto t0 = Clock::now();
    const MapNavigation nav(c.Map, c.Surface, c.Camera, c.Triangles);
    const auto t1 = Clock::now();
    const auto a = nav.SurfaceToMap(pts, {});
    const auto t2 = Clock::now();
    const auto b = nav.MapToSurface(mp, {});
    const auto t3 = Clock::now();
    cpu.push_back(static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
    build.push_back(secs(t0, t1));
    nearest.push_back(secs(t1, t2));
    mapq.push_back(secs(t2, t3));
    invalid = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
      invalid += (a[i].Valid ? 0 : 1) + (b[i].Valid ? 0 : 1);
    }
    std::printf("repeat %ld: %zu triangles, build %.3f s, %ld nearest (inside the tube) %.3f s, "
                "%ld map points %.3f s (wall clock); %.3f s CPU in all; %ld invalid answers\n",
      rep + 1, c.Triangles.size(), build.back(), queries, nearest.back(), queries, mapq.back(),
      cpu.back(), invalid);
  }
  std::printf("{\"benchmark\": \"navigation\", \"triangles\": %zu, \"queries\": %ld, "
              "\"repeats\": %ld, \"build_s\": %.4f, \"surface_to_map_s\": %.4f, "
              "\"map_to_surface_s\": %.4f, \"cpu_s\": %.4f, "
              "\"surface_to_map_per_query_us\": %.3f, \"map_to_surface_per_query_us\": %.3f, "
              "\"invalid\": %ld, \"load_average_1min\": %.2f}\n",
    c.Triangles.size(), queries, repeats, Median(build), Median(nearest), Median(mapq),
    Median(cpu), 1e6 * Median(nearest) / queries, 1e6 * Median(mapq) / queries, invalid,
    LoadAverage());
  return invalid == 0 ? 0 : 1;
}
