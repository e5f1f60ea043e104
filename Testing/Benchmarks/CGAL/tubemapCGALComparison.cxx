// SPDX-License-Identifier: BSD-3-Clause
// Side-by-side benchmark (not a test, not part of the library): on the same sliced 100k-face real
// colon (../shared/data/gca-colon, repaired to genus 0 and sliced along its midline by the Surface
// part), TubeMap's Ricci flow to a rectangle (paper section 5.1) against CGAL's discrete conformal
// map with a square border (arc-length border, the same four corners) and CGAL's LSCM (free
// border, two pinned vertices). Each map is scored by the same tubemap::ComputeMapQuality
// (sigma1 / sigma2 per triangle, area-weighted mean, max, flipped triangles), so only the method
// differs. CGAL uses its documented default solvers (BiCGSTAB + incomplete LUT for the fixed-border
// map, simplicial LDLT for LSCM). Prints a block per method and one JSON line with everything.
//
//   tubemapCGALComparison [mesh.vtk midline.json]   (default: the GCA colon's 100k mesh)
#include "../../../Filters/Core/Common/Testing/tubemapLegacyVtkTriangles.h"
#include "tubemapMapQuality.h"
#include "tubemapMidlineJSON.h"
#include "tubemapRicciFlow.h"
#include "tubemapSurfaceSlicing.h"
#include "tubemapTopologyRepair.h"

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Discrete_conformal_map_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Square_border_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>
#include <CGAL/version.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace
{
using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using VertexD = boost::graph_traits<Mesh>::vertex_descriptor;
using HalfedgeD = boost::graph_traits<Mesh>::halfedge_descriptor;
namespace SMP = CGAL::Surface_mesh_parameterization;

double Cpu()
{
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

double Now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}


struct Scored
{
  std::string Name;
  bool Ok = false;
  std::string Error;
  double Seconds = 0;    // wall clock
  double CpuSeconds = 0; // all threads (the machine is shared: this is the steadier figure)
  tubemap::MapQuality Quality;
};

void Print(const Scored& s)
{
  if (!s.Ok)
  {
    std::printf("   %-34s FAILED: %s (%.3f s)\n", s.Name.c_str(), s.Error.c_str(), s.Seconds);
    return;
  }
  std::printf("   %-34s %8.3f s (CPU %6.3f s)   distortion mean %9.4f  max %12.2f   flipped %lld\n", s.Name.c_str(),
    s.Seconds, s.CpuSeconds, s.Quality.MeanDistortion, s.Quality.MaxDistortion,
    static_cast<long long>(s.Quality.FlippedTriangles));
}

std::string Json(const Scored& s)
{
  char buf[512];
  if (!s.Ok)
  {
    std::snprintf(buf, sizeof(buf), "{\"method\":\"%s\",\"error\":\"%s\",\"seconds\":%.4f}",
      s.Name.c_str(), s.Error.c_str(), s.Seconds);
  }
  else
  {
    std::snprintf(buf, sizeof(buf),
      "{\"method\":\"%s\",\"seconds\":%.4f,\"cpu_seconds\":%.4f,\"distortion_mean\":%.5f,\"distortion_max\":%.4g,"
      "\"flipped\":%lld}",
      s.Name.c_str(), s.Seconds, s.CpuSeconds, s.Quality.MeanDistortion, s.Quality.MaxDistortion,
      static_cast<long long>(s.Quality.FlippedTriangles));
  }
  return buf;
}

// Runs one CGAL parameterizer on a fresh copy of the disk; UVs back in the disk's vertex order.
template <typename Parameterizer>
Scored RunCGAL(const char* name, const tubemap::TriMesh& disk, const Parameterizer& parameterizer)
{
  Scored s;
  s.Name = name;
  Mesh mesh;
  std::vector<VertexD> v;
  v.reserve(disk.Points.size());
  for (const auto& p : disk.Points)
  {
    v.push_back(mesh.add_vertex(Kernel::Point_3(p.x(), p.y(), p.z())));
  }
  for (const auto& t : disk.Triangles)
  {
    mesh.add_face(v[t[0]], v[t[1]], v[t[2]]);
  }
  auto uv = mesh.add_property_map<VertexD, Kernel::Point_2>("v:uv").first;
  const double t0 = Now(), c0 = Cpu();
  const HalfedgeD border = CGAL::Polygon_mesh_processing::longest_border(mesh).first;
  const SMP::Error_code err = SMP::parameterize(mesh, parameterizer, border, uv);
  s.Seconds = Now() - t0;
  s.CpuSeconds = Cpu() - c0;
  if (err != SMP::OK)
  {
    s.Error = SMP::get_error_message(err);
    return s;
  }
  tubemap::Polyline2 map(disk.Points.size());
  for (std::size_t i = 0; i < v.size(); ++i)
  {
    map[i] = tubemap::Vec2(uv[v[i]].x(), uv[v[i]].y());
  }
  s.Quality = tubemap::ComputeMapQuality(disk, map, 0);
  s.Ok = true;
  return s;
}
}

