// SPDX-License-Identifier: BSD-3-Clause
// Benchmark of the Surface part on the real 100k-triangle colon (not a test):
//   validation, then (timed separately) topology repair, then slicing, correspondence, radius
//   and boundary placement. Prints figures and one JSON line.
// Usage: tubemapSurfaceBenchmark [mesh.vtk [midline.json [repeats]]]
// (defaults: the shared data's large_intestine_100k.vtk and large_intestine_path.json, 5).
// Each stage's time is the median over the repeats.
#include "SurfaceTestUtils.h"
#include "tubemapMapBoundary.h"
#include "tubemapMeshValidation.h"
#include "tubemapPolygonSimplicity.h"
#include "tubemapTopologyRepair.h"

#ifdef TUBEMAP_SURFACE_HAVE_SKELETON_LAYOUT
#include "tubemapSkeletonLayout.h"
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

using namespace tubemap;
using namespace tubemap::surface_test;

namespace
{
double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double Time(const std::function<void()>& f)
{
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}

int main(int argc, char** argv)
{
  try
  {
    std::string meshPath = argc > 1 ? argv[1] : DataFile("gca-colon/large_intestine_100k.vtk");
    std::string midPath = argc > 2 ? argv[2] : DataFile("gca-colon/large_intestine_path.json");
    const int repeats = argc > 3 ? std::max(1, std::atoi(argv[3])) : 5;
    if (meshPath.empty() || midPath.empty())
    {
      std::fprintf(stderr, "tubemapSurfaceBenchmark: shared data not found (%s)\n", TUBEMAP_DATA_DIR);
      return 2;
    }
    const TriMesh input = ReadLegacyVtkTriangles(meshPath);
    const Polyline3 midline = ReadMidlinePoints(midPath);

    MeshValidation v;
    TopologyRepair rep;
    std::vector<double> tValidate, tRepair, tSlice, tCorr, tRadius, tPlace;
    Polyline3 centerline;
    Polyline2 skeleton;
    std::string skeletonKind;
#ifdef TUBEMAP_SURFACE_HAVE_SKELETON_LAYOUT
    centerline = ComputeSkeletonLayout(midline).Resampled.Points;
#else
    centerline = ResampleEveryMillimetre(midline);
#endif
    SlicedSurface s;
    SkeletalCorrespondence c;
    SkeletonRadius radius;
    BoundaryPolygon b;
    double tLayout = 0.0;
    for (int it = 0; it < repeats; ++it)
    {
      tValidate.push_back(Time([&] { v = ValidateMesh(input); }));
      tRepair.push_back(Time([&] { rep = RepairTopology(v.Mesh); }));
      tSlice.push_back(Time([&] { s = SliceSurface(rep.Mesh, centerline); }));
      tCorr.push_back(Time([&] { c = ComputeSkeletalCorrespondence(s, centerline); }));
      tRadius.push_back(Time([&] { radius = ComputeSkeletonRadius(s, c, centerline); }));
      if (it == 0)
      {
#ifdef TUBEMAP_SURFACE_HAVE_SKELETON_LAYOUT
        tLayout = Time([&] { skeleton = ComputeSkeletonLayout(midline, RadiusAtInputPoints(midline, radius.Radius)).Final.Points; });
        skeletonKind = "supine skeleton from the skeleton layout chain";
#else
        // Without the skeleton part: a straight skeleton of the same length (placement cost
        // only; no overlaps to remove).
        const double step = c.SkeletonLength / static_cast<double>(centerline.size() - 1);
        for (std::size_t j = 0; j < centerline.size(); ++j)
        {
          skeleton.emplace_back(step * static_cast<double>(j), 0.0);
        }
        skeletonKind = "straight skeleton (skeleton layout not built)";
#endif
      }
      const BoundaryLoopInput loop = MakeBoundaryLoopInput(s, c);
      tPlace.push_back(Time([&] { b = PlaceBoundary(skeleton, radius.Radius, loop); }));
    }
    const bool simple = IsSimplePolygon(b.Points);
    const double validate = Median(tValidate), repair = Median(tRepair), slice = Median(tSlice),
                 corr = Median(tCorr), rad = Median(tRadius), place = Median(tPlace);
    const double total = validate + slice + corr + rad + place;
    const HandleRepair h = rep.Handles.empty() ? HandleRepair{} : rep.Handles[0];
    std::printf("mesh: %s (%zu points, %zu triangles)\n", meshPath.c_str(), input.Points.size(),
      input.Triangles.size());
    std::printf("validation: %s\n", FormatMeshReport(v.Report).c_str());
    std::printf("repair: genus %lld -> %lld, %zu handle(s); first loop %.2f mm, %lld vertices, "
                "faces removed %lld, added %lld, area affected %.1f mm^2, roots %lld\n",
      static_cast<long long>(rep.GenusBefore), static_cast<long long>(rep.GenusAfter),
      rep.Handles.size(), h.LoopLength, static_cast<long long>(h.LoopVertices),
      static_cast<long long>(h.FacesRemoved), static_cast<long long>(h.FacesAdded), h.AreaAffected,
      static_cast<long long>(h.RootsSearched));
    std::printf("slicing: cut %zu vertices, %.1f mm; disk %zu points, %zu triangles, chi %lld\n",
      s.CutPath.size(), s.CutLength, s.Mesh.Points.size(), s.Mesh.Triangles.size(),
      static_cast<long long>(s.EulerCharacteristic));
    std::printf("boundary: %s; %zu vertices, simple %s, shrink min %.3f mean %.3f\n",
      skeletonKind.c_str(), b.Points.size(), simple ? "yes" : "NO", b.MinShrinkFactor,
      b.MeanShrinkFactor);
    std::printf("median of %d runs, seconds: validate %.4f | repair %.4f (separate) | slice %.4f "
                "| correspondence %.4f | radius %.4f | boundary %.4f | total without repair %.4f"
                " (skeleton layout %.4f, not included)\n",
      repeats, validate, repair, slice, corr, rad, place, total, tLayout);
    std::printf("{\"benchmark\":\"tubemapSurface\",\"triangles\":%zu,\"repeats\":%d,"
                "\"validate_s\":%.5f,\"repair_s\":%.5f,\"slice_s\":%.5f,\"correspondence_s\":%.5f,"
                "\"radius_s\":%.5f,\"boundary_s\":%.5f,\"total_s\":%.5f,\"handle_loop_mm\":%.3f,"
                "\"handle_area_mm2\":%.2f,\"cut_vertices\":%zu,\"boundary_vertices\":%zu,"
                "\"boundary_simple\":%s,\"min_shrink_factor\":%.4f,\"mean_shrink_factor\":%.4f}\n",
      input.Triangles.size(), repeats, validate, repair, slice, corr, rad, place, total,
      h.LoopLength, h.AreaAffected, s.CutPath.size(), b.Points.size(), simple ? "true" : "false",
      b.MinShrinkFactor, b.MeanShrinkFactor);
    return simple ? 0 : 1;
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "tubemapSurfaceBenchmark: %s\n", e.what());
    return 1;
  }
}
