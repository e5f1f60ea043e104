// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapEndoluminalView.h"

#include "tubemapError.h"
#include "tubemapReadingNumber.h"
#include "tubemapThreads.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <string>

namespace tubemap
{
namespace reading
{
std::vector<std::uint8_t> RenderEndoluminalView(
  const MapVolume& ct, const CameraFrame& camera, const EndoluminalViewOptions& o)
{
  if (ct.Empty())
  {
    throw Error("endoluminal view: no CT volume");
  }
  if (o.Size < 8 || o.Size > 8192)
  {
    throw Error("endoluminal view size must be in [8, 8192], got " + std::to_string(o.Size));
  }
  if (!(o.MaxDepthMM > 0) || !std::isfinite(o.MaxDepthMM))
  {
    throw Error("endoluminal view depth must be positive, got " + Number(o.MaxDepthMM));
  }
  const Vec3& d = camera.Direction;
  const Vec3& u = camera.Up;
  if (!camera.Position.allFinite() || !d.allFinite() || !u.allFinite() ||
    std::fabs(d.norm() - 1) > 1e-6 || std::fabs(u.norm() - 1) > 1e-6)
  {
    throw Error("endoluminal view: the camera's position, direction or up is not finite or not unit");
  }
  if (!(camera.FieldOfViewDegrees > 0 && camera.FieldOfViewDegrees < 180))
  {
    throw Error("endoluminal view: field of view must be in (0, 180), got " + Number(camera.FieldOfViewDegrees));
  }
  const Vec3 up = (u - u.dot(d) * d).normalized();
  const Vec3 right = d.cross(up);
  const double half = std::tan(0.5 * camera.FieldOfViewDegrees * 3.14159265358979323846 / 180.0);
  const double h = 0.5 * ct.MinSpacing();
  const int n = o.Size;
  std::vector<std::uint8_t> rgba(static_cast<size_t>(n) * static_cast<size_t>(n) * 4, 0);
  std::atomic<int> nextRow(0);
  auto work = [&]() {
    for (int row = nextRow++; row < n; row = nextRow++)
    {
      for (int col = 0; col < n; ++col)
      {
        const double x = (2.0 * (col + 0.5) / n - 1.0) * half;
        const double y = (1.0 - 2.0 * (row + 0.5) / n) * half;
        const Vec3 dir = (d + x * right + y * up).normalized();
        std::uint8_t* px = &rgba[(static_cast<size_t>(row) * static_cast<size_t>(n) + static_cast<size_t>(col)) * 4];
        px[3] = 255;
        double prev = std::numeric_limits<double>::quiet_NaN();
        for (double t = 0; t <= o.MaxDepthMM; t += h)
        {
          const Vec3 p = camera.Position + t * dir;
          if (!ct.Contains(p))
          {
            break;
          }
          const double f = ct.Sample(p);
          if (prev < o.IsoValueHU && f >= o.IsoValueHU)
          {
            const double w = (o.IsoValueHU - prev) / (f - prev);
            const Vec3 hit = camera.Position + (t - h + w * h) * dir;
            Vec3 g = -ct.Gradient(hit);
            const double c = g.norm() > 0 ? std::fabs(g.normalized().dot(-dir)) : 1.0;
            const Vec3 colour = o.SurfaceColor * (0.15 + 0.75 * c) + Vec3::Constant(0.25 * std::pow(c, 24));
            for (int k = 0; k < 3; ++k)
            {
              px[k] = static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(colour[k], 0.0, 1.0)));
            }
            break;
          }
          prev = f;
        }
      }
    }
  };
  RunOnThreads(WorkerThreadCount(o.Threads), work);
  return rgba;
}
}
}
