"""Supine-prone sweep (issue 22): for each seed, `tubemap phantom --prone-pair --no-dicom` and
`tubemap register` on the pair, and the same registration against the next seed's prone scan
(two different colons, which must be flagged low confidence). One JSON line per seed; a
summary line at the end (polyp error median / p95 over all polyps, dense error, costs, timing).

  /usr/bin/python3 Testing/Sweeps/sweep_supine_prone.py --bin build/bin --seeds 1-20 \
      --out Testing/Sweeps/supine-prone-2026-12-25.jsonl [--rings 2] [--work DIR]

--ct SPACING: the walls extracted from the CT instead (issue 22, the realistic case): the pair is
written with its DICOM series at SPACING mm, and `tubemap register` gets folders holding only
dicom/ (a link) and polyps.csv, so it extracts each surface and centerline in-process as
`tubemap map` does (the seconds per pair include both extractions). The dense error: every 37th
vertex of the phantom's supine surface passed with --points, its prediction against the
surface's ProneCorrespondence (the extracted wall lies within about a voxel of the phantom's).

  nice /usr/bin/python3 Testing/Sweeps/sweep_supine_prone.py --bin build/bin --seeds 1-20 \
      --ct 1.2 --out Testing/Sweeps/supine-prone-ct-2026-12-25.jsonl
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


def ct_folder(work, pair, role):
    """A folder with only the CT (dicom/, a link) and polyps.csv of pair/role."""
    src = os.path.join(work, pair, role)
    d = os.path.join(work, "ct_" + pair, role)
    if not os.path.isdir(d):
        os.makedirs(d)
        os.symlink(os.path.join(src, "dicom"), os.path.join(d, "dicom"))
        shutil.copy(os.path.join(src, "polyps.csv"), d)
    return d


def dense_points(supine):
    """Every 37th vertex of the phantom's supine surface and its true prone position."""
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(os.path.join(supine, "surface.vtp"))
    r.Update()
    pd = r.GetOutput()
    ids = np.arange(0, pd.GetNumberOfPoints(), 37)
    pts = vtk_to_numpy(pd.GetPoints().GetData())[ids]
    truth = vtk_to_numpy(pd.GetPointData().GetArray("ProneCorrespondence"))[ids]
    path = os.path.join(supine, "dense_points.csv")
    with open(path, "w") as f:
        f.write("id,x,y,z\n")
        for i, p in zip(ids, pts):
            f.write("%d,%.6f,%.6f,%.6f\n" % (i, p[0], p[1], p[2]))
    return path, dict(zip(ids.tolist(), truth.astype(float)))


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
    ap.add_argument("--ct", type=float, help="CT spacing (mm): register walls extracted from the CT")
    args = ap.parse_args()
    tool = os.path.join(args.bin, "tubemap")
    work = args.work or tempfile.mkdtemp(prefix="tubemap-sweep-prone-")
    seeds = seeds_of(args.seeds)
    for s in seeds + [seeds[-1] + 1]:
        d = os.path.join(work, "pair%d" % s)
        if not os.path.isdir(d):
            ct = ["--spacing", str(args.ct)] if args.ct else ["--no-dicom"]
            run([tool, "phantom", "--out", d, "--seed", str(s), "--prone-pair", "--rings", args.rings,
                 "--quiet"] + ct)
    errors, dense, same_cost, diff_cost, secs, flagged_same, missed_diff = [], [], [], [], [], 0, 0
    confident_wrong = 0  # pairs of one colon not flagged whose worst polyp is > 15 mm off
    with open(args.out, "w") as out:
        for s in seeds:
            sup = os.path.join(work, "pair%d" % s, "supine")
            row = {"seed": s, "rings_mm": float(args.rings)}
            pairs = (("same", os.path.join(work, "pair%d" % s, "prone")),
                     ("different", os.path.join(work, "pair%d" % (s + 1), "prone")))
            extra, truth = [], None
            if args.ct:
                row["ct_spacing_mm"] = args.ct
                points, truth = dense_points(sup)
                extra = ["--points", points]
                pairs = tuple((n, ct_folder(work, os.path.basename(os.path.dirname(p)), "prone"))
                              for n, p in pairs)
                sup = ct_folder(work, "pair%d" % s, "supine")
            for name, prone in pairs:
                reg = os.path.join(work, "reg_%s_%d" % (name, s))
                shutil.rmtree(reg, ignore_errors=True)
                wall = run([tool, "register", "--supine", sup, "--prone", prone, "--out", reg, "--quiet"]
                           + (extra if name == "same" else []))
                doc = json.load(open(os.path.join(reg, "registration.json")))
                r = doc["residuals"]
                t = r["warping_cost_terms"]
                cost = t["fold"] + t["radius"]
                entry = {"low_confidence": doc["confidence"]["low"], "fold_radius_cost": cost,
                         "angular_correlation": r["angular_correlation"],
                         "fold_correlation": r["fold_profile_correlation"],
                         "register_s": doc["timing"]["register_s"], "total_s": doc["timing"]["total_s"],
                         "process_s": wall, "supine_wall_points": doc["supine"]["wall_points"]}
                if name == "same" and truth is not None:
                    e = [float(np.linalg.norm(np.array(p["prone_predicted_lps"]) - truth[p["id"]]))
                         for p in doc["points"]]
                    r["dense_error_mean_mm"] = float(np.mean(e))
                    r["dense_error_p95_mm"] = float(np.percentile(e, 95))
                if name == "same":
                    entry["polyp_errors_mm"] = [p["error_mm"] for p in doc["polyps"]]
                    entry["dense_error_mean_mm"] = r["dense_error_mean_mm"]
                    entry["dense_error_p95_mm"] = r["dense_error_p95_mm"]
                    errors += entry["polyp_errors_mm"]
                    dense.append(r["dense_error_mean_mm"])
                    same_cost.append(cost)
                    secs.append(doc["timing"]["total_s"])
                    flagged_same += int(entry["low_confidence"])
                    confident_wrong += int(not entry["low_confidence"] and
                                           max(entry["polyp_errors_mm"]) > 15.0)
                else:
                    diff_cost.append(cost)
                    missed_diff += int(not entry["low_confidence"])
                row[name] = entry
            out.write(json.dumps(row) + "\n")
            print("seed %d: polyp errors %s mm, dense %.2f mm, cost %.3f, %s (different colon %.3f, %s), %.2f s"
                  % (s, " ".join("%.2f" % e for e in row["same"]["polyp_errors_mm"]),
                     row["same"]["dense_error_mean_mm"], row["same"]["fold_radius_cost"],
                     "low" if row["same"]["low_confidence"] else "confident",
                     row["different"]["fold_radius_cost"],
                     "flagged" if row["different"]["low_confidence"] else "NOT FLAGGED",
                     row["same"]["total_s"]))
            sys.stdout.flush()
        summary = {"summary": True, "seeds": args.seeds, "ct_spacing_mm": args.ct, "polyps": len(errors),
                   "polyp_error_median_mm": float(np.median(errors)),
                   "polyp_error_p95_mm": float(np.percentile(errors, 95)),
                   "polyp_error_max_mm": float(np.max(errors)),
                   "dense_error_mean_mm": float(np.mean(dense)),
                   "same_cost_max": float(np.max(same_cost)), "different_cost_min": float(np.min(diff_cost)),
                   "same_flagged": flagged_same, "different_not_flagged": missed_diff,
                   "confident_over_15mm": confident_wrong,
                   "seconds_per_pair_max": float(np.max(secs)), "seconds_per_pair_median": float(np.median(secs)),
                   "load": os.getloadavg()[0]}
        out.write(json.dumps(summary) + "\n")
    print(json.dumps(summary))
    if not args.work:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
