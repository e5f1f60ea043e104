"""Supine-prone sweep (issue 22): for each seed, `tubemap phantom --prone-pair --no-dicom` and
`tubemap register` on the pair, and the same registration against the next seed's prone scan
(two different colons, which must be flagged low confidence). One JSON line per seed; a
summary line at the end (polyp error median / p95 over all polyps, dense error, costs, timing).

  /usr/bin/python3 Testing/Sweeps/sweep_supine_prone.py --bin build/bin --seeds 1-20 \
      --out Testing/Sweeps/supine-prone-2026-12-25.jsonl [--rings 2] [--work DIR]
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np


def run(cmd):
    t0 = time.time()
    res = subprocess.run(cmd, capture_output=True, text=True)
    if res.returncode != 0:
        raise RuntimeError("%s: exit %d: %s" % (" ".join(cmd[:2]), res.returncode, res.stderr.strip()))
    return time.time() - t0


def seeds_of(text):
    lo, _, hi = text.partition("-")
    return list(range(int(lo), int(hi or lo) + 1))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", required=True)
    ap.add_argument("--seeds", default="1-20")
    ap.add_argument("--rings", default="2", help="tubemap phantom --rings (1.5 gives ~100k faces)")
    ap.add_argument("--out", required=True)
    ap.add_argument("--work")
    args = ap.parse_args()
    tool = os.path.join(args.bin, "tubemap")
    work = args.work or tempfile.mkdtemp(prefix="tubemap-sweep-prone-")
    seeds = seeds_of(args.seeds)
    for s in seeds + [seeds[-1] + 1]:
        d = os.path.join(work, "pair%d" % s)
        if not os.path.isdir(d):
            run([tool, "phantom", "--out", d, "--seed", str(s), "--prone-pair", "--no-dicom",
                 "--rings", args.rings, "--quiet"])
    errors, dense, same_cost, diff_cost, secs, flagged_same, missed_diff = [], [], [], [], [], 0, 0
    with open(args.out, "w") as out:
        for s in seeds:
            sup = os.path.join(work, "pair%d" % s, "supine")
            row = {"seed": s, "rings_mm": float(args.rings)}
            for name, prone in (("same", os.path.join(work, "pair%d" % s, "prone")),
                                ("different", os.path.join(work, "pair%d" % (s + 1), "prone"))):
                reg = os.path.join(work, "reg_%s_%d" % (name, s))
                shutil.rmtree(reg, ignore_errors=True)
                wall = run([tool, "register", "--supine", sup, "--prone", prone, "--out", reg, "--quiet"])
                doc = json.load(open(os.path.join(reg, "registration.json")))
                r = doc["residuals"]
                t = r["warping_cost_terms"]
                cost = t["fold"] + t["radius"]
                entry = {"low_confidence": doc["confidence"]["low"], "fold_radius_cost": cost,
                         "angular_correlation": r["angular_correlation"],
                         "fold_correlation": r["fold_profile_correlation"],
                         "register_s": doc["timing"]["register_s"], "total_s": doc["timing"]["total_s"],
                         "process_s": wall, "supine_wall_points": doc["supine"]["wall_points"]}
                if name == "same":
                    entry["polyp_errors_mm"] = [p["error_mm"] for p in doc["polyps"]]
                    entry["dense_error_mean_mm"] = r["dense_error_mean_mm"]
                    entry["dense_error_p95_mm"] = r["dense_error_p95_mm"]
                    errors += entry["polyp_errors_mm"]
                    dense.append(r["dense_error_mean_mm"])
                    same_cost.append(cost)
                    secs.append(doc["timing"]["total_s"])
                    flagged_same += int(entry["low_confidence"])
                else:
                    diff_cost.append(cost)
                    missed_diff += int(not entry["low_confidence"])
                row[name] = entry
            out.write(json.dumps(row) + "\n")
            print("seed %d: polyp errors %s mm, dense %.2f mm, cost %.3f (different colon %.3f, %s), %.2f s"
                  % (s, " ".join("%.2f" % e for e in row["same"]["polyp_errors_mm"]),
                     row["same"]["dense_error_mean_mm"], row["same"]["fold_radius_cost"],
                     row["different"]["fold_radius_cost"],
                     "flagged" if row["different"]["low_confidence"] else "NOT FLAGGED",
                     row["same"]["total_s"]))
            sys.stdout.flush()
        summary = {"summary": True, "seeds": args.seeds, "polyps": len(errors),
                   "polyp_error_median_mm": float(np.median(errors)),
                   "polyp_error_p95_mm": float(np.percentile(errors, 95)),
                   "polyp_error_max_mm": float(np.max(errors)),
                   "dense_error_mean_mm": float(np.mean(dense)),
                   "same_cost_max": float(np.max(same_cost)), "different_cost_min": float(np.min(diff_cost)),
                   "same_flagged": flagged_same, "different_not_flagged": missed_diff,
                   "seconds_per_pair_max": float(np.max(secs)), "seconds_per_pair_median": float(np.median(secs)),
                   "load": os.getloadavg()[0]}
        out.write(json.dumps(summary) + "\n")
    print(json.dumps(summary))
    if not args.work:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
