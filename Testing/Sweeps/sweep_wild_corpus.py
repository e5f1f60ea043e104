#!/usr/bin/env python3
"""Wild-corpus sweep (issue 15 point 4): random phantom CTs through TubeMap's own segmentation,
surface and centerline (`tubemap map --dicom`) at random voxel size, noise and decimation level,
and the true centerline perturbed as in issue 15 point 2 (cusp, small loop, reversed, resampled at
0.2 and 10 mm, jittered +-2 mm, offset towards the wall, consecutive duplicates) with the phantom's
true surface or the CT-extracted one. Every map's defects are counted independently from map.vtp
(wild_case.count_map_defects) and compared with report.json. See wild_case.py for one case and
README.md for the bar.

  . build/tubemap-env.sh
  /usr/bin/python3 Testing/Sweeps/sweep_wild_corpus.py --count 200 --start 1 --jobs 2 --time-limit 3000

Options:
  --count N          cases (default 200), seeds START .. START+N-1
  --start SEED       first seed (default 1)
  --jobs J           cases at the same time (default 1); every map runs with --threads 1
  --case-timeout S   wall-clock limit of one case (default 240 s): a command still running
                     then is killed and the map counted as "timeout" (a hang, or a fine CT that
                     is merely slow: see README.md)
  --time-limit S     start no new case after S seconds; the summary says how many ran
  --tool PATH        the tubemap executable (default: $TUBEMAP_BIN/tubemap, else on PATH)
  --results FILE     one JSON line per case, appended as cases finish (default
                     wild_results.jsonl)
  --summarize FILE   print the worst cases and the summary of a results file (no cases run)
  --case SEED        run one case and print its JSON (--keep --workdir DIR keeps its files)
Exit 0 when every map was clean, 1 otherwise, 2 on a bad command line.
"""
import argparse
import collections
import json
import os
import shutil
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import sweep_runner  # noqa: E402


def launch(args, seed, root):
    cmd = [sys.executable, os.path.abspath(__file__), "--case", str(seed), "--tool", args.tool,
           "--workdir", root, "--case-timeout", str(args.case_timeout)]
    return sweep_runner.launch(cmd, seed, args.case_timeout + 120, lambda s: {
        "seed": s, "maps": {}, "broken": True, "seconds": {}, "failures": []})


def line(r):
    p = r.get("params", {})
    parts = []
    for name, m in sorted(r.get("maps", {}).items()):
        ind = m.get("independent", {})
        parts.append("%s: %s rc %s flips %s/%s zero %s/%s" % (
            name, m.get("outcome"), m.get("rc"), m.get("flipped_triangles", "-"), ind.get("flipped", "-"),
            next((d["count"] for d in m.get("defects", []) if d["kind"] == "zero_area_triangles"), 0)
            if "defects" in m else "-", ind.get("zero_area", "-")))
    return "seed %4d %-12s %-9s h %4s mm noise %4s faces %5s %5.1fs  %s" % (
        r["seed"], p.get("kind", "?"), p.get("surface", "?"), p.get("spacing"), p.get("noise"), p.get("faces"),
        r["seconds"].get("wall", r["seconds"].get("case", 0)), "; ".join(parts) or "; ".join(r["failures"]))


