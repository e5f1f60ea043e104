// SPDX-License-Identifier: BSD-3-Clause
// Helpers shared by the fuzz targets: a byte reader that never reads past the end (it returns
// zeros there), and FUZZ_REQUIRE, which prints the broken property and aborts (a finding).
#ifndef tubemapFuzzCommon_h
#define tubemapFuzzCommon_h

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace tubemap_fuzz
{
class ByteReader
{
public:
  ByteReader(const std::uint8_t* data, std::size_t size)
    : Data(data)
    , Size(size)
  {
  }
  std::size_t Left() const { return this->Size - this->Pos; }
  std::uint8_t U8()
  {
    return this->Pos < this->Size ? this->Data[this->Pos++] : 0;
  }
  std::int8_t I8() { return static_cast<std::int8_t>(this->U8()); }
  std::int16_t I16()
  {
    const std::uint16_t lo = this->U8();
    const std::uint16_t hi = this->U8();
    return static_cast<std::int16_t>(static_cast<std::uint16_t>(lo | (hi << 8)));
  }
  // Raw IEEE bytes: NaN, infinities, denormals and huge values all occur.
  double F64()
  {
    std::uint8_t b[8] = {};
    for (auto& c : b)
    {
      c = this->U8();
    }
    double d;
    std::memcpy(&d, b, sizeof d);
    return d;
  }

private:
  const std::uint8_t* Data;
  std::size_t Size;
  std::size_t Pos = 0;
};
}

#define FUZZ_REQUIRE(cond, ...)                                                                  \
  do                                                                                             \
  {                                                                                              \
    if (!(cond))                                                                                 \
    {                                                                                            \
      std::fprintf(stderr, "FUZZ FINDING: %s: ", #cond);                                        \
      std::fprintf(stderr, __VA_ARGS__);                                                         \
      std::fprintf(stderr, "\n");                                                                \
      std::abort();                                                                              \
    }                                                                                            \
  } while (0)

#endif
