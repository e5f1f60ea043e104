#!/usr/bin/env python3
"""The defect table of issue 15 point 2 / point 5: every input of the wild corpus through
`tubemap map`, with exit code, report.json's verdict (valid, defects) and the independent count of
flipped, zero-area and unmapped map triangles (wild_case.count_map_defects: from map.vtp's points
only, no TubeMap code).

  . build/tubemap-env.sh
  /usr/bin/python3 Testing/Sweeps/wild_items.py [--out wild_items.json] [--workdir DIR] [--only REGEX] [--skip-fine]

Items (the inputs are made by this script, seeded, into --workdir):
  totalseg-nifti, totalseg-dicom   the TotalSegmentator CT from the CT alone (--volume / --dicom)
  phantom-H-nN                     `tubemap phantom --seed 1 --spacing H --noise N --polyps none`,
                                   then `tubemap map --dicom` (segmentation, surface, centerline),
                                   H in 0.5, 0.8, 1.5, 3 mm, N in 0, 20 HU (--skip-fine: no 0.5 mm)
  phantom-H-nN-truecl              the CT-extracted surface with the phantom's true centerline
  phantom-1.5-n20-cusp180          the same with a centerline that turns back at one end (cusp180)
  colon, colon-noise0.4, colon-loop-quadric, colon-decimate-8k, colon-decimate-4k
                                   the shared real colon (100k faces) with its midline .json: as
                                   given; after Gaussian vertex noise sigma 0.4 mm; after one Loop
                                   subdivision + vtkQuadricDecimation back to ~100k; after
                                   vtkQuadricDecimation to 8k and to 4k faces
  phantom-cl-KIND, colon-cl-KIND   the centerline variants of wild_case.perturb (cusp, loop,
                                   reversed, resample_0.2, resample_10, jitter, offset with 0.5 r,
                                   duplicates) on the phantom's true surface (seed 1, default
                                   resolution) and on the real colon (its midline; the radius for
                                   the perturbations is the distance to the nearest vertex);
                                   also cusp180, a cusp nearly back along itself
Prints one row per item and writes the rows (with the exact commands) to --out.
"""
import argparse
import json
import os
import random
import re
import shutil
import sys
import time

import numpy as np
import vtk
from scipy.spatial import cKDTree
from vtk.util import numpy_support as ns

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import wild_case  # noqa: E402

DATA = os.path.normpath(os.environ.get("TUBEMAP_DATA_DIR") or os.path.join(HERE, "..", "..", "..", "shared", "data"))
TIMEOUT = 900
PERTURB_SEED = 15


def write_poly(pd, path):
    w = vtk.vtkXMLPolyDataWriter()
    w.SetFileName(path)
    w.SetInputData(pd)
    w.SetDataModeToBinary()
    if w.Write() != 1:
        raise RuntimeError("cannot write %s" % path)
    return path


def colon_variant(kind, src, path):
    """The colon after vertex noise / re-triangulation / hard decimation (seeded)."""
    pd = wild_case.read_poly(src)
    if kind == "noise0.4":
        p = ns.vtk_to_numpy(pd.GetPoints().GetData()).astype(np.float64)
        p = p + np.random.default_rng(4).normal(0.0, 0.4, p.shape)
        out = wild_case.with_points(pd, p)
    elif kind == "loop-quadric":
        tri = vtk.vtkTriangleFilter()
        tri.SetInputData(pd)
        loop = vtk.vtkLoopSubdivisionFilter()
        loop.SetInputConnection(tri.GetOutputPort())
        loop.SetNumberOfSubdivisions(1)
        loop.Update()
        n = loop.GetOutput().GetNumberOfPolys()
        dec = vtk.vtkQuadricDecimation()
        dec.SetInputConnection(loop.GetOutputPort())
        dec.SetTargetReduction(1.0 - 100000.0 / n)
        dec.Update()
        out = dec.GetOutput()
    elif kind.startswith("decimate-"):
        target = float(kind.split("-")[1].rstrip("k")) * 1000.0
        dec = vtk.vtkQuadricDecimation()
        dec.SetInputData(pd)
        dec.SetTargetReduction(1.0 - target / pd.GetNumberOfPolys())
        dec.Update()
        out = dec.GetOutput()
    else:
        raise ValueError(kind)
    write_poly(out, path)
    return out.GetNumberOfPolys()


def midline(path):
    return np.array(json.load(open(path))["points"], dtype=np.float64)


