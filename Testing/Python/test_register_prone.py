"""Supine and prone (issue 22) through the CLI: `tubemap phantom --prone-pair` writes two valid
phantom folders of one colon with the true correspondence, and `tubemap register` predicts the
prone polyps within the issue's accuracy (median <= 5 mm, 95th percentile <= 15 mm), through
phantom-style folders and through map folders (with side_by_side.png), flags two different colons as low confidence
and refuses unusable input the catalogue's way (exit code, one stderr line with a phrase,
nothing in --out, time bound).

Rule of the flag (tubemapSupineProneRegistration.h): low when the centerline length ratio is
outside [0.8, 1.25], the mean fold + radius warping cost exceeds 0.2, the fold correlation is
below 0.5 or the angular correlation below 0.5 after the match, or the angle offset travels more
than 200 degrees along the path. On CT folders (walls extracted in-process): a confident pair
has every polyp within 15 mm, and two patients' CTs (seeds 1 and 5, 2.5 mm) are flagged. A
colon against another organ (a smooth fold-free tube of 450 or 1400 mm) is refused with a clear
error (lengths too different) or flagged, in either order.
"""
import json
import os
import shutil
import sys
import tempfile

import numpy as np
from vtk.util.numpy_support import vtk_to_numpy

from tubemap_testing import CaseFailure, read_polydata, run_case, run_timed

TOOL = os.path.join(os.environ["TUBEMAP_BIN"], "tubemap")
TIMEOUT = 120
SEEDS = (1, 2, 3)


def require(cond, message):
    if not cond:
        raise CaseFailure(message)


def run_ok(args):
    code, err, secs = run_timed([TOOL] + args + ["--quiet"], TIMEOUT)
    require(code == 0, "%s: exit %s: %s" % (" ".join(args[:2]), code, err))
    return err, secs


def read_polyps(path):
    rows = {}
    with open(path) as f:
        next(f)
        for line in f:
            i, d, x, y, z = line.strip().split(",")
            rows[int(i)] = (float(d), np.array([float(x), float(y), float(z)]))
    return rows


