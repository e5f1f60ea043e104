// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapSurfaceHalfEdges.h"

#include "tubemapError.h"

#include <cmath>
#include <string>

namespace tubemap
{
namespace surface
{
HalfEdges::HalfEdges(const TriMesh& mesh)
  : Tris(&mesh.Triangles)
{
  const Index nv = static_cast<Index>(mesh.Points.size());
  const Index nf = static_cast<Index>(mesh.Triangles.size());
  this->OutStart.assign(static_cast<std::size_t>(nv) + 1, 0);
  for (Index f = 0; f < nf; ++f)
  {
    const Triangle& t = mesh.Triangles[f];
    for (int k = 0; k < 3; ++k)
    {
      if (t[k] < 0 || t[k] >= nv)
      {
        throw Error("triangle " + std::to_string(f) + " has vertex index " +
          std::to_string(t[k]) + " outside [0, " + std::to_string(nv) + ")");
      }
    }
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
    {
      throw Error("triangle " + std::to_string(f) + " repeats a vertex");
    }
    for (int k = 0; k < 3; ++k)
    {
      ++this->OutStart[t[k] + 1];
    }
  }
  for (Index v = 0; v < nv; ++v)
  {
    this->OutStart[v + 1] += this->OutStart[v];
  }
  this->Tgt.resize(static_cast<std::size_t>(3 * nf));
  for (Index f = 0; f < nf; ++f)
  {
    const Triangle& t = mesh.Triangles[f];
    this->Tgt[3 * f] = t[1];
    this->Tgt[3 * f + 1] = t[2];
    this->Tgt[3 * f + 2] = t[0];
  }
  this->Out.resize(static_cast<std::size_t>(3 * nf));
  {
    std::vector<Index> fill(this->OutStart.begin(), this->OutStart.end() - 1);
    for (Index h = 0; h < 3 * nf; ++h)
    {
      this->Out[fill[this->Origin(h)]++] = h;
    }
  }
  this->TwinOf.assign(static_cast<std::size_t>(3 * nf), -1);
  for (Index h = 0; h < 3 * nf; ++h)
  {
    const Index a = this->Tgt[HalfEdges::Prev(h)], b = this->Tgt[h];
    // A second a -> b half-edge means two faces run the edge the same way.
    for (const Index* o = this->OutBegin(a); o != this->OutEnd(a); ++o)
    {
      if (*o != h && this->Target(*o) == b)
      {
        throw Error("edge (" + std::to_string(a) + ", " + std::to_string(b) +
          ") is used twice in the same direction: the mesh is not consistently oriented or "
          "the edge has more than two faces");
      }
    }
    Index twin = -1;
    for (const Index* o = this->OutBegin(b); o != this->OutEnd(b); ++o)
    {
      if (this->Target(*o) == a)
      {
        twin = *o;
        break;
      }
    }
    this->TwinOf[h] = twin;
    if (twin < 0)
    {
      ++this->Boundary;
    }
  }
}

Index HalfEdges::Find(Index from, Index to) const
{
  for (const Index* o = this->OutBegin(from); o != this->OutEnd(from); ++o)
  {
    if (this->Target(*o) == to)
    {
      return *o;
    }
  }
  return -1;
}

Index CheckClosedSurface(const TriMesh& mesh, const HalfEdges& he, const char* what)
{
  const std::string name(what);
  const Index nv = static_cast<Index>(mesh.Points.size());
  const Index nf = static_cast<Index>(mesh.Triangles.size());
  if (nv == 0 || nf == 0)
  {
    throw Error(name + " is empty (" + std::to_string(nv) + " points, " + std::to_string(nf) +
      " triangles)");
  }
  Index nonFinite = 0;
  for (const Vec3& p : mesh.Points)
  {
    if (!p.allFinite())
    {
      ++nonFinite;
    }
  }
  if (nonFinite > 0)
  {
    throw Error(name + " has NaN or infinite coordinates (" + std::to_string(nonFinite) +
      " points)");
  }
  if (he.NumberOfBoundaryHalfEdges() > 0)
  {
    throw Error(name + " is not closed: " + std::to_string(he.NumberOfBoundaryHalfEdges()) +
      " boundary edges");
  }
  Index unreferenced = 0;
  for (Index v = 0; v < nv; ++v)
  {
    const Index valence = he.Valence(v);
    if (valence == 0)
    {
      ++unreferenced;
      continue;
    }
    // One fan: walking counter-clockwise from any outgoing half-edge must visit all of them.
    const Index start = *he.OutBegin(v);
    Index h = start;
    Index steps = 0;
    do
    {
      h = he.RotateCCW(h);
      ++steps;
    } while (h != start && h >= 0 && steps <= valence);
    if (h != start || steps != valence)
    {
      throw Error(name + " has a non-manifold vertex (" + std::to_string(v) + ": " +
        std::to_string(valence) + " faces in more than one fan)");
    }
  }
  if (unreferenced > 0)
  {
    throw Error(name + " has " + std::to_string(unreferenced) +
      " unreferenced points (clean it with ValidateMesh first)");
  }
  // Components by a face flood fill.
  std::vector<char> seen(static_cast<std::size_t>(nf), 0);
  std::vector<Index> stack;
  Index components = 0;
  for (Index f0 = 0; f0 < nf; ++f0)
  {
    if (seen[f0])
    {
      continue;
    }
    ++components;
    seen[f0] = 1;
    stack.push_back(f0);
    while (!stack.empty())
    {
      const Index f = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k)
      {
        const Index g = HalfEdges::Face(he.Twin(3 * f + k));
        if (!seen[g])
        {
          seen[g] = 1;
          stack.push_back(g);
        }
      }
    }
  }
  if (components != 1)
  {
    throw Error(name + " has " + std::to_string(components) + " components");
  }
  const Index edges = he.NumberOfHalfEdges() / 2;
  const Index chi = nv - edges + nf;
  if (chi > 2 || (chi % 2) != 0)
  {
    throw Error(name + " has Euler characteristic " + std::to_string(chi) +
      ", impossible for a closed orientable surface");
  }
  return (2 - chi) / 2;
}

double FacesArea(const TriMesh& mesh, const std::vector<Index>& faces)
{
  double area = 0.0;
  for (Index f : faces)
  {
    const Triangle& t = mesh.Triangles[f];
    area += 0.5 *
      (mesh.Points[t[1]] - mesh.Points[t[0]]).cross(mesh.Points[t[2]] - mesh.Points[t[0]]).norm();
  }
  return area;
}
}
}
