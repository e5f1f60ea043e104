// SPDX-License-Identifier: BSD-3-Clause
#include "tubemapBatchRunner.h"

#include "tubemapCommandLine.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>

#include <fcntl.h>
#include <stdio.h> // renameat2
#include <unistd.h>

namespace tubemap
{
namespace cli
{
namespace
{
namespace fs = std::filesystem;
using Json = BatchJson;

std::string SelfExecutable()
{
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0)
  {
    throw std::runtime_error("cannot find the tubemap executable (/proc/self/exe)");
  }
  buf[n] = '\0';
  return buf;
}

std::string HostName()
{
  char buf[256] = { 0 };
  gethostname(buf, sizeof(buf) - 1);
  return buf;
}

std::string UtcNow()
{
  const std::time_t t = std::time(nullptr);
  std::tm tm;
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

Json Rounded(double v)
{
  return std::round(v * 1000.0) / 1000.0;
}

// The last "tubemap: error: " line of the study's log, without the prefix.
std::string ErrorLine(const std::string& log)
{
  std::ifstream in(log, std::ios::binary);
  std::string line, last;
  const std::string prefix = "tubemap: error: ";
  while (std::getline(in, line))
  {
    const auto at = line.find(prefix);
    if (at != std::string::npos)
    {
      last = line.substr(at + prefix.size());
    }
  }
  while (!last.empty() && (last.back() == '\r' || last.back() == ' '))
  {
    last.pop_back();
  }
  return last;
}

// A study folder moved into place: by rename when DIR/ID is new, by an atomic exchange when it
// replaces a failed study's folder (--retry-failed), whose old contents are then removed.
void Publish(const std::string& partial, const std::string& folder)
{
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(folder, ec)))
  {
    if (std::rename(partial.c_str(), folder.c_str()) != 0)
    {
      throw std::runtime_error("cannot move '" + partial + "' to '" + folder + "': " + std::strerror(errno));
    }
    return;
  }
  if (renameat2(AT_FDCWD, partial.c_str(), AT_FDCWD, folder.c_str(), RENAME_EXCHANGE) == 0)
  {
    fs::remove_all(partial, ec);
    return;
  }
  if (errno != EINVAL && errno != ENOSYS)
  {
    throw std::runtime_error("cannot replace '" + folder + "': " + std::strerror(errno));
  }
  // A file system without the exchange (NFS): the old folder is moved aside first. A crash
  // between the two renames leaves the study not done (run again), never a mixed folder.
  const std::string aside = partial + ".replaced";
  fs::remove_all(aside, ec);
  if (std::rename(folder.c_str(), aside.c_str()) != 0 || std::rename(partial.c_str(), folder.c_str()) != 0)
  {
    throw std::runtime_error("cannot replace '" + folder + "': " + std::strerror(errno));
  }
  fs::remove_all(aside, ec);
}
}

struct BatchRunner::Slot
{
  std::size_t Index = 0;
  std::string Id, Partial, StartedUtc, SetupError;
  std::vector<std::string> MapArgs;
  StudyProcess Process;
};

BatchRunner::BatchRunner(const BatchOptions& o, int rank, int childThreads)
  : Options(o)
  , Rank(rank)
  , ChildThreads(childThreads)
  , Executable(SelfExecutable())
  , Host(HostName())
{
}

BatchRunner::~BatchRunner() = default;

bool BatchRunner::Full() const
{
  return static_cast<long long>(this->Slots.size()) >= this->Options.Jobs;
}

void BatchRunner::Start(std::size_t index, const std::string& id, const std::vector<std::string>& mapArgs)
{
  auto slot = std::make_unique<Slot>();
  slot->Index = index;
  slot->Id = id;
  slot->Partial = BatchPartialFolder(this->Options, id);
  slot->StartedUtc = UtcNow();
  std::error_code ec;
  fs::remove_all(slot->Partial, ec); // a killed run's leftover
  fs::create_directory(slot->Partial, ec);
  std::vector<std::string> argv = { this->Executable, "map" };
  argv.insert(argv.end(), mapArgs.begin(), mapArgs.end());
  // A study's own --threads (a manifest column) is kept.
  if (this->ChildThreads > 0 &&
    std::find(mapArgs.begin(), mapArgs.end(), "--threads") == mapArgs.end())
  {
    argv.insert(argv.end(), { "--threads", std::to_string(this->ChildThreads) });
  }
  argv.insert(argv.end(), { "--out", slot->Partial });
  slot->MapArgs = mapArgs;
  if (!this->Options.Quiet)
  {
    std::fprintf(stderr, "tubemap: batch: rank %d starts study %s\n", this->Rank, id.c_str());
  }
  if (ec)
  {
    slot->SetupError = "cannot create '" + slot->Partial + "': " + ec.message();
  }
  else
  {
    try
    {
      slot->Process.Start(argv, slot->Partial + "/" + kBatchLogName, this->Options.Timeout);
    }
    catch (const std::exception& e)
    {
      slot->SetupError = e.what();
    }
  }
  this->Slots.push_back(std::move(slot));
}

