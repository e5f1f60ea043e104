// SPDX-License-Identifier: BSD-3-Clause
// `tubemap batch MANIFEST --out DIR`: the maps of a cohort. Each study is `tubemap map` of its
// inputs, run as a child process of this executable (the same code path as a plain map, and a
// crash or a hang is that study's failure). Under mpiexec the ranks share the studies: rank 0
// hands them out one at a time with MPI messages (a rank asks for the next study when it has a
// free slot) and writes the summary; MPI is the only transport.
#include "tubemapBatchManifest.h"
#include "tubemapCommandLine.h"
#include "tubemapCommands.h"
#include "tubemapStudyProcess.h"

#include <nlohmann/json.hpp>

#ifdef TUBEMAP_HAVE_MPI
// The C API only: Open MPI's and MPICH's mpi.h would pull in their C++ bindings' library too.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <deque>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <sched.h>
#include <stdio.h> // renameat2
#include <sys/file.h>
#include <unistd.h>

namespace tubemap
{
namespace cli
{
namespace
{
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

const char* const kBatchHelp = R"(tubemap batch MANIFEST --out DIR [--jobs N] [--retry-failed] [--timeout S] [map options]
mpiexec -n K tubemap batch MANIFEST --out DIR [--jobs N] ...

Runs `tubemap map` for every study of a cohort. MANIFEST is CSV (a header row, one row per
study) or JSON (an array of objects, or {"studies": [...]}); each study has an "id" (letters,
digits, '.', '_', '-'; not starting with '.') and its inputs as `tubemap map` takes them, the
option names without "--": mesh, centerline, dicom, volume, series, seed, threshold, faces,
view, resolution, no-render, ... (`tubemap help map`). An empty cell (null) leaves an option
out; flags take 1/0, true/false or yes/no; relative paths are taken from the manifest's folder.
Map options given to `tubemap batch` itself (e.g. --resolution 512 --no-render) apply to every
study that does not set them. Example CSV:
  id,mesh,centerline,dicom
  p001,p001/surface.vtp,p001/centerline.vtp,p001/dicom
  p002,,,p002/dicom

Writes to DIR:
  ID/             one folder per study: the map's files (map.vtp, map.png, report.json, ...),
                  study.log (the map's output) and study.json (status, seconds, exit code,
                  error, rank, host), written last
  summary.csv     id, status, exit_code, seconds, flipped_triangles, defects, rank, error
  summary.json    the same with the defect kinds, and the cohort's counts; both rewritten as
                  each study ends (pending: not run yet)
A study's status is ok, defective (the map was written but has defects: `tubemap map` exit 4) or
failed (the error line says why: the map's own message, "timed out after S s", "crashed:
killed by signal N"). A study runs in DIR/.ID.partial and becomes DIR/ID by one rename once
study.json is written, so DIR/ID is always complete.

Resuming: run the same command again. Completed studies (ok, defective) are skipped; failed ones
are kept and reported unless --retry-failed; a run that was killed leaves only .ID.partial
folders, removed and redone. To redo one study, remove DIR/ID.

Options:
  --out DIR          output folder (created; required); one batch at a time (locked)
  --jobs N           studies at once on this machine, each its own process (default 1; under
                     mpiexec: per rank)
  --retry-failed     run the failed studies again
  --timeout S        stop a study after S seconds (SIGTERM, SIGKILL 10 s later) and mark it
                     failed (default 0: no limit)
  --threads N        worker threads of each study (default: the cores divided among the
                     studies that run at once on this machine)
  --quiet            no progress lines (one per study started and ended)

MPI: under mpiexec (detected from its environment: OMPI_COMM_WORLD_SIZE, PMI_SIZE, PMIX_RANK
or MV2_COMM_WORLD_SIZE) the K ranks share the studies, each exactly once: rank 0 checks the
manifest and DIR, hands out the studies one at a time as ranks have a free slot (rank 0 runs
studies too), and writes the summary. DIR and the inputs must be on a file system every rank
sees. Without a launcher tubemap never initializes MPI. A tubemap built without MPI refuses
to run under mpiexec with more than one rank.

Exit codes:
  0    every study is ok
  1    at least one study failed (summary.csv says why; --retry-failed runs them again)
  2    bad command line or bad manifest (missing or unreadable file, unknown column, bad value,
       bad or duplicate id, no study): nothing is written
  3    DIR cannot be used (not a folder, not writable, in use by another batch, a DIR/ID that
       is not a study folder of tubemap batch)
  4    no study failed but some maps are defective
  130  interrupted by SIGINT (143: SIGTERM, 129: SIGHUP): the running studies are stopped and
       left to the next run
Errors are one line on stderr, starting with "tubemap: error: ".
)";

const char* const kRecordName = "study.json";
const char* const kLogName = "study.log";
const char* const kLockName = ".tubemap-batch.lock";

volatile std::sig_atomic_t gStopSignal = 0;
extern "C" void OnStopSignal(int sig)
{
  gStopSignal = sig;
}

void InstallStopHandlers()
{
  for (int s : { SIGINT, SIGTERM, SIGHUP })
  {
    struct sigaction old;
    sigaction(s, nullptr, &old);
    if (old.sa_handler == SIG_IGN)
    {
      continue; // nohup stays nohup
    }
    struct sigaction sa;
    std::memset(&sa, 0, sizeof(sa));
    sa.sa_handler = OnStopSignal;
    sigemptyset(&sa.sa_mask);
    sigaction(s, &sa, nullptr);
  }
}

const char* SignalName(int s)
{
  return s == SIGINT ? "SIGINT" : s == SIGTERM ? "SIGTERM" : s == SIGHUP ? "SIGHUP" : "a signal";
}

void Sleep(int ms)
{
  std::this_thread::sleep_for(std::chrono::milliseconds(ms));
}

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

int AvailableCores()
{
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof(set), &set) == 0)
  {
    return std::max(1, CPU_COUNT(&set));
  }
  return std::max(1u, std::thread::hardware_concurrency());
}

Json Rounded(double v)
{
  return std::round(v * 1000.0) / 1000.0;
}

struct BatchOptions
{
  std::string Manifest, Out;
  long long Jobs = 1;
  double Timeout = 0;
  bool RetryFailed = false, Quiet = false, ThreadsGiven = false;
  std::vector<std::pair<std::string, std::string>> Defaults;
};

Arguments BatchArguments()
{
  Arguments a = MapArguments();
  a.AddOption("jobs", "1");
  a.AddOption("timeout", "0");
  a.AddFlag("retry-failed");
  return a;
}

BatchOptions ParseBatchArguments(const std::vector<std::string>& words)
{
  if (words.empty() || words[0].rfind("--", 0) == 0)
  {
    throw UsageError("tubemap batch needs a MANIFEST (CSV or JSON) before its options");
  }
  BatchOptions o;
  o.Manifest = words[0];
  Arguments a = BatchArguments();
  a.Parse(std::vector<std::string>(words.begin() + 1, words.end()));
  if (!a.Has("out"))
  {
    throw UsageError("tubemap batch needs --out DIR");
  }
  o.Out = a.String("out");
  while (o.Out.size() > 1 && o.Out.back() == '/')
  {
    o.Out.pop_back();
  }
  o.Jobs = a.Integer("jobs", 1, 256);
  o.Timeout = a.Double("timeout", 0.0, 1e7);
  o.RetryFailed = a.Flag("retry-failed");
  o.Quiet = a.Flag("quiet");
  a.Integer("threads", 0, 1024);
  o.ThreadsGiven = a.Has("threads");
  const Arguments batchOnly = [] {
    Arguments b;
    b.AddOption("jobs");
    b.AddOption("timeout");
    b.AddFlag("retry-failed");
    return b;
  }();
  const std::vector<std::string> own = batchOnly.Names();
  for (const std::string& name : a.Names())
  {
    if (!a.Has(name) || name == "out" || name == "quiet" ||
      std::find(own.begin(), own.end(), name) != own.end())
    {
      continue;
    }
    if (IsStudyInputOption(name))
    {
      throw UsageError("option '--" + name + "' is a study's input: give it in the manifest");
    }
    o.Defaults.emplace_back(name, a.IsFlagOption(name) ? std::string("1") : a.String(name));
  }
  return o;
}

std::string StudyFolder(const BatchOptions& o, const std::string& id)
{
  return o.Out + "/" + id;
}

std::string PartialFolder(const BatchOptions& o, const std::string& id)
{
  return o.Out + "/." + id + ".partial";
}

bool IsComplete(const Json& record)
{
  return record.is_object() && (record.value("status", "") == "ok" || record.value("status", "") == "defective");
}

// DIR/ID/study.json: null when DIR/ID does not exist. A DIR/ID without a readable record is not
// ours: refused (exit 3) rather than overwritten.
Json ReadRecord(const BatchOptions& o, const std::string& id)
{
  const std::string folder = StudyFolder(o, id);
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(folder, ec)))
  {
    return nullptr;
  }
  Json r;
  try
  {
    std::ifstream in(folder + "/" + kRecordName);
    if (in)
    {
      r = Json::parse(in);
    }
  }
  catch (const std::exception&)
  {
    r = nullptr;
  }
  if (!r.is_object() || r.value("id", "") != id || !r.contains("status"))
  {
    throw InputError("'" + folder + "' exists but is not a study folder of tubemap batch (no "
                     "readable " + kRecordName + "): move it away or choose another --out");
  }
  return r;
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
  if (renameat2(AT_FDCWD, partial.c_str(), AT_FDCWD, folder.c_str(), RENAME_EXCHANGE) != 0)
  {
    throw std::runtime_error("cannot replace '" + folder + "': " + std::strerror(errno));
  }
  fs::remove_all(partial, ec);
}