def items(work, skip_fine):
    """(name, group, prepare) where prepare() returns (map args, shell commands, notes)."""
    tool = "tubemap"
    ts = os.path.join(DATA, "totalseg-ct")
    colon = os.path.join(DATA, "gca-colon", "large_intestine_100k.vtk")
    colon_path = os.path.join(DATA, "gca-colon", "large_intestine_path.json")
    out = []

    def simple(name, group, args):
        out.append((name, group, lambda: (args, [], {})))

    simple("totalseg-nifti", "TotalSegmentator CT", ["--volume", os.path.join(ts, "example_ct.nii.gz")])
    simple("totalseg-dicom", "TotalSegmentator CT", ["--dicom", os.path.join(ts, "dicom")])

    for h in ([] if skip_fine else [0.5]) + [0.8, 1.5, 3.0]:
        for noise in (0, 20):
            P = os.path.join(work, "phantom-%g-n%d" % (h, noise))
            ph = ["phantom", "--out", P, "--seed", "1", "--spacing", str(h), "--noise", str(noise),
                  "--polyps", "none", "--quiet"]

            def prep_ct(P=P, ph=ph):
                if not os.path.exists(os.path.join(P, "dicom")):
                    shutil.rmtree(P, ignore_errors=True)
                    r = wild_case.run_tool(TOOL, ph, TIMEOUT)
                    if r["rc"] != 0:
                        raise RuntimeError("phantom: %s" % r["stderr"])
                return ["--dicom", os.path.join(P, "dicom")], ["%s %s" % (tool, " ".join(ph))], {}
            out.append(("phantom-%g-n%d" % (h, noise), "phantom CT surface", prep_ct))

            def prep_true(name="phantom-%g-n%d" % (h, noise), P=P):
                mesh = os.path.join(work, "out-" + name, "surface.vtp")
                if not os.path.exists(mesh):
                    raise RuntimeError("no extracted surface (%s did not write one)" % name)
                return (["--mesh", mesh, "--centerline", os.path.join(P, "centerline.vtp")],
                        ["# the surface written by item %s" % name], {})
            out.append(("phantom-%g-n%d-truecl" % (h, noise), "phantom CT surface", prep_true))
            if h == 1.5 and noise == 20:
                def prep_cusp(name="phantom-%g-n%d" % (h, noise), P=P):
                    # The bent tube: a CT-extracted surface whose centerline turns back
                    # on itself at one end.
                    mesh = os.path.join(work, "out-" + name, "surface.vtp")
                    if not os.path.exists(mesh):
                        raise RuntimeError("no extracted surface (%s did not write one)" % name)
                    pts, rad = wild_case.read_centerline(os.path.join(P, "centerline.vtp"))
                    q, qr, info = wild_case.perturb("cusp180", pts, rad, random.Random(PERTURB_SEED))
                    cl = wild_case.write_centerline(os.path.join(work, name + "-cusp180.vtp"), q, qr)
                    return (["--mesh", mesh, "--centerline", cl],
                            ["# the surface written by item %s" % name,
                             "/usr/bin/python3 Testing/Sweeps/wild_case.py perturb cusp180 %s/centerline.vtp %s %d"
                             % (P, cl, PERTURB_SEED)], info)
                out.append(("phantom-%g-n%d-cusp180" % (h, noise), "phantom CT surface", prep_cusp))

    def prep_colon(kind):
        def f():
            if kind is None:
                return ["--mesh", colon, "--centerline", colon_path], [], {}
            path = os.path.join(work, "colon-%s.vtp" % kind)
            faces = colon_variant(kind, colon, path)
            return (["--mesh", path, "--centerline", colon_path],
                    ["cd Testing/Sweeps && /usr/bin/python3 -c 'import wild_items; wild_items.colon_variant(\"%s\", \"%s\", \"%s\")'"
                     % (kind, colon, path)], {"faces_in": faces})
        return f
    out.append(("colon", "real colon", prep_colon(None)))
    for k in ("noise0.4", "loop-quadric", "decimate-8k", "decimate-4k"):
        out.append(("colon-" + k, "real colon", prep_colon(k)))

    P1 = os.path.join(work, "phantom-true")
    for kind in wild_case.PERTURBATIONS[:1] + ["cusp180"] + wild_case.PERTURBATIONS[1:]:
        def prep_ph(kind=kind):
            ph = ["phantom", "--out", P1, "--seed", "1", "--polyps", "none", "--no-dicom", "--quiet"]
            if not os.path.exists(os.path.join(P1, "centerline.vtp")):
                r = wild_case.run_tool(TOOL, ph, TIMEOUT)
                if r["rc"] != 0:
                    raise RuntimeError("phantom: %s" % r["stderr"])
            pts, rad = wild_case.read_centerline(os.path.join(P1, "centerline.vtp"))
            q, qr, info = wild_case.perturb(kind, pts, rad, random.Random(PERTURB_SEED),
                                            offset_fraction=0.5 if kind == "offset" else None)
            cl = wild_case.write_centerline(os.path.join(work, "phantom-cl-%s.vtp" % kind), q, qr)
            return (["--mesh", os.path.join(P1, "surface.vtp"), "--centerline", cl],
                    ["%s %s" % (tool, " ".join(ph)),
                     "/usr/bin/python3 Testing/Sweeps/wild_case.py perturb %s %s/centerline.vtp %s %d%s"
                     % (kind, P1, cl, PERTURB_SEED, " 0.5" if kind == "offset" else "")], info)
        out.append(("phantom-cl-" + kind, "centerline variants", prep_ph))

        def prep_colon_cl(kind=kind):
            pts = midline(colon_path)
            surf = wild_case.read_poly(colon)
            v = ns.vtk_to_numpy(surf.GetPoints().GetData()).astype(np.float64)
            rad = cKDTree(v).query(pts)[0]
            q, qr, info = wild_case.perturb(kind, pts, rad, random.Random(PERTURB_SEED),
                                            offset_fraction=0.5 if kind == "offset" else None)
            cl = wild_case.write_centerline(os.path.join(work, "colon-cl-%s.vtp" % kind), q, None)
            return (["--mesh", colon, "--centerline", cl],
                    ["# wild_items.py: the midline's points, radius = distance to the nearest vertex, "
                     "wild_case.perturb(%r, seed %d), written without Radius" % (kind, PERTURB_SEED)], info)
        out.append(("colon-cl-" + kind, "centerline variants", prep_colon_cl))
    return out


