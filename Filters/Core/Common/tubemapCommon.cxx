// SPDX-License-Identifier: BSD-3-Clause
// Anchor translation unit for the header-only shared types, so that tubemapCore always has a
// source file even before any algorithm is added.
#include "tubemapArrayNames.h"
#include "tubemapError.h"
#include "tubemapTypes.h"

namespace tubemap
{
const char* CoreVersion()
{
  return "0.1.0";
}
}