// The studies running on this rank, each a child process.
class Runner
{
public:
  Runner(const BatchOptions& o, int rank, int childThreads)
    : Options(o)
    , Rank(rank)
    , ChildThreads(childThreads)
    , Executable(SelfExecutable())
    , Host(HostName())
  {
  }

  bool Full() const { return static_cast<long long>(this->Slots.size()) >= this->Options.Jobs; }
  bool Idle() const { return this->Slots.empty(); }

  void Start(std::size_t index, const std::string& id, const std::vector<std::string>& mapArgs)
  {
    auto slot = std::make_unique<Slot>();
    slot->Index = index;
    slot->Id = id;
    slot->Partial = PartialFolder(this->Options, id);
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
        slot->Process.Start(argv, slot->Partial + "/" + kLogName, this->Options.Timeout);
      }
      catch (const std::exception& e)
      {
        slot->SetupError = e.what();
      }
    }
    this->Slots.push_back(std::move(slot));
  }

  // Calls done(record) for every study that has ended since the last call.
  template <typename F>
  void Poll(F done)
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

  // Stops every running study (interrupt): their partial folders are removed.
  void StopAll()
  {
    for (auto& s : this->Slots)
    {
      s->Process.Stop();
      std::error_code ec;
      fs::remove_all(s->Partial, ec);
    }
    this->Slots.clear();
  }

