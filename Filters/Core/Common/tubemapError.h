// SPDX-License-Identifier: BSD-3-Clause
// Errors and progress reporting for the geometry core.
//
// The core throws tubemap::Error with a message that names the problem ("genus 1",
// "centerline has 2 points, at least 3 are needed"); VTK filters catch it and report it with
// vtkErrorMacro, the command-line tool prints it as one line on stderr.
#ifndef tubemapError_h
#define tubemapError_h

#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <string>

namespace tubemap
{
class Error : public std::runtime_error
{
public:
  explicit Error(const std::string& what)
    : std::runtime_error(what)
  {
  }
};

// Thrown when a progress callback asks to stop (the user pressed abort).
class Aborted : public Error
{
public:
  Aborted()
    : Error("aborted by the user")
  {
  }
};

// Option checks, one message form for every step: "<step>: <name> must be finite and >= <lo>"
// (RequireAtLeast) or "... and > <lo>" (RequireAbove); `lo` is printed as written (%g).
inline void RequireAtLeast(double v, double lo, const char* step, const char* name)
{
  if (!(v >= lo) || !std::isfinite(v))
  {
    char bound[32];
    std::snprintf(bound, sizeof(bound), "%g", lo);
    throw Error(std::string(step) + ": " + name + " must be finite and >= " + bound);
  }
}
inline void RequireAbove(double v, double lo, const char* step, const char* name)
{
  if (!(v > lo) || !std::isfinite(v))
  {
    char bound[32];
    std::snprintf(bound, sizeof(bound), "%g", lo);
    throw Error(std::string(step) + ": " + name + " must be finite and > " + bound);
  }
}

// Progress callback: receives a fraction in [0, 1]; returns false to abort the computation.
using ProgressCallback = std::function<bool(double)>;

// Reports progress and throws Aborted when the callback asks to stop.
inline void ReportProgress(const ProgressCallback& cb, double fraction)
{
  if (cb && !cb(fraction))
  {
    throw Aborted();
  }
}
}

#endif
