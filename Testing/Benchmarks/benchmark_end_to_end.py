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

With --baseline OTHER_TUBEMAP (issue 21.3: the colon to map and render in <= 1.0 s on 2 cores),
the colon case instead runs the baseline and this tubemap alternately --repeat times (default 5)
and records, for each, the median wall and CPU (user + sys) seconds, the load average, the ratio
to the baseline and whether the outputs are the same: map.vtp's points, cells and every point
and cell array bit for bit, and the PNGs pixel for pixel (needs VTK's Python module, e.g.
/usr/bin/python3 on Debian; otherwise "outputs_identical": null). On a loaded machine only the
ratios mean much.

Usage (after `. build-<part>/tubemap-env.sh`, or with --tubemap):
  /usr/bin/python3 Testing/Benchmarks/benchmark_end_to_end.py [--cases colon,phantom]
      [--threads N] [--resolution 2048] [--faces N] [--spacing MM] [--phantom-seed N]
      [--keep DIR] [--tubemap PATH] [--baseline PATH [--repeat N]]
"""
import argparse
import contextlib
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time


def run(argv, env, cpu=None):
    """Runs argv; returns (exit code, wall seconds, peak RSS in MiB of that process, stderr).
    `cpu`, a list, gets the process's user + sys seconds appended."""
    t0 = time.monotonic()
    proc = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=env)
    # Read stderr before waiting so a chatty child cannot block on a full pipe.
    err = proc.stderr.read().decode(errors="replace")
    _, status, usage = os.wait4(proc.pid, 0)
    proc.returncode = os.waitstatus_to_exitcode(status)
    wall = time.monotonic() - t0
    if cpu is not None:
        cpu.append(usage.ru_utime + usage.ru_stime)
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


def same_outputs(a, b):
    """None when VTK's Python module is missing; else the list of what differs between the map
    folders a and b (empty: map.vtp's points, cells and point/cell arrays bit-identical, the
    PNGs pixel-identical). Field data is not compared: it holds the stage seconds."""
    try:
        import numpy as np
        import vtk
        from vtk.util.numpy_support import vtk_to_numpy
    except ImportError:
        return None
    def read(path, reader):
        r = reader()
        r.SetFileName(path)
        r.Update()
        return r.GetOutput()
    def arr(x):
        return None if x is None else vtk_to_numpy(x)
    def equal(x, y):
        return x is not None and y is not None and x.dtype == y.dtype and np.array_equal(x, y, equal_nan=x.dtype.kind == "f")
    diff = []
    ma, mb = (read(os.path.join(d, "map.vtp"), vtk.vtkXMLPolyDataReader) for d in (a, b))
    if not equal(arr(ma.GetPoints().GetData()), arr(mb.GetPoints().GetData())):
        diff.append("points")
    for cells in ("GetPolys", "GetLines", "GetVerts", "GetStrips"):
        ca, cb = getattr(ma, cells)(), getattr(mb, cells)()
        if not (equal(arr(ca.GetConnectivityArray()), arr(cb.GetConnectivityArray())) and
                equal(arr(ca.GetOffsetsArray()), arr(cb.GetOffsetsArray()))):
            diff.append(cells[3:].lower())
    for part in ("GetPointData", "GetCellData"):
        da, db = getattr(ma, part)(), getattr(mb, part)()
        names = lambda d: sorted(d.GetAbstractArray(i).GetName() for i in range(d.GetNumberOfArrays()))
        if names(da) != names(db):
            diff.append(part[3:] + " array names")
        for name in names(da):
            if not equal(arr(da.GetArray(name)), arr(db.GetArray(name))):
                diff.append(part[3:] + " " + name)
    for png in ("map.png", "skeleton.png", "straight.png"):
        ia, ib = (read(os.path.join(d, png), vtk.vtkPNGReader) for d in (a, b))
        if ia.GetDimensions() != ib.GetDimensions() or not equal(
                arr(ia.GetPointData().GetScalars()), arr(ib.GetPointData().GetScalars())):
            diff.append(png)
    return diff


def alternate(tools, make_argv, work, env, repeat):
    """Runs each tool's argv (make_argv(tool, out)) in turn, `repeat` rounds; returns per tool the
    walls, CPU seconds, exit codes and its last output folder."""
    res = {label: {"wall_s": [], "cpu_s": [], "exit": [], "out": os.path.join(work, label)}
           for label, _ in tools}
    for _ in range(repeat):
        for label, tool in tools:
            out = res[label]["out"]
            shutil.rmtree(out, ignore_errors=True)
            code, wall, _, err = run(make_argv(tool, out), env, res[label]["cpu_s"])
            res[label]["wall_s"].append(round(wall, 3))
            res[label]["exit"].append(code)
            if code != 0:
                res[label]["error"] = (err.strip().splitlines() or ["exit %d" % code])[-1]
    return res


def colon_against_baseline(tool, baseline, mesh, midline, common, work, env, repeat):
    """The colon case, baseline and tool alternately (issue 21.3's target: <= 1.0 s)."""
    load_before = os.getloadavg()[0]
    argv = lambda t, out: [t, "map", "--mesh", mesh, "--centerline", midline, "--out", out,
                           "--quiet"] + common
    res = alternate([("baseline", baseline), ("tubemap", tool)], argv, work, env, repeat)
    rec = {"case": "colon_100k_vs_baseline", "baseline": baseline, "repeat": repeat,
           "load_average_1min_before": round(load_before, 2),
           "load_average_1min_after": round(os.getloadavg()[0], 2), "target_s": 1.0}
    for label, r in res.items():
        rec[label] = {"wall_s": r["wall_s"], "cpu_s": [round(c, 3) for c in r["cpu_s"]],
                      "exit": r["exit"], "error": r.get("error"),
                      "median_wall_s": round(statistics.median(r["wall_s"]), 3),
                      "median_cpu_s": round(statistics.median(r["cpu_s"]), 3)}
        report = os.path.join(r["out"], "report.json")
        if os.path.exists(report):
            rec[label]["stages_s"] = json.load(open(report)).get("stages", {})
    b, t = rec["baseline"], rec["tubemap"]
    rec["wall_ratio"] = round(t["median_wall_s"] / b["median_wall_s"], 3)
    rec["cpu_ratio"] = round(t["median_cpu_s"] / b["median_cpu_s"], 3)
    rec["exit"] = max(max(b["exit"]), max(t["exit"]))
    rec["meets_target"] = rec["exit"] == 0 and t["median_wall_s"] <= 1.0
    diff = same_outputs(res["baseline"]["out"], res["tubemap"]["out"]) if rec["exit"] == 0 else ["a run failed"]
    rec["outputs_identical"] = None if diff is None else not diff
    if diff:
        rec["outputs_differ"] = diff
    print("colon 100k, %d alternate runs, load %.2f -> %.2f: baseline %.3f s wall %.3f s CPU, "
          "tubemap %.3f s wall %.3f s CPU (ratio %.3f wall, %.3f CPU); outputs identical: %s"
          % (repeat, load_before, os.getloadavg()[0], b["median_wall_s"], b["median_cpu_s"],
             t["median_wall_s"], t["median_cpu_s"], rec["wall_ratio"], rec["cpu_ratio"],
             rec["outputs_identical"]), file=sys.stderr)
    return rec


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
    ap.add_argument("--baseline", help="colon case: another tubemap to compare with, run alternately")
    ap.add_argument("--repeat", type=int, default=5, help="alternate runs of each with --baseline")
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
                if args.baseline:
                    record["cases"].append(colon_against_baseline(
                        tool, args.baseline, mesh, midline, common, work, env, args.repeat))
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