private:
  struct Slot
  {
    std::size_t Index = 0;
    std::string Id, Partial, StartedUtc, SetupError;
    std::vector<std::string> MapArgs;
    StudyProcess Process;
  };

  Json Finish(Slot& s)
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
      error = p.ExitCode == ExitOk ? std::string() : ErrorLine(s.Partial + "/" + kLogName);
    }
    else
    {
      error = ErrorLine(s.Partial + "/" + kLogName);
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
      WriteFileAtomically(s.Partial + "/" + kRecordName, r.dump(2) + "\n");
      Publish(s.Partial, StudyFolder(this->Options, s.Id));
    }
    catch (const std::exception& e)
    {
      r["status"] = "failed";
      r["error"] = std::string("the study's folder could not be written: ") + e.what();
    }
    r["index"] = s.Index; // for rank 0, not part of study.json
    return r;
  }

  const BatchOptions& Options;
  int Rank;
  int ChildThreads;
  std::string Executable, Host;
  std::vector<std::unique_ptr<Slot>> Slots;
};

// The cohort as rank 0 (or the only process) sees it: the manifest, each study's record, the
// queue of studies to run, the lock on DIR and the summary.
class Cohort
{
public:
  Cohort(const BatchOptions& o, std::vector<BatchStudy> studies)
    : Options(o)
    , Studies(std::move(studies))
    , Records(this->Studies.size(), Json(nullptr))
  {
  }