int main(int argc, char** argv)
{
  using namespace tubemap;
  const std::string dir = TUBEMAP_DATA_DIR "/gca-colon/";
  const std::string meshPath = argc > 2 ? argv[1] : dir + "large_intestine_100k.vtk";
  const std::string midlinePath = argc > 2 ? argv[2] : dir + "large_intestine_path.json";
  TriMesh raw;
  if (!tubemap::test_support::ReadLegacyVtkTriangles(meshPath, raw))
  {
    std::fprintf(stderr, "tubemapCGALComparison: cannot read %s (skipped)\n", meshPath.c_str());
    return 77;
  }
  try
  {
    const TopologyRepair repaired = RepairTopology(raw);
    const Midline midline = ReadMidlineJSON(midlinePath);
    const SlicedSurface sliced = SliceSurface(repaired.Mesh, midline.Points);
    std::printf("== sliced real colon: %zu vertices, %zu faces, boundary %zu vertices (CGAL %s)\n",
      sliced.Mesh.Points.size(), sliced.Mesh.Triangles.size(), sliced.BoundaryLoop.size(),
      CGAL_VERSION_STR);

    Scored ricci;
    ricci.Name = "TubeMap Ricci flow (rectangle)";
    RicciFlowResult flow;
    {
      const double t0 = Now(), c0 = Cpu();
      const std::vector<Index> corners(sliced.Corners.begin(), sliced.Corners.end());
      flow = RicciFlowToRectangle(sliced.Mesh, sliced.BoundaryLoop, corners);
      ricci.Seconds = Now() - t0;
      ricci.CpuSeconds = Cpu() - c0;
      ricci.Quality = ComputeMapQuality(sliced.Mesh, flow.UV, flow.OrientationSign);
      ricci.Ok = true;
    }

    // CGAL's square border gets the same corners, in the order its border traversal meets them.
    Mesh probe;
    std::vector<VertexD> pv;
    for (const auto& p : sliced.Mesh.Points)
    {
      pv.push_back(probe.add_vertex(Kernel::Point_3(p.x(), p.y(), p.z())));
    }
    for (const auto& t : sliced.Mesh.Triangles)
    {
      probe.add_face(pv[t[0]], pv[t[1]], pv[t[2]]);
    }
    const HalfedgeD border = CGAL::Polygon_mesh_processing::longest_border(probe).first;
    std::vector<std::pair<int, Index>> order;
    int position = 0;
    for (HalfedgeD h : CGAL::halfedges_around_face(border, probe))
    {
      const Index id = static_cast<Index>(probe.target(h));
      if (std::find(sliced.Corners.begin(), sliced.Corners.end(), id) != sliced.Corners.end())
      {
        order.emplace_back(position, id);
      }
      ++position;
    }
    if (order.size() != 4)
    {
      throw Error("the four corners are not on CGAL's longest border");
    }
    // Vertex descriptors are indices, so a fresh mesh built the same way has the same ones.
    const VertexD c0(static_cast<Mesh::size_type>(order[0].second));
    const VertexD c1(static_cast<Mesh::size_type>(order[1].second));
    const VertexD c2(static_cast<Mesh::size_type>(order[2].second));
    const VertexD c3(static_cast<Mesh::size_type>(order[3].second));
    using SquareBorder = SMP::Square_border_arc_length_parameterizer_3<Mesh>;
    const Scored dcm = RunCGAL("CGAL DCM, square border",
      sliced.Mesh, SMP::Discrete_conformal_map_parameterizer_3<Mesh, SquareBorder>(SquareBorder(c0, c1, c2, c3)));
    const Scored lscm = RunCGAL("CGAL LSCM, free border", sliced.Mesh, SMP::LSCM_parameterizer_3<Mesh>());

    // Corners exact: the layout snaps them to the rectangle's corners; checked bit for bit.
    const Vec2 ideal[4] = { Vec2(0, 0), Vec2(flow.Width, 0), Vec2(flow.Width, flow.Height),
      Vec2(0, flow.Height) };
    bool cornersExact = true;
    for (int c = 0; c < 4; ++c)
    {
      cornersExact = cornersExact && flow.UV[sliced.Corners[c]] == ideal[c];
    }
    // Issue 21 target 1: Ricci flow / LSCM wall time in the same run (the machine is shared, so
    // only a ratio of one run means something), with the load it ran under.
    double load[3] = { -1, -1, -1 };
    if (std::FILE* f = std::fopen("/proc/loadavg", "r"))
    {
      if (std::fscanf(f, "%lf %lf %lf", &load[0], &load[1], &load[2]) != 3)
      {
        load[0] = load[1] = load[2] = -1;
      }
      std::fclose(f);
    }
    const double ratio = lscm.Ok && lscm.Seconds > 0 ? ricci.Seconds / lscm.Seconds : -1.0;

    Print(ricci);
    std::printf("      (%d Newton iterations, residual %.2e, modulus %.5f, corners exact %s)\n",
      flow.Iterations, flow.CurvatureResidual, flow.Modulus, cornersExact ? "yes" : "NO");
    std::printf("      (inside: analyse %.3f s x%lld, factorize %.3f s x%lld, stale-factor CG %.3f s "
                "x%lld, flips %.3f s, line search %.3f s, layout %.3f s, other %.3f s)\n",
      flow.AnalyzeSeconds, static_cast<long long>(flow.PatternAnalyses), flow.FactorizeSeconds,
      static_cast<long long>(flow.Factorizations), flow.StaleFactorSeconds,
      static_cast<long long>(flow.StaleFactorSolves), flow.FlipSeconds, flow.LineSearchSeconds,
      flow.LayoutSeconds,
      flow.Seconds - flow.AnalyzeSeconds - flow.FactorizeSeconds - flow.StaleFactorSeconds -
        flow.FlipSeconds - flow.LineSearchSeconds - flow.LayoutSeconds);
    for (std::size_t k = 0; k < flow.Trace.size(); ++k)
    {
      const RicciFlowResult::Iteration& r = flow.Trace[k];
      std::printf("      step %2zu: residual %.2e flips %lld splits %lld factorizations %d CG %d "
                  "t %.3g damping %.2g  %.3f s\n",
        k, r.Residual, static_cast<long long>(r.Flips), static_cast<long long>(r.Splits),
        r.Factorizations, r.CGIterations, r.Step, r.Damping, r.Seconds);
    }
    Print(dcm);
    Print(lscm);
    std::printf("   Ricci flow / LSCM wall time: %.3f (load %.2f %.2f %.2f)\n", ratio, load[0], load[1],
      load[2]);
    char ricciDetail[768];
    std::snprintf(ricciDetail, sizeof(ricciDetail),
      "{\"newton_iterations\":%d,\"residual\":%.3g,\"corners_exact\":%s,\"folded_before_repair\":%lld,"
      "\"pattern_analyses\":%lld,\"factorizations\":%lld,\"stale_factor_solves\":%lld,"
      "\"analyze_seconds\":%.4f,\"factorize_seconds\":%.4f,\"stale_factor_seconds\":%.4f,"
      "\"flip_seconds\":%.4f,\"line_search_seconds\":%.4f,\"layout_seconds\":%.4f,"
      "\"flow_seconds\":%.4f}",
      flow.Iterations, flow.CurvatureResidual, cornersExact ? "true" : "false",
      static_cast<long long>(flow.FoldedTrianglesBeforeRepair),
      static_cast<long long>(flow.PatternAnalyses), static_cast<long long>(flow.Factorizations),
      static_cast<long long>(flow.StaleFactorSolves), flow.AnalyzeSeconds, flow.FactorizeSeconds,
      flow.StaleFactorSeconds, flow.FlipSeconds, flow.LineSearchSeconds, flow.LayoutSeconds,
      flow.Seconds);
    std::printf("{\"benchmark\":\"cgal_comparison\",\"faces\":%zu,\"vertices\":%zu,\"cgal\":\"%s\","
                "\"methods\":[%s,%s,%s],\"ricci\":%s,\"ricci_over_lscm\":%.4f,"
                "\"loadavg\":[%.2f,%.2f,%.2f]}\n",
      sliced.Mesh.Triangles.size(), sliced.Mesh.Points.size(), CGAL_VERSION_STR, Json(ricci).c_str(),
      Json(dcm).c_str(), Json(lscm).c_str(), ricciDetail, ratio, load[0], load[1], load[2]);
  }
  catch (const Error& e)
  {
    std::fprintf(stderr, "tubemapCGALComparison: %s\n", e.what());
    return 1;
  }
  return 0;
}
