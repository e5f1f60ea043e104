// SPDX-License-Identifier: BSD-3-Clause
// Benchmark of the conformal part (not a test): times per stage of f = phi2^-1 o h o phi1 on a
// ~100k-face sliced tube disk (colon-sized: 1.4 m long, 15 mm radius, haustra-like folds) mapped
// onto a 30 mm wide ribbon, and, when /work/shared/data (TUBEMAP_DATA_DIR) has the real colon and
// the Surface part's repair and slicing are built, on the real 100k-face colon (repaired to
// genus 0, sliced along its midline) mapped onto a synthetic ribbon of the cut's length.
// Prints a human-readable block and one JSON line per case.
//
//   tubemapConformalBenchmark [faces]      (default 100000)
#include "../../Common/Testing/tubemapLegacyVtkTriangles.h"
#include "tubemapColonPhantom.h"
#include "tubemapConformalTestMeshes.h"
#include "tubemapQuadrilateralModulus.h"
#include "tubemapSurfaceToTarget.h"

#if __has_include("tubemapSurfaceSlicing.h") && __has_include("tubemapTopologyRepair.h") && \
  __has_include("tubemapMidlineJSON.h")
#include "tubemapMidlineJSON.h"
#include "tubemapSlicedSurfaceDisk.h"
#include "tubemapSurfaceSlicing.h"
#include "tubemapTopologyRepair.h"
#define TUBEMAP_CONFORMAL_BENCH_COLON 1
#endif

#include <chrono>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

using namespace tubemap;

namespace
{
double Now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
    .count();
}

void Report(const char* name, const conformal_test::SlicedDisk& d, const char* sliceLabel,
  double sliceSeconds, const Polyline2& polygon)
{
  std::printf("== %s: %zu vertices, %zu faces, boundary %zu vertices\n", name,
    d.Mesh.Points.size(), d.Mesh.Triangles.size(), d.Loop.size());
  SurfaceToTargetMap m;
  const std::clock_t cpu0 = std::clock();
  try
  {
    m = MapSurfaceToTarget(d.Mesh, d.Loop, d.Corners, polygon);
  }
  catch (const Error& e)
  {
    std::printf("   FAILED: %s\n", e.what());
    std::printf("{\"case\":\"%s\",\"error\":\"%s\"}\n", name, e.what());
    return;
  }
  const double cpuSeconds = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  const double t0 = Now();
  const QuadrilateralModulusResult annulus = HarmonicQuadrilateralModulus(d.Mesh, d.Loop, d.Corners);
  const double annulusSeconds = Now() - t0;
  const auto& s = m.Seconds;
  const auto& f1 = m.SurfaceFlow;
  const auto& f2 = m.TargetFlow;
  std::printf("   %-26s %7.3f s\n", sliceLabel, sliceSeconds);
  std::printf("   Ricci flow S1 -> D1        %7.3f s  %d iterations, residual %.2e, %lld flips (%.3f s), "
              "%lld boundary splits, %lld factorizations (%.3f s), %lld analyses (%.3f s), "
              "line search %.3f s, layout + repair %.3f s\n",
    s.SurfaceFlow, f1.Iterations, f1.CurvatureResidual, static_cast<long long>(f1.IntrinsicFlips),
    f1.FlipSeconds, static_cast<long long>(f1.AddedVertices), static_cast<long long>(f1.Factorizations),
    f1.FactorizeSeconds, static_cast<long long>(f1.PatternAnalyses), f1.AnalyzeSeconds,
    f1.LineSearchSeconds, f1.LayoutSeconds);
  std::printf("   CDT of S2                  %7.3f s  %zu triangles, %lld Steiner points, min angle %.1f deg\n",
    s.Triangulation, m.Target.Mesh.Triangles.size(), static_cast<long long>(m.Target.SteinerPoints),
    m.Target.MinAngleDegrees);
  std::printf("   Ricci flow S2 -> D2        %7.3f s  %d iterations, residual %.2e\n", s.TargetFlow,
    f2.Iterations, f2.CurvatureResidual);
  std::printf("   harmonic map D2 -> D2'     %7.3f s  %lld folds in D2'\n", s.Harmonic,
    static_cast<long long>(m.DeformedTargetFolds));
  std::printf("   point location + f         %7.3f s  %lld outside (max %.2e)\n", s.Locate,
    static_cast<long long>(m.PointsOutside), m.MaxOutsideDistance);
  std::printf("   fold check / repair        %7.3f s  %lld folded before, %lld after the local repair, "
              "%lld after untangling (%d patches), %lld moved; D1: %lld folded before repair, %lld after\n",
    s.Repair, static_cast<long long>(m.FoldedTrianglesBeforeRepair),
    static_cast<long long>(m.FoldedAfterLocalRepair), static_cast<long long>(m.FoldedTriangles),
    m.UntanglingPatches, static_cast<long long>(m.RepairedVertices),
    static_cast<long long>(f1.FoldedTrianglesBeforeRepair), static_cast<long long>(f1.FoldedTriangles));
  std::printf("   quality                    %7.3f s  distortion mean %.3f max %.2f, flipped %lld\n",
    s.Quality, m.Quality.MeanDistortion, m.Quality.MaxDistortion,
    static_cast<long long>(m.Quality.FlippedTriangles));
  std::printf("   total S1 -> S2             %7.3f s  (CPU time of all threads %.3f s)\n", s.Total, cpuSeconds);
  std::printf("   moduli: D1 %.6f (annulus check %.6f, %.3f s), D2 %.6f\n", m.SurfaceModulus,
    annulus.Modulus, annulusSeconds, m.TargetModulus);
  std::printf("{\"case\":\"%s\",\"faces\":%zu,\"vertices\":%zu,\"ricci_s1_s\":%.4f,"
              "\"ricci_s1_iterations\":%d,\"ricci_s1_residual\":%.3e,\"cdt_s\":%.4f,"
              "\"ricci_s2_s\":%.4f,\"ricci_s2_iterations\":%d,\"harmonic_s\":%.4f,\"locate_s\":%.4f,"
              "\"repair_s\":%.4f,\"total_s\":%.4f,\"total_cpu_s\":%.4f,\"modulus_d1\":%.6f,\"modulus_annulus\":%.6f,"
              "\"modulus_d2\":%.6f,\"distortion_mean\":%.4f,\"distortion_max\":%.3f,"
              "\"flipped\":%lld,\"folded_before_repair\":%lld,\"d1_folded_before_repair\":%lld}\n",
    name, d.Mesh.Triangles.size(), d.Mesh.Points.size(), s.SurfaceFlow, f1.Iterations,
    f1.CurvatureResidual, s.Triangulation, s.TargetFlow, f2.Iterations, s.Harmonic, s.Locate,
    s.Repair, s.Total, cpuSeconds, m.SurfaceModulus, annulus.Modulus, m.TargetModulus, m.Quality.MeanDistortion,
    m.Quality.MaxDistortion, static_cast<long long>(m.Quality.FlippedTriangles),
    static_cast<long long>(m.FoldedTrianglesBeforeRepair),
    static_cast<long long>(f1.FoldedTrianglesBeforeRepair));
  std::fflush(stdout);
}

}

