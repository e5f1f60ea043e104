// SPDX-License-Identifier: BSD-3-Clause
// Sparse solver comparison for the Ricci flow (issue #9; not a test). The default colon phantom
// (seed 1) is built at several resolutions, sliced as the pipeline slices it, and
// tubemap::RicciFlowToRectangle maps the disk S1 onto its rectangle with each symmetric solver of
// tubemap::SymmetricSolverNames(). Each (resolution, solver) run is a forked child, so its peak
// resident memory (wait4's ru_maxrss) is its own; the parent's resident memory at the fork (the
// mesh) is reported beside it. Prints one JSON record per run, and a summary per resolution with
// the largest relative difference of the modulus H/W between solvers (the same flow, so it should
// agree to ~1e-9).
//
//   benchmark_solvers [--levels 0,1,2,3] [--solvers ldlt,llt,cholmod,...] [--big-solvers ...] [--trace] [--no-reuse]
//                     [--threads 2]
// Levels (ring spacing mm x vertices per ring, close to square triangles):
//   0: 3.2 x 28 (~25k faces), 1: 1.6 x 56 (~100k), 2: 0.8 x 112 (~400k), 3: 0.43 x 224 (~1.5M).
// --big-solvers (default ldlt,cholmod) is used at level 3 instead of --solvers (all by default).
// --trace prints each Newton iteration of each run to stderr; --no-reuse turns off
// RicciFlowOptions::ReuseFactorization (a fresh factorization at every Newton step).
#include "tubemapColonPhantom.h"
#include "tubemapRicciFlow.h"
#include "tubemapSparseSolver.h"
#include "tubemapSurfaceSlicing.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

using namespace tubemap;

namespace
{
double Now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
    .count();
}

std::vector<std::string> Split(const std::string& s)
{
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
  {
    if (!item.empty())
    {
      out.push_back(item);
    }
  }
  return out;
}

double ResidentMiB()
{
  long pages = 0, resident = 0;
  FILE* f = std::fopen("/proc/self/statm", "r");
  if (f)
  {
    if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2)
    {
      resident = 0;
    }
    std::fclose(f);
  }
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / 1048576.0;
}

// What a child sends back through its pipe.
struct Record
{
  int Ok = 0;
  double Modulus = 0, Seconds = 0, FactorizeSeconds = 0, AnalyzeSeconds = 0, FlipSeconds = 0;
  double LineSearchSeconds = 0, LayoutSeconds = 0, Residual = 0, StaleSeconds = 0;
  long long Factorizations = 0, Analyses = 0, Flips = 0, Folds = 0, StaleSolves = 0, CG = 0;
  int Iterations = 0;
  char Error[256] = { 0 };
};
}

