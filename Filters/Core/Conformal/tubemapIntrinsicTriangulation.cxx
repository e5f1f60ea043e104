// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapIntrinsicTriangulation.h"

#include "tubemapConformalThreads.h"
#include "tubemapError.h"
#include "tubemapConstants.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>

namespace tubemap
{
namespace
{
// Opposite angle above which a boundary edge is split (0.8 pi = 144 degrees).
constexpr double SplitAngle = 0.8 * Pi;

// Angles opposite the three edges of a triangle with lengths l (any positive scale), and their
// cotangents. Half-angle formulas on sorted lengths (Kahan's ordering) stay accurate for
// needle-like triangles. Returns false, with angles (pi, 0, 0) and zero cotangents, when the
// lengths violate the triangle inequality (the convex extension of the energy).
bool TriangleAngles(const double l[3], double angle[3], double cot[3])
{
  int ia = 0;
  for (int k = 1; k < 3; ++k)
  {
    if (l[k] > l[ia])
    {
      ia = k;
    }
  }
  int ib = (ia + 1) % 3;
  int ic = (ia + 2) % 3;
  if (l[ic] > l[ib])
  {
    std::swap(ib, ic);
  }
  const double a = l[ia], b = l[ib], c = l[ic];
  const double p = c - (a - b);
  if (!(p > 0.0))
  {
    angle[ia] = Pi;
    angle[ib] = 0.0;
    angle[ic] = 0.0;
    cot[0] = cot[1] = cot[2] = 0.0;
    return false;
  }
  const double q = c + (a - b);
  const double r = a + (b - c);
  const double t = a + (b + c);
  const double tan2[3] = { std::sqrt(q * r / (t * p)), std::sqrt(p * r / (t * q)),
    std::sqrt(p * q / (t * r)) };
  const int idx[3] = { ia, ib, ic };
  for (int k = 0; k < 3; ++k)
  {
    angle[idx[k]] = 2.0 * std::atan(tan2[k]);
    cot[idx[k]] = (1.0 - tan2[k] * tan2[k]) / (2.0 * tan2[k]);
  }
  return true;
}

// Coefficients c_n = zeta(2n) / (n (2n + 1) pi^(2n)) of the Lobachevsky series.
struct LobachevskySeries
{
  static constexpr int Terms = 26;
  double C[Terms + 1];
  LobachevskySeries()
  {
    for (int n = 1; n <= Terms; ++n)
    {
      double zeta;
      const double pi2 = Pi * Pi;
      switch (n)
      {
        case 1: zeta = pi2 / 6.0; break;
        case 2: zeta = pi2 * pi2 / 90.0; break;
        case 3: zeta = pi2 * pi2 * pi2 / 945.0; break;
        case 4: zeta = pi2 * pi2 * pi2 * pi2 / 9450.0; break;
        default:
        {
          zeta = 0.0;
          for (int k = 60; k >= 1; --k)
          {
            zeta += std::pow(static_cast<double>(k), -2.0 * n);
          }
          zeta += std::pow(60.0, 1.0 - 2.0 * n) / (2.0 * n - 1.0);
        }
      }
      this->C[n] = zeta / (n * (2.0 * n + 1.0) * std::pow(Pi, 2.0 * n));
    }
  }
};

// Neumaier's compensated sum.
struct CompensatedSum
{
  double Sum = 0.0;
  double Correction = 0.0;
  void Add(double x)
  {
    const double t = this->Sum + x;
    if (std::abs(this->Sum) >= std::abs(x))
    {
      this->Correction += (this->Sum - t) + x;
    }
    else
    {
      this->Correction += (x - t) + this->Sum;
    }
    this->Sum = t;
  }
  double Value() const { return this->Sum + this->Correction; }
};
}

double IntrinsicTriangulation::Lobachevsky(double x)
{
  static const LobachevskySeries series;
  if (!std::isfinite(x))
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  x -= Pi * std::round(x / Pi); // now in [-pi/2, pi/2]
  const double ax = std::abs(x);
  if (ax == 0.0)
  {
    return 0.0;
  }
  const double y = ax * ax;
  double s = 0.0;
  // Terms decay like (x/pi)^(2n) / n^2: 26 reach round-off at pi/2, 12 at pi/4.
  for (int n = ax <= 0.25 * Pi ? 12 : LobachevskySeries::Terms; n >= 1; --n)
  {
    s = s * y + series.C[n];
  }
  s *= y;
  const double value = ax - ax * std::log(2.0 * ax) + ax * s;
  return x < 0 ? -value : value;
}

IntrinsicTriangulation::IntrinsicTriangulation(const TriMesh& mesh, const DiskTopology& topology,
  const std::vector<unsigned char>& sideMask)
{
  const Index nf = static_cast<Index>(mesh.Triangles.size());
  this->Origin.resize(3 * nf);
  this->Twin = topology.Twin;
  this->LogLength0.resize(3 * nf);
  this->BoundaryFlag = topology.IsBoundary;
  if (sideMask.empty())
  {
    this->SideMask.assign(topology.IsBoundary.begin(), topology.IsBoundary.end());
  }
  else
  {
    if (sideMask.size() != topology.IsBoundary.size())
    {
      throw Error("intrinsic triangulation: one side mask per vertex is needed");
    }
    this->SideMask = sideMask;
  }
  for (Index f = 0; f < nf; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const Index a = mesh.Triangles[f][k];
      const Index b = mesh.Triangles[f][(k + 1) % 3];
      this->Origin[3 * f + k] = a;
      const double len = (mesh.Points[a] - mesh.Points[b]).norm();
      if (!(len > 0.0) || !std::isfinite(len))
      {
        throw Error("edge " + std::to_string(a) + "-" + std::to_string(b) +
          " has zero or non-finite length (duplicate points?)");
      }
      this->LogLength0[3 * f + k] = std::log(len);
    }
  }
}