  ~Cohort()
  {
    if (this->LockDescriptor >= 0)
    {
      close(this->LockDescriptor);
    }
  }

  // Checks, creates and locks DIR, reads the records of earlier runs, removes their leftovers.
  void Open()
  {
    CheckOutputFolder(this->Options.Out);
    for (const BatchStudy& study : this->Studies)
    {
      ReadRecord(this->Options, study.Id); // a folder in the way is refused before DIR is touched
    }
    MakeDirectories(this->Options.Out);
    const std::string lock = this->Options.Out + "/" + kLockName;
    this->LockDescriptor = open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (this->LockDescriptor < 0)
    {
      throw InputError("cannot create '" + lock + "': " + std::strerror(errno));
    }
    if (flock(this->LockDescriptor, LOCK_EX | LOCK_NB) != 0)
    {
      throw InputError("output folder '" + this->Options.Out + "' is in use by another tubemap batch");
    }
    for (std::size_t i = 0; i < this->Studies.size(); ++i)
    {
      const std::string& id = this->Studies[i].Id;
      std::error_code ec;
      fs::remove_all(PartialFolder(this->Options, id), ec);
      const Json r = ReadRecord(this->Options, id);
      if (IsComplete(r))
      {
        this->Records[i] = r;
        ++this->Skipped;
      }
      else if (r.is_object() && !this->Options.RetryFailed)
      {
        this->Records[i] = r;
        ++this->FailedEarlier;
      }
      else
      {
        this->FailedEarlier += r.is_object();
        this->Queue.push_back(i);
      }
    }
    if (!this->Options.Quiet && (this->Skipped || this->FailedEarlier))
    {
      std::string failed;
      if (this->FailedEarlier)
      {
        failed = "; " + std::to_string(this->FailedEarlier) + " failed earlier (" +
          (this->Options.RetryFailed ? "run again" : "kept: --retry-failed runs them again") + ")";
      }
      std::fprintf(stderr, "tubemap: batch: %zu of %zu studies complete from an earlier run (skipped)%s\n",
        this->Skipped, this->Studies.size(), failed.c_str());
    }
    this->WriteSummary();
  }

  bool HasNext() const { return !this->Queue.empty(); }
  std::size_t Next()
  {
    const std::size_t i = this->Queue.front();
    this->Queue.pop_front();
    return i;
  }
  const BatchStudy& Study(std::size_t i) const { return this->Studies[i]; }

  void Record(Json r)
  {
    const std::size_t i = r.value("index", static_cast<std::size_t>(0));
    r.erase("index");
    if (i >= this->Records.size())
    {
      return;
    }
    this->Records[i] = r;
    ++this->Done;
    if (!this->Options.Quiet)
    {
      const std::string status = r.value("status", "");
      const std::string error = r["error"].is_string() ? r["error"].get<std::string>() : "";
      std::fprintf(stderr, "tubemap: batch: study %s %s in %.1f s on rank %d (%zu of %zu run)%s%s\n",
        this->Studies[i].Id.c_str(), status.c_str(), r.value("seconds", 0.0), r.value("rank", 0),
        this->Done, this->Done + this->Queue.size() + this->Running(), error.empty() ? "" : ": ",
        error.c_str());
    }
    this->WriteSummary();
  }

  // Counted by the caller: studies handed out and not yet recorded.
  std::size_t Outstanding = 0;

