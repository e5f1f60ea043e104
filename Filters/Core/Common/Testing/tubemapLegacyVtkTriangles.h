// SPDX-License-Identifier: BSD-3-Clause
// Test and benchmark support (header only, not part of the library): reads the POINTS and the
// triangle POLYGONS of a legacy ASCII VTK polydata file (the GCA colon files of ../shared/data)
// without VTK, so that core tests and benchmarks can use the real colon. Returns false when the
// file cannot be opened or is truncated, a polygon is not a triangle, or there are no points or
// triangles. Also RadiusAtInputPoints, which the layout tests on the real midline need.
#ifndef tubemapLegacyVtkTriangles_h
#define tubemapLegacyVtkTriangles_h

#include "tubemapTypes.h"

#include <algorithm>
#include <cstddef>
#include <fstream>
#include <string>
#include <vector>

namespace tubemap
{
namespace test_support
{
inline bool ReadLegacyVtkTriangles(const std::string& path, TriMesh& mesh)
{
  std::ifstream in(path);
  if (!in)
  {
    return false;
  }
  mesh = TriMesh();
  std::string word;
  while (in >> word)
  {
    if (word == "POINTS")
    {
      std::size_t n = 0;
      in >> n >> word;
      mesh.Points.resize(n);
      for (Vec3& p : mesh.Points)
      {
        if (!(in >> p.x() >> p.y() >> p.z()))
        {
          return false;
        }
      }
    }
    else if (word == "POLYGONS")
    {
      std::size_t n = 0, total = 0;
      in >> n >> total;
      mesh.Triangles.resize(n);
      for (Triangle& t : mesh.Triangles)
      {
        int k = 0;
        if (!(in >> k) || k != 3 || !(in >> t[0] >> t[1] >> t[2]))
        {
          return false;
        }
      }
    }
  }
  return !mesh.Points.empty() && !mesh.Triangles.empty();
}

// A radius given per point of a centerline resampled at equal arc-length steps along `input`
// (first and last points kept), interpolated back to the input's own points: what a chain that
// resamples its input needs to reproduce the radius on its resampled points.
inline std::vector<double> RadiusAtInputPoints(
  const Polyline3& input, const std::vector<double>& radius)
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
}
}

#endif
