// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapPhantomVolume.h"

#include "tubemapPhantomRandom.h"

#include <Eigen/LU>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <sstream>
#include <thread>
#include <vector>

namespace tubemap
{
namespace
{
constexpr double kCell = 4.0;       // mm, acceleration grid cell
constexpr Index kGroup = 8;         // sweep intervals per coarse capsule
constexpr int kMaxWalk = 400;       // sweep steps a voxel may walk from its cell's hint
constexpr double kTwoPi = 6.283185307179586;
const double kInf = std::numeric_limits<double>::infinity();

double Phi(double z)
{
  return 0.5 * std::erfc(-z * 0.70710678118654752440);
}

double DistanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b, double* fraction = nullptr)
{
  const Vec3 ab = b - a;
  const double l2 = ab.squaredNorm();
  double t = l2 > 0.0 ? (p - a).dot(ab) / l2 : 0.0;
  t = std::min(std::max(t, 0.0), 1.0);
  if (fraction)
  {
    *fraction = t;
  }
  return (p - (a + t * ab)).norm();
}

// The HU profile across the lumen surface (see the header).
struct Profile
{
  double Air, Wall, Fat, Thickness, Sigma, Delta;
  double FatBeyond; // F above which the value is exactly Fat
  double AirBelow;  // F below which the value is exactly Air

  Profile(const PhantomParameters& p, double sigma)
    : Air(p.AirHU)
    , Wall(p.WallHU)
    , Fat(p.FatHU)
    , Thickness(p.WallThickness)
    , Sigma(sigma)
  {
    // Solve HU(0) = SurfaceHU for delta: Phi(-delta / sigma) = target.
    const double outer = (this->Fat - this->Wall) * Phi(-this->Thickness / sigma);
    double target = (p.SurfaceHU - this->Air - outer) / (this->Wall - this->Air);
    target = std::min(std::max(target, 1e-12), 1.0 - 1e-12);
    double lo = -40.0, hi = 40.0; // z with Phi(z) = target
    for (int it = 0; it < 200; ++it)
    {
      const double mid = 0.5 * (lo + hi);
      (Phi(mid) < target ? lo : hi) = mid;
    }
    this->Delta = -0.5 * (lo + hi) * sigma;
    this->FatBeyond = this->Thickness + 6.0 * sigma;
    this->AirBelow = std::min(this->Delta, 0.0) - 6.0 * sigma;
  }

  // F: distance to the lumen surface; Fb: to the wall without polyps (Fb <= F); lumen: the
  // lumen's content (Air, or a blend with tagged fluid).
  double HU(double F, double Fb) const { return this->HU(F, Fb, this->Air); }
  double HU(double F, double Fb, double lumen) const
  {
    if (Fb >= this->FatBeyond)
    {
      return this->Fat;
    }
    if (F <= this->AirBelow)
    {
      return lumen;
    }
    const double inv = 1.0 / this->Sigma;
    return lumen + (this->Wall - lumen) * Phi((F - this->Delta) * inv) +
      (this->Fat - this->Wall) * Phi((Fb - this->Thickness) * inv);
  }
  // The lumen's content where the fluid level lies `depth` mm above x (see Distances).
  double Lumen(double depth, double fluid) const
  {
    return depth == -std::numeric_limits<double>::infinity()
      ? this->Air
      : this->Air + (fluid - this->Air) * Phi(depth / this->Sigma);
  }
};
}

// ------------------------------------------------------------------------------------------------
struct PhantomVolumeSampler::Accelerator
{
  double Band = 0.0; // distance beyond R(s) the structure covers
  Vec3 Origin = Vec3::Zero();
  Index N[3] = { 0, 0, 0 };
  std::vector<std::uint32_t> Offsets; // per cell, into Hints
  std::vector<std::int32_t> Hints;    // starting sweep samples

