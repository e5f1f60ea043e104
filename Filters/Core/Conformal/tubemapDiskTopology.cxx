// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapDiskTopology.h"

#include "tubemapError.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <unordered_map>

namespace tubemap
{
DiskTopology BuildDiskTopology(const TriMesh& mesh, const std::string& what)
{
  DiskTopology topo;
  const Index nv = static_cast<Index>(mesh.Points.size());
  const Index nf = static_cast<Index>(mesh.Triangles.size());
  topo.VertexCount = nv;
  topo.FaceCount = nf;
  if (nf == 0)
  {
    throw Error(what + " has no triangles");
  }
  for (Index i = 0; i < nv; ++i)
  {
    if (!mesh.Points[i].allFinite())
    {
      throw Error(what + " point " + std::to_string(i) + " has a non-finite coordinate");
    }
  }
  for (Index f = 0; f < nf; ++f)
  {
    const Triangle& t = mesh.Triangles[f];
    for (int k = 0; k < 3; ++k)
    {
      if (t[k] < 0 || t[k] >= nv)
      {
        throw Error(what + " triangle " + std::to_string(f) + " has vertex index " +
          std::to_string(t[k]) + " outside [0, " + std::to_string(nv) + ")");
      }
    }
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0])
    {
      throw Error(what + " triangle " + std::to_string(f) + " repeats a vertex");
    }
  }

  // Vertex -> faces (CSR).
  topo.VertexFacesStart.assign(nv + 1, 0);
  for (const Triangle& t : mesh.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      ++topo.VertexFacesStart[t[k] + 1];
    }
  }
  for (Index i = 0; i < nv; ++i)
  {
    if (topo.VertexFacesStart[i + 1] == 0)
    {
      throw Error(what + " vertex " + std::to_string(i) + " is used by no triangle");
    }
    topo.VertexFacesStart[i + 1] += topo.VertexFacesStart[i];
  }
  topo.VertexFaces.resize(3 * nf);
  {
    std::vector<Index> fill(topo.VertexFacesStart.begin(), topo.VertexFacesStart.end() - 1);
    for (Index f = 0; f < nf; ++f)
    {
      for (int k = 0; k < 3; ++k)
      {
        topo.VertexFaces[fill[mesh.Triangles[f][k]]++] = f;
      }
    }
  }

  // Twins: half-edge a->b looks for b->a among the faces around b. Stars are small, so this
  // is linear in practice and avoids a global hash or sort.
  topo.Twin.assign(3 * nf, -1);
  auto edgeName = [](Index a, Index b) { return std::to_string(a) + "-" + std::to_string(b); };
  Index edges = 0;
  for (Index h = 0; h < 3 * nf; ++h)
  {
    const Index a = DiskTopology::Origin(mesh, h);
    const Index b = DiskTopology::Target(mesh, h);
    Index twin = -1;
    int same = 0;
    for (Index s = topo.VertexFacesStart[a]; s < topo.VertexFacesStart[a + 1]; ++s)
    {
      const Index g = topo.VertexFaces[s];
      const Triangle& t = mesh.Triangles[g];
      for (int k = 0; k < 3; ++k)
      {
        if (t[k] == a && t[(k + 1) % 3] == b)
        {
          ++same;
        }
        else if (t[k] == b && t[(k + 1) % 3] == a)
        {
          if (twin >= 0)
          {
            throw Error(what + " edge " + edgeName(a, b) + " is shared by more than two triangles");
          }
          twin = 3 * g + k;
        }
      }
    }
    if (same > 1)
    {
      throw Error(what + " edge " + edgeName(a, b) +
        " is used twice in the same direction: it is shared by more than two triangles or "
        "neighbouring triangles have opposite orientations");
    }
    topo.Twin[h] = twin;
    if (twin < 0 || h < twin)
    {
      ++edges;
    }
  }
  topo.EdgeCount = edges;

  // Boundary: at most one outgoing boundary half-edge per vertex, and each vertex's star is one
  // fan (walk around it through twins and count the faces reached).
  topo.IsBoundary.assign(nv, 0);
  std::vector<Index> outBoundary(nv, -1);
  Index boundaryHalfEdges = 0;
  for (Index h = 0; h < 3 * nf; ++h)
  {
    if (topo.Twin[h] >= 0)
    {
      continue;
    }
    ++boundaryHalfEdges;
    const Index a = DiskTopology::Origin(mesh, h);
    if (outBoundary[a] >= 0)
    {
      throw Error(what + " vertex " + std::to_string(a) +
        " is non-manifold (two boundary loops touch there)");
    }
    outBoundary[a] = h;
    topo.IsBoundary[a] = 1;
  }
  for (Index v = 0; v < nv; ++v)
  {
    // Start at the boundary half-edge (if any) and rotate: from half-edge h out of v, the
    // previous half-edge in its face ends at v; its twin leaves v in the next face.
    Index start = outBoundary[v];
    if (start < 0)
    {
      const Index f = topo.VertexFaces[topo.VertexFacesStart[v]];
      for (int k = 0; k < 3; ++k)
      {
        if (mesh.Triangles[f][k] == v)
        {
          start = 3 * f + k;
        }
      }
    }
    Index count = 0;
    Index h = start;
    do
    {
      ++count;
      const Index prev = 3 * (h / 3) + (h % 3 + 2) % 3; // ends at v
      h = topo.Twin[prev];
    } while (h >= 0 && h != start && count <= 3 * nf);
    const Index degree = topo.VertexFacesStart[v + 1] - topo.VertexFacesStart[v];
    if (count != degree)
    {
      throw Error(what + " vertex " + std::to_string(v) +
        " is non-manifold (its triangles form more than one fan)");
    }
  }

  // Connected components (faces through twins).
  {
    std::vector<char> seen(nf, 0);
    std::vector<Index> stack;
    // Marks the faces of f0's component as seen; returns how many there are.
    const auto fill = [&](Index f0) {
      stack.push_back(f0);
      seen[f0] = 1;
      Index reached = 1;
      while (!stack.empty())
      {
        const Index f = stack.back();
        stack.pop_back();
        for (int k = 0; k < 3; ++k)
        {
          const Index t = topo.Twin[3 * f + k];
          if (t >= 0 && !seen[t / 3])
          {
            seen[t / 3] = 1;
            ++reached;
            stack.push_back(t / 3);
          }
        }
      }
      return reached;
    };
    if (fill(0) != nf)
    {
      Index components = 1;
      for (Index f = 0; f < nf; ++f)
      {
        if (!seen[f])
        {
          ++components;
          fill(f);
        }
      }
      throw Error(what + " has " + std::to_string(components) +
        " connected components; a single disk is needed");
    }
  }

  // Boundary loops.
  Index loops = 0;
  {
    std::vector<char> used(3 * nf, 0);
    for (Index h0 = 0; h0 < 3 * nf; ++h0)
    {
      if (topo.Twin[h0] >= 0 || used[h0])
      {
        continue;
      }
      ++loops;
      std::vector<Index> loop;
      Index h = h0;
      while (!used[h])
      {
        used[h] = 1;
        loop.push_back(DiskTopology::Origin(mesh, h));
        h = outBoundary[DiskTopology::Target(mesh, h)];
      }
      if (loops == 1)
      {
        topo.BoundaryLoop = std::move(loop);
      }
    }
  }
  const Index chi = nv - edges + nf;
  if (loops != 1 || chi != 1)
  {
    std::ostringstream msg;
    if (loops == 0)
    {
      msg << what << " is closed (no boundary; Euler characteristic " << chi << ", genus "
          << (2 - chi) / 2 << "); it must be cut open into a disk first";
    }
    else
    {
      const Index twiceGenus = 2 - chi - loops;
      msg << what << " is not a topological disk: it has " << loops
          << " boundary loop(s) and Euler characteristic " << chi;
      if (twiceGenus >= 0 && twiceGenus % 2 == 0)
      {
        msg << " (genus " << twiceGenus / 2 << ")";
      }
      msg << "; a disk has 1 loop and Euler characteristic 1";
    }
    throw Error(msg.str());
  }
  (void)boundaryHalfEdges;
  return topo;
}

