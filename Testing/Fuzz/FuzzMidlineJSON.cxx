// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target for the midline JSON reader (nlohmann-json's SAX parser plus the midline's
// checks, tubemapMidlineJSON.cxx): every input must either parse (and then write and re-parse
// to the same points) or throw tubemap::Error; an nlohmann exception escaping is a finding.
//   bash scripts/ci-fuzz.sh  (builds Testing/Fuzz with clang++ into build-fuzz/)
//   build-fuzz/tubemapFuzzMidlineJSON -max_total_time=60 Testing/Fuzz/corpus/midline_json
#include "tubemapError.h"
#include "tubemapMidlineJSON.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  try
  {
    const tubemap::Midline m =
      tubemap::ParseMidlineJSON(reinterpret_cast<const char*>(data), size);
    const tubemap::Midline back = tubemap::ParseMidlineJSON(tubemap::WriteMidlineJSON(m));
    if (back.Points != m.Points || back.Tangents != m.Tangents || back.Normals != m.Normals)
    {
      std::abort(); // the writer and the parser disagree
    }
  }
  catch (const tubemap::Error&)
  {
  }
  return 0;
}
