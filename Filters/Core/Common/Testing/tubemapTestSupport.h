// SPDX-License-Identifier: BSD-3-Clause
// What the core's unit tests of every part share (included by relative path, as
// tubemapLegacyVtkTriangles.h beside it).
#ifndef tubemapTestSupport_h
#define tubemapTestSupport_h

#include "tubemapError.h"

#include <functional>
#include <string>

namespace tubemap
{
namespace testsupport
{
// What ErrorMessage returns when nothing was thrown.
inline const char* const NoError = "(no error)";

// The message of the tubemap::Error that `f` throws, or NoError when it returns: the tests check
// that a refusal names the problem (EXPECT_NE(ErrorMessage(...).find("..."), npos)).
inline std::string ErrorMessage(const std::function<void()>& f)
{
  try
  {
    f();
  }
  catch (const Error& e)
  {
    return e.what();
  }
  return NoError;
}
}
}

#endif