  // The hints of the cell holding p, as [begin, end) pointers; empty outside.
  inline void Lookup(const Vec3& p, const std::int32_t*& begin, const std::int32_t*& end) const
  {
    const double fx = (p.x() - this->Origin.x()) * (1.0 / kCell);
    const double fy = (p.y() - this->Origin.y()) * (1.0 / kCell);
    const double fz = (p.z() - this->Origin.z()) * (1.0 / kCell);
    if (!(fx >= 0.0 && fy >= 0.0 && fz >= 0.0 && fx < static_cast<double>(this->N[0]) &&
          fy < static_cast<double>(this->N[1]) && fz < static_cast<double>(this->N[2])))
    {
      begin = end = nullptr;
      return;
    }
    const Index c = static_cast<Index>(fx) +
      this->N[0] * (static_cast<Index>(fy) + this->N[1] * static_cast<Index>(fz));
    begin = this->Hints.data() + this->Offsets[c];
    end = this->Hints.data() + this->Offsets[c + 1];
  }
};

namespace
{
std::shared_ptr<PhantomVolumeSampler::Accelerator> BuildAccelerator(
  const PhantomCenterline& centerline, double band)
{
  using Acc = PhantomVolumeSampler::Accelerator;
  auto acc = std::make_shared<Acc>();
  acc->Band = band;
  const Polyline3& P = centerline.SamplePoints();
  const Index intervals = centerline.SampleCount() - 1;
  const double h = centerline.SampleSpacing();
  const Index groups = (intervals + kGroup - 1) / kGroup;

  struct Capsule
  {
    Vec3 A, B;
    double Rho;
    Index I0, I1;
  };
  std::vector<Capsule> caps(groups);
  Vec3 lo = P[0], hi = P[0];
  for (Index g = 0; g < groups; ++g)
  {
    Capsule& c = caps[g];
    c.I0 = g * kGroup;
    c.I1 = std::min(intervals, c.I0 + kGroup);
    c.A = P[c.I0];
    c.B = P[c.I1];
    double sag = 0.0, rmax = 0.0;
    for (Index i = c.I0; i <= c.I1; ++i)
    {
      sag = std::max(sag, DistanceToSegment(P[i], c.A, c.B));
      rmax = std::max(rmax, centerline.RadiusAt(static_cast<double>(i) * h));
    }
    c.Rho = rmax + sag + band;
    lo = lo.cwiseMin(c.A.cwiseMin(c.B) - Vec3::Constant(c.Rho));
    hi = hi.cwiseMax(c.A.cwiseMax(c.B) + Vec3::Constant(c.Rho));
  }
  acc->Origin = lo - Vec3::Constant(kCell);
  for (int a = 0; a < 3; ++a)
  {
    acc->N[a] = static_cast<Index>(std::ceil((hi[a] - acc->Origin[a]) / kCell)) + 1;
  }
  const Index cells = acc->N[0] * acc->N[1] * acc->N[2];
  const double halfDiagonal = 0.5 * std::sqrt(3.0) * kCell;

  auto cellCenter = [&](Index x, Index y, Index z) {
    return Vec3(acc->Origin.x() + (static_cast<double>(x) + 0.5) * kCell,
      acc->Origin.y() + (static_cast<double>(y) + 0.5) * kCell,
      acc->Origin.z() + (static_cast<double>(z) + 0.5) * kCell);
  };
  // Pass 1 counts, pass 2 fills: capsule ids per cell in increasing order.
  std::vector<std::uint32_t> count(cells + 1, 0);
  std::vector<std::int32_t> ids;
  for (int pass = 0; pass < 2; ++pass)
  {
    if (pass == 1)
    {
      std::uint32_t sum = 0;
      for (Index c = 0; c < cells; ++c)
      {
        const std::uint32_t n = count[c];
        count[c] = sum;
        sum += n;
      }
      count[cells] = sum;
      ids.resize(sum);
    }
    std::vector<std::uint32_t> fill;
    if (pass == 1)
    {
      fill.assign(count.begin(), count.end() - 1);
    }
    for (Index g = 0; g < groups; ++g)
    {
      const Capsule& c = caps[g];
      const Vec3 bl = c.A.cwiseMin(c.B) - Vec3::Constant(c.Rho + halfDiagonal);
      const Vec3 bh = c.A.cwiseMax(c.B) + Vec3::Constant(c.Rho + halfDiagonal);
      Index r0[3], r1[3];
      for (int a = 0; a < 3; ++a)
      {
        r0[a] = std::max<Index>(0, static_cast<Index>(std::floor((bl[a] - acc->Origin[a]) / kCell)));
        r1[a] = std::min<Index>(acc->N[a] - 1,
          static_cast<Index>(std::floor((bh[a] - acc->Origin[a]) / kCell)));
      }
      for (Index z = r0[2]; z <= r1[2]; ++z)
        for (Index y = r0[1]; y <= r1[1]; ++y)
          for (Index x = r0[0]; x <= r1[0]; ++x)
          {
            if (DistanceToSegment(cellCenter(x, y, z), c.A, c.B) > c.Rho + halfDiagonal)
            {
              continue;
            }
            const Index cell = x + acc->N[0] * (y + acc->N[1] * z);
            if (pass == 0)
            {
              ++count[cell];
            }
            else
            {
              ids[fill[cell]++] = static_cast<std::int32_t>(g);
            }
          }
    }
  }
  // Runs of consecutive capsules (one per nearby part of the colon) -> one hint each: the sweep
  // sample of the run nearest the cell's centre.
  acc->Offsets.assign(cells + 1, 0);
  acc->Hints.clear();
  acc->Hints.reserve(ids.size() / 8 + 16);
  for (Index z = 0; z < acc->N[2]; ++z)
    for (Index y = 0; y < acc->N[1]; ++y)
      for (Index x = 0; x < acc->N[0]; ++x)
      {
        const Index cell = x + acc->N[0] * (y + acc->N[1] * z);
        acc->Offsets[cell] = static_cast<std::uint32_t>(acc->Hints.size());
        const std::uint32_t b = count[cell], e = count[cell + 1];
        if (b == e)
        {
          continue;
        }
        const Vec3 center = cellCenter(x, y, z);
        std::uint32_t k = b;
        while (k < e)
        {
          std::uint32_t stop = k + 1;
          while (stop < e && ids[stop] <= ids[stop - 1] + 2)
          {
            ++stop;
          }
          double best = kInf;
          Index bestSample = caps[ids[k]].I0;
          for (std::uint32_t q = k; q < stop; ++q)
          {
            const Capsule& c = caps[ids[q]];
            double t;
            const double d = DistanceToSegment(center, c.A, c.B, &t);
            if (d < best)
            {
              best = d;
              bestSample = c.I0 +
                static_cast<Index>(std::llround(t * static_cast<double>(c.I1 - c.I0)));
            }
          }
          acc->Hints.push_back(static_cast<std::int32_t>(bestSample));
          k = stop;
        }
      }
  acc->Offsets[cells] = static_cast<std::uint32_t>(acc->Hints.size());
  return acc;
}

struct Distances
{
  double F = kInf;  // to the lumen surface
  double Fb = kInf; // to the wall without polyps
  double Arc = 0.0;    // the slab's arc length, mm
  double Radius = 0.0; // r(s, theta) there, mm
  double Height = 0.0; // (x - c(s)) . gravity, mm
  // In a fluid pool: how far x lies below the fluid level, mm (negative above it); -inf outside.
  double FluidDepth = -kInf;
};

// F(x) for the part of the colon reached by walking from sweep sample `hint`; +inf when the
// walk does not settle.
Distances PartDistance(const PhantomCenterline& cl, const PhantomWall& wall, const Vec3& x,
  Index hint)
{
  const Polyline3& P = cl.SamplePoints();
  const Polyline3& T = cl.SampleTangents();
  const Index last = cl.SampleCount() - 1;
  auto f = [&](Index i) { return (x - P[i]).dot(T[i]); };
  Index i = std::min(std::max<Index>(hint, 0), last);
  double fi = f(i);
  double fn = 0.0;
  int steps = 0;
  if (fi >= 0.0)
  {
    for (;;)
    {
      if (i == last)
      {
        const double R = cl.RadiusAt(cl.Length());
        const double F = (x - P[last]).norm() - R; // cecum cap
        return { F, F, cl.Length(), R, 0.0, -kInf };
      }
      fn = f(i + 1);
      if (fn < 0.0)
      {
        break;
      }
      ++i;
      fi = fn;
      if (++steps > kMaxWalk)
      {
        return {};
      }
    }
  }
  else
  {
    for (;;)
    {
      if (i == 0)
      {
        const double R = cl.RadiusAt(0.0);
        const double F = (x - P[0]).norm() - R; // anus cap
        return { F, F, 0.0, R, 0.0, -kInf };
      }
      fn = fi;
      --i;
      fi = f(i);
      if (fi >= 0.0)
      {
        break;
      }
      if (++steps > kMaxWalk)
      {
        return {};
      }
    }
  }
  // Slab [i, i+1]: solve (x - c(t)) . Ttilde(t) = 0, c and Ttilde linear in t.
  const Vec3 dc = P[i + 1] - P[i];
  const Vec3 dT = T[i + 1] - T[i];
  const double a0 = fi;
  const double a2 = -dc.dot(dT);
  const double a1 = fn - a0 - a2;
  double t = a0 / (a0 - fn);
  for (int it = 0; it < 3; ++it)
  {
    const double q = a0 + t * (a1 + t * a2);
    const double dq = a1 + 2.0 * t * a2;
    if (dq == 0.0)
    {
      break;
    }
    t -= q / dq;
  }
  t = std::min(std::max(t, 0.0), 1.0);
  const PhantomFrame fr = cl.FrameAt(i, t);
  Vec3 v = x - fr.Origin;
  v -= v.dot(fr.Tangent) * fr.Tangent;
  const double d = v.norm();
  double c = 1.0, s = 0.0;
  if (d > 1e-12)
  {
    c = v.dot(fr.Normal) / d;
    s = v.dot(fr.Binormal) / d;
    const double n = std::sqrt(c * c + s * s);
    c /= n;
    s /= n;
  }
  const double arc = (static_cast<double>(i) + t) * cl.SampleSpacing();
  const PhantomWallSample w = wall.Evaluate(arc, c, s);
  // The angular term of the gradient is dr/dtheta / d; near the axis that is singular, but there
  // x is deep in the lumen and only the sign matters, so d is bounded below by r / 2.
  const double invd = 1.0 / std::max(d, std::max(0.5 * w.Radius, 1e-3));
  const double gt = w.DrDtheta * invd;
  Distances out;
  out.Arc = arc;
  out.Radius = w.Radius;
  out.Height = (x - fr.Origin).dot(PhantomGravity());
  out.F = (d - w.Radius) / std::sqrt(1.0 + w.DrDs * w.DrDs + gt * gt);
  if (w.PolypId < 0)
  {
    out.Fb = out.F;
  }
  else
  {
    const double gb = w.BaseDrDtheta * invd;
    out.Fb = (d - w.BaseRadius) / std::sqrt(1.0 + w.BaseDrDs * w.BaseDrDs + gb * gb);
  }
  return out;
}

// The nearest part of the colon wins (their walls never touch); then a collapse closes its
// lumen (tubemapPhantomCollapse.h): chosen before, so the part is picked by its open lumen.
inline Distances Distance(const PhantomCenterline& cl, const PhantomWall& wall,
  const std::vector<PhantomCollapse>& collapses, const std::vector<PhantomFluidPool>& pools,
  const PhantomVolumeSampler::Accelerator& acc, const Vec3& x)
{
  const std::int32_t* b;
  const std::int32_t* e;
  acc.Lookup(x, b, e);
  Distances best;
  for (const std::int32_t* h = b; h != e; ++h)
  {
    const Distances d = PartDistance(cl, wall, x, *h);
    if (d.F < best.F)
    {
      best = d;
    }
    if (best.F < -acc.Band)
    {
      break; // deep in one part's lumen: no other part can be near
    }
  }
  if (!collapses.empty() && best.F != kInf)
  {
    const double w = PhantomCollapseWeight(collapses, best.Arc);
    if (w > 0.0)
    {
      // Fb (the wall's outer side) stays: the closed lumen is tissue, not fat.
      best.F += w * (best.Radius + PhantomParameters::CollapseClosure);
    }
  }
  if (!pools.empty() && best.F != kInf)
  {
    const double f = PhantomFluidFill(pools, best.Arc);
    if (f > 0.0)
    {
      const double level =
        (cl.RadiusAt(best.Arc) + PhantomParameters::PoolClosure) * (1.0 - 2.0 * f);
      best.FluidDepth = best.Height - level;
    }
  }
  return best;
}

template <class T>
T Convert(double hu);
template <>
float Convert<float>(double hu)
{
  return static_cast<float>(hu);
}
template <>
std::int16_t Convert<std::int16_t>(double hu)
{
  const double r = std::nearbyint(hu);
  return static_cast<std::int16_t>(std::min(32767.0, std::max(-32768.0, r)));
}
}

