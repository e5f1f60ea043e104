// SPDX-License-Identifier: BSD-3-Clause
// Resident memory per pipeline stage (issue 9's scaling benchmark).
//
// On Linux the kernel keeps the process's resident high-water mark (VmHWM in
// /proc/self/status), and writing "5" to /proc/self/clear_refs resets it to the current
// resident size. A meter resets it when a stage starts and reads it when the stage ends, so
// the stage's peak is exact (no sampling), process-wide (every thread of the pool counts).
//
// The reset also lowers what getrusage/wait4 report as the process's ru_maxrss (the kernel
// takes that from the same counter), so a host that watches its own peak would see it drop:
// the meters therefore only reset when the process owner enabled them (SetEnabled(true), as
// the tubemap command does), and ProcessPeakMiB() gives the process's peak across resets.
// Elsewhere (disabled, no /proc, clear_refs not writable) the peak is -1 (unknown); a meter
// never throws and never fails the computation it measures.
#ifndef tubemapStageMemory_h
#define tubemapStageMemory_h

namespace tubemap
{
// Resident memory of one stage, in MiB; -1 where unknown.
struct StageMemory
{
  double StartMiB = -1.0; // resident at the stage start
  double PeakMiB = -1.0;  // highest resident during the stage (>= StartMiB)
};

// Measures consecutive stages: the constructor starts the first, Lap() ends the current one and
// starts the next. Meters nest (a meter running while inner ones reset the high-water mark
// still gets the whole peak of its stage). Thread-safe; not copyable.
class StageMemoryMeter
{
public:
  StageMemoryMeter();
  ~StageMemoryMeter();
  StageMemoryMeter(const StageMemoryMeter&) = delete;
  StageMemoryMeter& operator=(const StageMemoryMeter&) = delete;

  // The memory of the stage since the constructor or the previous Lap(); starts the next one.
  StageMemory Lap();

  // Whether meters may reset the process's high-water mark (default false). Only the owner of
  // the process should enable it (a command-line tool, a benchmark, a test).
  static void SetEnabled(bool enabled);
  static bool IsEnabled();

  // Resident memory now (VmRSS), in MiB; -1 where unknown.
  static double ResidentMiB();
  // The process's peak resident memory since it started, across the meters' resets; -1 where
  // unknown.
  static double ProcessPeakMiB();

private:
  void Start();

  double StartKiB = -1.0;
  double FoldedKiB = -1.0; // highest mark read at inner resets during the stage
  bool Reset = false;      // the high-water mark was reset at the stage start
};
}

#endif
