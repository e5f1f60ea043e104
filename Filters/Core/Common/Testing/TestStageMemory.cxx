// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapStageMemory.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <cstring>
#include <memory>
#include <string>

using namespace tubemap;

namespace
{
constexpr std::size_t AllocMiB = 200;
constexpr double MinGrowthMiB = 190.0; // the allocation, less the kernel's rounding

// Allocates AllocMiB, touches every page (resident, not just reserved) and frees it again:
// a stage whose peak is well above both its start and its end.
void AllocateAndTouch()
{
  const std::size_t n = AllocMiB << 20;
  std::unique_ptr<char[]> block(new char[n]);
  std::memset(block.get(), 1, n);
  // Read it back so the compiler cannot drop the memset.
  volatile char sink = 0;
  for (std::size_t i = 0; i < n; i += 4096)
  {
    sink = static_cast<char>(sink + block[i]);
  }
}

// True where the kernel lets this process reset its high-water mark; the message says why not.
bool CanMeasure(std::string& why)
{
  StageMemoryMeter::SetEnabled(true);
  StageMemoryMeter probe;
  const StageMemory s = probe.Lap();
  if (s.StartMiB < 0.0)
  {
    why = "/proc/self/status is not readable here";
    return false;
  }
  if (s.PeakMiB < 0.0)
  {
    why = "/proc/self/clear_refs does not accept \"5\" here (not Linux >= 4.0, or not writable)";
    return false;
  }
  return true;
}
}

TEST(StageMemory, StagePeakSeesATransientAllocation)
{
  std::string why;
  if (!CanMeasure(why))
  {
    GTEST_SKIP() << why;
  }
  StageMemoryMeter meter;
  AllocateAndTouch();
  const StageMemory s = meter.Lap();
  EXPECT_GE(s.PeakMiB - s.StartMiB, MinGrowthMiB) << "start " << s.StartMiB << " peak " << s.PeakMiB;
  // The next stage starts after the block was freed: its peak is its own, not the last one's.
  const StageMemory next = meter.Lap();
  EXPECT_LT(next.PeakMiB - next.StartMiB, MinGrowthMiB / 4) << "start " << next.StartMiB << " peak " << next.PeakMiB;
}

TEST(StageMemory, OuterStageKeepsThePeakOfInnerStages)
{
  std::string why;
  if (!CanMeasure(why))
  {
    GTEST_SKIP() << why;
  }
  StageMemoryMeter outer;
  StageMemory own;
  {
    StageMemoryMeter inner;
    AllocateAndTouch();
    own = inner.Lap(); // resets the mark again, after the block was freed
  }
  EXPECT_GE(own.PeakMiB - own.StartMiB, MinGrowthMiB) << "inner start " << own.StartMiB << " peak " << own.PeakMiB;
  const StageMemory s = outer.Lap();
  EXPECT_GE(s.PeakMiB - s.StartMiB, MinGrowthMiB) << "outer start " << s.StartMiB << " peak " << s.PeakMiB;
}

TEST(StageMemory, ProcessPeakSurvivesResets)
{
  std::string why;
  if (!CanMeasure(why))
  {
    GTEST_SKIP() << why;
  }
  const double before = StageMemoryMeter::ResidentMiB();
  AllocateAndTouch();
  StageMemoryMeter meter; // resets the kernel's mark below the allocation
  meter.Lap();
  EXPECT_GE(StageMemoryMeter::ProcessPeakMiB() - before, MinGrowthMiB);
}

TEST(StageMemory, DisabledMetersLeaveTheMarkAlone)
{
  StageMemoryMeter::SetEnabled(false);
  AllocateAndTouch();
  const double peak = StageMemoryMeter::ProcessPeakMiB();
  StageMemoryMeter meter;
  const StageMemory s = meter.Lap();
  EXPECT_EQ(s.PeakMiB, -1.0); // unknown, not a guess
  if (peak >= 0.0)
  {
    EXPECT_GE(s.StartMiB, 0.0);
    EXPECT_GE(StageMemoryMeter::ProcessPeakMiB(), peak); // no reset happened
  }
  StageMemoryMeter::SetEnabled(true);
}
