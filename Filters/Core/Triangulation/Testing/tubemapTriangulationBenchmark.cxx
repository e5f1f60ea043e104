// SPDX-License-Identifier: BSD-3-Clause
// Not a test: times the triangulator on 1000- and 4000-point 1400 x 30 mm ribbons.
//   tubemapTriangulationBenchmark [repeats]
#include "TriangulationTestPolygons.h"
#include "tubemapConstrainedDelaunay.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

using namespace tubemap;

int main(int argc, char** argv)
{
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  for (int n : { 1000, 2000, 4000 })
  {
    const Polyline2 p = testpoly::Ribbon(1400.0, 30.0, n, 11u);
    for (int refine = 0; refine < 2; ++refine)
    {
      TriangulationOptions o;
      o.Refine = refine != 0;
      double best = 1e300;
      TriangulationResult r;
      for (int k = 0; k < repeats; ++k)
      {
        r = TriangulatePolygon(p, o);
        best = std::min(best, r.Seconds);
      }
      std::printf("ribbon n=%5d refine=%d: %8.2f ms (best of %d), %6zu triangles, %6lld Steiner, "
                  "%6lld flips, %6lld iterations, min angle %.2f deg\n",
        n, refine, 1e3 * best, repeats, r.Triangles.size(), static_cast<long long>(r.SteinerPoints),
        static_cast<long long>(r.Flips), static_cast<long long>(r.Iterations), r.MinAngleDegrees);
    }
  }
  return 0;
}
