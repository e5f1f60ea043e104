// SPDX-License-Identifier: BSD-3-Clause
// Union-find with path halving for the Surface part (namespace tubemap::surface): the
// representative of a merged set is its smallest element, which keeps results in input order.
// Shared by the mesh validation (merged points, components) and the non-manifold repair (fans
// around a vertex, sheets of faces).
#ifndef tubemapSurfaceUnionFind_h
#define tubemapSurfaceUnionFind_h

#include "tubemapTypes.h"

#include <numeric>
#include <vector>

namespace tubemap
{
namespace surface
{
struct MinUnionFind
{
  std::vector<Index> Parent;
  explicit MinUnionFind(Index n)
    : Parent(static_cast<std::size_t>(n))
  {
    std::iota(this->Parent.begin(), this->Parent.end(), Index(0));
  }
  Index Find(Index x)
  {
    while (this->Parent[static_cast<std::size_t>(x)] != x)
    {
      this->Parent[static_cast<std::size_t>(x)] =
        this->Parent[static_cast<std::size_t>(this->Parent[static_cast<std::size_t>(x)])];
      x = this->Parent[static_cast<std::size_t>(x)];
    }
    return x;
  }
  // Merges the sets of a and b; false when they were one set already.
  bool Union(Index a, Index b)
  {
    a = this->Find(a);
    b = this->Find(b);
    if (a == b)
    {
      return false;
    }
    this->Parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
    return true;
  }
};
}
}

#endif
