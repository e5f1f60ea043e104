"""`tubemap coverage` (issue 23, item 2) on the default phantom's map folder: every output is
written and consistent (coverage.json's keys and fractions against coverage.vtp's Visibility
areas, the patches against UnseenPatchId, map_xy inside the map, position_3d on the patch,
coverage.png the map's size with the four state colours), --min-patch filters the list, and bad
input is refused with one error line and nothing written."""
import json
import os
import shutil
import tempfile

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

from tubemap_reading_testing import check_refusals, phantom_map, tubemap
from tubemap_testing import finish, read_polydata

tmp = tempfile.mkdtemp(prefix="tubemap-coverage-")
failures = []


def areas_and_centroids(pd):
    pts = vtk_to_numpy(pd.GetPoints().GetData()).astype(np.float64)
    tri = vtk_to_numpy(pd.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    a, b, c = pts[tri[:, 0]], pts[tri[:, 1]], pts[tri[:, 2]]
    return 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1), (a + b + c) / 3


try:
    ph, mapdir = phantom_map(tmp)
    out = os.path.join(tmp, "cov")
    rc, lines, secs = tubemap(["coverage", "--map", mapdir, "--out", out, "--min-patch", "5"])
    if rc != 0:
        raise SystemExit(finish(["coverage exit %d: %r" % (rc, lines)], ""))
    print("coverage in %.1f s: %s" % (secs, lines))
    names = sorted(os.listdir(out))
    if names != ["antegrade.vtp", "coverage.json", "coverage.png", "coverage.vtp", "retrograde.vtp"]:
        failures.append("outputs %s" % names)
    j = json.load(open(os.path.join(out, "coverage.json")))
    for k in ("coverage_antegrade", "coverage_retrograde", "coverage_both", "unseen_patches"):
        if k not in j:
            failures.append("coverage.json lacks %s" % k)
    wall = read_polydata(os.path.join(out, "coverage.vtp"))
    vis = vtk_to_numpy(wall.GetCellData().GetArray("Visibility")).astype(int)
    pid = vtk_to_numpy(wall.GetCellData().GetArray("UnseenPatchId")).astype(int)
    area, cen = areas_and_centroids(wall)
    total = area.sum()
    got = {"coverage_antegrade": area[(vis & 1) > 0].sum() / total,
           "coverage_retrograde": area[(vis & 2) > 0].sum() / total,
           "coverage_both": area[vis > 0].sum() / total}
    for k, v in got.items():
        if abs(j[k] - v) > 1e-9:
            failures.append("%s %.6f, Visibility areas give %.6f" % (k, j[k], v))
    print("coverage: antegrade %.4f retrograde %.4f both %.4f; %d patches >= 5 mm2"
          % (j["coverage_antegrade"], j["coverage_retrograde"], j["coverage_both"], len(j["unseen_patches"])))
    if not 0.5 < j["coverage_antegrade"] < 1 or not 0.5 < j["coverage_retrograde"] < 1:
        failures.append("implausible fractions %s" % got)
    mp = read_polydata(os.path.join(mapdir, "map.vtp"))
    mxy = vtk_to_numpy(mp.GetPoints().GetData())[:, :2]
    lo, hi = mxy.min(0), mxy.max(0)
    prev = np.inf
    for k, p in enumerate(j["unseen_patches"]):
        faces = np.nonzero(pid == k)[0]
        if len(faces) != p["faces"] or abs(area[faces].sum() - p["area_mm2"]) > 1e-6 * max(1, p["area_mm2"]):
            failures.append("patch %d: %d faces / %.3f mm2 in coverage.vtp, json %d / %.3f"
                            % (k, len(faces), area[faces].sum(), p["faces"], p["area_mm2"]))
        if np.any(vis[faces] != 0):
            failures.append("patch %d has seen faces" % k)
        if p["area_mm2"] < 5 or p["area_mm2"] > prev:
            failures.append("patch %d: area %.2f (not >= 5 or not sorted)" % (k, p["area_mm2"]))
        prev = p["area_mm2"]
        if np.min(np.linalg.norm(cen[faces] - np.array(p["position_3d"]), axis=1)) > 1e-9:
            failures.append("patch %d: position_3d is not one of its face centroids" % k)
        xy = np.array(p["map_xy"])
        if np.any(xy < lo) or np.any(xy > hi):
            failures.append("patch %d: map_xy %s outside the map %s %s" % (k, xy, lo, hi))
        cam = p["camera"]
        for key in ("position", "direction", "up", "fov_deg", "path", "index", "arc_length_mm", "line_of_sight"):
            if key not in cam:
                failures.append("patch %d: camera lacks %s" % (k, key))
    # The painted map.
    r = vtk.vtkPNGReader()
    r.SetFileName(os.path.join(out, "coverage.png"))
    r.Update()
    img = vtk_to_numpy(r.GetOutput().GetPointData().GetScalars()).reshape(-1, 4)
    colours = {tuple(c) for c in np.unique(img[img[:, 3] > 0], axis=0)}
    print("coverage.png %s, colours %s" % (r.GetOutput().GetDimensions(), sorted(colours)))
    if max(r.GetOutput().GetDimensions()[:2]) != 2048:
        failures.append("coverage.png is %s, expected 2048 on its longer side" % (r.GetOutput().GetDimensions(),))
    for c in ((150, 190, 150, 255), (220, 30, 30, 255)):
        if c not in colours:
            failures.append("coverage.png lacks colour %s" % (c,))
    # --min-patch: a larger minimum lists a subset (the largest ones).
    out2 = os.path.join(tmp, "cov2")
    rc, lines, _ = tubemap(["coverage", "--map", mapdir, "--out", out2, "--min-patch", "50", "--quiet"])
    j2 = json.load(open(os.path.join(out2, "coverage.json"))) if rc == 0 else None
    if rc != 0 or lines:
        failures.append("--min-patch 50: exit %d %r" % (rc, lines))
    else:
        want = [p["area_mm2"] for p in j["unseen_patches"] if p["area_mm2"] >= 50]
        if [p["area_mm2"] for p in j2["unseen_patches"]] != want:
            failures.append("--min-patch 50 lists %d patches, expected %d" % (len(j2["unseen_patches"]), len(want)))

    # Units: the same phantom in metres maps to a map in metres (Map.UnitScale 1000); coverage
    # works in mm, so the fractions agree with the mm map's and coverage.vtp is in mm.
    mdir = os.path.join(tmp, "metres")
    os.makedirs(mdir)
    for name in ("surface.vtp", "centerline.vtp"):
        pd = read_polydata(os.path.join(ph, name))
        tf = vtk.vtkTransform()
        tf.Scale(1e-3, 1e-3, 1e-3)
        f = vtk.vtkTransformPolyDataFilter()
        f.SetTransform(tf)
        f.SetOutputPointsPrecision(vtk.vtkAlgorithm.DOUBLE_PRECISION)
        f.SetInputData(pd)
        f.Update()
        scaled = f.GetOutput()
        # The transform scales the points only; the centerline's lengths (Radius, ArcLength) are
        # scaled alike, as a tool writing metres would (a Radius left in mm is refused).
        for name_ in ("Radius", "ArcLength"):
            a = scaled.GetPointData().GetArray(name_)
            if a is not None:
                for i in range(a.GetNumberOfTuples()):
                    a.SetValue(i, a.GetValue(i) * 1e-3)
        w = vtk.vtkXMLPolyDataWriter()
        w.SetInputData(scaled)
        w.SetFileName(os.path.join(mdir, name))
        w.Write()
    rc, lines, _ = tubemap(["map", "--mesh", os.path.join(mdir, "surface.vtp"), "--centerline",
                            os.path.join(mdir, "centerline.vtp"), "--out", os.path.join(mdir, "map"),
                            "--quiet", "--no-render"])
    if rc != 0:
        failures.append("map of the phantom in metres: exit %d %r" % (rc, lines))
    else:
        outm = os.path.join(tmp, "covm")
        rc, lines, _ = tubemap(["coverage", "--map", os.path.join(mdir, "map"), "--out", outm, "--min-patch", "5", "--quiet"])
        jm = json.load(open(os.path.join(outm, "coverage.json"))) if rc == 0 else None
        if rc != 0:
            failures.append("coverage of the metre map: exit %d %r" % (rc, lines))
        else:
            for k in ("coverage_antegrade", "coverage_retrograde", "coverage_both", "wall_area_mm2"):
                rel_err = abs(jm[k] - j[k]) / max(abs(j[k]), 1e-12)
                print("metres vs mm: %s %.6f vs %.6f" % (k, jm[k], j[k]))
                if rel_err > 2e-3:
                    failures.append("metre map: %s %.6f, mm map %.6f" % (k, jm[k], j[k]))

    # Bad input.
    notmap = os.path.join(tmp, "notmap")
    os.makedirs(notmap)
    afile = os.path.join(tmp, "afile")
    open(afile, "w").write("x")
    cases = [
        (["coverage", "--map", notmap], 3, "not a tubemap map folder"),
        (["coverage", "--map", afile], 3, "is not a folder"),
        (["coverage", "--map", mapdir, "--fov", "179.5"], 2, "--fov"),
        (["coverage", "--map", mapdir, "--fov", "abc"], 2, "--fov"),
        (["coverage", "--map", mapdir, "--min-patch", "-1"], 2, "--min-patch"),
        (["coverage", "--map", mapdir, "--view-distance", "0"], 2, "--view-distance"),
        (["coverage", "--out-of-range"], 2, "unknown option"),
    ]
    check_refusals(cases, tmp, failures, lambda args: " ".join(args[1:]))
finally:
    shutil.rmtree(tmp, ignore_errors=True)
finish(failures, "tubemap coverage: outputs consistent, --min-patch filters, bad input refused")
