#!/usr/bin/env python3
"""Scaling benchmark of `tubemap map` on the colon phantom (issue #9).

For each level, `tubemap phantom --no-dicom --rings R --ring-vertices N` writes the surface and
centerline (not timed), then `tubemap map --mesh --centerline --no-render` maps it. Per level the
record has the faces, the wall and CPU time and the peak resident memory of the map process
alone, and report.json's per-stage seconds and resident memory (stage_start_mib: at the stage
start; stage_peak_mib: the highest during the stage, from the kernel's VmHWM reset at the stage
start, Filters/Core/Common/tubemapStageMemory.h; process-wide, so the thread pool counts). The
resets lower what os.wait4's ru_maxrss reports (kept as map_ru_maxrss_mib), so the process peak
is report.json's peak_rss_mib (the mark carried across the resets). Then, per stage, the log-log
slope of seconds against faces (least squares over the levels where the stage took at least
0.05 s: below that the timer's noise dominates; 1 = linear), of its peak and of its growth (peak -
start, over the levels where it grew at least 1 MiB), and the same for wall time and process
memory. Growth counts only pages newly made resident: a stage that reuses heap an earlier stage
freed but glibc kept grows 0 although it allocates. Prints a per-stage memory table on stderr,
ONE JSON record on stdout, and draws log-log plots of seconds, peak and growth per stage
(--plot, default docs/images/scaling.png).

Levels (ring spacing mm x vertices per ring; close to square triangles, 4 times the faces each):
  25k  3.2 x 28      100k  1.6 x 56      400k  0.8 x 112      1.5M  0.43 x 224
(measured: 27,244 / 108,948 / 435,820 / 1,619,996 faces of the closed surface).
Measured at 975eac5 (the final code of issue 9's session 4), 2026-12-15 04:14 UTC, 2 threads, the
2-core machine idle (load average 1.1-1.3), CHOLMOD + OpenBLAS, stale-factor Newton:
  level   faces       wall     CPU      process peak   flipped triangles
  25k     27,244      0.65 s   0.78 s   115 MiB        0
  100k    108,948     2.05 s   2.23 s   180 MiB        0
  400k    435,820     9.56 s   10.19 s  503 MiB        0
  1.5M    1,619,996   41.67 s  43.86 s  1722 MiB       0
1.62M stages: ricci_surface 30.0 s, harmonic_composition 3.6 s, ricci_target 2.7 s, boundary 1.0 s,
validation 0.7 s, triangulation 0.3 s, repair 0.2 s, skeleton 0.2 s, metrics 0.2 s.
Slopes of seconds: wall 1.03, CPU 1.00, ricci_surface 1.26, ricci_target 1.19,
harmonic_composition 1.43, triangulation 1.26, repair 1.11, validation 1.10, boundary 1.02,
skeleton 0.02 (it depends on the centerline only).
Peak resident MiB per stage (growth peak - start in brackets), and the slopes of both:
  stage                   27k         109k         436k         1.62M        slope peak / growth
  validation              84 (4)      101 (15)     171 (59)     423 (219)    0.39 / 0.99
  repair                  84 (2)      103 (9)      179 (37)     455 (182)    0.41 / 1.10
  skeleton                84 (1)       99 (0)      161 (0)      400 (0)      0.38 / -
  boundary                90 (6)      125 (26)     264 (103)    766 (366)    0.52 / 1.00
  ricci_surface          104 (15)     180 (63)     503 (269)   1722 (1234)   0.69 / 1.07
  triangulation          100 (0)      180 (0)      309 (0)      800 (0)      0.50 / -
  ricci_target           100 (0)      180 (0)      309 (0)      800 (0)      0.50 / -
  harmonic_composition   100 (0)      180 (0)      325 (16)     934 (134)    0.53 / 1.61 (2 levels)
  metrics                100 (0)      180 (0)      309 (0)      800 (0)      0.50 / -
  process                115          180          503         1722          0.67
ricci_surface sets the process peak at every level but the smallest (there the writing of the
outputs after the map does): it grows 1234 MiB at 1.62M, about 800 bytes per face, linearly. The
peaks' slopes (0.4-0.7) are below 1 because each includes the 75-80 MiB resident before the map
(libraries, the input) and the data the stage inherits; the growths are linear (1.0-1.1) where
measurable. triangulation, ricci_target and metrics grow 0: they fit in what was already resident
(heap ricci_surface freed and glibc kept). wait4's ru_maxrss said 914 MiB at 1.62M: lowered by the
--stage-memory resets, which is why the process peak is report.json's peak_rss_mib.
docs/images/scaling.png was this run (seconds, peak and growth per stage) until 2026-12-25.
Re-measured 2026-12-25 05:53 UTC at 5a42bae (issue 21, pipeperf branch: input consumed and
intermediate meshes freed before the flows, sorted-key long-edge pass; Ricci flow unchanged),
the 2-core machine loaded by other builds (1-minute load 6.8-7.5: wall times 2-4 times the
idle ones): 1.62M faces 111.8 s wall / 51.1 s CPU, process peak 1563 MiB (1736 MiB with main's
build at 6796eb9 in the same hour, the same phantom); repair peak 661 -> 389 MiB, boundary 772 -> 659
MiB; 0 flipped triangles at every level. docs/images/scaling.png is now that run (the load is in
its title); Testing/Benchmarks/results-2026-12-25-pipeperf.json has the record.
Re-measured 2026-12-25 08:10 UTC at 0709d35 (after issue 21's Ricci flow change: 5 Newton steps,
1 factorization, CHOLMOD simplicial below 100k rows), load 3.7-6.1 from helpers' builds:
  level   faces       wall     CPU      process peak   flipped triangles
  25k     27,244      2.12 s   0.92 s   122 MiB        0
  100k    108,948     4.97 s   2.32 s   167 MiB        0
  400k    435,820     17.15 s  10.28 s  415 MiB        0
  1.5M    1,619,996   79.06 s  36.70 s  1365 MiB       0
(an idle-er run of the 1.5M level alone at load 3.2: 66.98 s wall, 39.68 s CPU, 1365 MiB).
docs/images/scaling.png is this run; Testing/Benchmarks/results-2026-12-25-scaling.json the record.
History at 1.62M faces: 160.8 s wall, 1811 MiB (2026-12-14, Eigen LDLT refactored every Newton
step, zlib output); 47.0 s (CHOLMOD, stale factor, LZ4); 40.9 s at 308b270 but with 6 flipped
triangles after the spacing change c6cd088, which the correspondence smoothing (c105e47) removed.

Issue 9's target: 1.5M faces end to end <= 60 s on 2 cores and <= 6 GB peak (target_1_5M).
Issue 21's: <= 10 s and <= 1 GB (target_issue21, judged on wall and on CPU time): not met.

Usage (after `. build-<part>/tubemap-env.sh`, or with --tubemap):
  /usr/bin/python3 Testing/Benchmarks/benchmark_scaling.py [--levels 25k,100k,400k,1.5M]
      [--threads 2] [--plot PNG | --no-plot] [--keep DIR] [--tubemap PATH] [--json FILE]
      [--from-json FILE]   (re-plot and re-fit an earlier record without running anything)
The 1.5M level needs about 4-6 GB; the script refuses to run it when /proc/meminfo's
MemAvailable is below 8 GB.
"""
import argparse
import json
import math
import os
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchmark_end_to_end import find_tool, scratch_folder  # noqa: E402  (one copy of each)

