// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapStageMemory.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <vector>

namespace tubemap
{
namespace
{
constexpr const char* StatusFile = "/proc/self/status";
constexpr const char* ClearRefsFile = "/proc/self/clear_refs";
constexpr const char* ResetPeakCommand = "5"; // clear_refs: reset the peak RSS (Linux >= 4.0)

// The meters' shared state: the high-water mark belongs to the process, not to one meter.
struct Registry
{
  std::mutex Mutex;
  std::vector<StageMemoryMeter*> Active;
  double ProcessFoldedKiB = -1.0; // highest mark read before any reset
  std::atomic<bool> Enabled{ false };
};

Registry& TheRegistry()
{
  static Registry r;
  return r;
}

// VmRSS and VmHWM in KiB from /proc/self/status; -1 each where absent or unreadable.
void ReadStatus(double& rssKiB, double& hwmKiB)
{
  rssKiB = hwmKiB = -1.0;
  std::FILE* f = std::fopen(StatusFile, "r");
  if (!f)
  {
    return;
  }
  char line[256];
  while (std::fgets(line, sizeof line, f))
  {
    if (std::strncmp(line, "VmRSS:", 6) == 0)
    {
      rssKiB = std::strtod(line + 6, nullptr);
    }
    else if (std::strncmp(line, "VmHWM:", 6) == 0)
    {
      hwmKiB = std::strtod(line + 6, nullptr);
    }
  }
  std::fclose(f);
}

// Resets the high-water mark to the current resident size; false where the kernel refused.
bool ResetPeak()
{
  std::FILE* f = std::fopen(ClearRefsFile, "w");
  if (!f)
  {
    return false;
  }
  // The write reaches the kernel at the flush: an old kernel's EINVAL shows there.
  const bool ok = std::fputs(ResetPeakCommand, f) >= 0 && std::fflush(f) == 0;
  return std::fclose(f) == 0 && ok;
}

double ToMiB(double kib)
{
  return kib < 0.0 ? -1.0 : kib / 1024.0;
}
}

StageMemoryMeter::StageMemoryMeter()
{
  Registry& reg = TheRegistry();
  const std::lock_guard<std::mutex> lock(reg.Mutex);
  this->Start();
  reg.Active.push_back(this);
}

StageMemoryMeter::~StageMemoryMeter()
{
  Registry& reg = TheRegistry();
  const std::lock_guard<std::mutex> lock(reg.Mutex);
  reg.Active.erase(std::remove(reg.Active.begin(), reg.Active.end(), this), reg.Active.end());
}

// Called with the registry locked.
void StageMemoryMeter::Start()
{
  Registry& reg = TheRegistry();
  double rss, hwm;
  ReadStatus(rss, hwm);
  this->StartKiB = rss;
  this->FoldedKiB = -1.0;
  this->Reset = false;
  if (!reg.Enabled || rss < 0.0 || hwm < 0.0)
  {
    return;
  }
  // The reset loses the mark so far: keep it for the process and for every other running
  // stage (this meter's previous stage has just been read).
  reg.ProcessFoldedKiB = std::max(reg.ProcessFoldedKiB, hwm);
  for (StageMemoryMeter* m : reg.Active)
  {
    if (m != this)
    {
      m->FoldedKiB = std::max(m->FoldedKiB, hwm);
    }
  }
  this->Reset = ResetPeak();
}

StageMemory StageMemoryMeter::Lap()
{
  Registry& reg = TheRegistry();
  const std::lock_guard<std::mutex> lock(reg.Mutex);
  double rss, hwm;
  ReadStatus(rss, hwm);
  StageMemory s;
  s.StartMiB = ToMiB(this->StartKiB);
  if (this->Reset && hwm >= 0.0)
  {
    // VmHWM is at least the resident size at the reset, so the peak is never below the start.
    s.PeakMiB = ToMiB(std::max({ hwm, this->FoldedKiB, this->StartKiB }));
  }
  this->Start();
  return s;
}

void StageMemoryMeter::SetEnabled(bool enabled)
{
  TheRegistry().Enabled = enabled;
}

bool StageMemoryMeter::IsEnabled()
{
  return TheRegistry().Enabled;
}

double StageMemoryMeter::ResidentMiB()
{
  double rss, hwm;
  ReadStatus(rss, hwm);
  return ToMiB(rss);
}

double StageMemoryMeter::ProcessPeakMiB()
{
  Registry& reg = TheRegistry();
  const std::lock_guard<std::mutex> lock(reg.Mutex);
  double rss, hwm;
  ReadStatus(rss, hwm);
  return hwm < 0.0 ? -1.0 : ToMiB(std::max(hwm, reg.ProcessFoldedKiB));
}
}