// ------------------------------------------------------------------------------------------------
void VolumeGrid::Validate() const
{
  for (int a = 0; a < 3; ++a)
  {
    if (this->Dimensions[a] < 1)
    {
      throw Error("volume grid dimension " + std::to_string(a) + " is " +
        std::to_string(this->Dimensions[a]) + "; it must be at least 1");
    }
    if (this->Dimensions[a] > (Index(1) << 20))
    {
      throw Error("volume grid dimension " + std::to_string(a) + " is " +
        std::to_string(this->Dimensions[a]) + "; at most 1048576 is supported");
    }
  }
  if (this->VoxelCount() > (Index(1) << 34))
  {
    throw Error("volume grid has " + std::to_string(this->VoxelCount()) +
      " voxels; at most 2^34 are supported");
  }
  for (int a = 0; a < 3; ++a)
  {
    if (!std::isfinite(this->Spacing[a]) || this->Spacing[a] <= 0.0)
    {
      std::ostringstream msg;
      msg << "volume grid spacing " << a << " is " << this->Spacing[a]
          << "; it must be a positive number";
      throw Error(msg.str());
    }
    if (!std::isfinite(this->Origin[a]))
    {
      throw Error("volume grid origin is not finite");
    }
  }
  if (!this->Direction.allFinite())
  {
    throw Error("volume grid direction matrix is not finite");
  }
  for (int a = 0; a < 3; ++a)
  {
    const double n = this->Direction.col(a).norm();
    if (std::abs(n - 1.0) > 1e-3)
    {
      std::ostringstream msg;
      msg << "volume grid direction column " << a << " has length " << n << "; it must be 1";
      throw Error(msg.str());
    }
  }
  if (std::abs(this->Direction.determinant()) < 1e-3)
  {
    throw Error("volume grid direction matrix is singular (its axes are nearly coplanar)");
  }
}

