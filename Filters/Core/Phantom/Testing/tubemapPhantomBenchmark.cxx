// SPDX-License-Identifier: BSD-3-Clause
// Generation timings of the colon phantom (not a test).
//
//   tubemapPhantomBenchmark [--seed N] [--threads N] [--noise SIGMA] [--repeat N]
//
// Prints one line per stage and, last, one JSON line with the same figures (seconds; the best of
// --repeat runs, default 3). Stages: centerline + wall (ColonPhantom construction), default mesh,
// ~1.5M-triangle mesh (192 vertices per ring, ring spacing chosen for 1.5M triangles), default
// volume (the colon's box + 20 mm at 1 mm, float), and a 512 x 512 x 400 int16 volume at 0.7 mm
// centred on the colon (with --noise, Gaussian noise of that sigma in HU is added to both).
#include "tubemapColonPhantom.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <thread>
#include <vector>

using namespace tubemap;

namespace
{
double Best(int repeat, const std::function<void()>& f)
{
  double best = 1e300;
  for (int r = 0; r < repeat; ++r)
  {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    best = std::min(best,
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}
}

int main(int argc, char** argv)
{
  PhantomParameters p;
  double noise = 0.0;
  int repeat = 3;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const bool hasValue = i + 1 < argc;
    if (a == "--seed" && hasValue)
    {
      p.Seed = std::strtoull(argv[++i], nullptr, 10);
    }
    else if (a == "--threads" && hasValue)
    {
      p.Threads = std::atoi(argv[++i]);
    }
    else if (a == "--noise" && hasValue)
    {
      noise = std::atof(argv[++i]);
    }
    else if (a == "--repeat" && hasValue)
    {
      repeat = std::max(1, std::atoi(argv[++i]));
    }
    else
    {
      std::fprintf(stderr,
        "usage: %s [--seed N] [--threads N] [--noise SIGMA] [--repeat N]\n", argv[0]);
      return 2;
    }
  }
  try
  {
    const int threads =
      p.Threads > 0 ? p.Threads : static_cast<int>(std::thread::hardware_concurrency());
    const double tCenterline = Best(std::max(repeat, 10), [&] { ColonPhantom ph(p); });
    const ColonPhantom ph(p);
    std::size_t defaultFaces = 0, fineFaces = 0;
    const double tMesh = Best(repeat, [&] { defaultFaces = ph.Surface().Triangles.size(); });
    const int finePerRing = 192;
    const double fineSpacing = 2.0 * finePerRing * ph.Length() / 1.5e6;
    const double tFine = Best(repeat, [&] {
      fineFaces = ph.SurfaceWithAttributes(fineSpacing, finePerRing).Mesh.Triangles.size();
    });
    const VolumeGrid grid = ph.DefaultGrid(1.0);
    std::vector<float> hu(static_cast<std::size_t>(grid.VoxelCount()));
    const double tVolume = Best(repeat, [&] { ph.SampleVolume(grid, hu.data(), noise); });
    VolumeGrid big;
    big.Dimensions = { 512, 512, 400 };
    big.Spacing = Vec3::Constant(0.7);
    Vec3 lo, hi;
    ph.Bounds(lo, hi);
    big.Origin = 0.5 * (lo + hi) - 0.5 * 0.7 * Vec3(511.0, 511.0, 399.0);
    std::vector<std::int16_t> bigHU(static_cast<std::size_t>(big.VoxelCount()));
    const double tBig = Best(repeat, [&] { ph.SampleVolume(big, bigHU.data(), noise); });

    std::printf("phantom seed %llu: length %.1f mm, %zu folds, %zu polyps, %d threads, noise %g HU\n",
      static_cast<unsigned long long>(p.Seed), ph.Length(), ph.Folds().size(), ph.Polyps().size(),
      threads, noise);
    std::printf("centerline + wall      %9.4f s\n", tCenterline);
    std::printf("default mesh           %9.4f s  (%zu triangles)\n", tMesh, defaultFaces);
    std::printf("fine mesh              %9.4f s  (%zu triangles, %.3f mm x %d)\n", tFine, fineFaces,
      fineSpacing, finePerRing);
    std::printf("default volume         %9.4f s  (%lld x %lld x %lld at 1 mm, float)\n", tVolume,
      static_cast<long long>(grid.Dimensions[0]), static_cast<long long>(grid.Dimensions[1]),
      static_cast<long long>(grid.Dimensions[2]));
    std::printf("512x512x400 volume     %9.4f s  (0.7 mm, int16)\n", tBig);
    std::printf("{\"benchmark\": \"tubemapPhantom\", \"seed\": %llu, \"threads\": %d, \"noise_hu\": %g, "
                "\"length_mm\": %.3f, \"centerline_s\": %.6f, \"default_mesh_s\": %.6f, "
                "\"default_mesh_triangles\": %zu, \"fine_mesh_s\": %.6f, \"fine_mesh_triangles\": %zu, "
                "\"default_volume_s\": %.6f, \"default_volume_voxels\": %lld, "
                "\"volume_512x512x400_s\": %.6f}\n",
      static_cast<unsigned long long>(p.Seed), threads, noise, ph.Length(), tCenterline, tMesh,
      defaultFaces, tFine, fineFaces, tVolume, static_cast<long long>(grid.VoxelCount()), tBig);
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "tubemapPhantomBenchmark: %s\n", e.what());
    return 1;
  }
  return 0;
}