  void WriteSummary() const
  {
    std::ostringstream csv;
    csv << "id,status,exit_code,seconds,flipped_triangles,defects,rank,error\n";
    Json rows = Json::array();
    std::size_t counts[4] = { 0, 0, 0, 0 }; // ok, defective, failed, pending
    for (std::size_t i = 0; i < this->Studies.size(); ++i)
    {
      const Json& r = this->Records[i];
      const std::string status = r.is_object() ? r.value("status", "failed") : "pending";
      counts[status == "ok" ? 0 : status == "defective" ? 1 : status == "failed" ? 2 : 3]++;
      auto field = [&](const char* key) {
        if (!r.is_object() || !r.contains(key) || r[key].is_null())
        {
          return std::string();
        }
        return r[key].is_string() ? r[key].get<std::string>() : r[key].dump();
      };
      csv << this->Studies[i].Id << ',' << status << ',' << field("exit_code") << ','
          << field("seconds") << ',' << field("flipped_triangles") << ',' << field("defects")
          << ',' << field("rank") << ',' << Quote(field("error")) << '\n';
      Json row;
      row["id"] = this->Studies[i].Id;
      row["status"] = status;
      for (const char* key : { "exit_code", "seconds", "flipped_triangles", "defects",
             "defect_kinds", "valid", "error", "rank", "host", "started_utc" })
      {
        row[key] = r.is_object() && r.contains(key) ? r[key] : Json(nullptr);
      }
      row["folder"] = r.is_object() ? Json(this->Studies[i].Id) : Json(nullptr);
      rows.push_back(row);
    }
    Json j;
    j["manifest"] = this->Options.Manifest;
    j["studies"] = this->Studies.size();
    j["ok"] = counts[0];
    j["defective"] = counts[1];
    j["failed"] = counts[2];
    j["pending"] = counts[3];
    j["complete"] = counts[3] == 0;
    j["results"] = rows;
    WriteFileAtomically(this->Options.Out + "/summary.csv", csv.str());
    WriteFileAtomically(this->Options.Out + "/summary.json", j.dump(2) + "\n");
  }

  // The batch's exit code, with its one line.
  int Finish() const
  {
    std::vector<std::size_t> failed, defective;
    for (std::size_t i = 0; i < this->Studies.size(); ++i)
    {
      const std::string s = this->Records[i].is_object() ? this->Records[i].value("status", "") : "";
      if (s == "failed")
      {
        failed.push_back(i);
      }
      else if (s == "defective")
      {
        defective.push_back(i);
      }
    }
    const std::string where = this->Options.Out + "/summary.csv";
    if (!failed.empty())
    {
      const Json& first = this->Records[failed[0]];
      const std::string reason = first["error"].is_string() ? first["error"].get<std::string>() : "";
      std::fprintf(stderr,
        "tubemap: error: %zu of %zu studies failed (%s: %s%s); see %s (--retry-failed runs them "
        "again)\n",
        failed.size(), this->Studies.size(), this->Studies[failed[0]].Id.c_str(), reason.c_str(),
        failed.size() > 1 ? (", and " + std::to_string(failed.size() - 1) + " more").c_str() : "",
        where.c_str());
      return ExitFailure;
    }
    if (!defective.empty())
    {
      std::string ids;
      for (std::size_t k = 0; k < defective.size() && k < 5; ++k)
      {
        ids += (k ? ", " : "") + this->Studies[defective[k]].Id;
      }
      std::fprintf(stderr, "tubemap: error: %zu of %zu maps are defective (%s%s); see %s\n",
        defective.size(), this->Studies.size(), ids.c_str(), defective.size() > 5 ? ", ..." : "",
        where.c_str());
      return ExitDefectiveMap;
    }
    if (!this->Options.Quiet)
    {
      std::fprintf(stderr, "tubemap: batch: %zu studies complete in %s\n", this->Studies.size(),
        this->Options.Out.c_str());
    }
    return ExitOk;
  }

  // The interrupt's line and exit code.
  int Interrupted(int sig) const
  {
    std::size_t complete = 0;
    for (const Json& r : this->Records)
    {
      complete += IsComplete(r);
    }
    std::fprintf(stderr,
      "tubemap: error: interrupted by %s; %zu of %zu studies complete, the running ones stopped "
      "(run the same command again to go on)\n",
      SignalName(sig), complete, this->Studies.size());
    return 128 + sig;
  }

private:
  static std::string Quote(const std::string& s)
  {
    if (s.find_first_of(",\"\n\r") == std::string::npos)
    {
      return s;
    }
    std::string q = "\"";
    for (char c : s)
    {
      q += c == '"' ? std::string("\"\"") : std::string(1, c);
    }
    return q + "\"";
  }
  std::size_t Running() const { return this->Outstanding; }