VolumeGrid AxisAlignedVolumeGrid(const Vec3& lo, const Vec3& hi, double spacing, double margin)
{
  if (!std::isfinite(spacing) || spacing <= 0.0)
  {
    std::ostringstream msg;
    msg << "volume grid spacing " << spacing << " mm is not a positive number";
    throw Error(msg.str());
  }
  if (!std::isfinite(margin) || margin < 0.0)
  {
    std::ostringstream msg;
    msg << "volume grid margin " << margin << " mm is not a non-negative number";
    throw Error(msg.str());
  }
  if (!lo.allFinite() || !hi.allFinite() || (hi - lo).minCoeff() < 0.0)
  {
    throw Error("volume grid box is empty or not finite");
  }
  VolumeGrid g;
  g.Origin = lo - Vec3::Constant(margin);
  g.Spacing = Vec3::Constant(spacing);
  for (int a = 0; a < 3; ++a)
  {
    g.Dimensions[a] =
      static_cast<Index>(std::ceil((hi[a] - lo[a] + 2.0 * margin) / spacing - 1e-9)) + 1;
  }
  g.Validate();
  return g;
}

// ------------------------------------------------------------------------------------------------
PhantomVolumeSampler::PhantomVolumeSampler(const PhantomCenterline& centerline,
  const PhantomWall& wall, const PhantomParameters& parameters)
  : Centerline(centerline)
  , Wall(wall)
  , Parameters(parameters)
{
  ValidatePhantomParameters(parameters);
  this->CollapseList = PlacePhantomCollapses(centerline, wall.Polyps(), parameters);
  this->PoolList =
    PlacePhantomFluidPools(centerline, wall.Polyps(), this->CollapseList, parameters);
}

