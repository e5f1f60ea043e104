// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapMapCorrespondence.h"

#include "tubemapError.h"
#include "tubemapThreads.h"

#include <algorithm>
#include <atomic>
#include <cmath>

namespace tubemap
{
namespace
{
constexpr double kCutSpreadFactor = 10.0; // (u, v) spread over 3D spread that marks the cut
constexpr double kCutSpreadSlack = 10.0;  // mm
constexpr std::size_t kChunk = 1024;      // vertices a worker takes at a time
}

double MapCorrespondence::ValidFraction() const
{
  if (this->Valid.empty())
  {
    return 0.0;
  }
  const auto n = std::count(this->Valid.begin(), this->Valid.end(), static_cast<unsigned char>(1));
  return static_cast<double>(n) / static_cast<double>(this->Valid.size());
}

MapCorrespondence CorrespondMapVertices(const SupineProneRegistration& registration,
  RegistrationDirection direction, const Polyline3& vertices, const MapNavigation& other,
  const MapCorrespondenceOptions& options)
{
  if (!(options.MaxWallDistance >= 0.0))
  {
    throw Error("map correspondence: MaxWallDistance must be >= 0");
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::size_t n = vertices.size();
  MapCorrespondence c;
  c.Position3D.assign(n, Vec3::Constant(nan));
  c.MapPosition.assign(n, Vec2::Constant(nan));
  c.WallDistance.assign(n, nan);
  c.Valid.assign(n, 0);
  const bool toProne = direction == RegistrationDirection::SupineToProne;
  std::atomic<std::size_t> next{ 0 };
  // Predict, PredictSupine and SurfaceToMap are const and keep no state: safe on threads.
  RunOnThreads(WorkerThreadCount(options.Threads), [&]() {
    for (std::size_t b = next.fetch_add(kChunk); b < n; b = next.fetch_add(kChunk))
    {
      for (std::size_t i = b; i < std::min(n, b + kChunk); ++i)
      {
        const Vec3 carried =
          toProne ? registration.Predict(vertices[i]) : registration.PredictSupine(vertices[i]);
        const MapNavigationHit h = other.SurfaceToMap(carried);
        c.WallDistance[i] = h.Distance;
        if (h.Valid && h.Distance <= options.MaxWallDistance)
        {
          c.Position3D[i] = h.Surface;
          c.MapPosition[i] = h.Map;
          c.Valid[i] = 1;
        }
      }
    }
  });
  return c;
}

MapToMapHit CarryMapPoint(const MapNavigationHit& own, const std::vector<Triangle>& triangles,
  const MapCorrespondence& correspondence)
{
  MapToMapHit out;
  if (!own.Valid || own.Triangle < 0 || static_cast<std::size_t>(own.Triangle) >= triangles.size())
  {
    return out;
  }
  const Triangle& t = triangles[static_cast<std::size_t>(own.Triangle)];
  for (Index v : t)
  {
    if (v < 0 || static_cast<std::size_t>(v) >= correspondence.Valid.size() ||
      correspondence.MapPosition.size() != correspondence.Valid.size() ||
      correspondence.Position3D.size() != correspondence.Valid.size())
    {
      throw Error("map correspondence: a triangle indexes past the correspondence's vertices");
    }
    if (!correspondence.Valid[static_cast<std::size_t>(v)])
    {
      return out;
    }
  }
  Vec2 uv = Vec2::Zero();
  Vec3 xyz = Vec3::Zero();
  double spread2 = 0.0, spread3 = 0.0;
  int heaviest = 0;
  for (int k = 0; k < 3; ++k)
  {
    const std::size_t a = static_cast<std::size_t>(t[static_cast<std::size_t>(k)]);
    uv += own.Barycentric[k] * correspondence.MapPosition[a];
    xyz += own.Barycentric[k] * correspondence.Position3D[a];
    if (own.Barycentric[k] > own.Barycentric[heaviest])
    {
      heaviest = k;
    }
    const std::size_t b = static_cast<std::size_t>(t[static_cast<std::size_t>((k + 1) % 3)]);
    spread2 = std::max(spread2, (correspondence.MapPosition[a] - correspondence.MapPosition[b]).norm());
    spread3 = std::max(spread3, (correspondence.Position3D[a] - correspondence.Position3D[b]).norm());
  }
  if (spread2 > kCutSpreadFactor * spread3 + kCutSpreadSlack)
  {
    uv = correspondence.MapPosition[static_cast<std::size_t>(t[static_cast<std::size_t>(heaviest)])];
    out.AcrossCut = true;
  }
  out.Valid = true;
  out.OtherMap = uv;
  out.OtherSurface = xyz;
  return out;
}
}