int main(int argc, char** argv)
{
  std::vector<int> levels{ 0, 1, 2, 3 };
  std::vector<std::string> solvers = SymmetricSolverNames();
  std::vector<std::string> bigSolvers{ "ldlt" };
  if (HaveCholmod())
  {
    bigSolvers.push_back("cholmod");
  }
  int threads = 2;
  bool trace = false;
  bool reuse = true;
  // Flags without a value first (removed from argv), then the option pairs.
  for (int i = 1; i < argc;)
  {
    const std::string a = argv[i];
    if (a == "--trace" || a == "--no-reuse")
    {
      (a == "--trace" ? trace : reuse) = (a == "--trace");
      for (int j = i; j + 1 < argc; ++j)
      {
        argv[j] = argv[j + 1];
      }
      --argc;
    }
    else
    {
      ++i;
    }
  }
  for (int i = 1; i + 1 < argc; i += 2)
  {
    const std::string a = argv[i];
    if (a == "--levels")
    {
      levels.clear();
      for (const std::string& l : Split(argv[i + 1]))
      {
        levels.push_back(std::atoi(l.c_str()));
      }
    }
    else if (a == "--solvers")
    {
      solvers = Split(argv[i + 1]);
    }
    else if (a == "--big-solvers")
    {
      bigSolvers = Split(argv[i + 1]);
    }
    else if (a == "--threads")
    {
      threads = std::atoi(argv[i + 1]);
    }
    else
    {
      std::fprintf(stderr, "unknown argument %s\n", argv[i]);
      return 2;
    }
  }
  const double spacing[4] = { 3.2, 1.6, 0.8, 0.43 };
  const int ringVertices[4] = { 28, 56, 112, 224 };

  const ColonPhantom phantom;
  for (int level : levels)
  {
    if (level < 0 || level > 3)
    {
      std::fprintf(stderr, "level %d is not in 0..3\n", level);
      return 2;
    }
    double t0 = Now();
    const TriMesh closed = phantom.SurfaceWithAttributes(spacing[level], ringVertices[level]).Mesh;
    const double surfaceSeconds = Now() - t0;
    t0 = Now();
    const SlicedSurface sliced = SliceSurface(closed, phantom.Centerline());
    const double sliceSeconds = Now() - t0;
    const std::vector<Index> corners(sliced.Corners.begin(), sliced.Corners.end());
    const double baseMiB = ResidentMiB();
    std::printf("== level %d: ring spacing %.2f mm x %d, closed %zu faces, disk %zu vertices "
                "%zu faces (surface %.2f s, slice %.2f s, resident %.0f MiB)\n",
      level, spacing[level], ringVertices[level], closed.Triangles.size(),
      sliced.Mesh.Points.size(), sliced.Mesh.Triangles.size(), surfaceSeconds, sliceSeconds,
      baseMiB);
    std::fflush(stdout);

    double minModulus = HUGE_VAL, maxModulus = -HUGE_VAL;
    for (const std::string& name : (level == 3 ? bigSolvers : solvers))
    {
      int fd[2];
      if (pipe(fd) != 0)
      {
        std::perror("pipe");
        return 1;
      }
      const pid_t pid = fork();
      if (pid == 0)
      {
        close(fd[0]);
        Record r;
        try
        {
          RicciFlowOptions options;
          options.Solver = SymmetricSolverFactory(name);
          options.Threads = threads;
          options.ReuseFactorization = reuse;
          const RicciFlowResult f =
            RicciFlowToRectangle(sliced.Mesh, sliced.BoundaryLoop, corners, options);
          r.Ok = 1;
          r.Modulus = f.Modulus;
          r.Seconds = f.Seconds;
          r.FactorizeSeconds = f.FactorizeSeconds;
          r.AnalyzeSeconds = f.AnalyzeSeconds;
          r.FlipSeconds = f.FlipSeconds;
          r.LineSearchSeconds = f.LineSearchSeconds;
          r.LayoutSeconds = f.LayoutSeconds;
          r.Residual = f.CurvatureResidual;
          r.Factorizations = f.Factorizations;
          r.Analyses = f.PatternAnalyses;
          r.Flips = f.IntrinsicFlips;
          r.Folds = f.FoldedTriangles;
          r.Iterations = f.Iterations;
          r.StaleSeconds = f.StaleFactorSeconds;
          r.StaleSolves = f.StaleFactorSolves;
          r.CG = f.CGIterations;
          if (trace)
          {
            for (std::size_t k = 0; k < f.Trace.size(); ++k)
            {
              const RicciFlowResult::Iteration& t = f.Trace[k];
              std::fprintf(stderr,
                "  %s it %2zu: residual %.3e flips %6lld splits %4lld factorizations %d cg %2d step %.3g "
                "damping %.2g degenerate %lld  %.3f s\n",
                name.c_str(), k, t.Residual, static_cast<long long>(t.Flips),
                static_cast<long long>(t.Splits), t.Factorizations, t.CGIterations, t.Step, t.Damping,
                static_cast<long long>(t.Degenerate), t.Seconds);
            }
          }
        }
        catch (const std::exception& e)
        {
          std::snprintf(r.Error, sizeof(r.Error), "%s", e.what());
        }
        const ssize_t written = write(fd[1], &r, sizeof(r));
        _exit(written == static_cast<ssize_t>(sizeof(r)) ? 0 : 1);
      }
      close(fd[1]);
      Record r;
      const double w0 = Now();
      const ssize_t got = read(fd[0], &r, sizeof(r));
      close(fd[0]);
      int status = 0;
      rusage usage{};
      wait4(pid, &status, 0, &usage);
      const double wall = Now() - w0;
      const double peakMiB = static_cast<double>(usage.ru_maxrss) / 1024.0;
      // CPU seconds of the child (user + system): on a shared machine a steadier figure than
      // the wall time.
      const double cpuSeconds = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
        1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
      if (got != static_cast<ssize_t>(sizeof(r)))
      {
        std::snprintf(r.Error, sizeof(r.Error), "child died (status %d)", status);
      }
      if (r.Ok)
      {
        minModulus = std::min(minModulus, r.Modulus);
        maxModulus = std::max(maxModulus, r.Modulus);
      }
      std::printf("{\"level\":%d,\"ring_spacing_mm\":%.2f,\"ring_vertices\":%d,\"faces\":%zu,"
                  "\"solver\":\"%s\",\"ok\":%s,\"error\":\"%s\",\"modulus\":%.15g,"
                  "\"residual\":%.3g,\"iterations\":%d,\"flow_s\":%.3f,\"factorize_s\":%.3f,"
                  "\"factorizations\":%lld,\"analyze_s\":%.3f,\"analyses\":%lld,\"flip_s\":%.3f,"
                  "\"line_search_s\":%.3f,\"layout_s\":%.3f,\"flips\":%lld,\"folds\":%lld,"
                  "\"child_wall_s\":%.3f,\"child_cpu_s\":%.3f,\"peak_rss_mib\":%.1f,\"rss_at_fork_mib\":%.1f,"
                  "\"threads\":%d,\"reuse_factorization\":%s,\"stale_factor_solves\":%lld,"
                  "\"cg_iterations\":%lld,\"stale_factor_s\":%.3f}\n",
        level, spacing[level], ringVertices[level], sliced.Mesh.Triangles.size(), name.c_str(),
        r.Ok ? "true" : "false", r.Error, r.Modulus, r.Residual, r.Iterations, r.Seconds,
        r.FactorizeSeconds, r.Factorizations, r.AnalyzeSeconds, r.Analyses, r.FlipSeconds,
        r.LineSearchSeconds, r.LayoutSeconds, r.Flips, r.Folds, wall, cpuSeconds, peakMiB, baseMiB, threads,
        reuse ? "true" : "false", r.StaleSolves, r.CG, r.StaleSeconds);
      std::fflush(stdout);
    }
    if (maxModulus >= minModulus)
    {
      std::printf("{\"level\":%d,\"summary\":true,\"modulus_max_relative_difference\":%.3g}\n",
        level, (maxModulus - minModulus) / maxModulus);
      std::fflush(stdout);
    }
  }
  return 0;
}
