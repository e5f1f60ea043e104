// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapTriangleBVH.h"

#include "tubemapError.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace tubemap
{
namespace reading
{
namespace
{
constexpr int LeafSize = 4;

// Closest point of triangle (a, a + e1, a + e2) to p (Ericson, Real-Time Collision Detection
// 5.1.5, by Voronoi regions), as the squared distance.
double SquaredDistanceToTriangle(const Vec3& p, const Vec3& a, const Vec3& e1, const Vec3& e2)
{
  const Vec3 b = a + e1, c = a + e2;
  const Vec3 ap = p - a;
  const double d1 = e1.dot(ap), d2 = e2.dot(ap);
  if (d1 <= 0 && d2 <= 0)
  {
    return ap.squaredNorm();
  }
  const Vec3 bp = p - b;
  const double d3 = e1.dot(bp), d4 = e2.dot(bp);
  if (d3 >= 0 && d4 <= d3)
  {
    return bp.squaredNorm();
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
  {
    const double v = d1 / (d1 - d3);
    return (p - (a + v * e1)).squaredNorm();
  }
  const Vec3 cp = p - c;
  const double d5 = e1.dot(cp), d6 = e2.dot(cp);
  if (d6 >= 0 && d5 <= d6)
  {
    return cp.squaredNorm();
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
  {
    const double w = d2 / (d2 - d6);
    return (p - (a + w * e2)).squaredNorm();
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
  {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return (p - (b + w * (c - b))).squaredNorm();
  }
  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return (p - (a + v * e1 + w * e2)).squaredNorm();
}

double SquaredDistanceToBox(const Vec3& p, const float* lo, const float* hi)
{
  double s = 0;
  for (int k = 0; k < 3; ++k)
  {
    const double d = std::max({ double(lo[k]) - p[k], 0.0, p[k] - double(hi[k]) });
    s += d * d;
  }
  return s;
}
}

TriangleBVH::TriangleBVH(const Polyline3& points, const std::vector<Triangle>& triangles)
{
  const Index n = static_cast<Index>(triangles.size());
  const Index np = static_cast<Index>(points.size());
  this->Corners.resize(static_cast<size_t>(9 * n));
  std::vector<Vec3, Eigen::aligned_allocator<Vec3>> centroids(static_cast<size_t>(n));
  for (Index t = 0; t < n; ++t)
  {
    const Triangle& tri = triangles[static_cast<size_t>(t)];
    for (Index v : tri)
    {
      if (v < 0 || v >= np)
      {
        throw Error("triangle " + std::to_string(t) + " refers to point " + std::to_string(v) +
          " of " + std::to_string(np));
      }
      if (!points[static_cast<size_t>(v)].allFinite())
      {
        throw Error("point " + std::to_string(v) + " is not finite");
      }
    }
    const Vec3& a = points[static_cast<size_t>(tri[0])];
    const Vec3 e1 = points[static_cast<size_t>(tri[1])] - a;
    const Vec3 e2 = points[static_cast<size_t>(tri[2])] - a;
    double* c = &this->Corners[static_cast<size_t>(9 * t)];
    for (int k = 0; k < 3; ++k)
    {
      c[k] = a[k];
      c[3 + k] = e1[k];
      c[6 + k] = e2[k];
    }
    centroids[static_cast<size_t>(t)] = a + (e1 + e2) / 3.0;
  }
  this->Order.resize(static_cast<size_t>(n));
  for (Index t = 0; t < n; ++t)
  {
    this->Order[static_cast<size_t>(t)] = t;
  }
  if (n > 0)
  {
    this->Nodes.reserve(static_cast<size_t>(2 * (n / LeafSize + 1)));
    this->Nodes.emplace_back();
    this->Build(0, 0, static_cast<int>(n), centroids);
  }
}

void TriangleBVH::Build(
  int self, int first, int count, std::vector<Vec3, Eigen::aligned_allocator<Vec3>>& centroids)
{
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  Vec3 clo = lo, chi = hi;
  for (int i = first; i < first + count; ++i)
  {
    const Index t = this->Order[static_cast<size_t>(i)];
    const double* c = &this->Corners[static_cast<size_t>(9 * t)];
    const Vec3 a(c[0], c[1], c[2]);
    const Vec3 b = a + Vec3(c[3], c[4], c[5]), d = a + Vec3(c[6], c[7], c[8]);
    lo = lo.cwiseMin(a).cwiseMin(b).cwiseMin(d);
    hi = hi.cwiseMax(a).cwiseMax(b).cwiseMax(d);
    clo = clo.cwiseMin(centroids[static_cast<size_t>(t)]);
    chi = chi.cwiseMax(centroids[static_cast<size_t>(t)]);
  }
  {
    Node& node = this->Nodes[static_cast<size_t>(self)];
    for (int k = 0; k < 3; ++k)
    {
      // Rounded outwards so that the float box contains the double triangles.
      node.Lo[k] = std::nextafter(static_cast<float>(lo[k]), -std::numeric_limits<float>::infinity());
      node.Hi[k] = std::nextafter(static_cast<float>(hi[k]), std::numeric_limits<float>::infinity());
    }
  }
  int axis = 0;
  (chi - clo).maxCoeff(&axis);
  if (count <= LeafSize || !(chi[axis] > clo[axis]))
  {
    this->Nodes[static_cast<size_t>(self)].First = first;
    this->Nodes[static_cast<size_t>(self)].Count = count;
    return;
  }
  const int mid = first + count / 2;
  std::nth_element(this->Order.begin() + first, this->Order.begin() + mid,
    this->Order.begin() + first + count, [&](Index x, Index y) {
      return centroids[static_cast<size_t>(x)][axis] < centroids[static_cast<size_t>(y)][axis];
    });
  const int left = static_cast<int>(this->Nodes.size());
  this->Nodes.emplace_back();
  this->Nodes.emplace_back();
  this->Nodes[static_cast<size_t>(self)].First = left;
  this->Nodes[static_cast<size_t>(self)].Count = 0;
  this->Build(left, first, mid - first, centroids);
  this->Build(left + 1, mid, first + count - mid, centroids);
}

bool TriangleBVH::SegmentBlocked(const Vec3& a, const Vec3& b, Index skip, double tolerance) const
{
  if (this->Nodes.empty())
  {
    return false;
  }
  const Vec3 dir = b - a;
  const double tLo = tolerance, tHi = 1.0 - tolerance;
  const Vec3 inv(1.0 / dir[0], 1.0 / dir[1], 1.0 / dir[2]);
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0)
  {
    const Node& node = this->Nodes[static_cast<size_t>(stack[--top])];
    // Slab test of the segment against the box (IEEE infinities handle axis-parallel rays).
    double t0 = tLo, t1 = tHi;
    for (int k = 0; k < 3; ++k)
    {
      double ta = (double(node.Lo[k]) - a[k]) * inv[k];
      double tb = (double(node.Hi[k]) - a[k]) * inv[k];
      if (ta > tb)
      {
        std::swap(ta, tb);
      }
      t0 = ta > t0 ? ta : t0; // NaN (0 * inf on a slab face) leaves the bound unchanged
      t1 = tb < t1 ? tb : t1;
    }
    if (t0 > t1)
    {
      continue;
    }
    if (node.Count == 0)
    {
      stack[top++] = node.First;
      stack[top++] = node.First + 1;
      continue;
    }
    for (int i = node.First; i < node.First + node.Count; ++i)
    {
      const Index t = this->Order[static_cast<size_t>(i)];
      if (t == skip)
      {
        continue;
      }
      // Moller-Trumbore.
      const double* c = &this->Corners[static_cast<size_t>(9 * t)];
      const Vec3 v0(c[0], c[1], c[2]), e1(c[3], c[4], c[5]), e2(c[6], c[7], c[8]);
      const Vec3 p = dir.cross(e2);
      const double det = e1.dot(p);
      if (det == 0.0)
      {
        continue;
      }
      const double invDet = 1.0 / det;
      const Vec3 s = a - v0;
      const double u = s.dot(p) * invDet;
      if (u < 0.0 || u > 1.0)
      {
        continue;
      }
      const Vec3 q = s.cross(e1);
      const double v = dir.dot(q) * invDet;
      if (v < 0.0 || u + v > 1.0)
      {
        continue;
      }
      const double tt = e2.dot(q) * invDet;
      if (tt > tLo && tt < tHi)
      {
        return true;
      }
    }
  }
  return false;
}

double TriangleBVH::NearestDistance(const Vec3& q) const
{
  double best = std::numeric_limits<double>::infinity();
  if (this->Nodes.empty())
  {
    return best;
  }
  std::vector<std::pair<double, int>> stack;
  stack.emplace_back(0.0, 0);
  while (!stack.empty())
  {
    const auto [d, index] = stack.back();
    stack.pop_back();
    if (d >= best)
    {
      continue;
    }
    const Node& node = this->Nodes[static_cast<size_t>(index)];
    if (node.Count == 0)
    {
      const double dl = SquaredDistanceToBox(q, this->Nodes[node.First].Lo, this->Nodes[node.First].Hi);
      const double dr =
        SquaredDistanceToBox(q, this->Nodes[node.First + 1].Lo, this->Nodes[node.First + 1].Hi);
      // The nearer child is popped first.
      if (dl < dr)
      {
        stack.emplace_back(dr, node.First + 1);
        stack.emplace_back(dl, node.First);
      }
      else
      {
        stack.emplace_back(dl, node.First);
        stack.emplace_back(dr, node.First + 1);
      }
      continue;
    }
    for (int i = node.First; i < node.First + node.Count; ++i)
    {
      const double* c = &this->Corners[static_cast<size_t>(9 * this->Order[static_cast<size_t>(i)])];
      best = std::min(best, SquaredDistanceToTriangle(
        q, Vec3(c[0], c[1], c[2]), Vec3(c[3], c[4], c[5]), Vec3(c[6], c[7], c[8])));
    }
  }
  return std::sqrt(best);
}
}
}