LEVELS = {
    "25k": (3.2, 28),
    "100k": (1.6, 56),
    "400k": (0.8, 112),
    "1.5M": (0.43, 224),
}
TARGET_FACES = 1.5e6
TARGET_SECONDS = 60.0          # issue 9
TARGET_MIB = 6 * 1024.0
ISSUE21_SECONDS = 10.0         # issue 21, item 2: 1.62M faces end to end on 2 cores
ISSUE21_MIB = 1024.0
MIN_STAGE_SECONDS = 0.05  # stages shorter than this are left out of the slope fit
MIN_STAGE_GROWTH_MIB = 1.0  # stage memory growths below this are left out of the slope fit


LAST_CPU_S = [0.0]  # CPU seconds (user + system) of the last run() child


def run(argv):
    """Runs argv; returns (exit code, wall seconds, peak RSS MiB of that process, stderr).
    LAST_CPU_S[0] gets its CPU seconds: on a shared machine the steadier figure."""
    t0 = time.monotonic()
    proc = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    err = proc.stderr.read().decode(errors="replace")  # before waiting: no full-pipe block
    _, status, usage = os.wait4(proc.pid, 0)
    code = os.waitstatus_to_exitcode(status)
    LAST_CPU_S[0] = usage.ru_utime + usage.ru_stime
    return code, time.monotonic() - t0, usage.ru_maxrss / 1024.0, err


