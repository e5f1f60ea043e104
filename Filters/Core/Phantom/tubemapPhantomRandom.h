// SPDX-License-Identifier: BSD-3-Clause
// The phantom's own pseudo-random numbers: xoshiro256** seeded through splitmix64.
//
// Why not <random>: std::uniform_real_distribution and std::normal_distribution are allowed to
// differ between standard libraries, and the phantom must be bitwise identical for a seed on every
// platform. Everything here is plain integer arithmetic plus IEEE double operations that are
// exactly specified (no libm calls except in Normal(), which uses std::log, std::sqrt, std::cos;
// those are deterministic for one build, and only the optional CT noise uses them).
#ifndef tubemapPhantomRandom_h
#define tubemapPhantomRandom_h

#include <cmath>
#include <cstdint>

namespace tubemap
{
// One splitmix64 step: a strong 64-bit mixing function, also used as a counter-based hash
// (PhantomHash(seed ^ index)) so that per-voxel noise does not depend on thread scheduling.
inline std::uint64_t PhantomHash(std::uint64_t x)
{
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

// Derives an independent stream seed for one component of the phantom (centerline, folds,
// polyps, noise) so that changing one component's parameters (e.g. removing the polyps) leaves
// the random numbers of every other component unchanged.
inline std::uint64_t PhantomSubSeed(std::uint64_t seed, std::uint64_t component)
{
  return PhantomHash(PhantomHash(seed) ^ (0xD1B54A32D192ED03ULL * (component + 1)));
}

// Maps the top 53 bits of a 64-bit word to a double in [0, 1).
inline double PhantomUnitDouble(std::uint64_t bits)
{
  return static_cast<double>(bits >> 11) * (1.0 / 9007199254740992.0);
}

// xoshiro256** (Blackman and Vigna, 2018): fast, 256-bit state, passes BigCrush.
class PhantomRandom
{
public:
  explicit PhantomRandom(std::uint64_t seed)
  {
    std::uint64_t x = seed;
    for (auto& s : this->State)
    {
      x += 0x9E3779B97F4A7C15ULL;
      std::uint64_t z = x;
      z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
      z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
      s = z ^ (z >> 31);
    }
  }

  std::uint64_t Next()
  {
    const std::uint64_t result = Rotl(this->State[1] * 5, 7) * 9;
    const std::uint64_t t = this->State[1] << 17;
    this->State[2] ^= this->State[0];
    this->State[3] ^= this->State[1];
    this->State[1] ^= this->State[2];
    this->State[0] ^= this->State[3];
    this->State[2] ^= t;
    this->State[3] = Rotl(this->State[3], 45);
    return result;
  }

  // Uniform in [0, 1).
  double Uniform() { return PhantomUnitDouble(this->Next()); }

  // Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * this->Uniform(); }

  // Uniform in [-amplitude, amplitude).
  double Symmetric(double amplitude) { return amplitude * (2.0 * this->Uniform() - 1.0); }

  // Standard normal (Box-Muller, one value per call).
  double Normal()
  {
    const double u1 = 1.0 - this->Uniform(); // (0, 1]: log is finite
    const double u2 = this->Uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

private:
  static std::uint64_t Rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t State[4];
};
}

#endif
