// SPDX-License-Identifier: BSD-3-Clause
// This file must be compiled without floating-point contraction (-ffp-contract=off, set in
// CMakeLists.txt): the error-free transformations below rely on every operation being rounded
// on its own.
#include "tubemapPredicates2D.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tubemap
{
namespace
{
// Half an ulp of 1.0 (Shewchuk's epsilon).
constexpr double Epsilon = 1.1102230246251565e-16;
// Shewchuk's ccwerrboundA: if |det| exceeds this times (|detleft| + |detright|) its sign is right.
constexpr double CcwErrBoundA = (3.0 + 16.0 * Epsilon) * Epsilon;
// Shewchuk's iccerrboundA, the same for the in-circle determinant and its permanent.
constexpr double InCircleBound = (10.0 + 96.0 * Epsilon) * Epsilon;

inline void TwoSum(double a, double b, double& x, double& y)
{
  x = a + b;
  const double bv = x - a;
  const double av = x - bv;
  const double br = b - bv;
  const double ar = a - av;
  y = ar + br;
}

inline void TwoDiff(double a, double b, double& x, double& y)
{
  x = a - b;
  const double bv = a - x;
  const double av = x + bv;
  const double br = bv - b;
  const double ar = a - av;
  y = ar + br;
}

inline void TwoProduct(double a, double b, double& x, double& y)
{
  x = a * b;
  y = std::fma(a, b, -x);
}

// Adds b to the nonoverlapping expansion e[0..m) (increasing magnitude) in place; returns the
// new length. Zero components are dropped.
int GrowExpansion(double* e, int m, double b)
{
  double q = b;
  int out = 0;
  for (int i = 0; i < m; ++i)
  {
    double hi, lo;
    TwoSum(q, e[i], hi, lo);
    q = hi;
    if (lo != 0.0)
    {
      e[out++] = lo;
    }
  }
  if (q != 0.0 || out == 0)
  {
    e[out++] = q;
  }
  return out;
}

double Orient2DExact(const Vec2& a, const Vec2& b, const Vec2& c)
{
  double x1[2], y1[2], x2[2], y2[2];
  TwoDiff(a.x(), c.x(), x1[1], x1[0]);
  TwoDiff(b.y(), c.y(), y1[1], y1[0]);
  TwoDiff(a.y(), c.y(), y2[1], y2[0]);
  TwoDiff(b.x(), c.x(), x2[1], x2[0]);
  double terms[16];
  int t = 0;
  for (int i = 0; i < 2; ++i)
  {
    for (int j = 0; j < 2; ++j)
    {
      double p, e;
      TwoProduct(x1[i], y1[j], p, e);
      terms[t++] = p;
      terms[t++] = e;
      TwoProduct(y2[i], x2[j], p, e);
      terms[t++] = -p;
      terms[t++] = -e;
    }
  }
  double expansion[40];
  int m = 0;
  for (double term : terms)
  {
    if (term != 0.0)
    {
      m = GrowExpansion(expansion, m, term);
    }
  }
  // The most significant component carries the sign of the exact sum.
  return m == 0 ? 0.0 : expansion[m - 1];
}

// Expansions as vectors (increasing magnitude, non-overlapping, no zeros), for InCircle,
// whose exact evaluation needs products of expansions.
using Expansion = std::vector<double>;

Expansion Difference(double a, double b)
{
  double x, y;
  TwoSum(a, -b, x, y);
  Expansion e;
  if (y != 0.0)
  {
    e.push_back(y);
  }
  if (x != 0.0)
  {
    e.push_back(x);
  }
  return e;
}

// Grow-expansion with zero elimination, applied once per component of f.
Expansion Sum(const Expansion& e, const Expansion& f)
{
  Expansion r = e;
  Expansion next;
  for (double b : f)
  {
    next.clear();
    double q = b;
    for (double c : r)
    {
      double s, h;
      TwoSum(q, c, s, h);
      q = s;
      if (h != 0.0)
      {
        next.push_back(h);
      }
    }
    if (q != 0.0)
    {
      next.push_back(q);
    }
    r.swap(next);
  }
  return r;
}

Expansion Negate(Expansion e)
{
  for (double& x : e)
  {
    x = -x;
  }
  return e;
}

Expansion Scale(const Expansion& e, double b)
{
  Expansion h;
  if (e.empty() || b == 0.0)
  {
    return h;
  }
  double q, hh;
  TwoProduct(e[0], b, q, hh);
  if (hh != 0.0)
  {
    h.push_back(hh);
  }
  for (std::size_t i = 1; i < e.size(); ++i)
  {
    double p1, p0, sum;
    TwoProduct(e[i], b, p1, p0);
    TwoSum(q, p0, sum, hh);
    if (hh != 0.0)
    {
      h.push_back(hh);
    }
    // Fast two-sum (|p1| >= |sum|).
    q = p1 + sum;
    hh = sum - (q - p1);
    if (hh != 0.0)
    {
      h.push_back(hh);
    }
  }
  if (q != 0.0)
  {
    h.push_back(q);
  }
  return h;
}

Expansion Product(const Expansion& e, const Expansion& f)
{
  Expansion r;
  for (double b : f)
  {
    r = Sum(r, Scale(e, b));
  }
  return r;
}

double SignOf(const Expansion& e)
{
  return e.empty() ? 0.0 : e.back();
}

inline bool Between(double lo, double hi, double v)
{
  return std::min(lo, hi) <= v && v <= std::max(lo, hi);
}

// p is collinear with [a,b]: does it lie on the closed segment?
inline bool OnSegmentCollinear(const Vec2& a, const Vec2& b, const Vec2& p)
{
  return Between(a.x(), b.x(), p.x()) && Between(a.y(), b.y(), p.y());
}
}

double Orient2D(const Vec2& a, const Vec2& b, const Vec2& c)
{
  const double detleft = (a.x() - c.x()) * (b.y() - c.y());
  const double detright = (a.y() - c.y()) * (b.x() - c.x());
  const double det = detleft - detright;
  double detsum;
  if (detleft > 0.0)
  {
    if (detright <= 0.0)
    {
      return det;
    }
    detsum = detleft + detright;
  }
  else if (detleft < 0.0)
  {
    if (detright >= 0.0)
    {
      return det;
    }
    detsum = -detleft - detright;
  }
  else
  {
    return det;
  }
  const double errbound = CcwErrBoundA * detsum;
  if (det >= errbound || -det >= errbound)
  {
    return det;
  }
  return Orient2DExact(a, b, c);
}

int Orient2DSign(const Vec2& a, const Vec2& b, const Vec2& c)
{
  const double d = Orient2D(a, b, c);
  return (d > 0.0) - (d < 0.0);
}

double InCircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d)
{
  const double adx = a.x() - d.x(), ady = a.y() - d.y();
  const double bdx = b.x() - d.x(), bdy = b.y() - d.y();
  const double cdx = c.x() - d.x(), cdy = c.y() - d.y();
  const double bc = bdx * cdy - cdx * bdy;
  const double ca = cdx * ady - adx * cdy;
  const double ab = adx * bdy - bdx * ady;
  const double alift = adx * adx + ady * ady;
  const double blift = bdx * bdx + bdy * bdy;
  const double clift = cdx * cdx + cdy * cdy;
  const double det = alift * bc + blift * ca + clift * ab;
  const double permanent = (std::abs(bdx * cdy) + std::abs(cdx * bdy)) * alift +
    (std::abs(cdx * ady) + std::abs(adx * cdy)) * blift +
    (std::abs(adx * bdy) + std::abs(bdx * ady)) * clift;
  if (std::abs(det) > InCircleBound * permanent)
  {
    return det;
  }
  const Expansion eadx = Difference(a.x(), d.x()), eady = Difference(a.y(), d.y());
  const Expansion ebdx = Difference(b.x(), d.x()), ebdy = Difference(b.y(), d.y());
  const Expansion ecdx = Difference(c.x(), d.x()), ecdy = Difference(c.y(), d.y());
  const Expansion ebc = Sum(Product(ebdx, ecdy), Negate(Product(ecdx, ebdy)));
  const Expansion eca = Sum(Product(ecdx, eady), Negate(Product(eadx, ecdy)));
  const Expansion eab = Sum(Product(eadx, ebdy), Negate(Product(ebdx, eady)));
  const Expansion ea = Sum(Product(eadx, eadx), Product(eady, eady));
  const Expansion eb = Sum(Product(ebdx, ebdx), Product(ebdy, ebdy));
  const Expansion ec = Sum(Product(ecdx, ecdx), Product(ecdy, ecdy));
  const Expansion e = Sum(Sum(Product(ea, ebc), Product(eb, eca)), Product(ec, eab));
  return SignOf(e);
}