PhantomVolumeSampler::~PhantomVolumeSampler() = default;

std::shared_ptr<const PhantomVolumeSampler::Accelerator> PhantomVolumeSampler::GetAccelerator(
  double band) const
{
  std::lock_guard<std::mutex> lock(this->CacheMutex);
  if (!this->Cache || this->Cache->Band < band)
  {
    // Round up generously so that typical voxel sizes share one structure.
    const double b = std::max(band, this->Parameters.WallThickness + 10.0);
    this->Cache = BuildAccelerator(this->Centerline, std::ceil(b));
  }
  return this->Cache;
}

double PhantomVolumeSampler::LumenDistance(const Vec3& point) const
{
  if (!point.allFinite())
  {
    throw Error("phantom volume: the query point is not finite");
  }
  auto acc = this->GetAccelerator(this->Parameters.WallThickness + 10.0);
  return Distance(this->Centerline, this->Wall, this->CollapseList, this->PoolList, *acc, point).F;
}

double PhantomVolumeSampler::SampleHU(const Vec3& point, double voxelSize) const
{
  if (!point.allFinite())
  {
    throw Error("phantom volume: the query point is not finite");
  }
  if (!std::isfinite(voxelSize) || voxelSize <= 0.0)
  {
    std::ostringstream msg;
    msg << "phantom volume: voxel size " << voxelSize << " mm is not a positive number";
    throw Error(msg.str());
  }
  const Profile prof(this->Parameters, this->Parameters.PartialVolumeSigma * voxelSize);
  auto acc = this->GetAccelerator(prof.FatBeyond + 1.0);
  const Distances d = Distance(this->Centerline, this->Wall, this->CollapseList, this->PoolList, *acc, point);
  return prof.HU(d.F, d.Fb, prof.Lumen(d.FluidDepth, this->Parameters.FluidHU));
}

