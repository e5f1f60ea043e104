// SPDX-License-Identifier: BSD-3-Clause
// Internal helper of the Reading part: a number for an error message, as %g writes it ("1", not
// std::to_string's "1.000000").
#ifndef tubemapReadingNumber_h
#define tubemapReadingNumber_h

#include <cstdio>
#include <string>

namespace tubemap
{
namespace reading
{
inline std::string Number(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}
}
}

#endif
