#!/usr/bin/env python3
"""Random phantom sweep (issue #9): N random phantoms end to end through `tubemap phantom` and
`tubemap map --mesh --centerline --dicom`, each checked for zero failures, zero flipped
triangles, zero skeleton and boundary self-intersections, and every polyp visible at its
predicted place on the rendered map (see phantom_case.py for what one case does and checks).

  . build-XXX/tubemap-env.sh   # PYTHONPATH (vtk + tubemap), PATH (tubemap)
  /usr/bin/python3 Testing/Sweeps/sweep_random_phantoms.py --count 200 --jobs 2 --start 1

Options:
  --count N          cases (default 200); seeds START .. START+N-1
  --start SEED       first seed (default 1)
  --jobs J           cases run at the same time (default 1); each map runs with --threads 1
  --threads-every K  every K-th case also maps with --threads 2 and compares map.vtp points bit
                     for bit with the --threads 1 map, and runs the negative control (the polyp
                     rule against polyps moved +-3 mm must fail) (default 10; 0 = never)
  --time-limit S     start no new case after S seconds (default: none); the summary says how
                     many ran and prints the command for the rest
  --tool PATH        the tubemap executable (default: $TUBEMAP_BIN/tubemap, else `tubemap` on PATH)
  --results FILE     one JSON line per case, appended as cases finish (default:
                     sweep_results.jsonl in the current folder)
  --summarize FILE   print the worst cases and the summary of a results file (no cases run)
  --workdir DIR      scratch folder (default: a temporary folder; each case's files are removed
                     when it finishes)
Output: one line per case, then the worst cases (most flipped triangles, smallest boundary
shrink factor, largest conformal distortion, worst polyp offset, ...) and a JSON summary on the
last lines. Exit 0 when every case passed, 1 when any failed, 2 on a bad command line.
One case (for debugging): --case SEED prints that case's JSON (files kept with --keep).
"""
import argparse
import json
import os
import shutil
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import sweep_runner  # noqa: E402


def one_case(args):
    sys.path.insert(0, HERE)
    import phantom_case
    wd = args.workdir or tempfile.mkdtemp(prefix="tubemap-sweep-%d-" % args.case)
    res = phantom_case.run_case(args.tool, args.case, os.path.join(wd, "case_%d" % args.case),
                                threads_check=args.threads_check, keep=args.keep,
                                control=args.control)
    print(json.dumps(res))
    return 0 if not res["failures"] else 1


def launch(args, seed, workdir):
    cmd = [sys.executable, os.path.abspath(__file__), "--case", str(seed), "--tool", args.tool,
           "--workdir", workdir]
    if args.threads_every and (seed - args.start) % args.threads_every == 0:
        cmd += ["--threads-check", "2", "--control"]
    return sweep_runner.launch(cmd, seed, 1800, lambda s: {"seed": s, "failures": [], "seconds": {}})


def fmt(v, f="%.3g"):
    return "-" if v is None else (f % v if isinstance(v, float) else str(v))


def failure_kinds(bad):
    """Failures counted by kind (the message without its numbers)."""
    import re
    kinds = {}
    for r in bad:
        for f in r["failures"]:
            k = re.sub(r"[-+]?\d+(\.\d+)?", "#", f.split(" (")[0])
            kinds[k] = kinds.get(k, 0) + 1
    return kinds