bool SegmentsIntersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d)
{
  // Cheap bounding-box rejection first (exact: comparisons only).
  if (std::max(a.x(), b.x()) < std::min(c.x(), d.x()) ||
    std::max(c.x(), d.x()) < std::min(a.x(), b.x()) ||
    std::max(a.y(), b.y()) < std::min(c.y(), d.y()) ||
    std::max(c.y(), d.y()) < std::min(a.y(), b.y()))
  {
    return false;
  }
  const int o1 = Orient2DSign(a, b, c);
  const int o2 = Orient2DSign(a, b, d);
  const int o3 = Orient2DSign(c, d, a);
  const int o4 = Orient2DSign(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0)
  {
    return true;
  }
  // Touching and collinear cases. For a degenerate segment (c == d) o3 = o4 = 0 and the tests
  // below reduce to "is the point on the other segment".
  if (o1 == 0 && OnSegmentCollinear(a, b, c))
  {
    return true;
  }
  if (o2 == 0 && OnSegmentCollinear(a, b, d))
  {
    return true;
  }
  if (o3 == 0 && OnSegmentCollinear(c, d, a))
  {
    return true;
  }
  if (o4 == 0 && OnSegmentCollinear(c, d, b))
  {
    return true;
  }
  // A degenerate [a,b] (a point) on [c,d] is covered by the o3/o4 tests, and a degenerate
  // [c,d] by o1/o2. Anything else with a zero orientation does not meet.
  return false;
}

