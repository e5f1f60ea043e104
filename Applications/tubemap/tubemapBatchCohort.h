// SPDX-License-Identifier: BSD-3-Clause
// The cohort as tubemap batch's rank 0 (or only process) sees it: the manifest's studies, each
// one's record, the queue of those to run, the lock on DIR, the summary and the exit code.
#ifndef tubemapBatchCohort_h
#define tubemapBatchCohort_h

#include "tubemapBatchManifest.h"
#include "tubemapBatchOptions.h"

#include <cstddef>
#include <deque>
#include <vector>

namespace tubemap
{
namespace cli
{
class BatchCohort
{
public:
  BatchCohort(const BatchOptions& o, std::vector<BatchStudy> studies);
  ~BatchCohort();
  BatchCohort(const BatchCohort&) = delete;
  BatchCohort& operator=(const BatchCohort&) = delete;

  // Checks DIR (InputError, exit 3, before anything is written: also a DIR/ID that is not a
  // study folder), creates and locks it, reads the records of earlier runs (complete ones are
  // skipped, failed ones kept unless --retry-failed), removes a killed run's partial folders,
  // writes the first summary.
  void Open();

  bool HasNext() const { return !this->Queue.empty(); }
  std::size_t Next(); // the next study to run; counted as outstanding until recorded
  const BatchStudy& Study(std::size_t i) const { return this->Studies[i]; }
  // A study's record (with "index"), from this process or another rank: kept, progress line,
  // summary rewritten.
  void Record(BatchJson record);

  // summary.csv and summary.json, written atomically.
  void WriteSummary() const;
  // The batch's exit code, with its one line (failed studies: 1, defective maps: 4).
  int Finish() const;
  // An interrupt's line and exit code (128 + signal).
  int Interrupted(int sig) const;

private:
  const BatchOptions& Options;
  std::vector<BatchStudy> Studies;
  std::vector<BatchJson> Records; // null: pending
  std::deque<std::size_t> Queue;
  std::size_t Skipped = 0, FailedEarlier = 0, Done = 0, Outstanding = 0;
  int LockDescriptor = -1;
};
}
}

#endif
