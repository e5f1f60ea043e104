// SPDX-License-Identifier: BSD-3-Clause
// The studies tubemap batch runs in this process (rank), at most --jobs at once, each a child
// `tubemap map` process (tubemapStudyProcess.h) in DIR/.ID.partial, moved to DIR/ID when ended.
#ifndef tubemapBatchRunner_h
#define tubemapBatchRunner_h

#include "tubemapBatchOptions.h"
#include "tubemapStudyProcess.h"

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace tubemap
{
namespace cli
{
class BatchRunner
{
public:
  // `childThreads` > 0: each study gets --threads childThreads (unless its row sets --threads).
  BatchRunner(const BatchOptions& o, int rank, int childThreads);
  ~BatchRunner();

  bool Full() const;
  bool Idle() const { return this->Slots.empty(); }

  // Starts study `index` (manifest order) with its map arguments; a process that cannot be
  // started is a failed study, reported by the next Poll.
  void Start(std::size_t index, const std::string& id, const std::vector<std::string>& mapArgs);
  // Calls done(record) for every study that has ended since the last call: its study.json
  // (status ok / defective / failed, exit code, signal, seconds, flipped triangles, defects,
  // error line, rank, host, ...) has been written and its folder moved to DIR/ID; the record
  // also has "index".
  void Poll(const std::function<void(const BatchJson&)>& done);
  // Stops every running study (an interrupt): their partial folders are removed.
  void StopAll();

private:
  struct Slot;
  BatchJson Finish(Slot& s);

  const BatchOptions& Options;
  int Rank;
  int ChildThreads;
  std::string Executable, Host;
  std::vector<std::unique_ptr<Slot>> Slots;
};
}
}

#endif