def summarize(results, args, planned, elapsed):
    ok = [r for r in results if not r["failures"]]
    bad = [r for r in results if r["failures"]]
    have = [r for r in results if r.get("figures")]

    def worst(key, reverse=True, n=5):
        rs = [r for r in have if r["figures"].get(key) is not None]
        return sorted(rs, key=lambda r: r["figures"][key], reverse=reverse)[:n]

    print("\n=== worst cases ===")
    for title, key, rev in (("most flipped triangles", "flipped_triangles", True),
                            ("most skeleton intersections", "skeleton_intersections", True),
                            ("most boundary self-intersections", "boundary_self_intersections", True),
                            ("smallest boundary min shrink factor", "boundary_min_shrink_factor", False),
                            ("largest conformal distortion max", "conformal_distortion_max", True),
                            ("largest conformal distortion mean", "conformal_distortion_mean", True),
                            ("smallest target min angle (deg)", "target_min_angle_deg", False),
                            ("largest polyp centroid offset from its footprint's (mm)", "worst_centroid_offset_mm", True),
                            ("smallest polyp footprint coverage", "worst_coverage", False),
                            ("most views of one polyp on the map", "polyp_views_max", True),
                            ("largest stray difference / level", "stray_max_over_level", True)):
        print("%s:" % title)
        for r in worst(key, rev, 3):
            p = r.get("params", {})
            print("  seed %d (%s, oblique %s, spacing %s, polyps %s): %s" % (
                r["seed"], p.get("position"), p.get("oblique"), p.get("spacing"),
                p.get("polyps"), fmt(r["figures"][key], "%.4g")))
    if bad:
        print("\n=== failures ===")
        for r in bad:
            print("seed %d: %s\n  reproduce: %s" % (r["seed"], "; ".join(r["failures"]),
                                                    r.get("reproducer", "-")))

    def stat(key, fn):
        v = [r["figures"][key] for r in have if r["figures"].get(key) is not None]
        return fn(v) if v else None

    done = sorted(r["seed"] for r in results)
    missing = [s for s in planned if s not in set(done)]
    walls = [r["seconds"].get("case") for r in results if r["seconds"].get("case")]
    thr = [r for r in results if "threads_bitwise_identical" in r]
    summary = {
        "cases_planned": len(planned), "cases_run": len(results), "passed": len(ok), "failed": len(bad),
        "failed_seeds": sorted(r["seed"] for r in bad), "seeds_not_run": len(missing),
        "jobs": args.jobs, "wall_s": round(elapsed, 1),
        "case_s_mean": round(sum(walls) / len(walls), 2) if walls else None,
        "case_s_max": max(walls) if walls else None,
        "flipped_triangles_max": stat("flipped_triangles", max),
        "skeleton_intersections_max": stat("skeleton_intersections", max),
        "boundary_self_intersections_max": stat("boundary_self_intersections", max),
        "boundary_min_shrink_factor_min": stat("boundary_min_shrink_factor", min),
        "boundary_mean_shrink_factor_min": stat("boundary_mean_shrink_factor", min),
        "conformal_distortion_max_max": stat("conformal_distortion_max", max),
        "conformal_distortion_mean_max": stat("conformal_distortion_mean", max),
        "target_min_angle_deg_min": stat("target_min_angle_deg", min),
        "worst_centroid_offset_mm": stat("worst_centroid_offset_mm", max),
        "worst_coverage": stat("worst_coverage", min),
        "polyps_checked": sum(len(r.get("polyps", [])) for r in results),
        "stray_pixels_total": stat("stray_pixels", sum),
        "camera_jump_max_mm": stat("camera_jump_max_mm", max),
        "cases_with_a_polyp_seen_twice": sum(1 for r in have if (r["figures"].get("polyp_views_max") or 0) > 1),
        "controls_run": sum(1 for r in results if "control" in r),
        "controls_failing_as_they_must": sum(1 for r in results if "control" in r and all(
            c["polyp_failures"] or c["stray_pixels"] for c in r["control"].values()
            if c.get("applicable", True)) and any(c.get("applicable", True) for c in r["control"].values())),
        "control_shifts_not_applicable": sum(1 for r in results if "control" in r
                                             for c in r["control"].values() if not c.get("applicable", True)),
        "failure_kinds": failure_kinds(bad),
        "threads_1_vs_2_checked": len(thr),
        "threads_1_vs_2_bitwise_identical": sum(1 for r in thr if r["threads_bitwise_identical"]),
    }
    if missing:
        first = missing[0]
        summary["rest_command"] = ("/usr/bin/python3 Testing/Sweeps/sweep_random_phantoms.py --start %d "
                                   "--count %d --jobs %d" % (first, planned[-1] - first + 1, args.jobs))
        print("\nNOT ALL CASES RAN: %d of %d; the rest: %s" % (len(results), len(planned),
                                                             summary["rest_command"]))
    print("\nSUMMARY " + json.dumps(summary))
    return 0 if not bad else 1


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sweep_runner.add_sweep_arguments(ap, None, "sweep_results.jsonl")
    ap.add_argument("--threads-every", type=int, default=10)
    ap.add_argument("--case", type=int, default=None, help=argparse.SUPPRESS)
    ap.add_argument("--threads-check", type=int, default=None, help=argparse.SUPPRESS)
    ap.add_argument("--keep", action="store_true", help=argparse.SUPPRESS)
    ap.add_argument("--control", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.case is not None:
        return one_case(args)
    if args.summarize:
        results, seeds = sweep_runner.load_results(args.summarize)
        return summarize(results, args, seeds if args.count is None else
                         list(range(args.start, args.start + args.count)), 0.0)
    if args.count is None:
        args.count = 200
    planned, root, t0 = sweep_runner.start_sweep(ap, args, "sweep", "tubemap-sweep-")

    def report(r):
        fg = r.get("figures", {})
        print("seed %4d %-4s %4.1fs flips %s skel %s bnd %s shrink %s dist %s/%s centroid %s mm cover %s%s" % (
            r["seed"], r.get("params", {}).get("position", "?"), r["seconds"].get("wall", 0),
            fmt(fg.get("flipped_triangles")), fmt(fg.get("skeleton_intersections")),
            fmt(fg.get("boundary_self_intersections")),
            fmt(fg.get("boundary_min_shrink_factor")), fmt(fg.get("conformal_distortion_mean")),
            fmt(fg.get("conformal_distortion_max")), fmt(fg.get("worst_centroid_offset_mm")),
            fmt(fg.get("worst_coverage")),
            "  FAIL: " + "; ".join(r["failures"]) if r["failures"] else ""))

    results = sweep_runner.run_pool(planned, args.jobs, args.time_limit, args.results,
                                    lambda seed: launch(args, seed, root), report)
    if not args.workdir:
        shutil.rmtree(root, ignore_errors=True)
    return summarize(results, args, planned, time.time() - t0)


if __name__ == "__main__":
    sys.exit(main())
