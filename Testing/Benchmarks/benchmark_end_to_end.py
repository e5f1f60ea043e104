#!/usr/bin/env python3
"""End-to-end benchmark of `tubemap map` (issue 8): prints ONE JSON record with, for each case,
the wall time, the peak resident memory of the tubemap process (os.wait4's ru_maxrss of that
child alone), the per-stage seconds from its report.json, the quality figures and the target.

Cases:
  colon    the real colon, ../shared/data/gca-colon/large_intestine_100k.vtk (97,154 faces,
           genus 1, repaired) with its midline JSON, map and a 2048-pixel render (mesh shading:
           there is no CT). Target <= 5 s on 2 cores.
  phantom  the default phantom (`tubemap phantom`, 0.8 mm CT) from its DICOM series alone:
           segmentation, surface (75k faces), centerline, map and a 2048-pixel render through
           the CT. Target <= 30 s. The phantom's generation is not timed.

Usage (after `. build-<part>/tubemap-env.sh`, or with --tubemap):
  /usr/bin/python3 Testing/Benchmarks/benchmark_end_to_end.py [--cases colon,phantom]
      [--threads N] [--resolution 2048] [--faces N] [--spacing MM] [--phantom-seed N]
      [--keep DIR] [--tubemap PATH]
"""
import argparse
import contextlib
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time


def run(argv, env):
    """Runs argv; returns (exit code, wall seconds, peak RSS in MiB of that process, stderr)."""
    t0 = time.monotonic()
    proc = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=env)
    # Read stderr before waiting so a chatty child cannot block on a full pipe.
    err = proc.stderr.read().decode(errors="replace")
    _, status, usage = os.wait4(proc.pid, 0)
    proc.returncode = os.waitstatus_to_exitcode(status)
    wall = time.monotonic() - t0
    return proc.returncode, wall, usage.ru_maxrss / 1024.0, err


def progress_times(stderr):
    """Elapsed seconds at the last progress line of each stage ("stage: 100% (12.3 s)"), which
    tubemap prints when stderr is not a terminal; kept for runs that fail before report.json."""
    out = {}
    for line in stderr.splitlines():
        m = re.match(r"^(.+): (\d+)% \(([0-9.]+) s\)$", line.strip())
        if m:
            out[m.group(1)] = float(m.group(3))
    return out


def find_tool(explicit):
    if explicit:
        return explicit
    for d in (os.environ.get("TUBEMAP_BIN", ""),) + tuple(os.environ.get("PATH", "").split(os.pathsep)):
        p = os.path.join(d, "tubemap")
        if d and os.access(p, os.X_OK):
            return p
    sys.exit("benchmark: tubemap not found (source build-<part>/tubemap-env.sh or pass --tubemap)")


def data_dir():
    here = os.path.dirname(os.path.abspath(__file__))
    return os.environ.get("TUBEMAP_DATA_DIR") or os.path.normpath(os.path.join(here, "..", "..", "..", "shared", "data"))


def figures(report):
    keys = ("skeleton_length_3d", "skeleton_length_2d", "skeleton_intersections",
            "boundary_self_intersections", "flipped_triangles", "conformal_distortion_mean",
            "conformal_distortion_max", "modulus_surface", "modulus_target", "map_aspect",
            "straight_aspect")
    return {k: report.get(k) for k in keys}


def case_record(name, argv, out, env, target, extra=None):
    code, wall, rss, err = run(argv, env)
    rec = {"case": name, "command": " ".join(argv), "exit": code, "wall_s": round(wall, 3),
           "peak_rss_mib": round(rss, 1), "target_s": target, "meets_target": code == 0 and wall <= target}
    if extra:
        rec.update(extra)
    report_path = os.path.join(out, "report.json")
    if code == 0 and os.path.exists(report_path):
        report = json.load(open(report_path))
        rec["stages_s"] = report.get("stages", {})
        # tubemap map resets the kernel's peak-RSS mark per stage (per-stage memory), so wait4's
        # ru_maxrss is only the peak since the last reset; report.json has the process's peak.
        if isinstance(report.get("peak_rss_mib"), (int, float)) and report["peak_rss_mib"] > rss:
            rec["peak_rss_mib"] = round(report["peak_rss_mib"], 1)
        rec["stage_peak_mib"] = report.get("stage_peak_mib", {})
        rec["input"] = report.get("input", {})
        rec["figures"] = figures(report)
        for block in ("segmentation", "surface", "centerline", "repair"):
            if block in report:
                rec[block] = report[block]
    else:
        lines = [l for l in err.splitlines() if l.startswith("tubemap: error")]
        rec["error"] = lines[-1] if lines else (err.strip().splitlines()[-1] if err.strip() else "no report.json")
        rec["elapsed_at_stage_end_s"] = progress_times(err)
    return rec


