// SPDX-License-Identifier: BSD-3-Clause
// Test and benchmark support (header only): the Surface part's SlicedSurface as a conformal test
// disk, with each boundary-loop entry's side and its parameter along the strip (arc length of
// the cut path in the closed mesh for the long sides, even steps across the ends), so that
// conformal_test::RibbonPolygon can build a ribbon that corresponds vertex for vertex. Include
// it only where the Surface part is built (it needs tubemapSurfaceSlicing.h).
#ifndef tubemapSlicedSurfaceDisk_h
#define tubemapSlicedSurfaceDisk_h

#include "tubemapConformalTestMeshes.h"
#include "tubemapSurfaceSlicing.h"

#include <vector>

namespace tubemap
{
namespace conformal_test
{
// `closed`: the mesh SliceSurface cut (its CutPath indexes it). cutLength, if given, receives
// the cut path's length.
inline SlicedDisk DiskFromSlicedSurface(
  const SlicedSurface& s, const TriMesh& closed, double* cutLength = nullptr)
{
  SlicedDisk d;
  d.Mesh = s.Mesh;
  d.Loop = s.BoundaryLoop;
  d.Corners.assign(s.Corners.begin(), s.Corners.end());
  const Index nb = static_cast<Index>(d.Loop.size());
  const Index n = static_cast<Index>(s.CutPath.size());
  std::vector<double> arc(n, 0.0);
  for (Index i = 1; i < n; ++i)
  {
    arc[i] = arc[i - 1] + (closed.Points[s.CutPath[i]] - closed.Points[s.CutPath[i - 1]]).norm();
  }
  d.LoopSide.resize(nb);
  d.LoopParameter.resize(nb);
  const Index cpos[5] = { 0, n - 1, n + 2, 2 * n + 1, nb };
  for (int side = 0; side < 4; ++side)
  {
    for (Index k = cpos[side]; k < cpos[side + 1]; ++k)
    {
      d.LoopSide[k] = side;
      if (side == 0)
      {
        d.LoopParameter[k] = arc[k] / arc.back();
      }
      else if (side == 2)
      {
        d.LoopParameter[k] = arc[n - 1 - (k - (n + 2))] / arc.back();
      }
      else
      {
        d.LoopParameter[k] = static_cast<double>(k - cpos[side]) / (cpos[side + 1] - cpos[side]);
      }
    }
  }
  if (cutLength)
  {
    *cutLength = arc.back();
  }
  return d;
}
}
}

#endif
