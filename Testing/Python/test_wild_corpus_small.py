"""Wild corpus, small (issue 15 point 4): the ctest version of Testing/Sweeps/sweep_wild_corpus.py
on a few fast, coarse cases of each kind (Testing/Sweeps/wild_case.py):
  ct            a phantom CT (3 mm and 2.5 mm voxels, 20 / 0 HU noise) through `tubemap map --dicom`
                (TubeMap's own segmentation, surface decimated to --faces, centerline);
  perturbations the phantom's true centerline with a cusp at one end, a small loop, reversed,
                resampled at 0.2 mm and 10 mm, jittered +-2 mm, offset towards the wall, and with
                consecutive duplicates, on the phantom's true surface (all eight) and on the
                CT-extracted surface (cusp and jitter; each of these also maps the CT).
Asserted for every map: no crash and no hang (a time limit per case); report.json's verdict agrees
with an independent count of flipped, zero-area and unmapped map triangles made from map.vtp's
points alone (valid false whenever that count is not 0, exit 4 exactly when valid is false, the
reported flipped / zero-area counts equal the independent ones); and for the cases known to be
clean (all of them; seed 31's centerline map and seed 167's CT map were defective before), exit 0,
valid, no defects and an independent count of 0.
copy of a clean map.vtp with one vertex moved onto its neighbour and two vertices swapped it must
find zero-area and flipped triangles.
"""
import os
import shutil
import sys
import tempfile
import time

import numpy as np
import vtk
from vtk.util import numpy_support as ns

from tubemap_testing import SKIP, finish, with_points

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Sweeps"))
import wild_case  # noqa: E402

TOOL = os.path.join(os.environ["TUBEMAP_BIN"], "tubemap")
CASE_TIMEOUT = 120


def params(seed, kind, surface, spacing=3.0, noise=20.0, faces=8000, position="HFS"):
    return {"seed": seed, "kind": kind, "surface": surface, "position": position, "oblique": 0.0,
            "spacing": spacing, "noise": noise, "faces": faces, "perturb_seed": 1000 + seed}


# (params, the maps known to be clean: "ct" and / or "centerline")
BOTH = ("ct", "centerline")
CASES = [(params(3, "ct", "extracted"), BOTH),
         (params(4, "ct", "extracted", spacing=2.5, noise=0.0, faces=15000, position="FFP"), BOTH)]
CASES += [(params(10 + i, k, "true"), BOTH) for i, k in enumerate(wild_case.PERTURBATIONS)]
# Seed 31 (jitter on the 3 mm extracted surface) was defective at e11066f (exit 4, 162 flipped
# map triangles in its centerline map, all reported); clean since rough centerlines are smoothed,
# so it must stay clean.
CASES += [(params(30, "cusp", "extracted", position="HFP"), BOTH),
          (params(31, "jitter", "extracted", noise=0.0), BOTH),
          # Sweep seed 167: TubeMap's own CT pipeline at 2.99 mm gave a map with 1 flipped
          # triangle (exit 4, e11066f to b3a637e): an ear of the sliced surface (a boundary vertex
          # whose only triangle is its two loop neighbours and itself) where the polygon turns
          # the wrong way; the ear vertex is now moved off the polygon, so it must stay clean.
          (wild_case.case_parameters(167), BOTH)]

if not os.path.exists(TOOL):
    print("SKIP: %s not built" % TOOL)
    sys.exit(SKIP)


def control(map_path, tmp):
    """The independent count must see a collapsed vertex and a swap of two vertices."""
    pd = wild_case.read_poly(map_path)
    t, _ = wild_case.triangles(pd)
    p = ns.vtk_to_numpy(pd.GetPoints().GetData()).astype(np.float64).copy()
    a, b, c = t[len(t) // 3]
    p[a] = p[b]                      # the triangles on edge a-b collapse
    u, v = t[2 * len(t) // 3][:2]    # swapping two vertices folds their triangles
    p[[u, v]] = p[[v, u]]
    out = with_points(pd, p)
    w = vtk.vtkXMLPolyDataWriter()
    bad = os.path.join(tmp, "control.vtp")
    w.SetFileName(bad)
    w.SetInputData(out)
    w.Write()
    return wild_case.count_map_defects(bad)


failures = []
tmp = tempfile.mkdtemp(prefix="tubemap-wild-small-")
t0 = time.time()
kinds = set()
try:
    for p, clean in CASES:
        wd = os.path.join(tmp, "case_%d" % p["seed"])
        keep = p["seed"] == 10
        r = wild_case.run_case(TOOL, p["seed"], wd, timeout=CASE_TIMEOUT, keep=keep, params=p)
        kinds.add(p["kind"])
        for name, m in sorted(r["maps"].items()):
            ind = m.get("independent", {})
            print("seed %d %s on the %s surface (%g mm, noise %g, faces %d), %s map: %s, exit %s, valid %s, "
                  "defects %s, independent flipped %s zero-area %s unmapped %s, %.1f s%s"
                  % (p["seed"], p["kind"], p["surface"], p["spacing"], p["noise"], p["faces"], name,
                     m.get("outcome"), m.get("rc"), m.get("valid"), m.get("defects"), ind.get("flipped"),
                     ind.get("zero_area"), ind.get("unmapped"), m.get("seconds", 0),
                     ": " + m["stderr"] if m.get("stderr") else ""))
            if m.get("outcome") in ("crash", "timeout", "inconsistent", "not_run"):
                failures.append("seed %d %s map: %s %s (reproduce: %s)" % (p["seed"], name, m.get("outcome"),
                                m.get("why", m.get("stderr", "")), r["reproducer"]))
            elif name not in clean and m.get("outcome") == "clean":
                print("note: seed %d %s map, known defective, is now clean" % (p["seed"], name))
            elif name in clean and m.get("outcome") != "clean":
                failures.append("seed %d %s map is known clean but is %s: exit %s, %s (reproduce: %s)"
                                % (p["seed"], name, m.get("outcome"), m.get("rc"), m.get("stderr"), r["reproducer"]))
        expected = (["ct"] if p["surface"] == "extracted" else []) + (["centerline"] if p["kind"] != "ct" else [])
        if sorted(r["maps"]) != sorted(expected):
            failures.append("seed %d: maps %s, expected %s (%s)" % (p["seed"], sorted(r["maps"]), expected,
                                                                   "; ".join(r["failures"])))
        if keep:
            mp = os.path.join(wd, "Z", "map.vtp")
            if os.path.exists(mp):
                c = control(mp, tmp)
                print("control (one vertex collapsed onto its neighbour, two vertices swapped): %s" % c)
                if not (c["zero_area"] > 0 and c["flipped"] > 0):
                    failures.append("the independent count misses the control's defects: %s" % c)
            else:
                failures.append("the control had no map.vtp (seed 10)")
        sys.stdout.flush()
    if kinds != set(wild_case.KINDS):
        failures.append("kinds covered %s, expected %s" % (sorted(kinds), sorted(wild_case.KINDS)))
finally:
    shutil.rmtree(tmp, ignore_errors=True)
print("total %.1f s" % (time.time() - t0))
finish(failures, "%d wild-corpus cases: no crash or hang, report.json's verdict matches the independent count, "
                 "every known-clean map clean; the independent count sees the control's defects" % len(CASES))