def mem_available_mib():
    try:
        with open("/proc/meminfo") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) / 1024.0
    except OSError:
        pass
    return float("nan")


def count_faces(report, vtp):
    """Faces of the input mesh: report.json's input block when it has them, else the VTP header."""
    inp = report.get("input", {}) if isinstance(report, dict) else {}
    for key in ("faces", "triangles", "mesh_faces", "polys"):
        if isinstance(inp.get(key), (int, float)):
            return int(inp[key])
    with open(vtp, "rb") as f:
        head = f.read(4096).decode(errors="replace")
    import re
    m = re.search(r'NumberOfPolys="(\d+)"', head)
    return int(m.group(1)) if m else None


def slope(xs, ys):
    """Least-squares slope of log y against log x; None with fewer than 2 points."""
    pts = [(math.log(x), math.log(y)) for x, y in zip(xs, ys) if x and y and x > 0 and y > 0]
    if len(pts) < 2:
        return None
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    if sxx == 0:
        return None
    return sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx


def fit(cases):
    ok = [c for c in cases if c.get("exit_code") == 0 and c.get("faces")]
    out = {"wall_s": slope([c["faces"] for c in ok], [c["map_wall_s"] for c in ok]),
           "cpu_s": slope([c["faces"] for c in ok], [c.get("map_cpu_s") for c in ok]),
           "peak_rss_mib": slope([c["faces"] for c in ok], [c["map_peak_rss_mib"] for c in ok]),
           "stages": {}}
    stages = sorted({s for c in ok for s in c.get("stages", {})})
    for s in stages:
        pts = [(c["faces"], c["stages"][s]) for c in ok
               if isinstance(c.get("stages", {}).get(s), (int, float)) and c["stages"][s] >= MIN_STAGE_SECONDS]
        out["stages"][s] = slope([p[0] for p in pts], [p[1] for p in pts])
    # Per-stage resident memory: the peak (includes the libraries and the data the stage
    # inherits, so its slope is below the stage's own), and the growth peak - start (the
    # stage's own allocations; left out below MIN_STAGE_GROWTH_MIB, where page rounding
    # dominates).
    out["stage_peak_mib"], out["stage_growth_mib"] = {}, {}
    for s in sorted({s for c in ok for s in c.get("stage_peak_mib", {})}):
        peak = [(c["faces"], c["stage_peak_mib"][s]) for c in ok if known(c, s)]
        out["stage_peak_mib"][s] = slope([p[0] for p in peak], [p[1] for p in peak])
        grow = [(f, g) for f, g in ((c["faces"], growth(c, s)) for c in ok if known(c, s))
                if g >= MIN_STAGE_GROWTH_MIB]
        out["stage_growth_mib"][s] = slope([p[0] for p in grow], [p[1] for p in grow])
    return out


