// SPDX-License-Identifier: BSD-3-Clause
// The orientation flood fill of the Surface part (namespace tubemap::surface): from one face,
// through manifold edges, every face of its sheet gets the flip that makes it agree with the
// first one. Shared by the mesh validation (orientability, reorientation) and the non-manifold
// repair (orienting each sheet before pairing faces around shared edges).
#ifndef tubemapSurfaceOrientationFill_h
#define tubemapSurfaceOrientationFill_h

#include "tubemapTypes.h"

#include <vector>

namespace tubemap
{
namespace surface
{
// Slot s = 3 f + k is the directed edge tris[f][k] -> tris[f][(k + 1) % 3]; mate[s] is the
// other slot of s's manifold edge, -1 where there is none. claim(g) marks face g as reached and
// returns false where it already was; f0 is claimed here and keeps flip[f0]. Appends the sheet's
// faces to members in visiting order (depth first, on stack, which is left empty); calls
// onOpen() for each slot without a mate and onConflict() for each mate reached before that
// would want the other flip (a non-orientable sheet; the first flip stays).
template <class Claim, class OnOpen, class OnConflict>
void FillOrientation(const std::vector<Triangle>& tris, const std::vector<Index>& mate, Index f0,
  std::vector<char>& flip, std::vector<Index>& stack, std::vector<Index>& members, Claim&& claim,
  OnOpen&& onOpen, OnConflict&& onConflict)
{
  claim(f0);
  stack.push_back(f0);
  while (!stack.empty())
  {
    const Index f = stack.back();
    stack.pop_back();
    members.push_back(f);
    for (int k = 0; k < 3; ++k)
    {
      const Index s = 3 * f + k, m = mate[s];
      if (m < 0)
      {
        onOpen();
        continue;
      }
      const Index g = m / 3;
      // Same traversal direction means the two faces disagree unless exactly one flips.
      const char same = tris[f][k] == tris[g][m % 3] ? 1 : 0;
      const char want = static_cast<char>(flip[f] ^ same);
      if (claim(g))
      {
        flip[g] = want;
        stack.push_back(g);
      }
      else if (flip[g] != want)
      {
        onConflict();
      }
    }
  }
}
}
}

#endif
