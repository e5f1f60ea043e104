// SPDX-License-Identifier: BSD-3-Clause
// tubemap: the command-line tool. `tubemap --help` documents every command and exit code.
#include "tubemapCommandLine.h"
#include "tubemapCommands.h"

#include <vtkSMPTools.h>

#include <cstdio>
#if defined(__GLIBC__)
#include <malloc.h>
#endif
#include <cstdlib>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

namespace
{
const char* const kHelp = R"(tubemap - context preserving maps of tubular structures

Usage:
  tubemap phantom --out DIR [options]    build the synthetic colon phantom
  tubemap map --dicom DIR | --volume F --out DIR [options]
                                         the map from a CT alone (segmentation, surface and
                                         centerline extracted)
  tubemap map --mesh F --centerline F [--dicom DIR | --volume F] --out DIR [options]
                                         the map of a given surface and centerline
  tubemap batch MANIFEST --out DIR [--jobs N] [--retry-failed]
                                         the maps of a cohort (also under mpiexec -n K)
  tubemap register --supine DIR --prone DIR --out DIR [--points F]
                                         supine-prone registration of one colon
  tubemap flythrough --map DIR --out DIR [options]
                                         fly-through cameras of a map folder's colon
  tubemap coverage --map DIR --out DIR [--fov DEG] [--min-patch MM2]
                                         which wall the fly-through shows; unseen patches
  tubemap help COMMAND                   options of one command
  tubemap --help | --version

Commands:
  phantom   Writes a synthetic large intestine to DIR: dicom/ (a CT series through GDCM),
            centerline.vtp (with a Radius array), surface.vtp (closed, genus 0) and
            polyps.csv (id, diameter_mm, x, y, z in patient LPS mm).
  map       Flattens the surface (given, or extracted from the CT) into the context
            preserving map and writes map.vtp, map.png, skeleton.png, straight.png and
            report.json to DIR (see `tubemap help map` for every option).
  flythrough Writes the endoluminal fly-through cameras along the centerline of a map
            folder, antegrade.vtp and retrograde.vtp (see `tubemap help flythrough`).
  coverage  Which parts of the wall the fly-through shows in each direction (occlusion by
            folds): coverage.json (fractions, unseen patches with a camera that sees each),
            coverage.png (the map painted by visibility), coverage.vtp.
  batch     Runs map for every study of a CSV or JSON manifest, each into DIR/ID/, with
            DIR/summary.csv and summary.json; resumable; N studies at once, and across
            machines under mpiexec (see `tubemap help batch`).
  register  Registers the supine and prone scans of one colon (phantom-style or map folders)
            and writes registration.json: each supine polyp's predicted prone position,
            residuals, a confidence flag and timing; for two map folders also side_by_side.png
            and both maps with each vertex's counterpart (see `tubemap help register`).

Common options:
  --quiet          no progress output
  --threads N      worker threads (default: VTK_SMP_MAX_THREADS, else all cores)

Exit codes:
  0    success
  1    the computation failed (the message names the stage and the reason)
  2    bad command line (unknown option, missing or malformed value)
  3    an input is missing or unusable (a missing, truncated or undecodable file, a non-CT
       DICOM series, a CT without lumen air), or an output cannot be written (the --out
       folder is checked before the computation; for map also locked against a second run;
       a full disk names the file)
  4    `map` wrote a defective map (folds, collapsed triangles, intersections; report.json
       "valid": false with the "defects" list, and one stderr line naming them)
  130  (map) interrupted by SIGINT; 143 SIGTERM, 129 SIGHUP

Errors are one line on stderr, starting with "tubemap: error: ". Every output file is written
under a temporary name and renamed when complete, so a failed run leaves no partial file; map
goes further: all its files are staged and moved in together, so a failed or interrupted run
leaves --out exactly as it was (`tubemap help map`, "Output").
)";

void SelectThreads(long long threads)
{
  // ParaView's VTK defaults to the sequential backend; the map is threaded with STDThread.
  if (std::string(vtkSMPTools::GetBackend()) == "Sequential")
  {
    vtkSMPTools::SetBackend("STDThread");
  }
  if (threads > 0)
  {
    vtkSMPTools::Initialize(static_cast<int>(threads));
  }
  else if (const char* env = std::getenv("VTK_SMP_MAX_THREADS"))
  {
    vtkSMPTools::Initialize(std::atoi(env));
  }
}
}

int main(int argc, char* argv[])
{
  using namespace tubemap::cli;
#if defined(__GLIBC__)
  // The stages allocate and free the mesh's arrays (tens of MB) over and over; glibc's defaults
  // hand each back to the kernel (munmap, heap trimming) and the next stage faults the pages in
  // again: about 12 % of the colon map's CPU was page faults. Blocks below 32 MiB come from the
  // heap and up to 1 GiB of freed heap is kept: 6 % less CPU on the 100k colon (issue 21).
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
  InstallQuietOutputWindow();
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h")
  {
    std::fputs(kHelp, args.empty() ? stderr : stdout);
    return args.empty() ? ExitUsage : ExitOk;
  }
  if (args[0] == "--version")
  {
    std::printf("tubemap 0.1.0\n");
    return ExitOk;
  }
  const std::string command = args[0];
  args.erase(args.begin());
  try
  {
    if (command == "help")
    {
      if (args.size() != 1)
      {
        throw UsageError("'tubemap help' needs one command name");
      }
      const std::string text = CommandHelp(args[0]);
      if (text.empty())
      {
        throw UsageError("unknown command '" + args[0] + "'");
      }
      std::fputs(text.c_str(), stdout);
      return ExitOk;
    }
    if (!args.empty() && (args[0] == "--help" || args[0] == "-h"))
    {
      const std::string text = CommandHelp(command);
      if (!text.empty())
      {
        std::fputs(text.c_str(), stdout);
        return ExitOk;
      }
    }
    if (command == "phantom")
    {
      Arguments a = PhantomArguments();
      a.Parse(args);
      SelectThreads(a.Integer("threads", 0, 1024));
      return RunPhantom(a);
    }
    if (command == "batch")
    {
      return RunBatch(args);
    }
    if (command == "register")
    {
      Arguments a = RegisterArguments();
      a.Parse(args);
      SelectThreads(a.Integer("threads", 0, 1024));
      return RunRegister(a);
    }
    if (command == "map")
    {
      Arguments a = MapArguments();
      a.Parse(args);
      SelectThreads(a.Integer("threads", 0, 1024));
      return RunMap(a);
    }
    if (command == "flythrough" || command == "coverage")
    {
      Arguments a = command == "coverage" ? CoverageArguments() : FlyThroughArguments();
      a.Parse(args);
      SelectThreads(a.Integer("threads", 0, 1024));
      return command == "coverage" ? RunCoverage(a) : RunFlyThrough(a);
    }
    throw UsageError("unknown command '" + command + "' (see tubemap --help)");
  }
  catch (const UsageError& e)
  {
    std::fprintf(stderr, "tubemap: error: %s\n", e.what());
    return ExitUsage;
  }
  catch (const InputError& e)
  {
    std::fprintf(stderr, "tubemap: error: %s\n", e.what());
    return ExitBadInput;
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "tubemap: error: %s\n", e.what());
    return ExitFailure;
  }
  catch (...)
  {
    // Caught so the stack unwinds: the output transaction then removes its staging folder.
    std::fprintf(stderr, "tubemap: error: unexpected failure (an unknown exception)\n");
    return ExitFailure;
  }
}
