#!/usr/bin/env python3
"""Cohort throughput of `tubemap batch` (issue 19): studies per hour on this machine, without MPI
(`tubemap batch`, one study at a time) and under `mpiexec -n 1` and `mpiexec -n 2`.

The cohort: --studies phantoms (not timed) of alternating sizes, `--rings 4 --ring-vertices 32`
(about 25k faces) and `--rings 2 --ring-vertices 48` (about 63k), seeds 1, 2, ..., the positions
HFS, HFP, FFS, FFP in turn, each with its CT (1.5 mm) and a --resolution 512 render through it:
the mix of study sizes of a real cohort. Each run writes into a fresh folder; the figure is
studies / wall seconds * 3600. For the -n K runs with K > 1 the record also has what a static
assignment (study i on rank i mod K) would have taken with the same per-study seconds (the
busiest rank's sum), against the dynamic hand-out that tubemap batch does: with sizes that
alternate, i mod 2 puts every large study on one rank.
Prints a table on stderr and ONE JSON record on stdout (--json FILE writes it there too).

Measured 2026-12-25 02:16 UTC with the build of f54e21b (tubemap batch's first version), the
shared 2-core machine under a 1-minute load average of 10-11 (three other builds running), 8
studies, sum of the per-study seconds 28-32 s alone:
  no MPI (one at a time)   28.8 s   999 studies/h
  mpiexec -n 1             33.1 s   870 studies/h
  mpiexec -n 2             30.8 s   935 studies/h   (each study's seconds about doubled: 54.1 s
                                                     summed; static i mod 2: 29.8 s)
Again at 0f303f9, 02:33 UTC, load 8.5-9.2: no MPI 38.2 s (753/h), -n 1 44.1 s (653/h), -n 2
37.5 s (767/h; static i mod 2: 35.2 s). The spread between the two runs (20-25 %) is the
machine's other load, larger than any difference between the modes.
On a saturated 2-core machine a second rank cannot add throughput: both ranks' studies share
the same two busy cores (the children get --threads 1 each instead of 2). mpiexec's own start
and MPI_Init cost about 1-2 s per batch. On idle machines -n K scales with the cores and
machines given, as each study is an independent process.

Usage (after `. build/tubemap-env.sh`, or with --tubemap):
  /usr/bin/python3 Testing/Benchmarks/benchmark_batch.py [--studies 8] [--ranks 1,2]
      [--resolution 512] [--keep DIR] [--tubemap PATH] [--json FILE]
"""
import argparse
import csv
import json
import os
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchmark_end_to_end import find_tool, scratch_folder  # noqa: E402  (one copy of each)

SIZES = [("25k", ["--rings", "4", "--ring-vertices", "32"]),
         ("63k", ["--rings", "2", "--ring-vertices", "48"])]
POSITIONS = ["HFS", "HFP", "FFS", "FFP"]


def load():
    with open("/proc/loadavg") as f:
        return [float(x) for x in f.read().split()[:3]]


def make_cohort(tool, tmp, n, resolution):
    rows = []
    for i in range(n):
        size, opts = SIZES[i % len(SIZES)]
        sid = "study%02d-%s" % (i + 1, size)
        ph = os.path.join(tmp, sid)
        subprocess.run([tool, "phantom", "--out", ph, "--seed", str(i + 1), "--position",
                        POSITIONS[i % len(POSITIONS)], "--spacing", "1.5", "--polyps", "6", "--quiet"]
                       + opts, check=True)
        rows.append({"id": sid, "mesh": sid + "/surface.vtp", "centerline": sid + "/centerline.vtp",
                     "dicom": sid + "/dicom", "resolution": resolution})
    manifest = os.path.join(tmp, "manifest.csv")
    with open(manifest, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    return manifest, [r["id"] for r in rows]


def run_batch(tool, manifest, out, ranks):
    """ranks 0: plain `tubemap batch`; K: under mpiexec -n K. Returns (exit code, wall s)."""
    cmd = [tool, "batch", manifest, "--out", out, "--quiet"]
    env = dict(os.environ)
    if ranks:
        mpiexec = os.environ.get("TUBEMAP_MPIEXEC") or shutil.which("mpiexec")
        if not mpiexec:
            sys.exit("benchmark: mpiexec not found (mpi-default-dev)")
        cmd = [mpiexec, "--allow-run-as-root", "--oversubscribe", "-n", str(ranks)] + cmd
        env["OMPI_MCA_mpi_yield_when_idle"] = "1"
    t0 = time.time()
    res = subprocess.run(cmd, env=env, capture_output=True, text=True)
    return res.returncode, time.time() - t0, res.stderr


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--studies", type=int, default=8)
    ap.add_argument("--ranks", default="1,2")
    ap.add_argument("--resolution", default="512")
    ap.add_argument("--keep")
    ap.add_argument("--tubemap")
    ap.add_argument("--json")
    a = ap.parse_args()
    tool = find_tool(a.tubemap)
    with scratch_folder(a.keep, "tubemap-batch-bench-") as tmp:
        manifest, ids = make_cohort(tool, tmp, a.studies, a.resolution)
        record = {"benchmark": "batch", "studies": a.studies, "resolution": int(a.resolution),
                  "cores": os.cpu_count(), "runs": []}
        for ranks in [0] + [int(k) for k in a.ranks.split(",")]:
            out = os.path.join(tmp, "out-n%d" % ranks)
            shutil.rmtree(out, ignore_errors=True)
            before = load()
            code, wall, err = run_batch(tool, manifest, out, ranks)
            if code != 0:
                sys.exit("benchmark: the batch failed (exit %d): %s" % (code, err.strip()[-2000:]))
            with open(os.path.join(out, "summary.json")) as f:
                results = json.load(f)["results"]
            seconds = [r["seconds"] for r in results]
            run = {"mode": "mpiexec -n %d" % ranks if ranks else "no MPI",
                   "ranks": ranks or 1, "wall_s": round(wall, 2),
                   "studies_per_hour": round(a.studies / wall * 3600.0, 1),
                   "study_seconds": seconds, "study_seconds_sum": round(sum(seconds), 2),
                   "ranks_used": sorted({r["rank"] for r in results}),
                   "load_before": before, "load_after": load()}
            if ranks > 1:
                run["static_mod_k_makespan_s"] = round(
                    max(sum(seconds[i] for i in range(r, len(seconds), ranks)) for r in range(ranks)), 2)
            record["runs"].append(run)
            print("%-14s %7.1f s  %7.1f studies/h  (sum of study seconds %.1f%s; load %.1f)"
                  % (run["mode"], wall, run["studies_per_hour"], run["study_seconds_sum"],
                     "; static i mod K would be %.1f s" % run["static_mod_k_makespan_s"]
                     if "static_mod_k_makespan_s" in run else "", before[0]), file=sys.stderr)
        text = json.dumps(record)
        print(text)
        if a.json:
            with open(a.json, "w") as f:
                f.write(text + "\n")


if __name__ == "__main__":
    main()