void BatchRunner::Poll(const std::function<void(const BatchJson&)>& done)
{
  for (std::size_t i = 0; i < this->Slots.size();)
  {
    Slot& s = *this->Slots[i];
    if (s.SetupError.empty() && !s.Process.Poll())
    {
      ++i;
      continue;
    }
    Json record = this->Finish(s);
    this->Slots.erase(this->Slots.begin() + static_cast<std::ptrdiff_t>(i));
    done(record);
  }
}

void BatchRunner::StopAll()
{
  for (auto& s : this->Slots)
  {
    s->Process.Stop();
    std::error_code ec;
    fs::remove_all(s->Partial, ec);
  }
  this->Slots.clear();
}

BatchJson BatchRunner::Finish(Slot& s)
{
  const StudyProcess& p = s.Process;
  Json r;
  r["id"] = s.Id;
  std::string status = "failed", error;
  if (!s.SetupError.empty())
  {
    error = s.SetupError;
  }
  else if (p.TimedOut)
  {
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%g", this->Options.Timeout);
    error = std::string("timed out after ") + buf + " s (stopped)";
  }
  else if (p.Signal != 0)
  {
    error = "crashed: killed by signal " + std::to_string(p.Signal) + " (" +
      strsignal(p.Signal) + ")";
  }
  else if (p.Exited && (p.ExitCode == ExitOk || p.ExitCode == ExitDefectiveMap))
  {
    status = p.ExitCode == ExitOk ? "ok" : "defective";
    error = p.ExitCode == ExitOk ? std::string() : ErrorLine(s.Partial + "/" + kBatchLogName);
  }
  else
  {
    error = ErrorLine(s.Partial + "/" + kBatchLogName);
    if (error.empty())
    {
      error = "tubemap map ended with exit code " + std::to_string(p.ExitCode) + " and no message";
    }
  }
  Json flipped = nullptr, defects = nullptr, kinds = Json::array(), valid = nullptr;
  if (status != "failed")
  {
    try
    {
      std::ifstream in(s.Partial + "/report.json");
      const Json report = Json::parse(in);
      flipped = report.value("flipped_triangles", Json(nullptr));
      valid = report.value("valid", Json(nullptr));
      const Json list = report.value("defects", Json::array());
      defects = list.size();
      for (const auto& d : list)
      {
        kinds.push_back(d.value("kind", ""));
      }
    }
    catch (const std::exception&)
    {
      status = "failed";
      error = "tubemap map ended with exit code " + std::to_string(p.ExitCode) +
        " but report.json is missing or unreadable";
    }
  }
  r["status"] = status;
  r["exit_code"] = p.Exited ? Json(p.ExitCode) : Json(nullptr);
  r["signal"] = p.Signal != 0 ? Json(p.Signal) : Json(nullptr);
  r["timed_out"] = p.TimedOut;
  r["seconds"] = Rounded(p.Seconds());
  r["flipped_triangles"] = flipped;
  r["defects"] = defects;
  r["defect_kinds"] = kinds;
  r["valid"] = valid;
  r["error"] = error.empty() ? Json(nullptr) : Json(error);
  r["rank"] = this->Rank;
  r["host"] = this->Host;
  r["pid"] = static_cast<long long>(p.Pid());
  r["started_utc"] = s.StartedUtc;
  r["map_args"] = s.MapArgs;
  try
  {
    // study.json last: its presence in DIR/ID is what "complete" means.
    WriteFileAtomically(s.Partial + "/" + kBatchRecordName, r.dump(2) + "\n");
    Publish(s.Partial, BatchStudyFolder(this->Options, s.Id));
  }
  catch (const std::exception& e)
  {
    r["status"] = "failed";
    r["error"] = std::string("the study's folder could not be written: ") + e.what();
  }
  r["index"] = s.Index; // for rank 0, not part of study.json
  return r;
}
}
}
