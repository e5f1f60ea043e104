// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapWallCoverage.h"

#include "tubemapError.h"
#include "tubemapReadingNumber.h"
#include "tubemapPointGrid.h"
#include "tubemapThreads.h"
#include "tubemapTriangleBVH.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <utility>

namespace tubemap
{
namespace reading
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

Index Find(std::vector<Index>& parent, Index x)
{
  while (parent[static_cast<size_t>(x)] != x)
  {
    parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
    x = parent[static_cast<size_t>(x)];
  }
  return x;
}

void CheckCamera(const CameraFrame& c, const char* path, size_t i)
{
  const std::string where = std::string(path) + " camera " + std::to_string(i);
  if (!c.Position.allFinite() || !c.Direction.allFinite() ||
    std::fabs(c.Direction.norm() - 1.0) > 1e-6)
  {
    throw Error(where + " has a non-finite position or a non-unit view direction");
  }
  if (!(c.FieldOfViewDegrees > 0 && c.FieldOfViewDegrees < 180))
  {
    throw Error(where + " has a field of view outside (0, 180) degrees: " +
      Number(c.FieldOfViewDegrees));
  }
}
}

bool InViewIgnoringOcclusion(
  const CameraFrame& c, const Vec3& q, const Vec3& n, double viewDistance)
{
  const Vec3 v = q - c.Position;
  const double dist = v.norm();
  if (!(dist > 0) || dist > viewDistance || v.dot(n) >= 0)
  {
    return false;
  }
  return v.dot(c.Direction) >= dist * std::cos(0.5 * c.FieldOfViewDegrees * Pi / 180.0);
}

WallFaces ComputeWallFaces(const TriMesh& wall, const Polyline3& insidePoints)
{
  const size_t n = wall.Triangles.size();
  const Index np = static_cast<Index>(wall.Points.size());
  WallFaces w;
  w.Centroids.resize(n);
  w.Normals.resize(n);
  w.Areas.resize(n);
  for (size_t t = 0; t < n; ++t)
  {
    const Triangle& tri = wall.Triangles[t];
    for (Index v : tri)
    {
      if (v < 0 || v >= np)
      {
        throw Error("wall triangle " + std::to_string(t) + " refers to point " +
          std::to_string(v) + " of " + std::to_string(np));
      }
    }
    const Vec3& a = wall.Points[static_cast<size_t>(tri[0])];
    const Vec3& b = wall.Points[static_cast<size_t>(tri[1])];
    const Vec3& c = wall.Points[static_cast<size_t>(tri[2])];
    if (!a.allFinite() || !b.allFinite() || !c.allFinite())
    {
      throw Error("wall triangle " + std::to_string(t) + " has a non-finite point");
    }
    const Vec3 cr = (b - a).cross(c - a);
    w.Areas[t] = 0.5 * cr.norm();
    w.Normals[t] = cr.norm() > 0 ? Vec3(cr.normalized()) : Vec3::Zero();
    w.Centroids[t] = (a + b + c) / 3.0;
  }
  if (!insidePoints.empty())
  {
    const PointGrid grid(insidePoints);
    double facing = 0;
    for (size_t t = 0; t < n; ++t)
    {
      const Index k = grid.Nearest(w.Centroids[t]);
      const double s = (insidePoints[static_cast<size_t>(k)] - w.Centroids[t]).dot(w.Normals[t]);
      facing += s > 0 ? w.Areas[t] : (s < 0 ? -w.Areas[t] : 0.0);
    }
    if (facing < 0)
    {
      for (Vec3& v : w.Normals)
      {
        v = -v;
      }
    }
  }
  return w;
}