@contextlib.contextmanager
def scratch_folder(keep, prefix):
    """A benchmark's work folder: `keep` when given (made if missing, left in place), else a new
    temporary folder, removed when the block ends however it ends."""
    work = keep or tempfile.mkdtemp(prefix=prefix)
    os.makedirs(work, exist_ok=True)
    try:
        yield work
    finally:
        if not keep:
            shutil.rmtree(work, ignore_errors=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cases", default="colon,phantom")
    ap.add_argument("--threads", type=int, default=0, help="worker threads (default: tubemap's default)")
    ap.add_argument("--resolution", type=int, default=2048)
    ap.add_argument("--faces", type=int, default=75000, help="phantom surface faces (default 75000)")
    ap.add_argument("--spacing", type=float, default=0.8, help="phantom CT voxel size, mm (default 0.8)")
    ap.add_argument("--phantom-seed", type=int, default=1, help="phantom random seed (default 1)")
    ap.add_argument("--keep", help="keep the outputs in this folder")
    ap.add_argument("--tubemap", help="path of the tubemap executable")
    args = ap.parse_args()
    tool = find_tool(args.tubemap)
    env = dict(os.environ)
    # Not --quiet: the progress lines give the stage times of a run that fails.
    common = ["--resolution", str(args.resolution)]
    if args.threads > 0:
        common += ["--threads", str(args.threads)]
    record = {"benchmark": "end_to_end", "tool": tool, "cpus": os.cpu_count(),
              "load_average_1min": round(os.getloadavg()[0], 2),
              "threads": args.threads or None, "cases": []}
    with scratch_folder(args.keep, "tubemap-bench-") as work:
        for case in args.cases.split(","):
            if case == "colon":
                colon = os.path.join(data_dir(), "gca-colon")
                mesh = os.path.join(colon, "large_intestine_100k.vtk")
                midline = os.path.join(colon, "large_intestine_path.json")
                if not (os.path.exists(mesh) and os.path.exists(midline)):
                    record["cases"].append({"case": "colon", "skipped": "no data at %s" % colon})
                    continue
                out = os.path.join(work, "colon")
                argv = [tool, "map", "--mesh", mesh, "--centerline", midline, "--out", out] + common
                record["cases"].append(case_record("colon_100k", argv, out, env, 5.0))
            elif case == "phantom":
                ph = os.path.join(work, "phantom")
                code, wall, rss, err = run([tool, "phantom", "--out", ph, "--spacing", str(args.spacing),
                                            "--seed", str(args.phantom_seed), "--quiet"], env)
                if code != 0:
                    record["cases"].append({"case": "phantom_from_dicom", "exit": code,
                                            "error": "phantom: " + err.strip()[-300:]})
                    continue
                out = os.path.join(work, "phantom_map")
                argv = [tool, "map", "--dicom", os.path.join(ph, "dicom"), "--out", out,
                        "--faces", str(args.faces)] + common
                record["cases"].append(case_record("phantom_from_dicom", argv, out, env, 30.0,
                                                   {"phantom_seed": args.phantom_seed,
                                                    "phantom_spacing_mm": args.spacing,
                                                    "phantom_generation_s": round(wall, 3),
                                                    "dicom_slices": len(os.listdir(os.path.join(ph, "dicom")))}))
            else:
                sys.exit("benchmark: unknown case '%s' (colon, phantom)" % case)
    print(json.dumps(record, indent=1))
    return 0 if all(c.get("exit", 0) == 0 for c in record["cases"]) else 1


if __name__ == "__main__":
    sys.exit(main())
