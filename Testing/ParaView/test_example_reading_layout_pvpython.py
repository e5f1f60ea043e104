# tubemap-test: render
# Examples/ParaView/reading_layout_pvpython.py (issue 23 item 4): the map, the endoluminal 3D
# view and the three CT planes in one ParaView layout, set to one map point through TubeMap Map
# Navigation. Run twice: at the middle map triangle, and at the second unseen patch (--patch 2,
# TubeMap Wall Coverage's UnseenPatches output). Each time: the picture is 1500 x 1000 and each of
# its 5 views shows something, the views differ; the 3D camera looks at the surface point; each
# plane's computed slice lies in its plane through the point (within half a voxel) and covers it,
# its view is centred on it; the surface point goes back to the map point (within 1 mm); with
# --patch, the point and the camera are the patch's.
import json
import os
import runpy
import sys
import tempfile

import numpy as np
import paraview.simple
from vtkmodules.vtkIOImage import vtkPNGReader
from vtk.util.numpy_support import vtk_to_numpy


def check(cond, msg):
    print(("ok: " if cond else "FAIL: ") + msg)
    if not cond:
        sys.exit(1)


def dist(a, b):
    return float(np.linalg.norm(np.asarray(a, float) - np.asarray(b, float)))


script = os.path.join(os.environ["TUBEMAP_SOURCE_DIR"], "Examples", "ParaView", "reading_layout_pvpython.py")
HALF_VOXEL = 0.75  # the example's phantom CT is at 1.5 mm
# The layout's cells as (x0, y0, x1, y1) fractions, y from the top (the PNG's row order here).
CELLS = {"map": (0, 0, 0.6, 0.5), "endoluminal": (0.6, 0, 1, 0.5), "axial": (0, 0.5, 1 / 3, 1),
         "coronal": (1 / 3, 0.5, 2 / 3, 1), "sagittal": (2 / 3, 0.5, 1, 1)}
with tempfile.TemporaryDirectory() as tmp:
    for name, extra in (("map point", []), ("patch 2", ["--patch", "2"])):
        png, state = os.path.join(tmp, "reading.png"), os.path.join(tmp, "state.json")
        sys.argv = [script, "--out", png, "--state", state, "--resolution", "512"] + extra
        runpy.run_path(script, run_name="__main__")
        paraview.simple.ResetSession()
        s = json.load(open(state))
        p = s["surface_point"]
        check(dist(s["camera"]["focal_point"], p) < 1e-6, "%s: the 3D camera looks at the surface point" % name)
        check(dist(s["camera"]["position"], p) > 1.0, "%s: from %.1f mm away" % (name, dist(s["camera"]["position"], p)))
        check(dist(s["map_marker"], s["map_point"]) < 1.0, "%s: the surface point goes back to the map point "
              "(%.2g mm)" % (name, dist(s["map_marker"], s["map_point"])))
        check(len(s["slices"]) == 3, "%s: three planes" % name)
        for sl in s["slices"]:
            b = sl["bounds"]
            inside = all(b[2 * i] - HALF_VOXEL <= p[i] <= b[2 * i + 1] + HALF_VOXEL for i in range(3))
            check(sl["points"] > 1000 and sl["max_distance_from_plane"] < HALF_VOXEL and inside,
                  "%s: the %s slice (%d points) lies in the plane through the point (%.2g mm) and covers it"
                  % (name, sl["name"], sl["points"], sl["max_distance_from_plane"]))
            check(dist(sl["camera_focal_point"], p) < HALF_VOXEL, "%s: the %s view is centred on the point"
                  % (name, sl["name"]))
        if extra:
            pa = s["patch"]
            check(pa is not None and pa["index"] == 1, "%s: the second patch of %d" % (name, pa["count"]))
            check(dist(p, pa["position_3d"]) < 1e-9 and dist(s["camera"]["position"], pa["camera_position"]) < 1e-9,
                  "%s: the point and the camera are the patch's" % name)
        r = vtkPNGReader()
        r.SetFileName(png)
        r.Update()
        img = r.GetOutput()
        w, h, _ = img.GetDimensions()
        check((w, h) == (1500, 1000), "%s: 1500 x 1000 pixels (%d x %d)" % (name, w, h))
        px = vtk_to_numpy(img.GetPointData().GetScalars())[:, :3].reshape(h, w, 3).astype(float)[::-1]
        bg = np.array([0.1, 0.1, 0.12]) * 255
        crops = {}
        for cell, (x0, y0, x1, y1) in CELLS.items():
            c = px[int(y0 * h) + 4:int(y1 * h) - 4, int(x0 * w) + 4:int(x1 * w) - 4]
            crops[cell] = c
            drawn = (np.abs(c - bg).max(axis=2) > 12).mean()
            check(drawn > 0.05, "%s: the %s view shows something (%.0f %% drawn)" % (name, cell, 100 * drawn))
        keys = list(crops)
        for i in range(len(keys)):
            for j in range(i + 1, len(keys)):
                a, b2 = crops[keys[i]], crops[keys[j]]
                hh, ww = min(a.shape[0], b2.shape[0]), min(a.shape[1], b2.shape[1])
                check(np.abs(a[:hh, :ww] - b2[:hh, :ww]).mean() > 3, "%s: the %s and %s views differ"
                      % (name, keys[i], keys[j]))
print("OK: the ParaView reading layout is set to one point in all five views")
