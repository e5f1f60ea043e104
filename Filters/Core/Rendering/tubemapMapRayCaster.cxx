// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapMapRayCaster.h"

#include "tubemapMapMeshShading.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <utility>

namespace tubemap
{
namespace
{
constexpr int TableSize = 4096;

void CheckArray(const Polyline3& a, const TriMesh& map, const char* name)
{
  if (a.empty())
  {
    std::ostringstream msg;
    msg << "the flattened map has no " << name << " array";
    throw Error(msg.str());
  }
  if (a.size() != map.Points.size())
  {
    std::ostringstream msg;
    msg << "the " << name << " array has " << a.size() << " points; the map has "
        << map.Points.size();
    throw Error(msg.str());
  }
  for (const Triangle& t : map.Triangles)
  {
    for (Index v : t)
    {
      if (v >= 0 && v < static_cast<Index>(a.size()) && !a[static_cast<std::size_t>(v)].allFinite())
      {
        std::ostringstream msg;
        msg << name << " of map point " << v << " is not finite";
        throw Error(msg.str());
      }
    }
  }
}

void CheckNonNegative(double v, const char* name)
{
  if (!(v >= 0.0) || !std::isfinite(v))
  {
    std::ostringstream msg;
    msg << name << " is " << v << "; it must be finite and >= 0";
    throw Error(msg.str());
  }
}

inline std::uint8_t ToByte(double c)
{
  c = c < 0.0 ? 0.0 : (c > 1.0 ? 1.0 : c);
  return static_cast<std::uint8_t>(c * 255.0 + 0.5);
}

inline void WritePixel(std::uint8_t* p, const Vec3& rgb)
{
  p[0] = ToByte(rgb[0]);
  p[1] = ToByte(rgb[1]);
  p[2] = ToByte(rgb[2]);
  p[3] = 255;
}

// Phong with the light at the eye: n.l is also n.h.
inline Vec3 Phong(const Vec3& color, double ndotl, const MapLighting& l)
{
  ndotl = ndotl > 0.0 ? ndotl : 0.0;
  const double spec = l.Specular * (ndotl > 0.0 ? std::pow(ndotl, l.SpecularPower) : 0.0);
  return color * (l.Ambient + l.Diffuse * ndotl) + Vec3::Constant(spec);
}
}

MapRayCaster::MapRayCaster(
  const MapRenderInput& input, const MapVolume* volume, const MapRenderOptions& options)
  : Opts(options)
  , Vol(volume)
  , MapMesh(input.Map)
  , X(input.Position3D)
  , C(input.CameraPosition)
{
  const MapRenderOptions& o = this->Opts;
  const bool volumeMode =
    o.Mode == MapRenderMode::Isosurface || o.Mode == MapRenderMode::DirectVolume;
  if (this->MapMesh.Points.empty() || this->MapMesh.Triangles.empty())
  {
    throw Error("the flattened map is empty (no points or no triangles)");
  }
  // Geometry first: it validates the triangles and the (u, v) coordinates.
  const MapImageGeometry g =
    ComputeMapImageGeometry(this->MapMesh, o.MmPerPixel, o.LongerSidePixels, o.MarginPixels);
  CheckArray(this->X, this->MapMesh, "Position3D");
  CheckArray(this->C, this->MapMesh, "CameraPosition");
  if (!std::isfinite(o.WallValue))
  {
    throw Error("the wall value is not finite");
  }
  if (!(o.StepFactor > 0.0 && o.StepFactor <= 0.5))
  {
    std::ostringstream msg;
    msg << "the step factor is " << o.StepFactor
        << "; it must be in (0, 0.5] (steps of at most half the smallest voxel spacing)";
    throw Error(msg.str());
  }
  CheckNonNegative(o.FarFactor, "the far factor");
  CheckNonNegative(o.FarOffset, "the far offset");
  if (o.RefineSteps < 0 || o.RefineSteps > 16)
  {
    throw Error("the number of refinement steps must be in [0, 16]");
  }
  CheckNonNegative(o.Lighting.Ambient, "the ambient coefficient");
  CheckNonNegative(o.Lighting.Diffuse, "the diffuse coefficient");
  CheckNonNegative(o.Lighting.Specular, "the specular coefficient");
  CheckNonNegative(o.Lighting.SpecularPower, "the specular power");
  if (!o.SurfaceColor.allFinite() || !o.Background.allFinite())
  {
    throw Error("the surface or background colour is not finite");
  }
  CheckNonNegative(o.CurvatureRange, "the curvature range");
  CheckNonNegative(o.MaxOutsideFraction, "the allowed fraction of points outside the volume");

  if (volumeMode)
  {
    if (!volume || volume->Empty())
    {
      throw Error(o.Mode == MapRenderMode::Isosurface
          ? "the Isosurface mode needs a volume (use a mesh mode without one)"
          : "the DirectVolume mode needs a volume (use a mesh mode without one)");
    }
    this->StepMm = o.StepFactor * volume->MinSpacing();
    // The volume must enclose the surface: count referenced Position3D points outside its box.
    std::vector<char> used(this->MapMesh.Points.size(), 0);
    for (const Triangle& t : this->MapMesh.Triangles)
    {
      for (Index v : t)
      {
        used[static_cast<std::size_t>(v)] = 1;
      }
    }
    Index n = 0;
    for (std::size_t i = 0; i < used.size(); ++i)
    {
      if (!used[i])
      {
        continue;
      }
      ++n;
      if (!volume->ContainsIndex(volume->WorldToIndex(this->X[i]), 1.0))
      {
        ++this->Outside;
      }
    }
    if (static_cast<double>(this->Outside) > o.MaxOutsideFraction * static_cast<double>(n))
    {
      Vec3 lo, hi;
      volume->WorldBounds(lo, hi);
      std::ostringstream msg;
      msg << this->Outside << " of " << n << " Position3D points ("
          << 100.0 * static_cast<double>(this->Outside) / static_cast<double>(n)
          << " %) lie outside the volume's bounds [" << lo.transpose() << "] - ["
          << hi.transpose()
          << "] mm: the volume does not enclose the surface (another volume, or another "
             "coordinate frame?)";
      throw Error(msg.str());
    }
  }
  if (o.Mode == MapRenderMode::DirectVolume)
  {
    if (o.OpacityFunction.Empty() || o.OpacityFunction.Components() != 1)
    {
      throw Error("the DirectVolume mode needs an opacity transfer function (HU, alpha nodes)");
    }
    if (o.ColorFunction.Empty() || o.ColorFunction.Components() != 3)
    {
      throw Error("the DirectVolume mode needs a colour transfer function (HU, r, g, b nodes)");
    }
    if (!(o.OpacityUnitDistance > 0.0) || !std::isfinite(o.OpacityUnitDistance))
    {
      throw Error("the opacity unit distance must be positive");
    }
    if (!(o.EarlyTermination > 0.0 && o.EarlyTermination <= 1.0))
    {
      throw Error("the early termination opacity must be in (0, 1]");
    }
    this->ColorLUT = rendering::TransferTable(o.ColorFunction, TableSize);
    this->OpacityLUT = rendering::TransferTable(o.OpacityFunction, TableSize);
    // Step correction baked into the table (VTK's volume mapper corrects its own the same way).
    const double e = this->StepMm / o.OpacityUnitDistance;
    for (std::size_t i = 0; i < this->OpacityLUT.RGBA.size(); ++i)
    {
      const double a = std::min(1.0, std::max(0.0, double(this->OpacityLUT.RGBA[i])));
      this->OpacityLUT.RGBA[i] = static_cast<float>(1.0 - std::pow(1.0 - a, e));
    }
  }
  if (o.Supersampling < 1 || o.Supersampling > 4)
  {
    throw Error("supersampling is " + std::to_string(o.Supersampling) +
      " rays per pixel side; it must be 1 to 4");
  }
  this->ImageGeometry = g;
  MapImageGeometry rays = g;
  if (o.Supersampling > 1)
  {
    // Sub-pixel centres of pixel (i, j): Origin + Spacing ((i, j) + ((k + 1/2) / S - 1/2)).
    const int ss = o.Supersampling;
    rays.Spacing = g.Spacing / ss;
    rays.Origin = g.Origin - Vec2::Constant(0.5 * g.Spacing * (ss - 1) / ss);
    rays.Width = g.Width * ss;
    rays.Height = g.Height * ss;
  }
  this->Raster = MapRasterizer(this->MapMesh, rays);
  this->PrepareMesh();
  if (volumeMode)
  {
    this->PrepareBlocks();
  }
}

void MapRayCaster::PrepareMesh()
{
  if (this->Opts.Mode == MapRenderMode::MeshShading)
  {
    this->VertexNormals = MapVertexNormals(this->X, this->MapMesh.Triangles);
  }
  else if (this->Opts.Mode == MapRenderMode::MeshCurvature)
  {
    this->VertexValues = MapMeanCurvature(this->X, this->C, this->MapMesh.Triangles);
    double range = this->Opts.CurvatureRange;
    if (range == 0.0)
    {
      std::vector<double> mags;
      mags.reserve(this->VertexValues.size());
      for (double h : this->VertexValues)
      {
        mags.push_back(std::abs(h));
      }
      if (!mags.empty())
      {
        const std::size_t k = static_cast<std::size_t>(0.95 * static_cast<double>(mags.size() - 1));
        std::nth_element(mags.begin(), mags.begin() + static_cast<std::ptrdiff_t>(k), mags.end());
        range = mags[k];
      }
    }
    this->CurvatureScale = range > 0.0 ? 1.0 / range : 1.0;
  }
}

namespace
{
constexpr int BlockCells = 8;

// Per block of BlockCells^3 cells: min and max over its voxels, far faces included (a sample in
// cell i interpolates voxels i and i+1). NaN voxels make the block unskippable (max = +inf).
template <class T>
void BlockRanges(const T* data, const std::array<int, 3>& dims, const std::array<int, 3>& nb,
  std::vector<float>& lo, std::vector<float>& hi)
{
  const std::size_t total = static_cast<std::size_t>(nb[0]) * nb[1] * nb[2];
  lo.assign(total, std::numeric_limits<float>::infinity());
  hi.assign(total, -std::numeric_limits<float>::infinity());
  const std::size_t sy = static_cast<std::size_t>(dims[0]);
  const std::size_t sz = sy * static_cast<std::size_t>(dims[1]);
  auto work = [&](int bz0, int bz1) {
    std::vector<float> rowLo(static_cast<std::size_t>(nb[0])), rowHi(rowLo.size());
    for (int bz = bz0; bz < bz1; ++bz)
    {
      const int z0 = bz * BlockCells, z1 = std::min(dims[2] - 1, z0 + BlockCells);
      for (int by = 0; by < nb[1]; ++by)
      {
        const int y0 = by * BlockCells, y1 = std::min(dims[1] - 1, y0 + BlockCells);
        std::fill(rowLo.begin(), rowLo.end(), std::numeric_limits<float>::infinity());
        std::fill(rowHi.begin(), rowHi.end(), -std::numeric_limits<float>::infinity());
        for (int z = z0; z <= z1; ++z)
        {
          for (int y = y0; y <= y1; ++y)
          {
            const T* row = data + static_cast<std::size_t>(z) * sz + static_cast<std::size_t>(y) * sy;
            for (int bx = 0; bx < nb[0]; ++bx)
            {
              const int x0 = bx * BlockCells, x1 = std::min(dims[0] - 1, x0 + BlockCells);
              float l = rowLo[static_cast<std::size_t>(bx)], h = rowHi[static_cast<std::size_t>(bx)];
              for (int x = x0; x <= x1; ++x)
              {
                const float v = static_cast<float>(row[x]);
                if (v == v)
                {
                  l = v < l ? v : l;
                  h = v > h ? v : h;
                }
                else
                {
                  h = std::numeric_limits<float>::infinity();
                }
              }
              rowLo[static_cast<std::size_t>(bx)] = l;
              rowHi[static_cast<std::size_t>(bx)] = h;
            }
          }
        }
        const std::size_t base = (static_cast<std::size_t>(bz) * nb[1] + by) * nb[0];
        std::copy(rowLo.begin(), rowLo.end(), lo.begin() + static_cast<std::ptrdiff_t>(base));
        std::copy(rowHi.begin(), rowHi.end(), hi.begin() + static_cast<std::ptrdiff_t>(base));
      }
    }
  };
  const int threads =
    static_cast<int>(std::max(1u, std::min(8u, std::thread::hardware_concurrency())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t)
  {
    pool.emplace_back(work, nb[2] * t / threads, nb[2] * (t + 1) / threads);
  }
  work(0, nb[2] / threads);
  for (std::thread& t : pool)
  {
    t.join();
  }
}
}

void MapRayCaster::PrepareBlocks()
{
  const std::array<int, 3>& dims = this->Vol->Dimensions();
  for (int a = 0; a < 3; ++a)
  {
    this->Blocks[a] = (dims[a] - 1 + BlockCells - 1) / BlockCells; // cells, not voxels
  }
  std::vector<float> lo, hi;
  if (!this->Opts.EmptySpaceSkipping)
  {
    this->Skip.assign(static_cast<std::size_t>(this->Blocks[0]) * this->Blocks[1] * this->Blocks[2], 0);
    return;
  }
  switch (this->Vol->Type())
  {
    case MapVoxelType::Int16:
      BlockRanges(static_cast<const std::int16_t*>(this->Vol->Data()), dims, this->Blocks, lo, hi);
      break;
    case MapVoxelType::UInt16:
      BlockRanges(static_cast<const std::uint16_t*>(this->Vol->Data()), dims, this->Blocks, lo, hi);
      break;
    case MapVoxelType::Float32:
    default:
      BlockRanges(static_cast<const float*>(this->Vol->Data()), dims, this->Blocks, lo, hi);
      break;
  }
  this->Skip.assign(lo.size(), 0);
  if (this->Opts.Mode == MapRenderMode::Isosurface)
  {
    for (std::size_t b = 0; b < lo.size(); ++b)
    {
      this->Skip[b] = hi[b] < this->Opts.WallValue;
    }
    return;
  }
  // DirectVolume: transparent when every table entry the block's values interpolate is zero.
  const rendering::TransferTable& t = this->OpacityLUT;
  std::vector<int> zeroUpTo(static_cast<std::size_t>(t.Size), 0); // prefix count of non-zero
  int count = 0;
  for (int i = 0; i < t.Size; ++i)
  {
    count += t.RGBA[static_cast<std::size_t>(i) * 4 + 3] > 0.0f;
    zeroUpTo[static_cast<std::size_t>(i)] = count;
  }
  auto entry = [&](double x) {
    double u = t.Max > t.Min ? (x - t.Min) / (t.Max - t.Min) : 0.0;
    u = u < 0.0 ? 0.0 : (u > 1.0 ? 1.0 : u);
    return static_cast<int>(u * (t.Size - 1));
  };
  for (std::size_t b = 0; b < lo.size(); ++b)
  {
    if (!(hi[b] < std::numeric_limits<float>::infinity()) || !(lo[b] <= hi[b]))
    {
      continue;
    }
    const int i0 = std::max(0, entry(lo[b]) - 1);
    const int i1 = std::min(t.Size - 1, entry(hi[b]) + 1);
    const int nonZero = zeroUpTo[static_cast<std::size_t>(i1)] -
      (i0 > 0 ? zeroUpTo[static_cast<std::size_t>(i0 - 1)] : 0);
    this->Skip[b] = nonZero == 0;
  }
}

namespace
{
// One ray of the map: from the camera point Cp through the wall point Xp (length L, direction d,
// l = -d towards the eye), in voxel-index space q0 + k dq, clipped to the samples kLo..kHi.
struct MapRay
{
  Vec3 Xp, Cp, D, L, Q0, DQ;
  double Length = 0.0, KLo = 0.0, KHi = 0.0;
};

// Empty-space skipping over MapRayCaster's blocks (see its Skip member).
class BlockSkipper
{
public:
  BlockSkipper(const std::uint8_t* skip, const std::array<int, 3>& dims, int nbx, int nby)
    : skip(skip)
    , dims(dims)
    , nbx(nbx)
    , nby(nby)
    , maxIdx{ dims[0] - 1.0, dims[1] - 1.0, dims[2] - 1.0 }
  {
  }