def known(case, stage):
    """Whether the case has the stage's peak and start memory (-1 or absent: unknown)."""
    peak = case.get("stage_peak_mib", {}).get(stage)
    start = case.get("stage_start_mib", {}).get(stage)
    return isinstance(peak, (int, float)) and isinstance(start, (int, float)) and peak >= 0 and start >= 0


def growth(case, stage):
    return case["stage_peak_mib"][stage] - case["stage_start_mib"][stage]


def memory_table(record):
    """Per-stage peak resident MiB (growth above the stage's start in brackets) per level, and
    the slopes, as text lines."""
    ok = [c for c in record["cases"] if c.get("exit_code") == 0 and c.get("faces")]
    stages = [s for s in ok[0].get("stage_peak_mib", {})] if ok else []
    if not stages:
        return ["(no per-stage memory in this record)"]
    head = f"{'stage':22s}" + "".join(f"{c['level'] + ' peak (growth)':>22s}" for c in ok) + "  slope peak / growth"
    lines = [head]
    for s in stages:
        row = f"{s:22s}"
        for c in ok:
            row += f"{c['stage_peak_mib'][s]:>12.0f} ({growth(c, s):>6.0f}) " if known(c, s) else f"{'unknown':>22s}"
        kp = record["slopes"]["stage_peak_mib"].get(s)
        kg = record["slopes"]["stage_growth_mib"].get(s)
        row += "  " + (f"{kp:.2f}" if kp is not None else "-") + " / " + (f"{kg:.2f}" if kg is not None else "-")
        lines.append(row)
    k = record["slopes"]["peak_rss_mib"]
    lines.append(f"{'process':22s}" + "".join(f"{c['map_peak_rss_mib']:>12.0f}{'':10s}" for c in ok)
                 + "  " + (f"{k:.2f}" if k is not None else "-"))
    return lines


