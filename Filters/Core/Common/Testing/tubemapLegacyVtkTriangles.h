// SPDX-License-Identifier: BSD-3-Clause
// Test and benchmark support (header only, not part of the library): reads the POINTS and the
// triangle POLYGONS of a legacy ASCII VTK polydata file (the GCA colon files of ../shared/data)
// without VTK, so that core tests and benchmarks can use the real colon. Returns false when the
// file cannot be opened, a polygon is not a triangle, or there are no points or triangles.
#ifndef tubemapLegacyVtkTriangles_h
#define tubemapLegacyVtkTriangles_h

#include "tubemapTypes.h"

#include <cstddef>
#include <fstream>
#include <string>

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
        in >> p.x() >> p.y() >> p.z();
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
        in >> k >> t[0] >> t[1] >> t[2];
        if (k != 3)
        {
          return false;
        }
      }
    }
  }
  return !mesh.Points.empty() && !mesh.Triangles.empty();
}
}
}

#endif