def summarize(results, planned, elapsed, jobs):
    maps = [(r, name, m) for r in results for name, m in r.get("maps", {}).items()]
    for _, _, m in maps:  # records written before the outcome was renamed
        if m.get("outcome") == "hang":
            m["outcome"] = "timeout"
    outcome = collections.Counter(m.get("outcome") for _, _, m in maps)
    by_kind = collections.defaultdict(collections.Counter)
    for r, name, m in maps:
        k = "ct (%s)" % r["params"]["kind"] if name == "ct" else "%s on the %s surface" % (
            r["params"]["kind"], r["params"]["surface"])
        by_kind["ct" if name == "ct" else k][m.get("outcome")] += 1

    def indep(m, key):
        return (m.get("independent") or {}).get(key) or 0

    print("\n=== worst cases ===")
    for title, key in (("most flipped triangles (independent)", lambda m: indep(m, "flipped")),
                       ("most zero-area triangles (independent)", lambda m: indep(m, "zero_area")),
                       ("largest conformal distortion max", lambda m: m.get("conformal_distortion_max") or 0),
                       ("largest conformal distortion mean", lambda m: m.get("conformal_distortion_mean") or 0),
                       ("slowest map (s)", lambda m: m.get("seconds") or 0)):
        print("%s:" % title)
        for r, name, m in sorted(maps, key=lambda x: key(x[2]), reverse=True)[:3]:
            print("  seed %d %s map (%s, %s surface, %s mm, noise %s, faces %s): %.4g  [%s]" % (
                r["seed"], name, r["params"]["kind"], r["params"]["surface"], r["params"]["spacing"],
                r["params"]["noise"], r["params"]["faces"], key(m), m.get("outcome")))
    bad = [r for r in results if r["failures"]]
    if bad:
        print("\n=== cases with a map that is not clean ===")
        for r in bad:
            print("seed %d (%s, %s surface): %s\n  reproduce: %s" % (
                r["seed"], r.get("params", {}).get("kind"), r.get("params", {}).get("surface"),
                "; ".join(r["failures"]), r.get("reproducer", "-")))
    done = set(r["seed"] for r in results)
    walls = [r["seconds"].get("case") for r in results if r["seconds"].get("case")]
    summary = {
        "cases_planned": len(planned), "cases_run": len(results),
        "seeds_not_run": len([s for s in planned if s not in done]),
        "cases_clean": sum(1 for r in results if not r["failures"]),
        "maps": len(maps), "map_outcomes": dict(outcome),
        "outcomes_by_kind": {k: dict(v) for k, v in sorted(by_kind.items())},
        "independent_flipped_max": max([indep(m, "flipped") for _, _, m in maps] or [0]),
        "independent_zero_area_max": max([indep(m, "zero_area") for _, _, m in maps] or [0]),
        "inconsistent_maps": outcome.get("inconsistent", 0),
        "crashes": outcome.get("crash", 0), "timeouts": outcome.get("timeout", 0),
        "broken_cases": sorted(r["seed"] for r in results if r.get("broken")),
        "jobs": jobs, "wall_s": round(elapsed, 1),
        "case_s_mean": round(sum(walls) / len(walls), 2) if walls else None,
        "case_s_max": max(walls) if walls else None,
    }
    print("\nSUMMARY " + json.dumps(summary))
    return 0 if not bad else 1


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sweep_runner.add_sweep_arguments(ap, 200, "wild_results.jsonl")
    ap.add_argument("--case-timeout", type=float, default=240.0)
    ap.add_argument("--case", type=int, default=None)
    ap.add_argument("--keep", action="store_true")
    args = ap.parse_args()
    if args.case is not None:
        sys.path.insert(0, HERE)
        import wild_case
        wd = args.workdir or tempfile.mkdtemp(prefix="tubemap-wild-")
        r = wild_case.run_case(args.tool, args.case, os.path.join(wd, "case_%d" % args.case),
                               timeout=args.case_timeout, keep=args.keep)
        print(json.dumps(r))
        return 0 if not r["failures"] else 1
    if args.summarize:
        results, seeds = sweep_runner.load_results(args.summarize)
        for r in results:
            print(line(r))
        return summarize(results, seeds, 0.0, None)
    planned, root, t0 = sweep_runner.start_sweep(ap, args, "wild sweep", "tubemap-wild-")
    results = sweep_runner.run_pool(planned, args.jobs, args.time_limit, args.results,
                                    lambda seed: launch(args, seed, root), lambda r: print(line(r)))
    if not args.workdir:
        shutil.rmtree(root, ignore_errors=True)
    if len(results) < len(planned):
        print("\nNOT ALL CASES RAN: %d of %d" % (len(results), len(planned)))
    return summarize(results, planned, time.time() - t0, args.jobs)


if __name__ == "__main__":
    sys.exit(main())