  // If sample k (index-space position q) lies in a skippable block, returns the next sample
  // that may not (> k); otherwise k. The block of a sample is that of its interpolation cell.
  long From(long k, const Vec3& q0, const Vec3& dq) const
  {
    const double q[3] = { q0[0] + k * dq[0], q0[1] + k * dq[1], q0[2] + k * dq[2] };
    int cell[3], b[3];
    for (int a = 0; a < 3; ++a)
    {
      const double c = q[a] < 0.0 ? 0.0 : (q[a] > maxIdx[a] ? maxIdx[a] : q[a]);
      cell[a] = std::min(static_cast<int>(c), dims[a] - 2);
      b[a] = cell[a] / BlockCells;
    }
    if (!skip[(static_cast<std::size_t>(b[2]) * nby + b[1]) * nbx + b[0]])
    {
      return k;
    }
    // Leave the block's box [lo, hi) of cells (the last block ends at n - 1 inclusive).
    double tExit = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a)
    {
      if (dq[a] > 0.0)
      {
        tExit = std::min(tExit, (double((b[a] + 1) * BlockCells) - q0[a]) / dq[a]);
      }
      else if (dq[a] < 0.0)
      {
        tExit = std::min(tExit, (double(b[a] * BlockCells) - q0[a]) / dq[a]);
      }
    }
    // The sample just before the exit is rechecked (rounding), so nothing is skipped wrongly.
    const double next = std::ceil(tExit) - 1.0;
    return next > static_cast<double>(k) + 1.0 && next < 9e18 ? static_cast<long>(next) : k + 1;
  }

private:
  // Named as in the ray loop that this was taken from.
  const std::uint8_t* skip;
  const std::array<int, 3>& dims;
  const int nbx, nby;
  const double maxIdx[3];
};

// Isosurface mode: the first crossing of WallValue along the ray (regula falsi), shaded with
// the volume's gradient; rays that never cross it are shaded at the wall point (fallback).
template <class T>
void CastIsosurface(const MapRenderOptions& o, const rendering::VoxelSampler<T>& S,
  const Eigen::Matrix3d& MT, const MapVolume& vol, const BlockSkipper& skipper, double h,
  const MapRay& ray, std::uint8_t* out, float* hp, MapRenderStats& stats)
{
  const MapLighting& light = o.Lighting;
  const double wall = o.WallValue;
  const bool sobel = o.SobelGradient;
  const Vec3 &Xp = ray.Xp, &Cp = ray.Cp, &d = ray.D, &l = ray.L, &q0 = ray.Q0, &dq = ray.DQ;
  const double L = ray.Length, kLo = ray.KLo, kHi = ray.KHi;
  auto skipFrom = [&skipper](long k, const Vec3& a, const Vec3& b) { return skipper.From(k, a, b); };
  bool found = false;
  double tHit = 0.0;
  if (kLo <= kHi)
  {
    const long k0 = static_cast<long>(kLo), k1 = static_cast<long>(kHi);
    double fprev = std::numeric_limits<double>::quiet_NaN();
    bool prevSkipped = false; // sample k-1 was skipped: below the wall, value not computed
    for (long k = k0; k <= k1; ++k)
    {
      const long next = skipFrom(k, q0, dq);
      if (next != k)
      {
        k = next - 1; // the loop's ++k lands on next
        prevSkipped = true;
        continue;
      }
      const double kk = static_cast<double>(k);
      const double f = S(q0[0] + kk * dq[0], q0[1] + kk * dq[1], q0[2] + kk * dq[2]);
      if (f >= wall && prevSkipped && k > k0)
      {
        const double km = kk - 1.0;
        fprev = S(q0[0] + km * dq[0], q0[1] + km * dq[1], q0[2] + km * dq[2]);
      }
      prevSkipped = false;
      if (f >= wall && fprev < wall)
      {
        // Bracket [t_{k-1}, t_k]: linear interpolation, then regula falsi.
        double ta = (kk - 1.0) * h, tb = kk * h, fa = fprev, fb = f;
        double t = ta + (wall - fa) / (fb - fa) * (tb - ta);
        for (int it = 0; it < o.RefineSteps; ++it)
        {
          const double s = t / h;
          const double ft = S(q0[0] + s * dq[0], q0[1] + s * dq[1], q0[2] + s * dq[2]);
          if (!(ft == ft))
          {
            break;
          }
          if (ft < wall)
          {
            ta = t, fa = ft;
          }
          else
          {
            tb = t, fb = ft;
          }
          if (!(fb > fa))
          {
            break;
          }
          t = ta + (wall - fa) / (fb - fa) * (tb - ta);
        }
        tHit = t;
        found = true;
        break;
      }
      fprev = f;
    }
  }
  Vec3 n = l;
  Vec3 hitPoint;
  if (found)
  {
    const double s = tHit / h;
    const double qx = q0[0] + s * dq[0], qy = q0[1] + s * dq[1], qz = q0[2] + s * dq[2];
    const Vec3 g = MT * (sobel ? S.SobelIndexGradient(qx, qy, qz) : S.IndexGradient(qx, qy, qz));
    const double gl = g.norm();
    if (gl > 0.0 && std::isfinite(gl))
    {
      n = -g / gl;
    }
    hitPoint = Cp + tHit * d;
  }
  else
  {
    ++stats.FallbackPixels;
    const double s = L / h;
    const Vec3 qx = q0 + s * dq;
    if (vol.ContainsIndex(qx))
    {
      const Vec3 g = MT * (sobel ? S.SobelIndexGradient(qx[0], qx[1], qx[2])
                                 : S.IndexGradient(qx[0], qx[1], qx[2]));
      const double gl = g.norm();
      if (gl > 0.0 && std::isfinite(gl))
      {
        n = -g / gl;
        if (n.dot(l) < 0.0)
        {
          n = -n;
        }
      }
    }
    hitPoint = Xp;
  }
  WritePixel(out, Phong(o.SurfaceColor, n.dot(l), light));
  if (hp)
  {
    hp[0] = float(hitPoint[0]), hp[1] = float(hitPoint[1]), hp[2] = float(hitPoint[2]);
  }
}

// Direct volume rendering, front to back, to EarlyTermination opacity.
template <class T>
void CastDirectVolume(const MapRenderOptions& o, const rendering::VoxelSampler<T>& S,
  const Eigen::Matrix3d& MT, const rendering::TransferTable& color,
  const rendering::TransferTable& opacity, const BlockSkipper& skipper, double h,
  const MapRay& ray, std::uint8_t* out, float* hp, MapRenderStats& stats)
{
  const MapLighting& light = o.Lighting;
  const Vec3 &Xp = ray.Xp, &Cp = ray.Cp, &d = ray.D, &l = ray.L, &q0 = ray.Q0, &dq = ray.DQ;
  const double kLo = ray.KLo, kHi = ray.KHi;
  auto skipFrom = [&skipper](long k, const Vec3& a, const Vec3& b) { return skipper.From(k, a, b); };
  Vec3 acc = Vec3::Zero();
  double A = 0.0;
  double tHalf = -1.0;
  if (kLo <= kHi)
  {
    const long k0 = static_cast<long>(kLo), k1 = static_cast<long>(kHi);
    for (long k = k0; k <= k1; ++k)
    {
      const long next = skipFrom(k, q0, dq);
      if (next != k)
      {
        k = next - 1;
        continue;
      }
      const double kk = static_cast<double>(k);
      const double qx = q0[0] + kk * dq[0], qy = q0[1] + kk * dq[1], qz = q0[2] + kk * dq[2];
      const double f = S(qx, qy, qz);
      if (!(f == f))
      {
        continue;
      }
      float op[4];
      opacity.Lookup(f, op);
      const double alpha = op[3];
      if (!(alpha > 0.0))
      {
        continue;
      }
      float col[4];
      color.Lookup(f, col);
      Vec3 rgb(col[0], col[1], col[2]);
      if (o.ShadeVolume)
      {
        const Vec3 g = MT * S.IndexGradient(qx, qy, qz);
        const double gl = g.norm();
        rgb = (gl > 0.0 && std::isfinite(gl)) ? Phong(rgb, -g.dot(l) / gl, light)
                                              : Vec3(rgb * (light.Ambient + light.Diffuse));
      }
      const double w = (1.0 - A) * alpha;
      acc += w * rgb;
      A += w;
      if (tHalf < 0.0 && A >= 0.5)
      {
        tHalf = kk * h;
      }
      if (A >= o.EarlyTermination)
      {
        break;
      }
    }
  }
  if (A < 0.5)
  {
    ++stats.LowOpacityPixels;
  }
  WritePixel(out, acc + (1.0 - A) * o.Background);
  if (hp)
  {
    const Vec3 p = tHalf >= 0.0 ? Vec3(Cp + tHalf * d) : Xp;
    hp[0] = float(p[0]), hp[1] = float(p[1]), hp[2] = float(p[2]);
  }
}
}

template <class T>
void MapRayCaster::CastRow(int row, const std::vector<MapPixelSample>& pixels, const T* voxels,
  std::uint8_t* rgba, float* hit, MapRenderStats& stats) const
{
  (void)row;
  const MapRenderOptions& o = this->Opts;
  const MapLighting& light = o.Lighting;
  const rendering::VoxelSampler<T> S(voxels, this->Vol->Dimensions());
  const Eigen::Matrix3d& M = this->Vol->IndexFromWorld();
  const Eigen::Matrix3d MT = M.transpose();
  const Vec3& origin = this->Vol->Origin();
  const std::array<int, 3>& dims = this->Vol->Dimensions();
  const double h = this->StepMm;
  const bool dvr = o.Mode == MapRenderMode::DirectVolume;
  const BlockSkipper skipper(this->Skip.data(), dims, this->Blocks[0], this->Blocks[1]);
  for (const MapPixelSample& px : pixels)
  {
    const Triangle& tri = this->MapMesh.Triangles[static_cast<std::size_t>(px.Triangle)];
    const std::size_t a = static_cast<std::size_t>(tri[0]), b = static_cast<std::size_t>(tri[1]),
                      c = static_cast<std::size_t>(tri[2]);
    const Vec3 Xp = px.B[0] * this->X[a] + px.B[1] * this->X[b] + px.B[2] * this->X[c];
    const Vec3 Cp = px.B[0] * this->C[a] + px.B[1] * this->C[b] + px.B[2] * this->C[c];
    std::uint8_t* out = rgba + 4 * static_cast<std::size_t>(px.X);
    float* hp = hit ? hit + 3 * static_cast<std::size_t>(px.X) : nullptr;
    const Vec3 D = Xp - Cp;
    const double L = D.norm();
    ++stats.MapPixels;
    if (!(L > 1e-9))
    {
      // No ray (the wall point is its own camera): flat fallback.
      WritePixel(out, Phong(o.SurfaceColor, 1.0, light));
      if (hp)
      {
        hp[0] = float(Xp[0]), hp[1] = float(Xp[1]), hp[2] = float(Xp[2]);
      }
      ++stats.FallbackPixels;
      continue;
    }
    MapRay ray;
    ray.Xp = Xp;
    ray.Cp = Cp;
    ray.Length = L;
    ray.D = D / L;
    ray.Q0 = M * (Cp - origin);
    ray.DQ = (M * ray.D) * h; // index-space step
    const double tEnd = o.FarFactor * L + o.FarOffset;
    ClipRayToGrid(ray.Q0, ray.DQ, dims, tEnd, h, ray.KLo, ray.KHi);
    ray.L = -ray.D;
    if (dvr)
    {
      CastDirectVolume(
        o, S, MT, this->ColorLUT, this->OpacityLUT, skipper, h, ray, out, hp, stats);
    }
    else
    {
      CastIsosurface(o, S, MT, *this->Vol, skipper, h, ray, out, hp, stats);
    }
  }
}

void MapRayCaster::MeshRow(
  const std::vector<MapPixelSample>& pixels, std::uint8_t* rgba, float* hit) const
{
  const MapRenderOptions& o = this->Opts;
  for (const MapPixelSample& px : pixels)
  {
    const Triangle& tri = this->MapMesh.Triangles[static_cast<std::size_t>(px.Triangle)];
    const std::size_t a = static_cast<std::size_t>(tri[0]), b = static_cast<std::size_t>(tri[1]),
                      c = static_cast<std::size_t>(tri[2]);
    const Vec3 Xp = px.B[0] * this->X[a] + px.B[1] * this->X[b] + px.B[2] * this->X[c];
    std::uint8_t* out = rgba + 4 * static_cast<std::size_t>(px.X);
    if (o.Mode == MapRenderMode::MeshShading)
    {
      const Vec3 Cp = px.B[0] * this->C[a] + px.B[1] * this->C[b] + px.B[2] * this->C[c];
      Vec3 n = px.B[0] * this->VertexNormals[a] + px.B[1] * this->VertexNormals[b] +
        px.B[2] * this->VertexNormals[c];
      Vec3 l = Cp - Xp;
      const double ll = l.norm(), nl = n.norm();
      double ndotl = 1.0;
      if (ll > 0.0 && nl > 0.0)
      {
        ndotl = std::abs(n.dot(l)) / (ll * nl);
      }
      WritePixel(out, o.SurfaceColor * (o.Lighting.Ambient + o.Lighting.Diffuse * ndotl));
    }
    else
    {
      const double hv = px.B[0] * this->VertexValues[a] + px.B[1] * this->VertexValues[b] +
        px.B[2] * this->VertexValues[c];
      double t = hv * this->CurvatureScale;
      t = t < -1.0 ? -1.0 : (t > 1.0 ? 1.0 : t);
      const Vec3 white(1.0, 1.0, 1.0), blue(0.23, 0.30, 0.75), red(0.71, 0.02, 0.15);
      WritePixel(out, t < 0.0 ? Vec3(white + (-t) * (blue - white)) : Vec3(white + t * (red - white)));
    }
    if (hit)
    {
      float* hp = hit + 3 * static_cast<std::size_t>(px.X);
      hp[0] = float(Xp[0]), hp[1] = float(Xp[1]), hp[2] = float(Xp[2]);
    }
  }
}

void MapRayCaster::RenderRayRow(int row, std::vector<MapPixelSample>& pixels,
  std::uint8_t* rowRGBA, float* rowHit, std::int32_t* rowTri, MapRenderStats& stats) const
{
  const std::size_t w = static_cast<std::size_t>(this->Raster.Geometry().Width);
  std::fill(rowRGBA, rowRGBA + 4 * w, std::uint8_t(0));
  if (rowHit)
  {
    std::fill(rowHit, rowHit + 3 * w, std::numeric_limits<float>::quiet_NaN());
  }
  this->Raster.RasterizeRow(row, pixels);
  if (rowTri)
  {
    std::fill(rowTri, rowTri + w, -1);
    for (const MapPixelSample& p : pixels)
    {
      rowTri[p.X] = static_cast<std::int32_t>(p.Triangle);
    }
  }
  switch (this->Opts.Mode)
  {
    case MapRenderMode::MeshShading:
    case MapRenderMode::MeshCurvature:
      stats.MapPixels += static_cast<Index>(pixels.size());
      this->MeshRow(pixels, rowRGBA, rowHit);
      break;
    default:
      switch (this->Vol->Type())
      {
        case MapVoxelType::Int16:
          this->CastRow(row, pixels, static_cast<const std::int16_t*>(this->Vol->Data()), rowRGBA,
            rowHit, stats);
          break;
        case MapVoxelType::UInt16:
          this->CastRow(row, pixels, static_cast<const std::uint16_t*>(this->Vol->Data()),
            rowRGBA, rowHit, stats);
          break;
        case MapVoxelType::Float32:
        default:
          this->CastRow(
            row, pixels, static_cast<const float*>(this->Vol->Data()), rowRGBA, rowHit, stats);
          break;
      }
  }
}

MapRenderStats MapRayCaster::RenderRows(
  int rowBegin, int rowEnd, std::uint8_t* rgba, float* hitPoints, std::int32_t* triangleIds) const
{
  MapRenderStats stats;
  if (!rgba)
  {
    throw Error("RenderRows needs an RGBA buffer");
  }
  const MapImageGeometry& g = this->Geometry();
  rowBegin = std::max(0, rowBegin);
  rowEnd = std::min(g.Height, rowEnd);
  std::vector<MapPixelSample> pixels;
  const std::size_t w = static_cast<std::size_t>(g.Width);
  const int ss = this->Opts.Supersampling;
  if (ss == 1)
  {
    for (int row = rowBegin; row < rowEnd; ++row)
    {
      const std::size_t r = static_cast<std::size_t>(row);
      this->RenderRayRow(row, pixels, rgba + 4 * w * r, hitPoints ? hitPoints + 3 * w * r : nullptr,
        triangleIds ? triangleIds + w * r : nullptr, stats);
    }
    return stats;
  }
  // Supersampled: the ss ray rows of each pixel row into scratch rows, then the box filter.
  const std::size_t sw = w * static_cast<std::size_t>(ss);
  std::vector<std::uint8_t> subRGBA(4 * sw * static_cast<std::size_t>(ss));
  std::vector<float> subHit(hitPoints ? 3 * sw * static_cast<std::size_t>(ss) : 0);
  std::vector<std::int32_t> subTri(sw * static_cast<std::size_t>(ss));
  // Sub-samples in order of distance to the pixel's centre (ties in raster order): the first
  // covered one gives HitPoint and TriangleId.
  std::vector<std::pair<int, int>> order;
  for (int b = 0; b < ss; ++b)
  {
    for (int a = 0; a < ss; ++a)
    {
      order.emplace_back(a, b);
    }
  }
  const double mid = 0.5 * (ss - 1);
  std::stable_sort(order.begin(), order.end(), [mid](const auto& p, const auto& q) {
    const double dp = (p.first - mid) * (p.first - mid) + (p.second - mid) * (p.second - mid);
    const double dq = (q.first - mid) * (q.first - mid) + (q.second - mid) * (q.second - mid);
    return dp < dq;
  });
  const double n = static_cast<double>(ss * ss);
  for (int row = rowBegin; row < rowEnd; ++row)
  {
    for (int b = 0; b < ss; ++b)
    {
      const std::size_t o = static_cast<std::size_t>(b) * sw;
      this->RenderRayRow(row * ss + b, pixels, subRGBA.data() + 4 * o,
        hitPoints ? subHit.data() + 3 * o : nullptr, subTri.data() + o, stats);
    }
    const std::size_t r = static_cast<std::size_t>(row);
    std::uint8_t* out = rgba + 4 * w * r;
    for (std::size_t x = 0; x < w; ++x)
    {
      double sum[3] = { 0.0, 0.0, 0.0 }, alpha = 0.0;
      for (int b = 0; b < ss; ++b)
      {
        for (int a = 0; a < ss; ++a)
        {
          const std::uint8_t* q =
            subRGBA.data() + 4 * (static_cast<std::size_t>(b) * sw + x * ss + a);
          const double qa = q[3];
          alpha += qa;
          for (int c = 0; c < 3; ++c)
          {
            sum[c] += qa * q[c];
          }
        }
      }
      std::uint8_t* px = out + 4 * x;
      for (int c = 0; c < 3; ++c)
      {
        px[c] = alpha > 0.0 ? static_cast<std::uint8_t>(std::lround(sum[c] / alpha)) : 0;
      }
      px[3] = static_cast<std::uint8_t>(std::lround(alpha / n));
      std::int32_t tri = -1;
      const float* hit = nullptr;
      for (const auto& ab : order)
      {
        const std::size_t k = static_cast<std::size_t>(ab.second) * sw + x * ss + ab.first;
        if (subTri[k] >= 0)
        {
          tri = subTri[k];
          hit = hitPoints ? subHit.data() + 3 * k : nullptr;
          break;
        }
      }
      if (triangleIds)
      {
        triangleIds[w * r + x] = tri;
      }
      if (hitPoints)
      {
        float* h = hitPoints + 3 * (w * r + x);
        for (int c = 0; c < 3; ++c)
        {
          h[c] = hit ? hit[c] : std::numeric_limits<float>::quiet_NaN();
        }
      }
    }
  }
  return stats;
}

MapRenderStats MapRayCaster::Render(std::uint8_t* rgba, float* hitPoints,
  std::int32_t* triangleIds, int threads, const ProgressCallback& progress) const
{
  const int height = this->Geometry().Height;
  if (threads <= 0)
  {
    threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  }
  constexpr int Chunk = 16;
  const int chunks = (height + Chunk - 1) / Chunk;
  threads = std::max(1, std::min(threads, chunks));
  std::atomic<int> next{ 0 };
  std::atomic<int> done{ 0 };
  std::atomic<bool> stop{ false };
  std::mutex mutex;
  MapRenderStats total;
  std::exception_ptr failure;
  auto work = [&](bool reporter) {
    MapRenderStats local;
    try
    {
      for (;;)
      {
        if (stop.load())
        {
          break;
        }
        const int c = next.fetch_add(1);
        if (c >= chunks)
        {
          break;
        }
        local += this->RenderRows(c * Chunk, std::min(height, (c + 1) * Chunk), rgba, hitPoints,
          triangleIds);
        const int d = done.fetch_add(1) + 1;
        if (reporter)
        {
          ReportProgress(progress, static_cast<double>(d) / chunks);
        }
      }
    }
    catch (...)
    {
      stop.store(true);
      std::lock_guard<std::mutex> lock(mutex);
      if (!failure)
      {
        failure = std::current_exception();
      }
    }
    std::lock_guard<std::mutex> lock(mutex);
    total += local;
  };
  ReportProgress(progress, 0.0);
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t)
  {
    pool.emplace_back(work, false);
  }
  work(true);
  for (std::thread& t : pool)
  {
    t.join();
  }
  if (failure)
  {
    std::rethrow_exception(failure);
  }
  ReportProgress(progress, 1.0);
  return total;
}

