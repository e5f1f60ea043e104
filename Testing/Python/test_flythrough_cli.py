"""`tubemap flythrough` (issue 23, item 1) on the default phantom's map folder: both paths are
written, every camera is on the centerline, at least 1 mm from the wall, with unit orthogonal
direction and up, turning by at most --max-turn degrees per mm, and retrograde is antegrade
reversed; bad input is refused with one error line and nothing written."""
import os
import shutil
import sys
import tempfile

import numpy as np
from vtk.util.numpy_support import vtk_to_numpy

from tubemap_reading_testing import camera_path, check_refusals, phantom_map, tubemap
from tubemap_testing import distances_to_polyline, finish, read_polydata

tmp = tempfile.mkdtemp(prefix="tubemap-flythrough-")
failures = []
try:
    ph, mapdir = phantom_map(tmp)
    line = vtk_to_numpy(read_polydata(os.path.join(ph, "centerline.vtp")).GetPoints().GetData()).astype(np.float64)
    out = os.path.join(tmp, "fly")
    rc, lines, secs = tubemap(["flythrough", "--map", mapdir, "--out", out, "--max-turn", "2", "--step", "0.5"])
    if rc != 0:
        failures.append("flythrough exit %d: %r" % (rc, lines))
    else:
        print("flythrough in %.1f s: %s" % (secs, lines))
        paths = {}
        for name in ("antegrade", "retrograde"):
            pts, d, up, fov, arc, clear = paths[name] = camera_path(os.path.join(out, name + ".vtp"))
            n = len(pts)
            if n < 1000:
                failures.append("%s: %d cameras for a %.0f mm centerline" % (name, n, arc.max()))
            if np.abs(np.linalg.norm(d, axis=1) - 1).max() > 1e-9 or np.abs(np.linalg.norm(up, axis=1) - 1).max() > 1e-9:
                failures.append("%s: directions or ups not unit" % name)
            if np.abs((d * up).sum(1)).max() > 1e-9:
                failures.append("%s: up not perpendicular to the view direction" % name)
            turn = np.degrees(np.arccos(np.clip((d[1:] * d[:-1]).sum(1), -1, 1)))
            step = np.linalg.norm(pts[1:] - pts[:-1], axis=1)
            print("%s: %d cameras, largest turn %.3f deg per step (bound %.3f), step <= %.3f mm, "
                  "clearance >= %.2f mm" % (name, n, turn.max(), 2 * 0.5, step.max(), clear.min()))
            if turn.max() > 2 * 0.5 * (1 + 1e-9):
                failures.append("%s: turn %.4f deg in one 0.5 mm step (bound 1)" % (name, turn.max()))
            if step.max() > 0.5 + 1e-9:
                failures.append("%s: step %.3f mm" % (name, step.max()))
            if distances_to_polyline(pts, line).max() > 1e-6:
                failures.append("%s: a camera is off the centerline" % name)
            if clear.min() < 1.0:
                failures.append("%s: clearance %.3f mm < 1 mm" % (name, clear.min()))
            if not np.all(fov == 90):
                failures.append("%s: field of view %s, expected 90" % (name, np.unique(fov)))
        a, r = paths["antegrade"], paths["retrograde"]
        if len(a[0]) == len(r[0]):
            if np.abs(a[0] - r[0][::-1]).max() > 1e-6 or np.abs(a[4] - r[4][::-1]).max() > 1e-6:
                failures.append("retrograde positions are not antegrade's reversed")
            # On the straight parts the two directions look opposite ways.
            opposite = ((a[1] * r[1][::-1]).sum(1) < -0.5).mean()
            print("opposite view directions at %.0f %% of positions" % (100 * opposite))
            if opposite < 0.8:
                failures.append("retrograde looks the other way at only %.0f %% of positions" % (100 * opposite))
        else:
            failures.append("antegrade %d and retrograde %d cameras" % (len(a[0]), len(r[0])))

    # Where the centerline comes from: DIR/centerline.vtp first (a CT run's folder), else
    # report.json's input.centerline, a relative path tried relative to DIR.
    if rc == 0:
        ct_like = os.path.join(tmp, "ctlike")
        os.makedirs(ct_like)
        shutil.copy(os.path.join(mapdir, "map.vtp"), ct_like)
        shutil.copy(os.path.join(ph, "centerline.vtp"), ct_like)
        rel = os.path.join(tmp, "rel")
        os.makedirs(os.path.join(rel, "in"))
        shutil.copy(os.path.join(mapdir, "map.vtp"), rel)
        shutil.copy(os.path.join(ph, "centerline.vtp"), os.path.join(rel, "in", "c.vtp"))
        open(os.path.join(rel, "report.json"), "w").write('{"input": {"centerline": "in/c.vtp"}}')
        for folder in (ct_like, rel):
            o = os.path.join(tmp, "fly-" + os.path.basename(folder))
            rc2, lines2, _ = tubemap(["flythrough", "--map", folder, "--out", o, "--quiet", "--max-turn", "2", "--step", "0.5"])
            if rc2 != 0 or lines2:
                failures.append("%s: exit %d %r" % (os.path.basename(folder), rc2, lines2))
            elif np.abs(camera_path(os.path.join(o, "antegrade.vtp"))[0] - paths["antegrade"][0]).max() > 1e-9:
                failures.append("%s: other cameras than from report.json's centerline" % os.path.basename(folder))
            else:
                print("ok: the centerline of %s found" % os.path.basename(folder))

    # Bad input (catalogue conventions).
    notmap = os.path.join(tmp, "notmap")
    os.makedirs(notmap)
    broken = os.path.join(tmp, "broken")
    os.makedirs(broken)
    open(os.path.join(broken, "map.vtp"), "w").write("not a vtp file\n")
    lost = os.path.join(tmp, "lost")
    os.makedirs(lost)
    shutil.copy(os.path.join(mapdir, "map.vtp"), lost)
    open(os.path.join(lost, "report.json"), "w").write('{"input": {"centerline": "/nonexistent/c.vtp"}}')
    afile = os.path.join(tmp, "afile")
    open(afile, "w").write("x")
    cases = [
        (["flythrough", "--map", os.path.join(tmp, "nothing")], 3, "is not a folder"),
        (["flythrough", "--map", notmap], 3, "not a tubemap map folder"),
        (["flythrough", "--map", broken], 3, "cannot read"),
        (["flythrough", "--map", lost], 3, "is missing"),
        (["flythrough", "--map", mapdir, "--fov", "180"], 2, "--fov"),
        (["flythrough", "--map", mapdir, "--fov", "0"], 2, "--fov"),
        (["flythrough", "--map", mapdir, "--step", "0"], 2, "--step"),
        (["flythrough", "--map", mapdir, "--frobnicate", "1"], 2, "unknown option"),
        (["flythrough"], 2, "needs --map"),
    ]
    check_refusals(cases, tmp, failures, lambda args: " ".join(args[1:3]) or args[0])
    rc, lines, _ = tubemap(["flythrough", "--map", mapdir, "--out", os.path.join(afile, "x"), "--quiet"])
    if rc != 3 or len(lines) != 1 or not lines[0].startswith("tubemap: error: "):
        failures.append("--out under a file: exit %d %r" % (rc, lines))
finally:
    shutil.rmtree(tmp, ignore_errors=True)
finish(failures, "tubemap flythrough: paths on the centerline, smooth, clear of the wall; bad input refused")