bool IntrinsicTriangulation::IsDelaunay(const Eigen::VectorXd& u, Index h) const
{
  const Index t = this->Twin[h];
  if (t < 0)
  {
    return true;
  }
  const double xab = this->LogLength(u, h);
  const double bc = std::exp(this->LogLength(u, Next(h)) - xab);
  const double ca = std::exp(this->LogLength(u, Prev(h)) - xab);
  const double ad = std::exp(this->LogLength(u, Next(t)) - xab);
  const double db = std::exp(this->LogLength(u, Prev(t)) - xab);
  // 2 cos(gamma) + 2 cos(delta) >= 0 <=> gamma + delta <= pi for the two opposite angles.
  const double s = (bc * bc + ca * ca - 1.0) / (bc * ca) + (ad * ad + db * db - 1.0) / (ad * db);
  return s >= -1e-12;
}

void IntrinsicTriangulation::Flip(const Eigen::VectorXd& u, Index h, bool euclidean)
{
  const Index t = this->Twin[h];
  const Index h1 = Next(h), h2 = Prev(h), t1 = Next(t), t2 = Prev(t);
  const Index a = this->Origin[h], b = this->Origin[h1], c = this->Origin[h2];
  const Index d = this->Origin[t2];
  const double xab = this->LogLength(u, h);
  double xcd;
  if (euclidean)
  {
    // Unfold the two triangles around a: |cd|^2 = |ac|^2 + |ad|^2 - 2 |ac||ad| cos(alpha),
    // alpha the sum of the corner angles at a (both triangles are Euclidean here).
    const double lab = std::exp(xab), lbc = std::exp(this->LogLength(u, h1));
    const double lca = std::exp(this->LogLength(u, h2)), lad = std::exp(this->LogLength(u, t1));
    const double ldb = std::exp(this->LogLength(u, t2));
    auto corner = [](double adj1, double adj2, double opp) {
      const double c = (adj1 * adj1 + adj2 * adj2 - opp * opp) / (2.0 * adj1 * adj2);
      return std::acos(std::clamp(c, -1.0, 1.0));
    };
    const double alpha = corner(lab, lca, lbc) + corner(lab, lad, ldb);
    const double lcd2 = lca * lca + lad * lad - 2.0 * lca * lad * std::cos(alpha);
    xcd = 0.5 * std::log(std::max(lcd2, 1e-300));
  }
  else
  {
    const double x1 = this->LogLength(u, t1) + this->LogLength(u, h1); // ad * bc
    const double x2 = this->LogLength(u, t2) + this->LogLength(u, h2); // db * ca
    const double m = std::max(x1, x2);
    xcd = m + std::log(std::exp(x1 - m) + std::exp(x2 - m)) - xab;
  }
  const double l0cd = xcd - 0.5 * (u[c] + u[d]);

  struct Slot
  {
    Index Origin, Twin;
    double L0;
  };
  const Slot ca{ c, this->Twin[h2], this->LogLength0[h2] };
  const Slot ad{ a, this->Twin[t1], this->LogLength0[t1] };
  const Slot db{ d, this->Twin[t2], this->LogLength0[t2] };
  const Slot bc{ b, this->Twin[h1], this->LogLength0[h1] };
  auto assign = [this](Index slot, const Slot& s) {
    this->Origin[slot] = s.Origin;
    this->Twin[slot] = s.Twin;
    this->LogLength0[slot] = s.L0;
    if (s.Twin >= 0)
    {
      this->Twin[s.Twin] = slot;
    }
  };
  // Face of h becomes (d, c, a), face of t becomes (c, d, b).
  this->Origin[h] = d;
  this->LogLength0[h] = l0cd;
  assign(h1, ca);
  assign(h2, ad);
  this->Origin[t] = c;
  this->LogLength0[t] = l0cd;
  assign(t1, db);
  assign(t2, bc);
  this->Twin[h] = t;
  this->Twin[t] = h;
}