bool AdjacentSegmentsOverlap(const Vec2& a, const Vec2& b, const Vec2& c)
{
  if (a == b || b == c)
  {
    return false;
  }
  if (Orient2DSign(a, b, c) != 0)
  {
    return false;
  }
  // Collinear: they overlap when a and c lie on the same side of b. The sign of this dot
  // product is exact enough: a, b, c are exactly collinear, so a - b and c - b are parallel
  // (or anti-parallel) and each coordinate difference has the same (or opposite) sign.
  const double dx1 = a.x() - b.x(), dy1 = a.y() - b.y();
  const double dx2 = c.x() - b.x(), dy2 = c.y() - b.y();
  const bool sameX = (dx1 > 0 && dx2 > 0) || (dx1 < 0 && dx2 < 0);
  const bool sameY = (dy1 > 0 && dy2 > 0) || (dy1 < 0 && dy2 < 0);
  return sameX || sameY;
}

SegmentMeeting SegmentIntersectionPoint(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d)
{
  SegmentMeeting m;
  const Vec2 r = b - a;
  const Vec2 s = d - c;
  const double denom = r.x() * s.y() - r.y() * s.x();
  const double rr = r.squaredNorm();
  const double ss = s.squaredNorm();
  const double scale = std::max(rr, ss);
  if (scale == 0.0)
  {
    m.Point = 0.5 * (a + c);
    return m;
  }
  if (std::abs(denom) > 1e-12 * std::sqrt(rr * ss))
  {
    const Vec2 ca = c - a;
    double ta = (ca.x() * s.y() - ca.y() * s.x()) / denom;
    double tc = (ca.x() * r.y() - ca.y() * r.x()) / denom;
    ta = std::clamp(ta, 0.0, 1.0);
    tc = std::clamp(tc, 0.0, 1.0);
    m.ParamA = ta;
    m.ParamB = tc;
    m.Point = a + ta * r;
    return m;
  }
  // (Nearly) parallel: project the end points of each on the other and take the middle of the
  // overlap along the longer one.
  const bool alongA = rr >= ss;
  const Vec2 o = alongA ? a : c;
  const Vec2 dir = alongA ? r : s;
  const double dd = alongA ? rr : ss;
  const double t0 = ((alongA ? c : a) - o).dot(dir) / dd;
  const double t1 = ((alongA ? d : b) - o).dot(dir) / dd;
  const double lo = std::max(0.0, std::min(t0, t1));
  const double hi = std::min(1.0, std::max(t0, t1));
  const double tm = std::clamp(0.5 * (lo + hi), 0.0, 1.0);
  m.Point = o + tm * dir;
  double pa = 0.0, pc = 0.0;
  PointSegmentDistance(m.Point, a, b, &pa);
  PointSegmentDistance(m.Point, c, d, &pc);
  m.ParamA = pa;
  m.ParamB = pc;
  return m;
}

double PointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b, double* param)
{
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = 0.0;
  if (len2 > 0.0)
  {
    t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  }
  if (param)
  {
    *param = t;
  }
  return (a + t * ab - p).norm();
}

Vec2 ReflectThroughLine(const Vec2& p, const Vec2& a, const Vec2& b)
{
  const Vec2 u = (b - a).normalized();
  const Vec2 q = p - a;
  return a + 2.0 * q.dot(u) * u - q;
}
}