  const BatchOptions& Options;
  std::vector<BatchStudy> Studies;
  std::vector<Json> Records;
  std::deque<std::size_t> Queue;
  std::size_t Skipped = 0, FailedEarlier = 0, Done = 0;
  int LockDescriptor = -1;
};

// Threads of each study: the cores divided among the studies that run at once on this
// machine (`ranksHere` batch processes with --jobs each); 0 (the map's own default) when that
// is all of them, so that a lone study runs exactly as a plain `tubemap map`.
int ChildThreads(const BatchOptions& o, int ranksHere)
{
  if (o.ThreadsGiven || std::getenv("VTK_SMP_MAX_THREADS"))
  {
    return 0; // the option (forwarded as a default) or the environment decides
  }
  const long long together = o.Jobs * std::max(1, ranksHere);
  const int cores = AvailableCores();
  return together <= 1 ? 0 : static_cast<int>(std::max(1LL, cores / together));
}

int RunLocal(const BatchOptions& o, Cohort& cohort, Runner& runner)
{
  while (true)
  {
    if (gStopSignal)
    {
      runner.StopAll();
      cohort.WriteSummary();
      return cohort.Interrupted(gStopSignal);
    }
    while (!runner.Full() && cohort.HasNext())
    {
      const std::size_t i = cohort.Next();
      ++cohort.Outstanding;
      runner.Start(i, cohort.Study(i).Id, cohort.Study(i).MapArgs);
    }
    runner.Poll([&](const Json& r) {
      --cohort.Outstanding;
      cohort.Record(r);
    });
    if (runner.Idle() && !cohort.HasNext())
    {
      break;
    }
    Sleep(20);
  }
  (void)o;
  return cohort.Finish();
}