Index IntrinsicTriangulation::FlipToDelaunay(const Eigen::VectorXd& u, Index maxFlips, bool euclidean)
{
  const Index nh = this->HalfEdgeCount();
  std::vector<char> queued(nh, 0);
  // Parallel scan for the non-Delaunay edges; the flips themselves are sequential.
  conformal_threads::ParallelChunks(nh, this->Threads, [&](Index begin, Index end, int) {
    for (Index h = begin; h < end; ++h)
    {
      if (this->Twin[h] > h && !this->IsDelaunay(u, h))
      {
        queued[h] = 1;
      }
    }
  });
  std::vector<Index> stack;
  for (Index h = 0; h < nh; ++h)
  {
    if (queued[h])
    {
      stack.push_back(h);
    }
  }
  Index flips = 0;
  while (!stack.empty() && flips < maxFlips)
  {
    const Index h = stack.back();
    stack.pop_back();
    queued[h] = 0;
    const Index t = this->Twin[h];
    if (t < 0 || this->IsDelaunay(u, h))
    {
      continue;
    }
    const Index c = this->Origin[Prev(h)];
    const Index d = this->Origin[Prev(t)];
    if (c == d || (this->SideMask[c] & this->SideMask[d]) != 0)
    {
      continue;
    }
    this->Flip(u, h, euclidean);
    ++flips;
    for (Index s : { Next(h), Prev(h), Next(t), Prev(t) })
    {
      if (this->Twin[s] >= 0 && !queued[s])
      {
        queued[s] = 1;
        stack.push_back(s);
      }
    }
  }
  return flips;
}

void IntrinsicTriangulation::SplitBoundaryEdge(Eigen::VectorXd& u, Index h, double t)
{
  const Index h1 = Next(h), h2 = Prev(h);
  const Index a = this->Origin[h], b = this->Origin[h1], c = this->Origin[h2];
  // Split in the base metric (u = 0), where the triangle is a Euclidean triangle of the input
  // (or of its Ptolemy-flipped, conformally equivalent version): Stewart's theorem then refines
  // that piecewise-flat metric exactly, without changing it.
  const double lab = std::exp(this->LogLength0[h]);
  const double lbc = std::exp(this->LogLength0[h1]);
  const double lca = std::exp(this->LogLength0[h2]);
  double lmc2 = (1 - t) * lca * lca + t * lbc * lbc - t * (1 - t) * lab * lab;
  lmc2 = std::max(lmc2, 1e-6 * std::min(lca * lca, lbc * lbc));
  const Index m = static_cast<Index>(this->BoundaryFlag.size());
  const Index nv = u.size();
  u.conservativeResize(nv + 1);
  // Scale factor of the new vertex: the mean of the edge's ends; x0 is metric-independent.
  u[m] = 0.5 * (u[a] + u[b]);
  this->BoundaryFlag.push_back(1);
  this->SideMask.push_back(static_cast<unsigned char>(this->SideMask[a] & this->SideMask[b]));
  const double x0am = std::log(t * lab);
  const double x0mb = std::log((1 - t) * lab);
  const double x0mc = 0.5 * std::log(lmc2);
  const Index g = this->FaceCount();
  const Index g0 = 3 * g, g1 = g0 + 1, g2 = g0 + 2;
  this->Origin.resize(3 * (g + 1));
  this->Twin.resize(3 * (g + 1));
  this->LogLength0.resize(3 * (g + 1));
  // New face (m, b, c): m->b on the boundary, b->c moved from h1, c->m.
  this->Origin[g0] = m;
  this->Twin[g0] = -1;
  this->LogLength0[g0] = x0mb;
  this->Origin[g1] = b;
  this->Twin[g1] = this->Twin[h1];
  this->LogLength0[g1] = this->LogLength0[h1];
  if (this->Twin[g1] >= 0)
  {
    this->Twin[this->Twin[g1]] = g1;
  }
  this->Origin[g2] = c;
  this->Twin[g2] = h1;
  this->LogLength0[g2] = x0mc;
  // Old face becomes (a, m, c).
  this->LogLength0[h] = x0am;
  this->Origin[h1] = m;
  this->Twin[h1] = g2;
  this->LogLength0[h1] = x0mc;
  ++this->Splits;
}

