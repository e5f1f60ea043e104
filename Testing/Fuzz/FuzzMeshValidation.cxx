// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target for mesh validation (Surface/tubemapMeshValidation.h) and, for a cleaned
// closed mesh of genus > 0, topology repair (Surface/tubemapTopologyRepair.h).
//
// Input bytes:
//   byte 0: flags. bit 0: points as raw doubles (24 bytes; NaN/Inf/huge occur), else 3 signed
//           bytes / 4 (a coarse grid: many exact and near duplicates, zero-area triangles);
//           bit 1: 16-bit triangle indices (else 8-bit); both are signed, so negative and
//           out-of-range ids occur; bits 2-6 switch off merging, degenerate dropping,
//           duplicate dropping, unreferenced-point removal, reorientation; bit 7: merge
//           tolerance 0 (exact copies only).
//   byte 1: number of points (0-255); then the points; the rest: triangles.
// Properties checked (a violation aborts: a finding): the report's counts match the cleaned
// mesh, every cleaned triangle has three distinct in-range ids, PointMap has one in-range
// entry per input point, cleaned points are finite when unreferenced ones are removed, an
// empty or non-finite input is described as unusable, and a repaired mesh has genus 0.
// tubemap::Error is a normal outcome.
#include "FuzzCommon.h"

#include "tubemapError.h"
#include "tubemapMeshValidation.h"
#include "tubemapTopologyRepair.h"

#include <cmath>
#include <set>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  using namespace tubemap;
  tubemap_fuzz::ByteReader in(data, size);
  const std::uint8_t flags = in.U8();
  const bool rawPoints = flags & 1;
  const bool wideIds = flags & 2;
  MeshValidationOptions options;
  options.MergeDuplicatePoints = !(flags & 4);
  options.DropDegenerateTriangles = !(flags & 8);
  options.DropDuplicateTriangles = !(flags & 16);
  options.RemoveUnreferencedPoints = !(flags & 32);
  options.Reorient = !(flags & 64);
  if (flags & 128)
  {
    options.MergeTolerance = 0.0;
  }

  TriMesh mesh;
  const int n = in.U8();
  for (int i = 0; i < n; ++i)
  {
    if (rawPoints)
    {
      const double x = in.F64(), y = in.F64(), z = in.F64();
      mesh.Points.emplace_back(x, y, z);
    }
    else
    {
      const double x = in.I8() / 4.0, y = in.I8() / 4.0, z = in.I8() / 4.0;
      mesh.Points.emplace_back(x, y, z);
    }
  }
  const std::size_t idBytes = wideIds ? 2 : 1;
  while (in.Left() >= 3 * idBytes && mesh.Triangles.size() < 4096)
  {
    Triangle t;
    for (auto& id : t)
    {
      id = wideIds ? Index(in.I16()) : Index(in.I8());
    }
    mesh.Triangles.push_back(t);
  }

  bool anyNonFinite = false;
  for (const Vec3& p : mesh.Points)
  {
    anyNonFinite = anyNonFinite || !p.allFinite();
  }

  MeshValidation v;
  try
  {
    v = ValidateMesh(mesh, options);
  }
  catch (const Error&)
  {
    return 0;
  }
  const MeshReport& r = v.Report;
  const Index np = Index(v.Mesh.Points.size());
  FUZZ_REQUIRE(r.InputPoints == Index(mesh.Points.size()), "%lld", (long long)r.InputPoints);
  FUZZ_REQUIRE(r.InputTriangles == Index(mesh.Triangles.size()), "%lld",
    (long long)r.InputTriangles);
  FUZZ_REQUIRE(r.Points == np, "report %lld, mesh %lld", (long long)r.Points, (long long)np);
  FUZZ_REQUIRE(r.Triangles == Index(v.Mesh.Triangles.size()), "report %lld, mesh %zu",
    (long long)r.Triangles, v.Mesh.Triangles.size());
  FUZZ_REQUIRE(v.PointMap.size() == mesh.Points.size(), "PointMap has %zu entries",
    v.PointMap.size());
  for (Index m : v.PointMap)
  {
    FUZZ_REQUIRE(m >= -1 && m < np, "PointMap entry %lld of %lld", (long long)m, (long long)np);
  }
  std::vector<char> used(std::size_t(np), 0);
  for (const Triangle& t : v.Mesh.Triangles)
  {
    for (Index id : t)
    {
      FUZZ_REQUIRE(id >= 0 && id < np, "cleaned id %lld of %lld points", (long long)id,
        (long long)np);
      used[std::size_t(id)] = 1;
    }
    if (options.DropDegenerateTriangles)
    {
      FUZZ_REQUIRE(t[0] != t[1] && t[1] != t[2] && t[0] != t[2], "repeated id kept");
    }
  }
  if (options.RemoveUnreferencedPoints)
  {
    for (Index i = 0; i < np; ++i)
    {
      FUZZ_REQUIRE(used[std::size_t(i)], "unreferenced point %lld kept", (long long)i);
      FUZZ_REQUIRE(v.Mesh.Points[std::size_t(i)].allFinite(), "non-finite point %lld kept",
        (long long)i);
    }
  }
  FUZZ_REQUIRE(r.Genus >= -1, "genus %lld", (long long)r.Genus);
  FUZZ_REQUIRE(r.BoundaryEdges >= 0 && r.BoundaryEdges <= r.Edges, "%lld boundary of %lld",
    (long long)r.BoundaryEdges, (long long)r.Edges);
  const std::string problems = DescribeMeshProblems(r);
  FUZZ_REQUIRE(np > 0 || !problems.empty(), "an empty mesh is described as usable");
  FUZZ_REQUIRE(!anyNonFinite || !problems.empty(), "a NaN mesh is described as usable");
  (void)FormatMeshReport(r);

  // A usable closed mesh with handles: repair must reach genus 0 or refuse with an Error.
  if (DescribeMeshProblems(r, false).empty() && r.Genus > 0 && options.RemoveUnreferencedPoints &&
    options.Reorient && options.DropDegenerateTriangles)
  {
    try
    {
      const TopologyRepair rep = RepairTopology(v.Mesh);
      FUZZ_REQUIRE(rep.GenusAfter == 0, "repair left genus %lld", (long long)rep.GenusAfter);
      const MeshValidation again = ValidateMesh(rep.Mesh);
      FUZZ_REQUIRE(again.Report.Genus == 0, "repaired mesh validates to genus %lld",
        (long long)again.Report.Genus);
    }
    catch (const Error&)
    {
    }
  }
  return 0;
}