// The launcher's world size from its environment, 0 when not under one (-1: a launcher whose
// environment does not give the size).
int LauncherWorldSize()
{
  for (const char* name : { "OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "MV2_COMM_WORLD_SIZE" })
  {
    if (const char* v = std::getenv(name))
    {
      return std::max(1, std::atoi(v));
    }
  }
  return std::getenv("PMIX_RANK") ? -1 : 0;
}

int LauncherRank()
{
  for (const char* name : { "OMPI_COMM_WORLD_RANK", "PMI_RANK", "MV2_COMM_WORLD_RANK", "PMIX_RANK" })
  {
    if (const char* v = std::getenv(name))
    {
      return std::atoi(v);
    }
  }
  return 0;
}

int ReportError(const char* message, int code, bool print)
{
  if (print)
  {
    std::fprintf(stderr, "tubemap: error: %s\n", message);
  }
  return code;
}

// Manifest and DIR, checked and opened; exceptions become (exit code, line).
int OpenCohort(const BatchOptions& o, std::unique_ptr<Cohort>& cohort, std::string& line)
{
  try
  {
    std::vector<BatchStudy> studies = ReadBatchManifest(o.Manifest, o.Defaults);
    cohort = std::make_unique<Cohort>(o, std::move(studies));
    cohort->Open();
    return ExitOk;
  }
  catch (const UsageError& e)
  {
    line = e.what();
    return ExitUsage;
  }
  catch (const InputError& e)
  {
    line = e.what();
    return ExitBadInput;
  }
  catch (const std::exception& e)
  {
    line = e.what();
    return ExitFailure;
  }
}

#ifdef TUBEMAP_HAVE_MPI
// Messages between rank 0 and the other ranks; bodies are text (JSON).
enum Tag
{
  TagRequest = 1,  // rank -> 0: a slot is free
  TagAssign = 2,   // 0 -> rank: {"index", "id", "map_args"}, or empty: no study left
  TagResult = 3,   // rank -> 0: a study's record
  TagFinished = 4, // rank -> 0: no study running, none will be asked for
  TagExit = 5,     // 0 -> rank: the batch's exit code; the rank ends with it
};

// Sends without blocking the CPU: MPI's blocking calls poll a core, which the studies need.
bool SendText(int dest, int tag, const std::string& body)
{
  MPI_Request request;
  MPI_Isend(body.data(), static_cast<int>(body.size()), MPI_CHAR, dest, tag, MPI_COMM_WORLD, &request);
  int done = 0;
  while (true)
  {
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done)
    {
      return true;
    }
    if (gStopSignal)
    {
      return false;
    }
    Sleep(1);
  }
}

bool TryReceive(int source, int* from, int* tag, std::string* body)
{
  int flag = 0;
  MPI_Status status;
  MPI_Iprobe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
  if (!flag)
  {
    return false;
  }
  int count = 0;
  MPI_Get_count(&status, MPI_CHAR, &count);
  body->assign(static_cast<std::size_t>(count), '\0');
  MPI_Recv(count ? &(*body)[0] : nullptr, count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG,
    MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  *from = status.MPI_SOURCE;
  *tag = status.MPI_TAG;
  return true;
}

bool Receive(int source, int* from, int* tag, std::string* body)
{
  while (!TryReceive(source, from, tag, body))
  {
    if (gStopSignal)
    {
      return false;
    }
    Sleep(2);
  }
  return true;
}

int RunRankZero(const BatchOptions& o, int size, int ranksHere)
{
  std::unique_ptr<Cohort> cohort;
  std::string line;
  int code = OpenCohort(o, cohort, line);
  if (code != ExitOk)
  {
    // Every other rank waits for a study: it is told to end instead.
    for (int r = 1; r < size; ++r)
    {
      int from = 0, tag = 0;
      std::string body;
      if (!Receive(r, &from, &tag, &body))
      {
        break;
      }
      SendText(r, TagExit, std::to_string(code));
    }
    return ReportError(line.c_str(), code, true);
  }
  Runner runner(o, 0, ChildThreads(o, ranksHere));
  int finished = 0;
  while (true)
  {
    if (gStopSignal)
    {
      runner.StopAll();
      cohort->WriteSummary();
      return cohort->Interrupted(gStopSignal);
    }
    while (!runner.Full() && cohort->HasNext())
    {
      const std::size_t i = cohort->Next();
      ++cohort->Outstanding;
      runner.Start(i, cohort->Study(i).Id, cohort->Study(i).MapArgs);
    }
    int from = 0, tag = 0;
    std::string body;
    while (TryReceive(MPI_ANY_SOURCE, &from, &tag, &body))
    {
      if (tag == TagRequest)
      {
        Json a;
        if (cohort->HasNext())
        {
          const std::size_t i = cohort->Next();
          ++cohort->Outstanding;
          a["index"] = i;
          a["id"] = cohort->Study(i).Id;
          a["map_args"] = cohort->Study(i).MapArgs;
        }
        SendText(from, TagAssign, a.is_null() ? std::string() : a.dump());
      }
      else if (tag == TagResult)
      {
        --cohort->Outstanding;
        cohort->Record(Json::parse(body));
      }
      else if (tag == TagFinished)
      {
        ++finished;
      }
    }
    runner.Poll([&](const Json& r) {
      --cohort->Outstanding;
      cohort->Record(r);
    });
    if (runner.Idle() && !cohort->HasNext() && finished == size - 1)
    {
      break;
    }
    Sleep(20);
  }
  code = cohort->Finish();
  for (int r = 1; r < size; ++r)
  {
    SendText(r, TagExit, std::to_string(code));
  }
  return code;
}

int RunOtherRank(const BatchOptions& o, int rank, int ranksHere)
{
  std::unique_ptr<Runner> runner; // made on the first study: rank 0 may refuse the batch
  bool noMore = false;
  while (true)
  {
    if (gStopSignal)
    {
      if (runner)
      {
        runner->StopAll();
      }
      return 128 + gStopSignal;
    }
    while (!noMore && (!runner || !runner->Full()))
    {
      SendText(0, TagRequest, std::string());
      int from = 0, tag = 0;
      std::string body;
      if (!Receive(0, &from, &tag, &body))
      {
        break;
      }
      if (tag == TagExit)
      {
        return std::atoi(body.c_str());
      }
      if (body.empty())
      {
        noMore = true;
        break;
      }
      const Json a = Json::parse(body);
      if (!runner)
      {
        runner = std::make_unique<Runner>(o, rank, ChildThreads(o, ranksHere));
      }
      runner->Start(a["index"].get<std::size_t>(), a["id"].get<std::string>(),
        a["map_args"].get<std::vector<std::string>>());
    }
    if (runner)
    {
      runner->Poll([&](const Json& r) { SendText(0, TagResult, r.dump()); });
    }
    if (noMore && (!runner || runner->Idle()))
    {
      break;
    }
    Sleep(20);
  }
  SendText(0, TagFinished, std::string());
  int from = 0, tag = 0;
  std::string body;
  while (Receive(0, &from, &tag, &body))
  {
    if (tag == TagExit)
    {
      return std::atoi(body.c_str());
    }
  }
  return 128 + gStopSignal;
}

int RunUnderMPI(const BatchOptions& o, int launcherSize)
{
  int argc = 0;
  char** argv = nullptr;
  MPI_Init(&argc, &argv);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (launcherSize > 1 && size != launcherSize)
  {
    // Each process an MPI world of its own: another MPI library's launcher. Every rank would
    // run every study.
    const int code = ReportError(("started by an mpiexec for " + std::to_string(launcherSize) +
      " ranks, but this tubemap's MPI library sees a world of " + std::to_string(size) +
      " (an mpiexec of another MPI implementation?); use the mpiexec of the MPI tubemap was "
      "built with").c_str(), ExitUsage, LauncherRank() == 0);
    MPI_Finalize();
    return code;
  }
  // Ranks on this machine, to share its cores among their studies.
  MPI_Comm local;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank, MPI_INFO_NULL, &local);
  int ranksHere = 1;
  MPI_Comm_size(local, &ranksHere);
  MPI_Comm_free(&local);
  int code = ExitFailure;
  try
  {
    code = rank == 0 ? RunRankZero(o, size, ranksHere) : RunOtherRank(o, rank, ranksHere);
  }
  catch (const std::exception& e)
  {
    // The other ranks wait for messages this rank will not send: the whole job ends.
    std::fprintf(stderr, "tubemap: error: rank %d: %s\n", rank, e.what());
    MPI_Abort(MPI_COMM_WORLD, ExitFailure);
  }
  if (gStopSignal)
  {
    return code; // the other ranks are being stopped too: no collective finalize
  }
  MPI_Finalize();
  return code;
}
#endif
}

