// SPDX-License-Identifier: BSD-3-Clause
// Helpers shared by the skeleton tests and the benchmark: seeded random curves (portable: only
// std::mt19937_64's specified output is used), brute-force references, Procrustes distance.
#ifndef SkeletonTestUtils_h
#define SkeletonTestUtils_h

#include "tubemapError.h"
#include "tubemapSelfIntersections.h"
#include "tubemapSkeletonTypes.h"

#include <Eigen/SVD>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>

namespace tubemap
{
namespace skeltest
{
class Random
{
public:
  explicit Random(std::uint64_t seed)
    : Engine(seed)
  {
  }
  // Uniform in [0, 1).
  double Uniform() { return static_cast<double>(this->Engine() >> 11) * 0x1.0p-53; }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * this->Uniform(); }
  // Standard normal (Box-Muller).
  double Normal()
  {
    const double u1 = 1.0 - this->Uniform();
    const double u2 = this->Uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }
  int Int(int lo, int hi) { return lo + static_cast<int>(this->Uniform() * (hi - lo + 1)); }

private:
  std::mt19937_64 Engine;
};

// A smooth random space curve: a Fourier series with `modes` modes per coordinate (amplitude
// ~ 1/k), sampled at `samples` points and scaled to the given length (mm).
inline Polyline3 RandomSmoothCurve(Random& rng, int modes, double length, int samples = 1500)
{
  std::vector<double> a(3 * modes), b(3 * modes);
  for (int i = 0; i < 3 * modes; ++i)
  {
    const int k = i / 3 + 1;
    a[i] = rng.Normal() / k;
    b[i] = rng.Normal() / k;
  }
  Polyline3 p(samples);
  for (int s = 0; s < samples; ++s)
  {
    const double t = static_cast<double>(s) / (samples - 1);
    Vec3 q = Vec3::Zero();
    for (int i = 0; i < 3 * modes; ++i)
    {
      const int k = i / 3 + 1;
      const double w = 3.14159265358979323846 * k * t; // half periods: open curve
      q[i % 3] += a[i] * std::cos(w) + b[i] * std::sin(w);
    }
    p[s] = q;
  }
  const double l = PolylineLength(p);
  for (Vec3& q : p)
  {
    q *= length / l;
  }
  return p;
}

// O(n^2) reference count with the same definition as CountSelfIntersections.
inline Index BruteForceCount(const Polyline2& p, bool closed = false)
{
  const Index n = static_cast<Index>(p.size());
  const Index m = closed ? (n < 3 ? 0 : n) : (n < 2 ? 0 : n - 1);
  Index count = 0;
  for (Index s = 0; s < m; ++s)
  {
    for (Index t = s + 1; t < m; ++t)
    {
      count += PolylineSegmentsIntersect(p, s, t, closed) ? 1 : 0;
    }
  }
  return count;
}

// Full Procrustes distance between two 2D point sets of the same size: both centred and scaled
// to unit Frobenius norm, then the best rotation and scale; sqrt(1 - (s1 + s2)^2) with s the
// singular values of A^T B. 0 = same shape, 1 = unrelated. Reflections are not allowed.
inline double ProcrustesDistance(const Polyline2& a, const Polyline2& b)
{
  const Index n = static_cast<Index>(a.size());
  Eigen::MatrixXd A(n, 2), B(n, 2);
  for (Index i = 0; i < n; ++i)
  {
    A.row(i) = a[i].transpose();
    B.row(i) = b[i].transpose();
  }
  A.rowwise() -= A.colwise().mean();
  B.rowwise() -= B.colwise().mean();
  A /= A.norm();
  B /= B.norm();
  const Eigen::Matrix2d M = A.transpose() * B;
  Eigen::JacobiSVD<Eigen::Matrix2d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  double s = svd.singularValues()[0];
  const double det = (svd.matrixU() * svd.matrixV().transpose()).determinant();
  s += det < 0.0 ? -svd.singularValues()[1] : svd.singularValues()[1];
  return std::sqrt(std::max(0.0, 1.0 - s * s));
}

inline std::string DataFile(const std::string& relative)
{
#ifdef TUBEMAP_DATA_DIR
  return std::string(TUBEMAP_DATA_DIR) + "/" + relative;
#else
  return relative;
#endif
}
}
}

#endif
