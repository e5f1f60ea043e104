// SPDX-License-Identifier: BSD-3-Clause
// tubemap batch's manifest: the studies of a cohort, each an id and the `tubemap map` options of
// its inputs, read from CSV or JSON and checked as `tubemap map` checks a command line.
#ifndef tubemapBatchManifest_h
#define tubemapBatchManifest_h

#include <string>
#include <utility>
#include <vector>

namespace tubemap
{
namespace cli
{
class Arguments;

struct BatchStudy
{
  std::string Id;
  // The `tubemap map` arguments of the study, without --out (the batch adds it).
  std::vector<std::string> MapArgs;
  int Line = 0; // CSV line or JSON array index (1-based), for messages
};

// Reads MANIFEST (.json: an array of objects or {"studies": [...]}; otherwise CSV with a header
// row). Columns / keys: "id" (required: letters, digits, '.', '_', '-', not starting with '.')
// and the options of `tubemap map` without their "--" (mesh, centerline, dicom, volume, seed,
// resolution, no-render, ...); "out" and "quiet" are the batch's. An empty cell (null in JSON)
// leaves the option out; a flag takes 1/0, true/false, yes/no. Relative paths of mesh,
// centerline, dicom and volume are taken from the manifest's folder. `defaults` are map options
// given to `tubemap batch` itself, used by every study that does not set them. Each study's
// arguments are checked as `tubemap map` checks its command line (the files excepted: a
// missing input is that study's failure). Throws UsageError naming the manifest, the line and
// the problem (missing or unreadable file, bad column, bad value, bad or duplicate id, no study).
// Each default is (option name, value), the value "1" for a flag.
std::vector<BatchStudy> ReadBatchManifest(const std::string& path,
  const std::vector<std::pair<std::string, std::string>>& defaults);

// The map options that are a study's inputs (not accepted as defaults on the batch line).
bool IsStudyInputOption(const std::string& name);
}
}

#endif