Index IntrinsicTriangulation::SplitObtuseBoundaryEdges(Eigen::VectorXd& u, Index maxSplits)
{
  Index splits = 0;
  const Index nh = this->HalfEdgeCount();
  for (Index h = 0; h < nh && this->Splits < maxSplits; ++h)
  {
    if (this->Twin[h] >= 0)
    {
      continue;
    }
    const double xab = this->LogLength(u, h);
    const double bc = std::exp(this->LogLength(u, Next(h)) - xab);
    const double ca = std::exp(this->LogLength(u, Prev(h)) - xab);
    // 2 cos(gamma) at the opposite corner (ab normalized to 1); below -2 when degenerate.
    // Split when gamma > SplitAngle (see the header for the choice of threshold).
    const double twoCos = (bc * bc + ca * ca - 1.0) / (bc * ca);
    if (twoCos >= 2.0 * std::cos(SplitAngle))
    {
      continue;
    }
    this->SplitBoundaryEdge(u, h, 0.5);
    ++splits;
  }
  return splits;
}

Index IntrinsicTriangulation::ComputeAngles(
  const Eigen::VectorXd& u, std::vector<double>& angle, std::vector<double>* cot) const
{
  const Index nf = this->FaceCount();
  angle.resize(3 * nf);
  if (cot)
  {
    cot->resize(3 * nf);
  }
  Index degenerateCount[conformal_threads::MaxChunks] = {};
  conformal_threads::ParallelChunks(nf, this->Threads, [&](Index begin, Index end, int chunk) {
    Index degenerate = 0;
    for (Index f = begin; f < end; ++f)
    {
      double x[3];
      for (int k = 0; k < 3; ++k)
      {
        x[k] = this->LogLength(u, 3 * f + k);
      }
      const double xm = std::max(x[0], std::max(x[1], x[2]));
      const double l[3] = { std::exp(x[0] - xm), std::exp(x[1] - xm), std::exp(x[2] - xm) };
      double opp[3], c[3];
      if (!TriangleAngles(l, opp, c))
      {
        ++degenerate;
      }
      // Corner at Origin(3f+k) is opposite edge k+1.
      for (int k = 0; k < 3; ++k)
      {
        angle[3 * f + k] = opp[(k + 1) % 3];
        if (cot)
        {
          (*cot)[3 * f + k] = c[k];
        }
      }
    }
    degenerateCount[chunk] = degenerate;
  });
  Index degenerate = 0;
  for (Index d : degenerateCount)
  {
    degenerate += d;
  }
  return degenerate;
}

