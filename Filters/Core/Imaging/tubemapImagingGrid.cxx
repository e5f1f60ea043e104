// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapImagingGrid.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <sstream>
#include <thread>
#include <vector>

namespace tubemap
{
Vec3 ImagingGrid::ContinuousIndex(const Vec3& world) const
{
  const Vec3 local = this->Direction.inverse() * (world - this->Origin);
  return local.cwiseQuotient(this->Spacing);
}

void ImagingGrid::Validate() const
{
  for (int a = 0; a < 3; ++a)
  {
    if (this->Dimensions[a] <= 0)
    {
      std::ostringstream msg;
      msg << "volume is empty (dimensions " << this->Dimensions[0] << " x " << this->Dimensions[1]
          << " x " << this->Dimensions[2] << ")";
      throw Error(msg.str());
    }
  }
  if (static_cast<double>(this->Dimensions[0]) * static_cast<double>(this->Dimensions[1]) *
      static_cast<double>(this->Dimensions[2]) >
    4294967294.0)
  {
    throw Error("volume has more than 2^32 - 2 voxels; crop or resample it first");
  }
  for (int a = 0; a < 3; ++a)
  {
    if (!(this->Spacing[a] > 0.0) || !std::isfinite(this->Spacing[a]))
    {
      std::ostringstream msg;
      msg << "voxel spacing must be positive and finite (axis " << a << ": " << this->Spacing[a]
          << " mm)";
      throw Error(msg.str());
    }
  }
  if (!this->Origin.allFinite())
  {
    throw Error("volume origin is not finite");
  }
  if (!this->Direction.allFinite() || std::abs(this->Direction.determinant()) < 1e-6)
  {
    throw Error("volume direction matrix is singular or not finite");
  }
}

int ImagingGrid::HeadFeetAxis(bool* headAtZero) const
{
  int best = 2;
  double bestZ = -1.0;
  for (int a = 0; a < 3; ++a)
  {
    const double z = std::abs(this->Direction(2, a)) / this->Direction.col(a).norm();
    if (z > bestZ + 1e-12)
    {
      bestZ = z;
      best = a;
    }
  }
  if (headAtZero)
  {
    // World +z is the head: index 0 is the head end when the axis points towards the feet.
    *headAtZero = this->Direction(2, best) < 0.0;
  }
  return best;
}

int ImagingThreadCount()
{
  if (const char* env = std::getenv("VTK_SMP_MAX_THREADS"))
  {
    const int n = std::atoi(env);
    if (n > 0)
    {
      return n;
    }
  }
  return std::max(1u, std::thread::hardware_concurrency());
}

void ImagingParallelFor(Index count, const std::function<void(Index, Index)>& body, int threads)
{
  if (count <= 0)
  {
    return;
  }
  if (threads <= 0)
  {
    threads = ImagingThreadCount();
  }
  threads = static_cast<int>(std::min<Index>(threads, count));
  if (threads <= 1)
  {
    body(0, count);
    return;
  }
  std::exception_ptr failure;
  std::mutex failureMutex;
  std::vector<std::thread> pool;
  pool.reserve(static_cast<size_t>(threads));
  for (int t = 0; t < threads; ++t)
  {
    const Index begin = count * t / threads;
    const Index end = count * (t + 1) / threads;
    pool.emplace_back([&, begin, end]() {
      try
      {
        body(begin, end);
      }
      catch (...)
      {
        std::lock_guard<std::mutex> lock(failureMutex);
        if (!failure)
        {
          failure = std::current_exception();
        }
      }
    });
  }
  for (std::thread& th : pool)
  {
    th.join();
  }
  if (failure)
  {
    std::rethrow_exception(failure);
  }
}

std::vector<std::uint8_t> ResampleMaskNearest(const std::uint8_t* mask, const ImagingGrid& from,
  const ImagingGrid& to)
{
  from.Validate();
  to.Validate();
  const Index n = to.VoxelCount();
  if (from.Dimensions == to.Dimensions && (from.Origin - to.Origin).norm() < 1e-6 &&
    (from.Spacing - to.Spacing).norm() < 1e-9 && (from.Direction - to.Direction).norm() < 1e-9)
  {
    return std::vector<std::uint8_t>(mask, mask + n);
  }
  std::vector<std::uint8_t> out(static_cast<std::size_t>(n), 0);
  const std::array<Index, 3>& fd = from.Dimensions;
  ImagingParallelFor(to.Dimensions[2], [&](Index k0, Index k1) {
    for (Index k = k0; k < k1; ++k)
    {
      for (Index j = 0; j < to.Dimensions[1]; ++j)
      {
        for (Index i = 0; i < to.Dimensions[0]; ++i)
        {
          const Vec3 c = from.ContinuousIndex(to.Point(i, j, k));
          const long long a = std::llround(c[0]), b = std::llround(c[1]), d = std::llround(c[2]);
          if (a >= 0 && b >= 0 && d >= 0 && a < fd[0] && b < fd[1] && d < fd[2])
          {
            out[static_cast<std::size_t>(to.Linear(i, j, k))] = mask[from.Linear(a, b, d)] ? 1 : 0;
          }
        }
      }
    }
  });
  return out;
}
}
