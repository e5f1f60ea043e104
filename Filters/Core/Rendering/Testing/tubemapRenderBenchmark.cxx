// SPDX-License-Identifier: BSD-3-Clause
// Benchmark (not a test): the CPU map renderer on a synthetic 512 x 512 x 400 CT (a gently bent
// tube of radius 20 mm, 0.7 x 0.7 x 1.0 mm voxels) and a map whose longer side is 2048 pixels.
// Prints a human-readable summary and one JSON line.
//
//   tubemapRenderBenchmark [--threads N] [--repeat N] [--mode iso|dvr] [--int16] [--no-skip]
// (--no-skip turns empty-space skipping off, to measure what it saves; the image is the same.)
#include "tubemapMapRayCaster.h"
#include "tubemapMapTestScene.h"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>

using namespace tubemap;

int main(int argc, char** argv)
{
  int threads = 2, repeat = 3;
  bool dvr = false, int16 = false, noSkip = false;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--threads") && i + 1 < argc)
      threads = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc)
      repeat = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--mode") && i + 1 < argc)
      dvr = std::string(argv[++i]) == "dvr";
    else if (!std::strcmp(argv[i], "--int16"))
      int16 = true;
    else if (!std::strcmp(argv[i], "--no-skip"))
      noSkip = true;
    else
    {
      std::fprintf(stderr, "usage: %s [--threads N] [--repeat N] [--mode iso|dvr] [--int16] [--no-skip]\n", argv[0]);
      return 2;
    }
  }
  using Clock = std::chrono::steady_clock;
  try
  {
    const auto t0 = Clock::now();
    MapTestSceneOptions o;
    o.Radius = 20.0;
    o.Length = 380.0;
    o.BendRadius = 400.0;
    o.WallThickness = 4.0;
    o.Spacing = Vec3(0.7, 0.7, 1.0);
    o.Dimensions = { { 512, 512, 400 } };
    o.NoiseAmplitude = 20.0;
    o.Polyps = { { 60.0, 1.0, 6.0 }, { 200.0, 4.0, 10.0 }, { 320.0, 2.5, 4.0 } };
    const MapTestScene scene = MakeMapTestScene(o);
    std::vector<std::int16_t> shorts;
    MapVolume volume = scene.Volume();
    if (int16)
    {
      shorts.resize(scene.Voxels.size());
      for (std::size_t i = 0; i < shorts.size(); ++i)
        shorts[i] = static_cast<std::int16_t>(std::lround(scene.Voxels[i]));
      volume = MapVolume(scene.Dimensions, scene.Origin, scene.Spacing, scene.Direction,
        shorts.data(), MapVoxelType::Int16);
    }
    const double setup = std::chrono::duration<double>(Clock::now() - t0).count();

    MapRenderOptions opt;
    opt.LongerSidePixels = 2048;
    opt.EmptySpaceSkipping = !noSkip;
    if (dvr)
    {
      opt.Mode = MapRenderMode::DirectVolume;
      opt.OpacityFunction = MapTransferFunction::Opacity({ { -700.0, 0.0 }, { -300.0, 0.9 } });
      opt.ColorFunction =
        MapTransferFunction::Color({ { -1000.0, 0.2, 0.2, 0.2 }, { 0.0, 0.95, 0.7, 0.6 } });
    }
    const auto t1 = Clock::now();
    const MapRayCaster caster(scene.Map, &volume, opt);
    const double prepare = std::chrono::duration<double>(Clock::now() - t1).count();
    const MapImageGeometry& g = caster.Geometry();
    std::vector<std::uint8_t> rgba(4 * static_cast<std::size_t>(g.NumberOfPixels()));
    double best = 1e300;
    MapRenderStats stats;
    for (int r = 0; r < repeat; ++r)
    {
      const auto t2 = Clock::now();
      stats = caster.Render(rgba.data(), nullptr, nullptr, threads);
      best = std::min(best, std::chrono::duration<double>(Clock::now() - t2).count());
    }
    std::printf("volume 512 x 512 x 400 (%s), map %d x %d pixels (%.4f mm/pixel), %lld map pixels, "
                "%lld fallback\n",
      int16 ? "int16" : "float", g.Width, g.Height, g.Spacing, (long long)stats.MapPixels,
      (long long)stats.FallbackPixels);
    std::printf("scene setup %.2f s, prepare %.3f s, render %.3f s with %d threads (best of %d), "
                "%.2f Mpixel/s\n",
      setup, prepare, best, threads, repeat, stats.MapPixels / best * 1e-6);
    std::printf("{\"benchmark\": \"tubemapRenderBenchmark\", \"renderer\": \"cpu\", \"mode\": \"%s\", "
                "\"voxel\": \"%s\", \"skipping\": %s, \"volume\": [512, 512, 400], \"image\": [%d, %d], "
                "\"map_pixels\": %lld, \"threads\": %d, \"prepare_s\": %.4f, \"render_s\": %.4f, "
                "\"total_s\": %.4f}\n",
      dvr ? "dvr" : "iso", int16 ? "int16" : "float", noSkip ? "false" : "true", g.Width, g.Height,
      (long long)stats.MapPixels, threads, prepare, best, prepare + best);
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