double IntrinsicTriangulation::TriangleEnergy(const Eigen::VectorXd& u, Index f,
  const double* cornerAngles) const
{
  double x[3];
  for (int k = 0; k < 3; ++k)
  {
    x[k] = this->LogLength(u, 3 * f + k);
  }
  double opp[3];
  if (cornerAngles)
  {
    // Corner at Origin(3f+k) is opposite edge k+1.
    for (int k = 0; k < 3; ++k)
    {
      opp[(k + 1) % 3] = cornerAngles[k];
    }
  }
  else
  {
    const double xm = std::max(x[0], std::max(x[1], x[2]));
    const double l[3] = { std::exp(x[0] - xm), std::exp(x[1] - xm), std::exp(x[2] - xm) };
    double c[3];
    TriangleAngles(l, opp, c);
  }
  double v = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    v += 2.0 * (opp[k] * x[k] + Lobachevsky(opp[k]));
    v -= Pi * u[this->Origin[3 * f + k]];
  }
  return v;
}

void IntrinsicTriangulation::TriangleEnergies(
  const Eigen::VectorXd& u, const std::vector<double>& angle, std::vector<double>& energy) const
{
  const Index nf = this->FaceCount();
  energy.resize(nf);
  conformal_threads::ParallelChunks(nf, this->Threads, [&](Index begin, Index end, int) {
    for (Index f = begin; f < end; ++f)
    {
      energy[f] = this->TriangleEnergy(u, f, &angle[3 * f]);
    }
  });
}

double IntrinsicTriangulation::TriangleEnergyDifference(
  const std::vector<double>& energy0, const Eigen::VectorXd& u1) const
{
  const Index nf = this->FaceCount();
  CompensatedSum parts[conformal_threads::MaxChunks];
  conformal_threads::ParallelChunks(nf, this->Threads, [&](Index begin, Index end, int chunk) {
    CompensatedSum sum;
    for (Index f = begin; f < end; ++f)
    {
      sum.Add(this->TriangleEnergy(u1, f, nullptr) - energy0[f]);
    }
    parts[chunk] = sum;
  });
  CompensatedSum total;
  for (const CompensatedSum& p : parts)
  {
    total.Add(p.Sum);
    total.Add(p.Correction);
  }
  return total.Value();
}

Polyline2 IntrinsicTriangulation::Layout(const Eigen::VectorXd& u, Index seedFace) const
{
  const Index nf = this->FaceCount();
  const Index nv = this->VertexCount();
  std::vector<double> angle;
  this->ComputeAngles(u, angle);
  Polyline2 pos(nv, Vec2::Zero());
  std::vector<char> placed(nv, 0);
  std::vector<char> faceDone(nf, 0);
  // Direction angle of each half-edge of a placed face (radians, kept in [-pi, pi]).
  std::vector<double> direction(this->HalfEdgeCount(), 0.0);
  std::deque<Index> queue;

  // Face of h = (p, q, w) counter-clockwise, with h (p -> q) at direction phi: fills the
  // directions of its three half-edges and places w (if not placed yet) from p.
  auto placeFace = [&](Index h, double phi) {
    const Index hn = Next(h), hp = Prev(h);
    const Index p = this->Origin[h];
    const Index w = this->Origin[hp];
    const double atP = angle[h], atQ = angle[hn];
    direction[h] = std::remainder(phi, 2.0 * Pi);
    direction[hn] = std::remainder(phi + Pi - atQ, 2.0 * Pi); // q -> w
    direction[hp] = std::remainder(phi + atP + Pi, 2.0 * Pi); // w -> p
    if (!placed[w])
    {
      const double a = phi + atP; // p -> w
      const double len = std::exp(this->LogLength(u, hp));
      pos[w] = pos[p] + len * Vec2(std::cos(a), std::sin(a));
      placed[w] = 1;
    }
    faceDone[h / 3] = 1;
    queue.push_back(h / 3);
  };

  const Index h0 = 3 * seedFace;
  const Index a = this->Origin[h0];
  const Index b = this->Origin[Next(h0)];
  pos[a] = Vec2::Zero();
  pos[b] = Vec2(std::exp(this->LogLength(u, h0)), 0.0);
  placed[a] = placed[b] = 1;
  placeFace(h0, 0.0);
  while (!queue.empty())
  {
    const Index f = queue.front();
    queue.pop_front();
    for (int k = 0; k < 3; ++k)
    {
      const Index h = 3 * f + k;
      const Index t = this->Twin[h];
      if (t < 0 || faceDone[t / 3])
      {
        continue;
      }
      placeFace(t, direction[h] + Pi);
    }
  }
  return pos;
}
}
