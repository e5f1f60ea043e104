// SPDX-License-Identifier: BSD-3-Clause
// tubemap batch's checked command line and the names it gives to what it writes in --out.
#ifndef tubemapBatchOptions_h
#define tubemapBatchOptions_h

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace tubemap
{
namespace cli
{
using BatchJson = nlohmann::ordered_json; // ordered: study.json and summary.json as written

struct BatchOptions
{
  std::string Manifest, Out;
  long long Jobs = 1;
  double Timeout = 0; // seconds per study, 0: none
  bool RetryFailed = false, Quiet = false, ThreadsGiven = false;
  // Map options given to the batch: (name, value; "1" for a flag), for every study.
  std::vector<std::pair<std::string, std::string>> Defaults;
};

// In a study's folder: its record (written last: its presence means complete) and the map's log.
constexpr const char* kBatchRecordName = "study.json";
constexpr const char* kBatchLogName = "study.log";
// In --out: the lock against a second batch.
constexpr const char* kBatchLockName = ".tubemap-batch.lock";

inline std::string BatchStudyFolder(const BatchOptions& o, const std::string& id)
{
  return o.Out + "/" + id;
}

// Where a study runs until it is complete.
inline std::string BatchPartialFolder(const BatchOptions& o, const std::string& id)
{
  return o.Out + "/." + id + ".partial";
}
}
}

#endif