CoverageResult ComputeWallCoverage(const TriMesh& wall, const CameraPath& antegrade,
  const CameraPath& retrograde, const CoverageOptions& options,
  const std::vector<Index>& vertexIdentity)
{
  const auto start = std::chrono::steady_clock::now();
  const Index nf = static_cast<Index>(wall.Triangles.size());
  if (nf == 0)
  {
    throw Error("the wall has no faces");
  }
  if (!(options.ViewDistanceMM > 0) || !std::isfinite(options.ViewDistanceMM))
  {
    throw Error("view distance must be positive, got " + Number(options.ViewDistanceMM));
  }
  if (!(options.MinPatchAreaMM2 >= 0))
  {
    throw Error("minimum patch area must be >= 0, got " + Number(options.MinPatchAreaMM2));
  }
  if (!vertexIdentity.empty() && vertexIdentity.size() != wall.Points.size())
  {
    throw Error("vertex identity has " + std::to_string(vertexIdentity.size()) +
      " entries for " + std::to_string(wall.Points.size()) + " wall points");
  }
  // All cameras in one list: antegrade first.
  std::vector<const CameraFrame*> cams;
  std::vector<std::uint8_t> bitOf;
  for (const CameraPath* p : { &antegrade, &retrograde })
  {
    for (size_t i = 0; i < p->Frames.size(); ++i)
    {
      CheckCamera(p->Frames[i], p == &antegrade ? "antegrade" : "retrograde", i);
      cams.push_back(&p->Frames[i]);
      bitOf.push_back(p == &antegrade ? SeenAntegrade : SeenRetrograde);
    }
  }
  if (cams.empty())
  {
    throw Error("no camera: both fly-through paths are empty");
  }
  Polyline3 positions;
  positions.reserve(cams.size());
  for (const CameraFrame* c : cams)
  {
    positions.push_back(c->Position);
  }
  const WallFaces faces = ComputeWallFaces(wall, positions);
  const TriangleBVH bvh(wall.Points, wall.Triangles);
  const PointGrid grid(positions);
  std::vector<double> cosHalf(cams.size());
  for (size_t i = 0; i < cams.size(); ++i)
  {
    cosHalf[i] = std::cos(0.5 * cams[i]->FieldOfViewDegrees * Pi / 180.0);
  }
  const bool hasAnte = !antegrade.Frames.empty(), hasRetro = !retrograde.Frames.empty();
  const std::uint8_t all = (hasAnte ? SeenAntegrade : 0) | (hasRetro ? SeenRetrograde : 0);

  CoverageResult r;
  r.State.assign(static_cast<size_t>(nf), Unseen);
  const double D = options.ViewDistanceMM;
  std::atomic<Index> next(0), rays(0);
  const Index chunk = 256;
  auto work = [&]() {
    std::vector<Index> cand;
    Index myRays = 0;
    for (;;)
    {
      const Index begin = next.fetch_add(chunk);
      if (begin >= nf)
      {
        break;
      }
      const Index end = std::min(nf, begin + chunk);
      for (Index f = begin; f < end; ++f)
      {
        const Vec3& q = faces.Centroids[static_cast<size_t>(f)];
        const Vec3& n = faces.Normals[static_cast<size_t>(f)];
        if (faces.Areas[static_cast<size_t>(f)] <= 0)
        {
          continue; // a degenerate face has no front side; it is counted with zero area
        }
        cand.clear();
        grid.WithinRadius(q, D, cand);
        std::uint8_t state = Unseen;
        for (Index k : cand)
        {
          const std::uint8_t bit = bitOf[static_cast<size_t>(k)];
          if (state & bit)
          {
            continue;
          }
          const CameraFrame& c = *cams[static_cast<size_t>(k)];
          const Vec3 v = q - c.Position;
          const double dist = v.norm();
          if (!(dist > 0) || dist > D || v.dot(n) >= 0 ||
            v.dot(c.Direction) < dist * cosHalf[static_cast<size_t>(k)])
          {
            continue;
          }
          ++myRays;
          if (!bvh.SegmentBlocked(c.Position, q, f))
          {
            state |= bit;
            if (state == all)
            {
              break;
            }
          }
        }
        r.State[static_cast<size_t>(f)] = state;
      }
    }
    rays += myRays;
  };
  RunOnThreads(WorkerThreadCount(options.Threads), work);
  r.RaysCast = rays.load();

  for (Index f = 0; f < nf; ++f)
  {
    const double a = faces.Areas[static_cast<size_t>(f)];
    const std::uint8_t s = r.State[static_cast<size_t>(f)];
    r.TotalArea += a;
    r.AreaAntegrade += (s & SeenAntegrade) ? a : 0.0;
    r.AreaRetrograde += (s & SeenRetrograde) ? a : 0.0;
    r.AreaEither += s ? a : 0.0;
    r.AreaBoth += s == SeenBoth ? a : 0.0;
  }
  if (r.TotalArea > 0)
  {
    r.FractionAntegrade = r.AreaAntegrade / r.TotalArea;
    r.FractionRetrograde = r.AreaRetrograde / r.TotalArea;
    r.FractionEither = r.AreaEither / r.TotalArea;
    r.FractionBoth = r.AreaBoth / r.TotalArea;
  }

  // Unseen patches: union of unseen faces across shared (identified) edges.
  std::vector<std::pair<std::pair<Index, Index>, Index>> edges;
  edges.reserve(static_cast<size_t>(3 * nf));
  auto id = [&](Index v) { return vertexIdentity.empty() ? v : vertexIdentity[static_cast<size_t>(v)]; };
  for (Index f = 0; f < nf; ++f)
  {
    if (r.State[static_cast<size_t>(f)] != Unseen)
    {
      continue;
    }
    const Triangle& t = wall.Triangles[static_cast<size_t>(f)];
    for (int e = 0; e < 3; ++e)
    {
      const Index a = id(t[e]), b = id(t[(e + 1) % 3]);
      edges.push_back({ { std::min(a, b), std::max(a, b) }, f });
    }
  }
  std::sort(edges.begin(), edges.end());
  std::vector<Index> parent(static_cast<size_t>(nf));
  std::iota(parent.begin(), parent.end(), Index(0));
  for (size_t i = 1; i < edges.size(); ++i)
  {
    if (edges[i].first == edges[i - 1].first)
    {
      const Index a = Find(parent, edges[i].second), b = Find(parent, edges[i - 1].second);
      if (a != b)
      {
        parent[static_cast<size_t>(std::max(a, b))] = std::min(a, b);
      }
    }
  }
  std::vector<Index> patchOf(static_cast<size_t>(nf), -1);
  for (Index f = 0; f < nf; ++f)
  {
    if (r.State[static_cast<size_t>(f)] != Unseen)
    {
      continue;
    }
    const Index root = Find(parent, f);
    if (patchOf[static_cast<size_t>(root)] < 0)
    {
      patchOf[static_cast<size_t>(root)] = static_cast<Index>(r.Patches.size());
      r.Patches.emplace_back();
    }
    UnseenPatch& p = r.Patches[static_cast<size_t>(patchOf[static_cast<size_t>(root)])];
    p.Faces.push_back(f);
    p.Area += faces.Areas[static_cast<size_t>(f)];
  }
  r.Patches.erase(std::remove_if(r.Patches.begin(), r.Patches.end(),
                    [&](const UnseenPatch& p) { return p.Area < options.MinPatchAreaMM2 || p.Area <= 0; }),
    r.Patches.end());
  std::stable_sort(r.Patches.begin(), r.Patches.end(),
    [](const UnseenPatch& a, const UnseenPatch& b) { return a.Area > b.Area; });

  std::vector<std::pair<double, Index>> order(cams.size());
  for (UnseenPatch& p : r.Patches)
  {
    Vec3 c = Vec3::Zero();
    for (Index f : p.Faces)
    {
      c += faces.Areas[static_cast<size_t>(f)] * faces.Centroids[static_cast<size_t>(f)];
    }
    c /= p.Area;
    double best = std::numeric_limits<double>::infinity();
    for (Index f : p.Faces)
    {
      const double d = (faces.Centroids[static_cast<size_t>(f)] - c).squaredNorm();
      if (d < best)
      {
        best = d;
        p.Face = f;
      }
    }
    p.Position = faces.Centroids[static_cast<size_t>(p.Face)];
    const Vec3& n = faces.Normals[static_cast<size_t>(p.Face)];
    for (size_t k = 0; k < cams.size(); ++k)
    {
      order[k] = { (cams[k]->Position - p.Position).norm(), static_cast<Index>(k) };
    }
    std::sort(order.begin(), order.end());
    Index chosen = order.front().second;
    p.LineOfSight = false;
    for (const auto& [dist, k] : order)
    {
      if (dist > D)
      {
        break;
      }
      const CameraFrame& cam = *cams[static_cast<size_t>(k)];
      if ((cam.Position - p.Position).dot(n) > 0 && !bvh.SegmentBlocked(cam.Position, p.Position, p.Face))
      {
        chosen = k;
        p.LineOfSight = true;
        break;
      }
    }
    const CameraFrame& from = *cams[static_cast<size_t>(chosen)];
    p.Camera = from;
    const Vec3 aim = p.Position - from.Position;
    if (aim.norm() > 0)
    {
      p.Camera.Direction = aim.normalized();
      Vec3 up = from.Up - from.Up.dot(p.Camera.Direction) * p.Camera.Direction;
      p.Camera.Up = up.norm() > 1e-6 ? Vec3(up.normalized()) : Vec3(p.Camera.Direction.unitOrthogonal());
    }
    p.CameraAntegrade = bitOf[static_cast<size_t>(chosen)] == SeenAntegrade;
    p.CameraIndex = p.CameraAntegrade ? chosen : chosen - static_cast<Index>(antegrade.Frames.size());
  }
  r.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}
}
}