def plot(record, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    ok = [c for c in record["cases"] if c.get("exit_code") == 0 and c.get("faces")]
    if not ok:
        return
    fig, (ax, am, ag) = plt.subplots(1, 3, figsize=(19, 5.5))
    faces = [c["faces"] for c in ok]
    stages = sorted({s for c in ok for s in c.get("stages", {}) if not s.endswith("_total")})
    colour = {s: f"C{i % 10}" for i, s in enumerate(stages)}  # one colour per stage, all panels
    for s in stages:
        xs = [c["faces"] for c in ok if c["stages"].get(s, 0) >= MIN_STAGE_SECONDS]
        ys = [c["stages"][s] for c in ok if c["stages"].get(s, 0) >= MIN_STAGE_SECONDS]
        if xs:
            k = record["slopes"]["stages"].get(s)
            ax.plot(xs, ys, "o-", color=colour[s], label=f"{s} (slope {k:.2f})" if k is not None else s)
    k = record["slopes"]["wall_s"]
    ax.plot(faces, [c["map_wall_s"] for c in ok], "k^-", lw=2,
            label=f"tubemap map wall (slope {k:.2f})" if k is not None else "tubemap map wall")
    if all("map_cpu_s" in c for c in ok):
        k = record["slopes"].get("cpu_s")
        ax.plot(faces, [c["map_cpu_s"] for c in ok], "kv--", lw=1.5,
                label=f"tubemap map CPU (slope {k:.2f})" if k is not None else "tubemap map CPU")
    ax.axhline(TARGET_SECONDS, color="r", ls="--", lw=1)
    ax.axvline(TARGET_FACES, color="r", ls=":", lw=1)
    ax.text(TARGET_FACES, TARGET_SECONDS, " target 60 s at 1.5M", color="r", va="bottom", ha="right")
    ax.axhline(ISSUE21_SECONDS, color="m", ls="--", lw=1)
    ax.text(TARGET_FACES, ISSUE21_SECONDS, " issue 21: 10 s", color="m", va="bottom", ha="right")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("faces of the closed phantom surface")
    ax.set_ylabel("seconds")
    # The machine's load belongs with every figure: timings on the shared 2-core machine vary
    # several-fold with it.
    loads = [c["load_average_1min_after"] for c in ok if "load_average_1min_after" in c]
    load = f", load {min(loads):.1f}-{max(loads):.1f}" if loads else ""
    ax.set_title(f"tubemap map --no-render, per stage ({record['threads']} threads{load})")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, loc="upper left")
    # Memory per stage (tubemapStageMemory.h): the peak resident during the stage, and its
    # growth above the resident size at the stage start. The process first, dashed, so that the
    # stage that sets its peak stays visible on top of it.
    k = record["slopes"]["peak_rss_mib"]
    am.plot(faces, [c["map_peak_rss_mib"] for c in ok], "ks--", lw=2, mfc="none", ms=9,
            label=f"whole process (slope {k:.2f})" if k is not None else "whole process")
    am.axhline(TARGET_MIB, color="r", ls="--", lw=1)
    am.text(faces[-1], TARGET_MIB, "target 6 GB ", color="r", va="bottom", ha="right")
    am.axhline(ISSUE21_MIB, color="m", ls="--", lw=1)
    am.text(faces[-1], ISSUE21_MIB, "issue 21: 1 GB ", color="m", va="bottom", ha="right")
    for s in stages:
        pts = [(c["faces"], c["stage_peak_mib"][s]) for c in ok if known(c, s)]
        if pts:
            k = record["slopes"].get("stage_peak_mib", {}).get(s)
            am.plot([p[0] for p in pts], [p[1] for p in pts], "o-", color=colour[s],
                    label=f"{s} (slope {k:.2f})" if k is not None else s)
        pts = [(c["faces"], growth(c, s)) for c in ok if known(c, s) and growth(c, s) >= MIN_STAGE_GROWTH_MIB]
        if pts:
            k = record["slopes"].get("stage_growth_mib", {}).get(s)
            ag.plot([p[0] for p in pts], [p[1] for p in pts], "o-", color=colour[s],
                    label=f"{s} (slope {k:.2f})" if k is not None else s)
    for a, title, ylabel in ((am, "peak resident memory, per stage", "MiB"),
                             (ag, "growth of resident memory in the stage (peak - start)", "MiB")):
        a.set_xscale("log")
        a.set_yscale("log")
        a.set_xlabel("faces of the closed phantom surface")
        a.set_ylabel(ylabel)
        a.set_title(title)
        a.grid(True, which="both", alpha=0.3)
        a.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--levels", default="25k,100k,400k,1.5M")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--plot", default=os.path.join(here, "..", "..", "docs", "images", "scaling.png"))
    ap.add_argument("--no-plot", action="store_true")
    ap.add_argument("--keep", help="keep the phantoms and maps under this folder")
    ap.add_argument("--tubemap")
    ap.add_argument("--json", help="also write the record to this file")
    ap.add_argument("--from-json", help="re-fit and re-plot this earlier record; runs nothing")
    args = ap.parse_args()

    if args.from_json:
        with open(args.from_json) as f:
            record = json.load(f)
        record["slopes"] = fit(record["cases"])
    else:
        tool = find_tool(args.tubemap)
        levels = [l for l in args.levels.split(",") if l]
        for l in levels:
            if l not in LEVELS:
                sys.exit(f"benchmark_scaling: unknown level {l!r}; use {','.join(LEVELS)}")
        cases = []
        with scratch_folder(args.keep, "tubemap-scaling-") as work:
            for l in levels:
                rings, nv = LEVELS[l]
                case = {"level": l, "rings_mm": rings, "ring_vertices": nv}
                avail = mem_available_mib()
                case["mem_available_mib_before"] = round(avail)
                if l == "1.5M" and avail < 8192:
                    case["skipped"] = f"MemAvailable {avail:.0f} MiB < 8192 MiB"
                    cases.append(case)
                    print(f"[{l}] skipped: {case['skipped']}", file=sys.stderr)
                    continue
                pdir = os.path.join(work, f"phantom-{l}")
                mdir = os.path.join(work, f"map-{l}")
                shutil.rmtree(mdir, ignore_errors=True)
                code, wall, rss, err = run([tool, "phantom", "--out", pdir, "--no-dicom", "--quiet",
                                            "--rings", str(rings), "--ring-vertices", str(nv),
                                            "--threads", str(args.threads)])
                case["phantom_wall_s"] = round(wall, 3)
                if code != 0:
                    case["exit_code"] = code
                    case["error"] = err.strip().splitlines()[-1:] if err.strip() else []
                    cases.append(case)
                    continue
                code, wall, rss, err = run([tool, "map", "--mesh", os.path.join(pdir, "surface.vtp"),
                                            "--centerline", os.path.join(pdir, "centerline.vtp"),
                                            "--out", mdir, "--no-render", "--stage-memory",
                                            "--threads", str(args.threads)])
                case.update({"exit_code": code, "map_wall_s": round(wall, 3), "map_cpu_s": round(LAST_CPU_S[0], 3),
                             "map_peak_rss_mib": round(rss, 1), "load_average_1min_after": round(os.getloadavg()[0], 2)})
                report = {}
                rp = os.path.join(mdir, "report.json")
                if os.path.exists(rp):
                    with open(rp) as f:
                        report = json.load(f)
                case["faces"] = count_faces(report, os.path.join(pdir, "surface.vtp"))
                case["stages"] = report.get("stages", {})
                # The map resets the kernel's peak-RSS mark per stage, which lowers wait4's
                # ru_maxrss to the peak since the last reset; report.json's peak_rss_mib is the
                # process's peak across the resets.
                for key in ("stage_start_mib", "stage_peak_mib"):
                    case[key] = report.get(key, {})
                case["map_ru_maxrss_mib"] = round(rss, 1)  # wait4's, for comparison
                if isinstance(report.get("peak_rss_mib"), (int, float)) and report["peak_rss_mib"] > rss:
                    case["map_peak_rss_mib"] = round(report["peak_rss_mib"], 1)
                for key in ("flipped_triangles", "modulus_surface", "conformal_distortion_mean"):
                    if key in report:
                        case[key] = report[key]
                if code != 0:
                    case["error"] = err.strip().splitlines()[-3:]
                print(f"[{l}] faces {case['faces']} exit {code} wall {wall:.2f} s cpu {LAST_CPU_S[0]:.2f} s "
                      f"peak {case['map_peak_rss_mib']:.0f} MiB load {os.getloadavg()[0]:.1f}",
                      file=sys.stderr)
                cases.append(case)
        record = {"benchmark": "scaling", "tool": tool, "threads": args.threads,
                  "cpus": os.cpu_count(), "cases": cases}
        record["slopes"] = fit(cases)
    big = [c for c in record["cases"] if c.get("level") == "1.5M" and c.get("exit_code") == 0]
    if big:
        c = big[0]
        record["target_1_5M"] = {"wall_s": c["map_wall_s"], "cpu_s": c.get("map_cpu_s"),
                                 "peak_rss_mib": c["map_peak_rss_mib"],
                                 "seconds_ok": c["map_wall_s"] <= TARGET_SECONDS,
                                 "memory_ok": c["map_peak_rss_mib"] <= TARGET_MIB}
        # Wall time on a shared machine is load-bound; CPU time is the steadier figure.
        record["target_issue21"] = {"seconds": ISSUE21_SECONDS, "mib": ISSUE21_MIB,
                                    "wall_ok": c["map_wall_s"] <= ISSUE21_SECONDS,
                                    "cpu_ok": (c.get("map_cpu_s") or 1e9) <= ISSUE21_SECONDS,
                                    "memory_ok": c["map_peak_rss_mib"] <= ISSUE21_MIB}
    print("\n".join(memory_table(record)), file=sys.stderr)
    print(json.dumps(record))
    if args.json:
        with open(args.json, "w") as f:
            json.dump(record, f, indent=1)
    if not args.no_plot:
        plot(record, args.plot)


if __name__ == "__main__":
    main()
