#!/usr/bin/env python3
"""Benchmark of issue 21 item 3 against a baseline build in the same run: a CT of about
512 x 512 x 400 voxels to mesh and centerline (target <= 4 s), and the real 100k colon to map and
2048-pixel render (target <= 1.0 s), on 2 cores. Prints ONE JSON record.

ct     `tubemap phantom --spacing S` writes the phantom's DICOM series once (S chosen so that the
       voxel count is --voxels, default 512*512*400; 0.736 mm gives 474 x 342 x 632 = 102.5 M);
       then, for each build, `tubemap map --dicom DIR --no-render` and its report.json stages:
       read_total (the DICOM series), segmentation, surface, centerline and, where the build runs
       the last two at once, surface_and_centerline_total (their wall time). The figures:
         mesh_and_centerline_s       segmentation + surface and centerline (wall)
         with_read_s                 read + the above
       (the map after them is not part of the figure; the command's wall time is recorded too).
colon  `tubemap map --mesh large_intestine_100k.vtk --centerline large_intestine_path.json
       --resolution 2048`: map_total + render_total + render_straight_total from report.json and
       the command's wall time (which includes reading the mesh and writing the outputs).

The builds alternate round by round (baseline first), and every run records `uptime`'s load, so a
ratio branch / baseline is taken from runs a few seconds apart on the same machine. Wall times on a
shared 2-core machine follow the load of the others: read the load with each figure.

    /usr/bin/python3 Testing/Benchmarks/benchmark_ct.py --tubemap build/bin/tubemap \\
        --baseline /work/main/build/bin/tubemap [--rounds 2] [--cases ct,colon] [--keep DIR]
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchmark_end_to_end import scratch_folder  # noqa: E402  (one copy)

HERE = os.path.dirname(os.path.abspath(__file__))


def data_dir():
    return os.environ.get("TUBEMAP_DATA_DIR") or os.path.normpath(os.path.join(HERE, "..", "..", "..", "shared", "data"))


def load():
    return [round(x, 2) for x in os.getloadavg()]


def run(argv):
    """(exit code, wall seconds, peak RSS MiB of the child, stderr tail)."""
    t0 = time.monotonic()
    proc = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    err = proc.stderr.read().decode(errors="replace")
    _, status, usage = os.wait4(proc.pid, 0)
    return os.waitstatus_to_exitcode(status), time.monotonic() - t0, usage.ru_maxrss / 1024.0, err[-300:]


def ct_figures(stages):
    seg = stages.get("segmentation", 0.0)
    pair = stages.get("surface_and_centerline_total")
    concurrent = pair is not None
    if pair is None:
        pair = stages.get("surface", 0.0) + stages.get("centerline", 0.0)
    without = seg + pair
    return {"read_s": round(stages.get("read_total", 0.0), 3), "segmentation_s": round(seg, 3),
            "surface_s": round(stages.get("surface", 0.0), 3),
            "centerline_s": round(stages.get("centerline", 0.0), 3),
            "surface_and_centerline_s": round(pair, 3), "concurrent": concurrent,
            "mesh_and_centerline_s": round(without, 3),
            "with_read_s": round(without + stages.get("read_total", 0.0), 3)}


def colon_figures(stages):
    keys = ("map_total", "render_total", "render_straight_total")
    return {"map_s": round(stages.get("map_total", 0.0), 3), "render_s": round(stages.get("render_total", 0.0), 3),
            "render_straight_s": round(stages.get("render_straight_total", 0.0), 3),
            "map_and_render_s": round(sum(stages.get(k, 0.0) for k in keys), 3),
            "ricci_surface_s": round(stages.get("ricci_surface", 0.0), 3)}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--tubemap", required=True, help="the build to measure (its bin/tubemap)")
    ap.add_argument("--baseline", required=True, help="the baseline build's bin/tubemap (e.g. main's)")
    ap.add_argument("--cases", default="ct,colon")
    ap.add_argument("--rounds", type=int, default=2)
    ap.add_argument("--spacing", type=float, default=0.7362, help="phantom CT voxel size, mm (default 0.7362: "
                    "102.5 M voxels, the 512 x 512 x 400 class)")
    ap.add_argument("--dicom", help="use this DICOM folder instead of writing the phantom's")
    ap.add_argument("--keep", help="keep the outputs in this folder")
    args = ap.parse_args()
    builds = [("baseline", args.baseline), ("branch", args.tubemap)]
    record = {"benchmark": "ct", "cpus": os.cpu_count(), "builds": dict(builds), "runs": [], "summary": {}}
    with scratch_folder(args.keep, "tubemap-bench-ct-") as work:
        cases = args.cases.split(",")
        dicom = args.dicom
        if "ct" in cases and not dicom:
            ph = os.path.join(work, "phantom")
            code, wall, _, err = run([args.baseline, "phantom", "--out", ph, "--spacing", str(args.spacing),
                                      "--seed", "1", "--quiet"])
            if code != 0:
                sys.exit("benchmark: phantom failed: " + err)
            dicom = os.path.join(ph, "dicom")
            record["phantom"] = {"spacing_mm": args.spacing, "slices": len(os.listdir(dicom)),
                                 "generation_s": round(wall, 2)}
        colon = os.path.join(data_dir(), "gca-colon")
        for r in range(args.rounds):
            for case in cases:
                for name, tool in builds:
                    out = os.path.join(work, "%s-%s-%d" % (case, name, r))
                    shutil.rmtree(out, ignore_errors=True)
                    if case == "ct":
                        argv = [tool, "map", "--dicom", dicom, "--no-render", "--quiet", "--out", out]
                    elif case == "colon":
                        mesh = os.path.join(colon, "large_intestine_100k.vtk")
                        if not os.path.exists(mesh):
                            record["runs"].append({"case": case, "skipped": "no data at %s" % colon})
                            continue
                        argv = [tool, "map", "--mesh", mesh, "--centerline",
                                os.path.join(colon, "large_intestine_path.json"), "--resolution", "2048",
                                "--quiet", "--out", out]
                    else:
                        sys.exit("benchmark: unknown case '%s' (ct, colon)" % case)
                    before = load()
                    code, wall, rss, err = run(argv)
                    rec = {"case": case, "build": name, "round": r, "load_before": before, "load_after": load(),
                           "exit": code, "wall_s": round(wall, 3), "peak_rss_mib": round(rss, 1)}
                    rep_path = os.path.join(out, "report.json")
                    if code == 0 and os.path.exists(rep_path):
                        rep = json.load(open(rep_path))
                        stages = rep.get("stages", {})
                        rec["peak_rss_mib"] = round(max(rss, rep.get("peak_rss_mib") or 0), 1)
                        rec.update(ct_figures(stages) if case == "ct" else colon_figures(stages))
                        if case == "ct":
                            rec["dimensions"] = rep.get("input", {}).get("dimensions")
                            rec["surface_timing"] = rep.get("surface", {}).get("timing")
                            rec["centerline_timing"] = rep.get("centerline", {}).get("timing")
                        rec["flipped_triangles"] = rep.get("flipped_triangles")
                        rec["skeleton_intersections"] = rep.get("skeleton_intersections")
                        rec["boundary_self_intersections"] = rep.get("boundary_self_intersections")
                    else:
                        rec["error"] = err
                    record["runs"].append(rec)
                    print(json.dumps(rec), file=sys.stderr)
        # Ratios branch / baseline per round (the two runs of a round are adjacent).
        for case, keys in (("ct", ("mesh_and_centerline_s", "with_read_s", "read_s", "surface_and_centerline_s")),
                           ("colon", ("map_and_render_s", "wall_s"))):
            rows = [x for x in record["runs"] if x.get("case") == case and x.get("exit") == 0]
            if not rows:
                continue
            summary = {}
            for k in keys:
                pairs = []
                for r in range(args.rounds):
                    b = [x[k] for x in rows if x["round"] == r and x["build"] == "baseline"]
                    n = [x[k] for x in rows if x["round"] == r and x["build"] == "branch"]
                    if b and n and b[0] > 0:
                        pairs.append({"baseline": b[0], "branch": n[0], "ratio": round(n[0] / b[0], 3)})
                summary[k] = pairs
            summary["target_s"] = 4.0 if case == "ct" else 1.0
            best = min((x["mesh_and_centerline_s"] if case == "ct" else x["map_and_render_s"])
                       for x in rows if x["build"] == "branch") if any(x["build"] == "branch" for x in rows) else None
            summary["branch_best_s"] = best
            summary["meets_target"] = best is not None and best <= summary["target_s"]
            record["summary"][case] = summary
    print(json.dumps(record, indent=1))
    return 0 if all(x.get("exit", 0) == 0 for x in record["runs"]) else 1


if __name__ == "__main__":
    sys.exit(main())
