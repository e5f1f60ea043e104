// SPDX-License-Identifier: BSD-3-Clause
// What the core's unit tests of every part share (included by relative path, as
// tubemapLegacyVtkTriangles.h beside it).
#ifndef tubemapTestSupport_h
#define tubemapTestSupport_h

#include "tubemapError.h"

#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <sstream>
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

// Checks the counters named in `expected`, "Name=value" separated by spaces, against `actual`
// (a result's counters by member name), e.g. ExpectCounts(counts, "Components=1 Genus=0"): one
// line per check instead of one EXPECT_EQ each, and the failing name in the message.
inline void ExpectCounts(const std::map<std::string, long long>& actual, const std::string& expected)
{
  std::istringstream in(expected);
  std::string item;
  while (in >> item)
  {
    const std::size_t eq = item.find('=');
    const auto it = actual.find(item.substr(0, eq));
    ASSERT_TRUE(eq != std::string::npos && it != actual.end()) << "bad expectation " << item;
    EXPECT_EQ(it->second, std::stoll(item.substr(eq + 1))) << it->first;
  }
}
}
}

#endif