int CheckBoundaryLoop(const TriMesh& mesh, const DiskTopology& topology,
  const std::vector<Index>& loop, const std::string& what)
{
  const std::vector<Index>& ref = topology.BoundaryLoop;
  const Index n = static_cast<Index>(ref.size());
  if (static_cast<Index>(loop.size()) != n)
  {
    throw Error(what + " boundary loop has " + std::to_string(loop.size()) +
      " vertices but the mesh boundary has " + std::to_string(n));
  }
  std::vector<Index> position(topology.VertexCount, -1);
  for (Index k = 0; k < n; ++k)
  {
    position[ref[k]] = k;
  }
  std::vector<char> seen(topology.VertexCount, 0);
  for (Index k = 0; k < n; ++k)
  {
    const Index v = loop[k];
    if (v < 0 || v >= topology.VertexCount)
    {
      throw Error(what + " boundary loop entry " + std::to_string(k) + " is vertex " +
        std::to_string(v) + ", outside the mesh");
    }
    if (position[v] < 0)
    {
      throw Error(what + " boundary loop entry " + std::to_string(k) + " is vertex " +
        std::to_string(v) + ", which is not on the mesh boundary");
    }
    if (seen[v])
    {
      throw Error(what + " boundary loop repeats vertex " + std::to_string(v));
    }
    seen[v] = 1;
  }
  if (n < 3)
  {
    throw Error(what + " boundary has fewer than 3 vertices");
  }
  const Index p0 = position[loop[0]];
  const Index p1 = position[loop[1]];
  int direction = 0;
  if (p1 == (p0 + 1) % n)
  {
    direction = 1;
  }
  else if (p0 == (p1 + 1) % n)
  {
    direction = -1;
  }
  for (Index k = 0; k < n; ++k)
  {
    const Index a = position[loop[k]];
    const Index b = position[loop[(k + 1) % n]];
    const bool ok = direction == 1 ? b == (a + 1) % n : (direction == -1 && a == (b + 1) % n);
    if (!ok)
    {
      throw Error(what + " boundary loop is not in boundary order: vertices " +
        std::to_string(loop[k]) + " and " + std::to_string(loop[(k + 1) % n]) +
        " (entries " + std::to_string(k) + ", " + std::to_string((k + 1) % n) +
        ") do not share a boundary edge");
    }
  }
  (void)mesh;
  return direction;
}

