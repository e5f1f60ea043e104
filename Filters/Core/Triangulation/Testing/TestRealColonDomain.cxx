// SPDX-License-Identifier: BSD-3-Clause
// The target domain S2 of the real GCA colon (shared data): the boundary polygon that the
// surface part places around the untangled supine skeleton (paper 4.4), triangulated here.
// Needs the skeleton and surface parts (TUBEMAP_TRIANGULATION_HAVE_MAP_BOUNDARY, set by
// CMakeLists.txt when their headers exist) and the shared data; skipped otherwise.
#include "TriangulationChecks.h"

#ifdef TUBEMAP_TRIANGULATION_HAVE_MAP_BOUNDARY
#include "tubemapMapBoundary.h"
#include "tubemapMeshValidation.h"
#include "tubemapMidlineJSON.h"
#include "tubemapSkeletonLayout.h"
#include "tubemapTopologyRepair.h"
#endif

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

using namespace tubemap;
using namespace tubemap::tricheck;

namespace
{
#ifdef TUBEMAP_TRIANGULATION_HAVE_MAP_BOUNDARY
// Minimal legacy ASCII VTK polydata reader (POINTS and triangle POLYGONS only).
TriMesh ReadVtkTriangles(const std::string& path)
{
  std::ifstream in(path);
  TriMesh m;
  std::string word;
  while (in >> word)
  {
    if (word == "POINTS")
    {
      Index n;
      std::string type;
      in >> n >> type;
      m.Points.resize(static_cast<std::size_t>(n));
      for (Vec3& p : m.Points)
      {
        in >> p.x() >> p.y() >> p.z();
      }
    }
    else if (word == "POLYGONS")
    {
      Index cells, size;
      in >> cells >> size;
      for (Index c = 0; c < cells; ++c)
      {
        Index k;
        Triangle t;
        in >> k >> t[0] >> t[1] >> t[2];
        if (k != 3)
        {
          throw Error("not a triangle in " + path);
        }
        m.Triangles.push_back(t);
      }
    }
  }
  return m;
}

// Radius sampled on the resampled centerline, interpolated to the original midline's points.
std::vector<double> RadiusAtMidline(const Polyline3& input, const std::vector<double>& radius)
{
  std::vector<double> s(input.size(), 0.0);
  for (std::size_t i = 1; i < input.size(); ++i)
  {
    s[i] = s[i - 1] + (input[i] - input[i - 1]).norm();
  }
  std::vector<double> out(input.size());
  const double step = s.back() / static_cast<double>(radius.size() - 1);
  for (std::size_t i = 0; i < input.size(); ++i)
  {
    const double t = std::min(s[i] / step, static_cast<double>(radius.size() - 1));
    const std::size_t k = std::min(static_cast<std::size_t>(t), radius.size() - 2);
    const double a = t - static_cast<double>(k);
    out[i] = (1.0 - a) * radius[k] + a * radius[k + 1];
  }
  return out;
}
#endif

void RunRealDomain(const std::string& file)
{
  const std::string mesh = std::string(TUBEMAP_DATA_DIR) + "/gca-colon/" + file;
  const std::string midlinePath = std::string(TUBEMAP_DATA_DIR) + "/gca-colon/large_intestine_path.json";
  if (!std::ifstream(mesh) || !std::ifstream(midlinePath))
  {
    GTEST_SKIP() << "shared data gca-colon/" << file << " is absent";
  }
#ifdef TUBEMAP_TRIANGULATION_HAVE_MAP_BOUNDARY
  const TriMesh closed = RepairTopology(ValidateMesh(ReadVtkTriangles(mesh)).Mesh).Mesh;
  const Polyline3 midline = ReadMidlineJSON(midlinePath).Points;
  SkeletonLayoutOptions lo;
  lo.KeepStages = true;
  const Polyline3 centerline = ComputeSkeletonLayout(midline, {}, lo).Resampled.Points;
  const SlicedSurface sliced = SliceSurface(closed, centerline);
  const SkeletalCorrespondence corr = ComputeSkeletalCorrespondence(sliced, centerline);
  const SkeletonRadius radius = ComputeSkeletonRadius(sliced, corr, centerline);
  const SkeletonLayoutResult layout =
    ComputeSkeletonLayout(midline, RadiusAtMidline(midline, radius.Radius));
  const Polyline2 s2 =
    PlaceBoundary(layout.Final.Points, radius.Radius, MakeBoundaryLoopInput(sliced, corr)).Points;
  ASSERT_GE(s2.size(), 100u);

  const TriangulationResult r = TriangulatePolygon(s2);
  CheckOptions co;
  co.CheckQuality = true;
  co.NeckFactor = 0.5;
  CheckTriangulation(s2, r, co);
  Index bad = 0;
  for (const Triangle& t : r.Triangles)
  {
    bad += TriangleMinAngle(r.Points, t) < 20.0 ? 1 : 0;
  }
  std::printf("[ figures  ] %s: S2 boundary %zu points -> %zu triangles, %lld Steiner, min angle "
              "%.2f deg, %lld triangles below 20 deg (all near necks), %.2f ms\n",
    file.c_str(), s2.size(), r.Triangles.size(), static_cast<long long>(r.SteinerPoints),
    r.MinAngleDegrees, static_cast<long long>(bad), 1e3 * r.Seconds);
#else
  GTEST_SKIP() << "the skeleton and surface parts are not built: no real S2 boundary";
#endif
}
}

TEST(TriangulationRealColon, TargetDomain20k)
{
  RunRealDomain("large_intestine_20k.vtk");
}

TEST(TriangulationRealColon, TargetDomain100k)
{
  RunRealDomain("large_intestine_100k.vtk");
}