def main():
    tmp = tempfile.mkdtemp(prefix="tubemap-prone-")
    pairs = {}
    try:
        def pair_folders():
            # One pair with its CTs (coarse voxels: the volume path is the same at any spacing).
            for seed in SEEDS:
                out = os.path.join(tmp, "pair%d" % seed)
                extra = ["--spacing", "2.5"] if seed == 1 else ["--no-dicom"]
                run_ok(["phantom", "--out", out, "--seed", str(seed), "--prone-pair"] + extra)
                sup, pro = os.path.join(out, "supine"), os.path.join(out, "prone")
                for d in (sup, pro):
                    for f in ("surface.vtp", "centerline.vtp", "polyps.csv"):
                        require(os.path.isfile(os.path.join(d, f)), "missing %s/%s" % (d, f))
                ps, pp = read_polyps(os.path.join(sup, "polyps.csv")), read_polyps(os.path.join(pro, "polyps.csv"))
                require(sorted(ps) == sorted(pp), "seed %d: polyp ids %s vs %s" % (seed, sorted(ps), sorted(pp)))
                moved = [np.linalg.norm(ps[i][1] - pp[i][1]) for i in ps]
                require(max(moved) > 5.0, "seed %d: the prone polyps did not move (%s)" % (seed, moved))
                require(all(ps[i][0] == pp[i][0] for i in ps), "seed %d: polyp diameters differ" % seed)
                s = read_polydata(os.path.join(sup, "surface.vtp"))
                corr = s.GetPointData().GetArray("ProneCorrespondence")
                require(corr is not None and corr.GetNumberOfComponents() == 3
                        and corr.GetNumberOfTuples() == s.GetNumberOfPoints(),
                        "seed %d: supine surface lacks the 3-component ProneCorrespondence array" % seed)
                # The correspondence puts the supine wall onto the prone wall: every mapped point
                # is within a ring spacing of a prone vertex.
                import vtk
                p = read_polydata(os.path.join(pro, "surface.vtp"))
                loc = vtk.vtkStaticPointLocator()
                loc.SetDataSet(p)
                loc.BuildLocator()
                mapped = vtk_to_numpy(corr)[::50]
                prone_pts = vtk_to_numpy(p.GetPoints().GetData())
                far = max(np.linalg.norm(prone_pts[loc.FindClosestPoint(q)] - q) for q in mapped)
                require(far < 4.0, "seed %d: a mapped supine vertex is %.2f mm from the prone wall" % (seed, far))
                if seed == 1:
                    for d, pos in ((sup, b"HFS"), (pro, b"HFP")):
                        slices = sorted(os.listdir(os.path.join(d, "dicom")))
                        require(len(slices) > 10, "%s: %d DICOM slices" % (d, len(slices)))
                        with open(os.path.join(d, "dicom", slices[0]), "rb") as f:
                            require(pos in f.read(), "%s: PatientPosition %s not in the DICOM" % (d, pos))
                pairs[seed] = (sup, pro)
            print("prone pairs written for seeds %s" % (SEEDS,))

        def accuracy():
            errors, secs = [], []
            for seed, (sup, pro) in sorted(pairs.items()):
                out = os.path.join(tmp, "reg%d" % seed)
                run_ok(["register", "--supine", sup, "--prone", pro, "--out", out])
                doc = json.load(open(os.path.join(out, "registration.json")))
                require(not doc["confidence"]["low"], "seed %d: low confidence: %s" % (seed, doc["confidence"]["reason"]))
                require(not any(os.path.exists(os.path.join(out, f)) for f in ("side_by_side.png", "supine_map.vtp", "prone_map.vtp"))
                        and doc["side_by_side"]["file"] == "" and "map_correspondence" not in doc,
                        "seed %d: no map, no side_by_side.png and no maps' correspondence" % seed)
                ids = sorted(p["id"] for p in doc["polyps"])
                require(ids == sorted(read_polyps(os.path.join(sup, "polyps.csv"))), "seed %d: polyps %s" % (seed, ids))
                for p in doc["polyps"]:
                    require(len(p["supine_lps"]) == 3 and len(p["prone_predicted_lps"]) == 3, "seed %d: malformed polyp entry" % seed)
                    errors.append(p["error_mm"])
                secs.append(doc["timing"]["total_s"])
                r = doc["residuals"]
                print("seed %d: polyp errors %s mm; dense mean %.2f mm p95 %.2f mm; cost %.3f; %.2f s"
                      % (seed, " ".join("%.2f" % p["error_mm"] for p in doc["polyps"]),
                         r["dense_error_mean_mm"], r["dense_error_p95_mm"], r["warping_cost"], doc["timing"]["total_s"]))
            med, p95 = np.median(errors), np.percentile(errors, 95)
            print("polyp error over %d polyps: median %.2f mm, p95 %.2f mm (target median <= 5, p95 <= 15); "
                  "slowest pair %.2f s" % (len(errors), med, p95, max(secs)))
            require(med <= 5.0 and p95 <= 15.0, "polyp error median %.2f / p95 %.2f mm misses the target" % (med, p95))
            # Speed (issue 22: <= 10 s a pair) is a benchmark figure, not asserted here (issue 20):
            # Testing/Sweeps/supine-prone-*.jsonl record it; ctest's TIMEOUT guards against a hang.

        def map_folders():
            sup, pro = pairs[1]
            maps = []
            for d, name in ((sup, "map_supine"), (pro, "map_prone")):
                m = os.path.join(tmp, name)
                run_ok(["map", "--mesh", os.path.join(d, "surface.vtp"), "--centerline",
                        os.path.join(d, "centerline.vtp"), "--out", m])
                shutil.copy(os.path.join(d, "polyps.csv"), m)
                maps.append(m)
            # Through report.json's input surface and centerline; then from map.vtp alone (the
            # map's smoothed skeleton: less accurate, its confidence is printed, not asserted).
            bare = []
            for m in maps:
                b = m + "_bare"
                os.makedirs(b)
                for f in ("map.vtp", "polyps.csv"):
                    shutil.copy(os.path.join(m, f), b)
                bare.append(b)
            for label, (s_dir, p_dir), kind in (("map folders", maps, "map (its input surface and centerline)"),
                                                ("map.vtp only", bare, "map")):
                out = os.path.join(tmp, "reg_" + label.replace(" ", "_").replace(".", "_"))
                run_ok(["register", "--supine", s_dir, "--prone", p_dir, "--out", out])
                doc = json.load(open(os.path.join(out, "registration.json")))
                require(doc["supine"]["kind"] == kind, "%s read as %r" % (label, doc["supine"]["kind"]))
                errs = [p["error_mm"] for p in doc["polyps"]]
                t = doc["residuals"]["warping_cost_terms"]
                print("%s, seed 1: polyp errors %s mm, fold + radius cost %.3f, low confidence %s"
                      % (label, " ".join("%.2f" % e for e in errs), t["fold"] + t["radius"], doc["confidence"]["low"]))
                if kind != "map":
                    require(not doc["confidence"]["low"], "%s: low confidence: %s" % (label, doc["confidence"]["reason"]))
                png = os.path.join(out, "side_by_side.png")
                require(os.path.isfile(png) and doc["side_by_side"]["linked_points"] == len(errs),
                        "%s: side_by_side.png with %d linked points (%s)" % (label, len(errs), doc["side_by_side"]))
                import vtk
                r = vtk.vtkPNGReader()
                r.SetFileName(png)
                r.Update()
                dims = r.GetOutput().GetDimensions()
                require(dims[0] > 200 and dims[1] > 200, "%s: side_by_side.png is %s pixels" % (label, dims))
                require(np.median(errs) <= 5.0, "%s: polyp error median %.2f mm" % (label, np.median(errs)))

        def different_colons():
            # Supine of one phantom, prone of another: a confident match would be wrong.
            for a, b in ((1, 2), (3, 1)):
                out = os.path.join(tmp, "reg_%d_%d" % (a, b))
                code, err, _ = run_timed([TOOL, "register", "--supine", pairs[a][0], "--prone", pairs[b][1],
                                          "--out", out, "--quiet"], TIMEOUT)
                require(code == 0, "different colons %d/%d: exit %s: %s" % (a, b, code, err))
                doc = json.load(open(os.path.join(out, "registration.json")))
                t = doc["residuals"]["warping_cost_terms"]
                require(doc["confidence"]["low"], "different colons %d/%d: not flagged (fold + radius cost %.3f)"
                        % (a, b, t["fold"] + t["radius"]))
                lines = [l for l in err.splitlines() if l.strip()]
                require(len(lines) == 1 and lines[0].startswith("tubemap: warning: low-confidence"),
                        "different colons %d/%d: stderr %r" % (a, b, err))
                print("different colons %d/%d flagged: %s" % (a, b, doc["confidence"]["reason"]))

        def different_organ():
            # A colon against another organ: a smooth vessel-like tube (450 or 1400 mm, radius
            # 12 mm, no folds), built here as a closed capped surface with its centerline. Either
            # order must be flagged (the length ratio and the fold correlation), never a confident map.
            import vtk
            from vtk.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
            for length in (450.0, 1400.0):  # shorter than a colon; as long, without folds
                organ = os.path.join(tmp, "vessel%d" % length)
                os.makedirs(organ)
                t = np.linspace(0.0, 1.0, int(length / 2) + 1)
                axis = np.stack([length * t, 30.0 * np.sin(2.0 * np.pi * t), 10.0 * np.cos(np.pi * t)], axis=1)
                tangent = np.gradient(axis, axis=0)
                tangent /= np.linalg.norm(tangent, axis=1)[:, None]
                side = np.cross(tangent, [0.0, 0.0, 1.0])
                side /= np.linalg.norm(side, axis=1)[:, None]
                up = np.cross(side, tangent)
                k = 32
                ang = 2.0 * np.pi * np.arange(k) / k
                rings = axis[:, None, :] + 12.0 * (np.cos(ang)[None, :, None] * side[:, None, :]
                                                   + np.sin(ang)[None, :, None] * up[:, None, :])
                pts = np.vstack([rings.reshape(-1, 3), axis[:1], axis[-1:]])
                n, first, last = len(axis), len(pts) - 2, len(pts) - 1
                tris = []
                for i in range(n - 1):
                    for j in range(k):
                        a0, a1 = i * k + j, i * k + (j + 1) % k
                        tris += [(a0, a1, a1 + k), (a0, a1 + k, a0 + k)]
                for j in range(k):
                    tris += [(first, (j + 1) % k, j), (last, (n - 1) * k + j, (n - 1) * k + (j + 1) % k)]

                def write(points, cells, kind, name):
                    pd = vtk.vtkPolyData()
                    vp = vtk.vtkPoints()
                    vp.SetData(numpy_to_vtk(np.ascontiguousarray(points), deep=True))
                    pd.SetPoints(vp)
                    ca = vtk.vtkCellArray()
                    ca.SetData(numpy_to_vtkIdTypeArray(np.arange(0, cells.size + 1, cells.shape[1], dtype=np.int64),
                                                       deep=True),
                               numpy_to_vtkIdTypeArray(cells.ravel().astype(np.int64), deep=True))
                    (pd.SetPolys if kind == "polys" else pd.SetLines)(ca)
                    w = vtk.vtkXMLPolyDataWriter()
                    w.SetFileName(os.path.join(organ, name))
                    w.SetInputData(pd)
                    w.Write()

                write(pts, np.array(tris, dtype=np.int64), "polys", "surface.vtp")
                write(axis, np.arange(n, dtype=np.int64)[None, :], "lines", "centerline.vtp")
                for label, sup, pro in (("colon/vessel", pairs[1][0], organ), ("vessel/colon", organ, pairs[1][1])):
                    out = os.path.join(tmp, "reg_%d_" % length + label.replace("/", "_"))
                    code, err, _ = run_timed([TOOL, "register", "--supine", sup, "--prone", pro, "--out", out,
                                              "--quiet"], TIMEOUT)
                    lines = [l for l in err.splitlines() if l.strip()]
                    if code == 0:
                        doc = json.load(open(os.path.join(out, "registration.json")))
                        require(doc["confidence"]["low"] and len(lines) == 1
                                and lines[0].startswith("tubemap: warning: low-confidence"),
                                "%s: registered without the low-confidence flag (%r)" % (label, lines))
                        print("%s (%d mm) flagged: %s" % (label, length, doc["confidence"]["reason"]))
                    else:
                        # A refusal must name the mismatch, not fail on the test's own files.
                        require(len(lines) == 1 and lines[0].startswith("tubemap: error:")
                                and "cannot read" not in lines[0] and not os.path.exists(out),
                                "%s: exit %s without one clear error line (%r)" % (label, code, lines))
                        print("%s (%d mm) refused: %s" % (label, length, lines[0]))

        def bad_input():
            sup, pro = pairs[1]
            empty = os.path.join(tmp, "empty")
            os.makedirs(empty)
            two_volumes = os.path.join(tmp, "two_volumes")
            os.makedirs(two_volumes)
            for name in ("a.nii.gz", "b.mha"):
                open(os.path.join(two_volumes, name), "w").close()
            bad_csv = os.path.join(tmp, "bad.csv")
            with open(bad_csv, "w") as f:
                f.write("id,x,y,z\n0,1,2,oops\n")
            cases = [
                (["--supine", sup], 2, "needs --prone"),
                (["--supine", empty, "--prone", pro], 3, "neither surface.vtp"),
                (["--supine", sup, "--prone", two_volumes], 3, "2 volume files"),
                (["--supine", os.path.join(tmp, "absent"), "--prone", pro], 3, "does not exist"),
                (["--supine", sup, "--prone", pro, "--points", bad_csv], 3, "not a finite number"),
            ]
            for k, (args, want, phrase) in enumerate(cases):
                out = os.path.join(tmp, "bad_out%d" % k)
                code, err, secs = run_timed([TOOL, "register"] + args + ["--out", out], 60)
                lines = [l for l in err.splitlines() if l.strip()]
                require(code == want, "case %d: exit %s, expected %d (%s)" % (k, code, want, err))
                require(len(lines) == 1 and lines[0].startswith("tubemap: error: ")
                        and phrase in lines[0].lower(), "case %d: stderr %r lacks %r" % (k, err, phrase))
                require(not os.path.exists(out), "case %d: left %s" % (k, out))
            code, err, _ = run_timed([TOOL, "phantom", "--out", os.path.join(tmp, "x"), "--prone-pair",
                                      "--position", "FFS"], 60)
            require(code == 2 and "drop '--position'" in err, "--prone-pair --position FFS: %s %s" % (code, err))
            print("bad input: %d register cases and one phantom case refused" % len(cases))

        def ct_folder(d, name):
            # A folder with only the CT (and polyps.csv) of phantom folder d.
            f = os.path.join(tmp, name)
            os.makedirs(f)
            shutil.copytree(os.path.join(d, "dicom"), os.path.join(f, "dicom"))
            shutil.copy(os.path.join(d, "polyps.csv"), f)
            return f

        def ct_folders():
            # Folders with only a CT (and polyps.csv): the surface and centerline are extracted
            # as `tubemap map` does. The accuracy figures of CT-extracted walls are the sweep's
            # (Testing/Sweeps/sweep_supine_prone.py --ct 1.2); here the flag's promise: a
            # confident pair has no polyp more than 15 mm off (at 2.5 mm the folds are barely
            # resolved: the angular correlation is about 0.2, flagged).
            sup, pro = pairs[1]
            folders = [ct_folder(d, "ct_" + os.path.basename(d)) for d in (sup, pro)]
            # A private temporary folder (TMPDIR): other tubemap runs on the machine make theirs.
            private = os.path.join(tmp, "tmpdir")
            os.makedirs(private)
            saved = os.environ.get("TMPDIR")
            os.environ["TMPDIR"] = private
            try:
                out = os.path.join(tmp, "reg_ct")
                run_ok(["register", "--supine", folders[0], "--prone", folders[1], "--out", out])
            finally:
                if saved is None:
                    del os.environ["TMPDIR"]
                else:
                    os.environ["TMPDIR"] = saved
            with open(os.path.join(out, "registration.json")) as f:
                reg = json.load(f)
            require(reg["supine"]["kind"].startswith("CT") and reg["prone"]["kind"].startswith("CT"),
                    "both scans read as CTs: %s, %s" % (reg["supine"]["kind"], reg["prone"]["kind"]))
            truth = read_polyps(os.path.join(pro, "polyps.csv"))
            require(len(reg["polyps"]) == len(truth), "every polyp predicted")
            errors = [float(np.linalg.norm(np.array(p["prone_predicted_lps"]) - truth[p["id"]][1]))
                      for p in reg["polyps"]]
            left = os.listdir(private)
            require(not left, "the temporary extraction folders are removed: %s" % sorted(left))
            print("CT folders: polyp errors %s mm (true prone polyps.csv), confidence low %s"
                  % ([round(e, 1) for e in errors], reg["confidence"]["low"]))
            require(reg["confidence"]["low"] or max(errors) <= 15.0,
                    "CT folders: confident, yet a polyp is %.1f mm off" % max(errors))

        def ct_different_patients():
            # Two patients' CTs (the supine CT of seed 1, the prone CT of seed 5, 2.5 mm): the
            # extracted walls' smoothed folds line up under any warp (fold + radius cost
            # 0.07-0.19 between colons from 1.2 mm CTs, under the 0.2 that separates the phantom
            # surfaces), so the angular criteria must flag it.
            out = os.path.join(tmp, "ct_pair5")
            run_ok(["phantom", "--out", out, "--seed", "5", "--prone-pair", "--spacing", "2.5"])
            scans = [ct_folder(pairs[1][0], "ct_only1_supine"), ct_folder(os.path.join(out, "prone"), "ct_only5_prone")]
            out = os.path.join(tmp, "reg_ct_1_5")
            code, err, _ = run_timed([TOOL, "register", "--supine", scans[0], "--prone", scans[1],
                                      "--out", out, "--quiet"], TIMEOUT)
            require(code == 0, "CTs of seeds 1/5: exit %s: %s" % (code, err))
            doc = json.load(open(os.path.join(out, "registration.json")))
            r = doc["residuals"]
            require(doc["confidence"]["low"], "CTs of seeds 1/5: not flagged (angular correlation %.3f, offset "
                    "travel %.0f degrees, polyps %s mm off)" % (r["angular_correlation"], r["offset_travel_deg"],
                                                                [round(p["error_mm"]) for p in doc["polyps"]]))
            require(err.strip().startswith("tubemap: warning: low-confidence"), "CTs of seeds 1/5: stderr %r" % err)
            print("CTs of seeds 1/5 flagged: %s" % doc["confidence"]["reason"])

        results = [run_case(n, f) for n, f in (("prone pair folders", pair_folders),)]
        if all(results):
            results += [run_case(n, f) for n, f in (("accuracy", accuracy), ("map folders", map_folders),
                                                    ("different colons", different_colons),
                                                    ("different organ", different_organ),
                                                    ("CT folders", ct_folders),
                                                    ("CTs of two patients", ct_different_patients),
                                                    ("bad input", bad_input))]
        if not all(results):
            sys.exit(1)
        print("ok: supine-prone pairs and their registration")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
