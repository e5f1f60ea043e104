// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapAutoView.h"

#include "tubemapSelfIntersections.h"
#include "tubemapConstants.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace tubemap
{
namespace
{
// Sum of radius overlaps between non-neighbouring points (see header), with a point grid.
double Overlap(const Polyline2& p, const std::vector<double>& radius, double defaultRadius,
  const std::vector<double>& arc, double factor)
{
  const Index n = static_cast<Index>(p.size());
  double rmax = defaultRadius;
  if (!radius.empty())
  {
    rmax = *std::max_element(radius.begin(), radius.end());
  }
  if (!(rmax > 0.0) || n < 2)
  {
    return 0.0;
  }
  auto r = [&](Index i) { return radius.empty() ? defaultRadius : radius[i]; };
  Vec2 lo = p[0], hi = p[0];
  for (const Vec2& q : p)
  {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  double cell = 2.0 * rmax;
  const double w = hi.x() - lo.x(), h = hi.y() - lo.y();
  cell = std::max({ cell, std::sqrt(w * h / (4.0 * n)), std::max(w, h) / (4.0 * n) });
  const int nx = static_cast<int>(std::min(w / cell, 4.0 * n)) + 1;
  const int ny = static_cast<int>(std::min(h / cell, 4.0 * n)) + 1;
  auto clampCell = [](double v, int count) {
    return v > 0.0 ? static_cast<int>(std::min(v, static_cast<double>(count - 1))) : 0;
  };
  auto cx = [&](double x) { return clampCell((x - lo.x()) / cell, nx); };
  auto cy = [&](double y) { return clampCell((y - lo.y()) / cell, ny); };
  // Counting sort of the points into cells.
  std::vector<Index> start(static_cast<std::size_t>(nx) * ny + 1, 0);
  std::vector<int> cellOf(n);
  for (Index i = 0; i < n; ++i)
  {
    cellOf[i] = cy(p[i].y()) * nx + cx(p[i].x());
    ++start[cellOf[i] + 1];
  }
  for (std::size_t c = 1; c < start.size(); ++c)
  {
    start[c] += start[c - 1];
  }
  std::vector<Index> order(n);
  {
    std::vector<Index> fill(start.begin(), start.end() - 1);
    for (Index i = 0; i < n; ++i)
    {
      order[fill[cellOf[i]]++] = i;
    }
  }
  double total = 0.0;
  for (Index i = 0; i < n; ++i)
  {
    const int x = cellOf[i] % nx, y = cellOf[i] / nx;
    const double ri = r(i);
    for (int yy = std::max(0, y - 1); yy <= std::min(ny - 1, y + 1); ++yy)
    {
      for (int xx = std::max(0, x - 1); xx <= std::min(nx - 1, x + 1); ++xx)
      {
        const int c = yy * nx + xx;
        for (Index k = start[c]; k < start[c + 1]; ++k)
        {
          const Index j = order[k];
          if (j <= i)
          {
            continue;
          }
          const double rr = ri + r(j);
          if (std::abs(arc[j] - arc[i]) <= factor * rr)
          {
            continue;
          }
          const double d = (p[j] - p[i]).norm();
          if (d < rr)
          {
            total += rr - d;
          }
        }
      }
    }
  }
  return total;
}

Vec3 Perpendicular(const Vec3& d)
{
  Eigen::Index axis = 0;
  d.cwiseAbs().minCoeff(&axis);
  return d.cross(Vec3::Unit(axis)).normalized();
}
}

ViewScore ScoreView(const Skeleton3& skeleton, const ViewPlane& plane, double defaultRadius,
  double neighbourArcFactor)
{
  ValidateSkeleton(skeleton, "centerline");
  RequireAtLeast(defaultRadius, 0.0, "view score", "default radius");
  RequireAtLeast(neighbourArcFactor, 0.0, "view score", "neighbour arc factor");
  const Polyline2 p = ProjectPoints(skeleton.Points, plane);
  ViewScore s;
  s.Intersections = CountSelfIntersections(p);
  s.Overlap = Overlap(p, skeleton.Radius, defaultRadius, skeleton.ArcLength, neighbourArcFactor);
  s.ProjectedLength = PolylineLength(p);
  return s;
}

AutoViewResult FindBestViewPlane(
  const Skeleton3& skeleton, const AutoViewOptions& options, const ProgressCallback& progress)
{
  ValidateSkeleton(skeleton, "centerline");
  if (options.Directions < 1 || options.Candidates < 1 || options.MaxEvaluations < 1)
  {
    throw Error("automatic view: Directions, Candidates and MaxEvaluations must be >= 1");
  }
  RequireAbove(options.MinStepDegrees, 0.0, "automatic view", "MinStepDegrees");
  const Vec3 pref = options.PreferredViewDirection;
  if (!pref.allFinite() || !(pref.norm() > 0.0))
  {
    throw Error("automatic view: preferred view direction is zero or non-finite");
  }
  // Validates the hint once (throws for a zero one).
  ViewPlaneFromDirection(pref, options.UpHint);

  const Vec3 axis = pref.normalized();
  const Vec3 e1 = Perpendicular(axis);
  const Vec3 e2 = axis.cross(e1);
  Index evaluations = 0;
  const double budget = static_cast<double>(
    std::min<Index>(options.MaxEvaluations, options.Directions + 40 * options.Candidates));
  auto score = [&](const Vec3& d) {
    ++evaluations;
    if (evaluations % 16 == 0)
    {
      ReportProgress(progress, std::min(1.0, evaluations / budget));
    }
    return ScoreView(skeleton, ViewPlaneFromDirection(d, options.UpHint), options.DefaultRadius,
      options.NeighbourArcFactor);
  };

  struct Candidate
  {
    Vec3 D;
    ViewScore S;
  };
  std::vector<Candidate> lattice;
  const double golden = Pi * (3.0 - std::sqrt(5.0));
  const int nd = options.Directions;
  for (int i = 0; i < nd && evaluations < options.MaxEvaluations; ++i)
  {
    const double z = 1.0 - (i + 0.5) / nd; // (0, 1): the half sphere around `axis`
    const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = golden * i;
    const Vec3 d = (z * axis + rho * std::cos(phi) * e1 + rho * std::sin(phi) * e2).normalized();
    lattice.push_back({ d, score(d) });
  }
  std::stable_sort(lattice.begin(), lattice.end(),
    [](const Candidate& a, const Candidate& b) { return a.S < b.S; });

  Candidate best = lattice.front();
  const double startStep = std::sqrt(2.0 * Pi / nd);
  const double minStep = options.MinStepDegrees * Pi / 180.0;
  const int nc = std::min<int>(options.Candidates, static_cast<int>(lattice.size()));
  for (int c = 0; c < nc; ++c)
  {
    Candidate cur = lattice[c];
    double step = startStep;
    while (step >= minStep && evaluations < options.MaxEvaluations)
    {
      const Vec3 t1 = Perpendicular(cur.D);
      const Vec3 t2 = cur.D.cross(t1);
      bool moved = false;
      for (int k = 0; k < 8 && evaluations < options.MaxEvaluations; ++k)
      {
        const double a = k * Pi / 4.0;
        const Vec3 d =
          (cur.D + std::tan(step) * (std::cos(a) * t1 + std::sin(a) * t2)).normalized();
        const ViewScore s = score(d);
        if (s < cur.S)
        {
          cur = { d, s };
          moved = true;
        }
      }
      if (!moved)
      {
        step *= 0.5;
      }
    }
    if (cur.S < best.S)
    {
      best = cur;
    }
  }
  AutoViewResult result;
  result.ViewDirection = best.D.dot(pref) < 0.0 ? Vec3(-best.D) : best.D;
  result.Plane = ViewPlaneFromDirection(result.ViewDirection, options.UpHint);
  result.Score = best.S;
  result.Evaluations = evaluations;
  ReportProgress(progress, 1.0);
  return result;
}
}