void ClipRayToGrid(const Vec3& q0, const Vec3& dq, const std::array<int, 3>& dims, double tEnd,
  double h, double& kLo, double& kHi)
{
  kLo = 0.0;
  kHi = std::floor(tEnd / h);
  for (int ax = 0; ax < 3 && kLo <= kHi; ++ax)
  {
    const double hiIdx = dims[ax] - 1;
    if (dq[ax] == 0.0)
    {
      if (q0[ax] < 0.0 || q0[ax] > hiIdx)
      {
        kHi = -1.0;
      }
      continue;
    }
    double k0 = (0.0 - q0[ax]) / dq[ax], k1 = (hiIdx - q0[ax]) / dq[ax];
    if (k0 > k1)
    {
      std::swap(k0, k1);
    }
    kLo = std::max(kLo, std::ceil(k0));
    kHi = std::min(kHi, std::floor(k1));
  }
}

MapImage RenderMap(const MapRenderInput& input, const MapVolume* volume,
  const MapRenderOptions& options, int threads, const ProgressCallback& progress)
{
  MapRayCaster caster(input, volume, options);
  MapImage image;
  image.Geometry = caster.Geometry();
  const std::size_t n = static_cast<std::size_t>(image.Geometry.NumberOfPixels());
  image.RGBA.assign(4 * n, 0);
  image.HitPoints.assign(3 * n, 0.0f);
  image.TriangleIds.assign(n, -1);
  image.Stats = caster.Render(
    image.RGBA.data(), image.HitPoints.data(), image.TriangleIds.data(), threads, progress);
  return image;
}
}
