// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapRobustPredicates.h"

#include <cmath>
#include <vector>

namespace tubemap
{
namespace predicates
{
namespace
{
// An expansion: non-overlapping doubles in increasing magnitude, no zeros (empty means 0).
using Expansion = std::vector<double>;

constexpr double Epsilon = 1.1102230246251565e-16; // 2^-53
constexpr double OrientBound = (3.0 + 16.0 * Epsilon) * Epsilon;
constexpr double InCircleBound = (10.0 + 96.0 * Epsilon) * Epsilon;

inline void TwoSum(double a, double b, double& x, double& y)
{
  x = a + b;
  const double bv = x - a;
  const double av = x - bv;
  y = (a - av) + (b - bv);
}

inline void TwoProduct(double a, double b, double& x, double& y)
{
  x = a * b;
  y = std::fma(a, b, -x);
}

Expansion FromDiff(double a, double b)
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

// e + b (Shewchuk's Grow-Expansion with zero elimination).
void Grow(const Expansion& e, double b, Expansion& h)
{
  h.clear();
  double q = b;
  for (double ei : e)
  {
    double qn, hh;
    TwoSum(q, ei, qn, hh);
    q = qn;
    if (hh != 0.0)
    {
      h.push_back(hh);
    }
  }
  if (q != 0.0)
  {
    h.push_back(q);
  }
}

// e + f: grow e by each component of f. O(|e| |f|) but the exact path is rare.
Expansion Sum(const Expansion& e, const Expansion& f)
{
  Expansion h = e;
  Expansion tmp;
  for (double fi : f)
  {
    Grow(h, fi, tmp);
    h.swap(tmp);
  }
  return h;
}

Expansion Negate(Expansion e)
{
  for (double& x : e)
  {
    x = -x;
  }
  return e;
}

// e * b (Shewchuk's Scale-Expansion with zero elimination; two-sums throughout).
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
    double p1, p0, s;
    TwoProduct(e[i], b, p1, p0);
    TwoSum(q, p0, s, hh);
    if (hh != 0.0)
    {
      h.push_back(hh);
    }
    TwoSum(p1, s, q, hh);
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
  Expansion h;
  for (double fi : f)
  {
    h = Sum(h, Scale(e, fi));
  }
  return h;
}

inline double Sign(const Expansion& e)
{
  return e.empty() ? 0.0 : e.back();
}
}

double Orient2D(const Vec2& a, const Vec2& b, const Vec2& c)
{
  const double l = (a.x() - c.x()) * (b.y() - c.y());
  const double r = (a.y() - c.y()) * (b.x() - c.x());
  const double det = l - r;
  const double bound = OrientBound * (std::fabs(l) + std::fabs(r));
  if (det > bound || -det > bound)
  {
    return det;
  }
  const Expansion acx = FromDiff(a.x(), c.x()), acy = FromDiff(a.y(), c.y());
  const Expansion bcx = FromDiff(b.x(), c.x()), bcy = FromDiff(b.y(), c.y());
  return Sign(Sum(Product(acx, bcy), Negate(Product(acy, bcx))));
}

double InCircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d)
{
  const double adx = a.x() - d.x(), ady = a.y() - d.y();
  const double bdx = b.x() - d.x(), bdy = b.y() - d.y();
  const double cdx = c.x() - d.x(), cdy = c.y() - d.y();
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double alift = adx * adx + ady * ady;
  const double blift = bdx * bdx + bdy * bdy;
  const double clift = cdx * cdx + cdy * cdy;
  const double det = alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady);
  const double permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * alift +
    (std::fabs(cdxady) + std::fabs(adxcdy)) * blift + (std::fabs(adxbdy) + std::fabs(bdxady)) * clift;
  const double bound = InCircleBound * permanent;
  if (det > bound || -det > bound)
  {
    return det;
  }
  const Expansion ex = FromDiff(a.x(), d.x()), ey = FromDiff(a.y(), d.y());
  const Expansion fx = FromDiff(b.x(), d.x()), fy = FromDiff(b.y(), d.y());
  const Expansion gx = FromDiff(c.x(), d.x()), gy = FromDiff(c.y(), d.y());
  const Expansion al = Sum(Product(ex, ex), Product(ey, ey));
  const Expansion bl = Sum(Product(fx, fx), Product(fy, fy));
  const Expansion cl = Sum(Product(gx, gx), Product(gy, gy));
  const Expansion bc = Sum(Product(fx, gy), Negate(Product(gx, fy)));
  const Expansion ca = Sum(Product(gx, ey), Negate(Product(ex, gy)));
  const Expansion ab = Sum(Product(ex, fy), Negate(Product(fx, ey)));
  return Sign(Sum(Sum(Product(al, bc), Product(bl, ca)), Product(cl, ab)));
}
}
}