void PhantomVolumeSampler::Sample(
  const VolumeGrid& grid, float* hu, double noiseSigma, const ProgressCallback& progress) const
{
  this->SampleImpl(grid, hu, noiseSigma, progress);
}

void PhantomVolumeSampler::Sample(const VolumeGrid& grid, std::int16_t* hu, double noiseSigma,
  const ProgressCallback& progress) const
{
  this->SampleImpl(grid, hu, noiseSigma, progress);
}

template <class T>
void PhantomVolumeSampler::SampleImpl(
  const VolumeGrid& grid, T* out, double noiseSigma, const ProgressCallback& progress) const
{
  grid.Validate();
  if (!out)
  {
    throw Error("phantom volume: the output buffer is null");
  }
  if (!std::isfinite(noiseSigma) || noiseSigma < 0.0)
  {
    std::ostringstream msg;
    msg << "phantom volume: noise sigma " << noiseSigma << " HU is not a non-negative number";
    throw Error(msg.str());
  }
  const double voxel = grid.Spacing.maxCoeff();
  const Profile prof(this->Parameters, this->Parameters.PartialVolumeSigma * voxel);
  auto accPtr = this->GetAccelerator(prof.FatBeyond + 1.0);
  const Accelerator& acc = *accPtr;
  const PhantomCenterline& cl = this->Centerline;
  const PhantomWall& wall = this->Wall;
  const std::vector<PhantomCollapse>& collapses = this->CollapseList;
  const std::vector<PhantomFluidPool>& pools = this->PoolList;
  const double fluidHU = this->Parameters.FluidHU;

  const Index nx = grid.Dimensions[0], ny = grid.Dimensions[1], nz = grid.Dimensions[2];
  const Vec3 ax = grid.Direction.col(0) * grid.Spacing[0];
  const Vec3 ay = grid.Direction.col(1) * grid.Spacing[1];
  const Vec3 az = grid.Direction.col(2) * grid.Spacing[2];
  const std::uint64_t noiseSeed = PhantomSubSeed(this->Parameters.Seed, 5);

  auto slice = [&](Index k) {
    for (Index j = 0; j < ny; ++j)
    {
      const Vec3 row = grid.Origin + static_cast<double>(j) * ay + static_cast<double>(k) * az;
      T* dst = out + nx * (j + ny * k);
      const Index base = nx * (j + ny * k);
      std::uint64_t cachedPair = ~std::uint64_t(0);
      double z0 = 0.0, z1 = 0.0;
      for (Index i = 0; i < nx; ++i)
      {
        const Vec3 x = row + static_cast<double>(i) * ax;
        const Distances d = Distance(cl, wall, collapses, pools, acc, x);
        double value = d.Fb == kInf ? prof.Fat
          : pools.empty()             ? prof.HU(d.F, d.Fb)
                                      : prof.HU(d.F, d.Fb, prof.Lumen(d.FluidDepth, fluidHU));
        if (noiseSigma > 0.0)
        {
          // Box-Muller on a counter-based hash: voxel pairs (2m, 2m+1) share one draw.
          const std::uint64_t lin = static_cast<std::uint64_t>(base + i);
          const std::uint64_t pair = lin >> 1;
          if (pair != cachedPair)
          {
            const std::uint64_t h1 = PhantomHash(noiseSeed ^ (2 * pair));
            const std::uint64_t h2 = PhantomHash(noiseSeed ^ (2 * pair + 1));
            const double u1 = 1.0 - PhantomUnitDouble(h1);
            const double u2 = PhantomUnitDouble(h2);
            const double r = std::sqrt(-2.0 * std::log(u1));
            z0 = r * std::cos(kTwoPi * u2);
            z1 = r * std::sin(kTwoPi * u2);
            cachedPair = pair;
          }
          value += noiseSigma * ((lin & 1) ? z1 : z0);
        }
        dst[i] = Convert<T>(value);
      }
    }
  };

  int threads = this->Parameters.Threads > 0 ? this->Parameters.Threads
                                              : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::max(1, std::min<int>(threads, static_cast<int>(std::min<Index>(nz, 256))));
  std::atomic<Index> nextSlice{ 0 };
  std::atomic<Index> doneSlices{ 0 };
  std::atomic<bool> stop{ false };
  std::exception_ptr workerError;
  std::mutex errorMutex;
  auto worker = [&]() {
    try
    {
      for (;;)
      {
        if (stop.load(std::memory_order_relaxed))
        {
          return;
        }
        const Index k = nextSlice.fetch_add(1);
        if (k >= nz)
        {
          return;
        }
        slice(k);
        doneSlices.fetch_add(1);
      }
    }
    catch (...)
    {
      std::lock_guard<std::mutex> lock(errorMutex);
      if (!workerError)
      {
        workerError = std::current_exception();
      }
      stop = true;
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  for (int t = 1; t < threads; ++t)
  {
    pool.emplace_back(worker);
  }
  std::exception_ptr mainError;
  try
  {
    ReportProgress(progress, 0.0);
    for (;;)
    {
      if (stop.load())
      {
        break;
      }
      const Index k = nextSlice.fetch_add(1);
      if (k >= nz)
      {
        break;
      }
      slice(k);
      const Index done = doneSlices.fetch_add(1) + 1;
      ReportProgress(progress, static_cast<double>(done) / static_cast<double>(nz));
    }
  }
  catch (...)
  {
    mainError = std::current_exception();
    stop = true;
  }
  for (std::thread& t : pool)
  {
    t.join();
  }
  if (mainError)
  {
    std::rethrow_exception(mainError);
  }
  if (workerError)
  {
    std::rethrow_exception(workerError);
  }
  ReportProgress(progress, 1.0);
}

}
