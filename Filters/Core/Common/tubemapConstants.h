// SPDX-License-Identifier: BSD-3-Clause
// Numerical constants of the core, defined once (M_PI is POSIX, not C++17).
#ifndef tubemapConstants_h
#define tubemapConstants_h

namespace tubemap
{
constexpr double Pi = 3.14159265358979323846;
}

#endif