std::string BatchCommandHelp()
{
  return kBatchHelp;
}

int RunBatch(const std::vector<std::string>& words)
{
  const int launcherSize = LauncherWorldSize();
#ifndef TUBEMAP_HAVE_MPI
  if (launcherSize > 1)
  {
    return ReportError(("this tubemap was built without MPI, so under mpiexec each of the " +
      std::to_string(launcherSize) + " ranks would run every study; rebuild with MPI "
      "(mpi-default-dev, -DTUBEMAP_ENABLE_MPI=ON) or run tubemap batch without mpiexec "
      "(--jobs N)").c_str(), ExitUsage, LauncherRank() == 0);
  }
#endif
  BatchOptions o;
  try
  {
    o = ParseBatchArguments(words);
  }
  catch (const UsageError& e)
  {
    return ReportError(e.what(), ExitUsage, LauncherRank() == 0);
  }
  InstallStopHandlers();
#ifdef TUBEMAP_HAVE_MPI
  if (launcherSize != 0)
  {
    return RunUnderMPI(o, launcherSize);
  }
#endif
  std::unique_ptr<Cohort> cohort;
  std::string line;
  const int code = OpenCohort(o, cohort, line);
  if (code != ExitOk)
  {
    return ReportError(line.c_str(), code, true);
  }
  Runner runner(o, 0, ChildThreads(o, 1));
  return RunLocal(o, *cohort, runner);
}
}
}