std::vector<Index> CornerPositionsInLoop(
  const std::vector<Index>& loop, const std::vector<Index>& corners, const std::string& what)
{
  if (corners.size() != 4)
  {
    throw Error(what + " has " + std::to_string(corners.size()) +
      " corners; a rectangle map needs exactly 4");
  }
  std::unordered_map<Index, Index> position;
  position.reserve(loop.size() * 2);
  for (Index k = 0; k < static_cast<Index>(loop.size()); ++k)
  {
    position[loop[k]] = k;
  }
  std::vector<Index> pos(4);
  for (int c = 0; c < 4; ++c)
  {
    auto it = position.find(corners[c]);
    if (it == position.end())
    {
      throw Error(what + " corner " + std::to_string(c) + " (vertex " +
        std::to_string(corners[c]) + ") is not on the boundary loop");
    }
    pos[c] = it->second;
  }
  const Index n = static_cast<Index>(loop.size());
  // Cyclic order: the offsets from corner 0 must increase strictly.
  Index last = 0;
  for (int c = 1; c < 4; ++c)
  {
    const Index offset = ((pos[c] - pos[0]) % n + n) % n;
    if (offset <= last)
    {
      throw Error(what + " corners are repeated or not in boundary-loop order (corner " +
        std::to_string(c) + " comes before corner " + std::to_string(c - 1) + ")");
    }
    last = offset;
  }
  return pos;
}
}
