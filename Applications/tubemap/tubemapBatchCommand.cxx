// SPDX-License-Identifier: BSD-3-Clause
// `tubemap batch MANIFEST --out DIR`: the maps of a cohort. Each study is `tubemap map` of its
// inputs, run as a child process of this executable (the same code path as a plain map, and a
// crash or a hang is that study's failure). Under mpiexec the ranks share the studies: rank 0
// hands them out one at a time with MPI messages (a rank asks for the next study when it has a
// free slot) and writes the summary; MPI is the only transport.
#include "tubemapBatchCohort.h"
#include "tubemapBatchManifest.h"
#include "tubemapBatchOptions.h"
#include "tubemapBatchRunner.h"
#include "tubemapCommandLine.h"
#include "tubemapCommands.h"

#ifdef TUBEMAP_HAVE_MPI
// The C API only: Open MPI's and MPICH's mpi.h would pull in their C++ bindings' library too.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <thread>

#include <sched.h>
#include <unistd.h>

namespace tubemap
{
namespace cli
{
namespace
{
using Json = BatchJson;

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

void Sleep(int ms)
{
  std::this_thread::sleep_for(std::chrono::milliseconds(ms));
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

Arguments BatchArguments()
{
  Arguments a = MapArguments();
  a.AddOptions("jobs=1 timeout=0");
  a.AddFlags("retry-failed");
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

int RunLocal(const BatchOptions& o, BatchCohort& cohort, BatchRunner& runner)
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
      runner.Start(i, cohort.Study(i).Id, cohort.Study(i).MapArgs);
    }
    runner.Poll([&](const Json& r) {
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
int OpenCohort(const BatchOptions& o, std::unique_ptr<BatchCohort>& cohort, std::string& line)
{
  try
  {
    std::vector<BatchStudy> studies = ReadBatchManifest(o.Manifest, o.Defaults);
    cohort = std::make_unique<BatchCohort>(o, std::move(studies));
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
  std::unique_ptr<BatchCohort> cohort;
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
  BatchRunner runner(o, 0, ChildThreads(o, ranksHere));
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
              a["index"] = i;
          a["id"] = cohort->Study(i).Id;
          a["map_args"] = cohort->Study(i).MapArgs;
        }
        SendText(from, TagAssign, a.is_null() ? std::string() : a.dump());
      }
      else if (tag == TagResult)
      {
        cohort->Record(Json::parse(body));
      }
      else if (tag == TagFinished)
      {
        ++finished;
      }
    }
    runner.Poll([&](const Json& r) {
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
  std::unique_ptr<BatchRunner> runner; // made on the first study: rank 0 may refuse the batch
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
        runner = std::make_unique<BatchRunner>(o, rank, ChildThreads(o, ranksHere));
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
  std::unique_ptr<BatchCohort> cohort;
  std::string line;
  const int code = OpenCohort(o, cohort, line);
  if (code != ExitOk)
  {
    return ReportError(line.c_str(), code, true);
  }
  BatchRunner runner(o, 0, ChildThreads(o, 1));
  return RunLocal(o, *cohort, runner);
}
}
}