def markdown(rows):
    """The README table of a results file."""
    print("| item | exit | valid | report.json defects | flipped* | zero-area* | unmapped* | s | note |")
    print("|---|---|---|---|---|---|---|---|---|")
    for x in rows:
        ind = x.get("independent", {})
        dfx = ", ".join("%s %d" % (d["kind"], int(d["count"])) for d in x.get("defects", []))
        note = x.get("stderr") or ", ".join("%s %s" % (k, round(v, 1) if isinstance(v, float) else v)
                                           for k, v in x.get("repair", {}).items())
        if x.get("outcome") == "not_run":
            note = "not run: " + x.get("why", "")
        print("| %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            x["item"], x.get("rc", "-"), {True: "true", False: "false"}.get(x.get("valid"), "-"),
            dfx or ("none" if "valid" in x else "-"), ind.get("flipped", "-"), ind.get("zero_area", "-"),
            ind.get("unmapped", "-"), "%.0f" % x["seconds"] if "seconds" in x else "-",
            note.replace("|", "/")[:260]))
    return 0


def main():
    global TOOL
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default="wild_items.json")
    ap.add_argument("--workdir", default="wild_items_work")
    ap.add_argument("--only", default=None, help="regex on item names")
    ap.add_argument("--skip-fine", action="store_true", help="no 0.5 mm phantom CT (4 GB, minutes)")
    ap.add_argument("--tool", default=os.path.join(os.environ.get("TUBEMAP_BIN", ""), "tubemap")
                    if os.environ.get("TUBEMAP_BIN") else (shutil.which("tubemap") or "tubemap"))
    ap.add_argument("--markdown", default=None, help="print the table of a JSON file written before (no runs)")
    args = ap.parse_args()
    if args.markdown:
        return markdown(json.load(open(args.markdown)))
    TOOL = args.tool
    os.makedirs(args.workdir, exist_ok=True)
    rows = []
    print("%-26s %4s %-5s %-34s %6s %6s %4s  %s" % ("item", "exit", "valid", "report defects", "flip*",
                                                      "zero*", "s", "stderr / repair"))
    for name, group, prep in items(os.path.abspath(args.workdir), args.skip_fine):
        if args.only and not re.search(args.only, name):
            continue
        row = {"item": name, "group": group}
        try:
            margs, cmds, notes = prep()
        except Exception as e:
            row.update(outcome="not_run", why=str(e))
            rows.append(row)
            print("%-26s not run: %s" % (name, e))
            continue
        o = os.path.join(os.path.abspath(args.workdir), "out-" + name)
        shutil.rmtree(o, ignore_errors=True)
        full = ["map"] + margs + ["--out", o, "--no-render", "--threads", "1", "--quiet"]
        r = wild_case.judge_map(o, wild_case.run_tool(TOOL, full, TIMEOUT))
        row.update(r)
        row["notes"] = notes
        row["commands"] = cmds + ["tubemap " + " ".join(full)]
        rows.append(row)
        ind = r.get("independent", {})
        dfx = ",".join("%s:%s" % (d["kind"].replace("_triangles", ""), int(d["count"])) for d in r.get("defects", []))
        print("%-26s %4s %-5s %-34s %6s %6s %4.0f  %s" % (
            name, r["rc"], r.get("valid", "-"), dfx or ("-" if "valid" not in r else "none"),
            ind.get("flipped", "-"), ind.get("zero_area", "-"), r["seconds"],
            r["stderr"][:200] if r["stderr"] else json.dumps(r.get("repair", {}))))
        sys.stdout.flush()
        with open(args.out, "w") as f:
            json.dump(rows, f, indent=1)
    with open(args.out, "w") as f:
        json.dump(rows, f, indent=1)
    bad = [x for x in rows if x.get("outcome") != "clean"]
    print("\n%d items, %d clean, not clean: %s" % (len(rows), len(rows) - len(bad),
                                                    ", ".join("%s (%s)" % (x["item"], x.get("outcome")) for x in bad)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