int main(int argc, char** argv)
{
  const double faces = argc > 1 ? std::atof(argv[1]) : 100000.0;
  {
    // Colon-sized tube: 1.4 m, radius 15 mm, folds; `around` x `rings` quads give the faces.
    const conformal_test::TubeShape shape =
      conformal_test::DeformedTube(1400.0, 15.0, 0.15, 0.3, 0.12, 11);
    const int around = 48;
    const int rings = std::max(8, static_cast<int>(faces / (2.0 * around)) - 8);
    const double t0 = Now();
    const TriMesh closed = conformal_test::CappedTube(shape, around, rings, 4);
    const conformal_test::SlicedDisk d = conformal_test::SliceAlongShortestPath(closed, 0, 1);
    const double sliceSeconds = Now() - t0;
    const Polyline2 ribbon = conformal_test::RibbonPolygon(d, 1400.0, 15.0, 1.0, 5);
    Report("synthetic tube", d, "slicing (test helper)", sliceSeconds, ribbon);
  }
#ifdef TUBEMAP_CONFORMAL_BENCH_COLON
  {
    // The default colon phantom (seed 1), sliced like the pipeline slices it, onto a synthetic
    // bent ribbon of the cut's length (the pipeline's own polygon: see the Pipeline part).
    const ColonPhantom phantom;
    const TriMesh closed = phantom.Surface();
    double t0 = Now();
    const SlicedSurface sliced = SliceSurface(closed, phantom.Centerline());
    const double sliceSeconds = Now() - t0;
    double cut = 0.0;
    const conformal_test::SlicedDisk d = conformal_test::DiskFromSlicedSurface(sliced, closed, &cut);
    Report("colon phantom", d, "SliceSurface (Surface part)", sliceSeconds,
      conformal_test::RibbonPolygon(d, cut, 15.0, 1.0, 5));
  }
#endif
#ifdef TUBEMAP_CONFORMAL_BENCH_COLON
  {
    const std::string dir = TUBEMAP_DATA_DIR "/gca-colon/";
    TriMesh raw;
    if (!test_support::ReadLegacyVtkTriangles(dir + "large_intestine_100k.vtk", raw))
    {
      std::printf("== real colon: %s not found, skipped\n", (dir + "large_intestine_100k.vtk").c_str());
      return 0;
    }
    try
    {
      double t0 = Now();
      const TopologyRepair repaired = RepairTopology(raw);
      const double repairSeconds = Now() - t0;
      const Midline midline = ReadMidlineJSON(dir + "large_intestine_path.json");
      t0 = Now();
      const SlicedSurface sliced = SliceSurface(repaired.Mesh, midline.Points);
      const double sliceSeconds = Now() - t0;
      std::printf("== real colon: repair to genus %lld in %.3f s (Surface part)\n",
        static_cast<long long>(repaired.GenusAfter), repairSeconds);
      // Sides and parameters for the synthetic ribbon: path arc length along the long sides.
      double cut = 0.0;
      const conformal_test::SlicedDisk d =
        conformal_test::DiskFromSlicedSurface(sliced, repaired.Mesh, &cut);
      const Polyline2 ribbon = conformal_test::RibbonPolygon(d, cut, 15.0, 1.0, 5);
      Report("real colon 100k", d, "SliceSurface (Surface part)", sliceSeconds, ribbon);
    }
    catch (const Error& e)
    {
      std::printf("== real colon: FAILED before the conformal part: %s\n", e.what());
    }
  }
#else
  std::printf("== real colon: skipped (the Surface part's repair/slicing headers are not available)\n");
#endif
  return 0;
}
