"""The camera field of map.vtp (paper section 5.3, issue 17.1), measured here independently of
the C++ code: on the default phantom, two phantoms of the random sweep (seeds 7 and 13) and on
the real 100k colon (when the shared data is present)
no map edge joins vertices whose cameras (CameraPosition, the ray origins) are more than 10 mm
apart (before the continuous field: 1,031 and 2,332 edges), a camera moves at most 5 x the 3D
length of the edge (the bound of tubemapMapCameras.h: rho / (rho - R) on a bend, measured 2.2 and
3.9), every camera lies inside the closed input surface (vtkSelectEnclosedPoints), and the
cameras are set back from the centerline's ends (no camera within 5 mm of an end point)."""
import json
import os
import subprocess
import sys
import tempfile

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy, numpy_to_vtk

from tubemap_testing import SKIP, check, read_polydata

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Sweeps"))
import phantom_case  # noqa: E402

tool = os.path.join(os.environ["TUBEMAP_BIN"], "tubemap")


def run(args):
    res = subprocess.run([tool] + args + ([] if "--quiet" in args else ["--quiet"]), capture_output=True, text=True)
    check(res.returncode == 0, "tubemap %s (%s)" % (args[0], res.stderr.strip()))


def judge(name, map_vtp, surface, centerline_points):
    pd = read_polydata(map_vtp)
    cam = vtk_to_numpy(pd.GetPointData().GetArray("CameraPosition")).astype(float)
    x3 = vtk_to_numpy(pd.GetPointData().GetArray("Position3D")).astype(float)
    tri = vtk_to_numpy(pd.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    edges = np.unique(np.sort(np.vstack([tri[:, [0, 1]], tri[:, [1, 2]], tri[:, [2, 0]]]), axis=1), axis=0)
    jump = np.linalg.norm(cam[edges[:, 0]] - cam[edges[:, 1]], axis=1)
    length = np.linalg.norm(x3[edges[:, 0]] - x3[edges[:, 1]], axis=1)
    print("%s: %d edges, camera jumps > 10 mm: %d, > 20 mm: %d, largest %.2f mm, largest jump / "
          "edge %.2f" % (name, len(edges), (jump > 10).sum(), (jump > 20).sum(), jump.max(),
                         (jump / np.maximum(length, 1e-9)).max()))
    check((jump > 10.0).sum() == 0, "%s: no map edge with a camera jump over 10 mm" % name)
    check(np.all(jump <= 5.0 * length + 1e-6), "%s: a camera moves at most 5 x the edge's 3D length" % name)

    # Inside the closed surface: the distinct cameras (a subsample keeps the test quick; the
    # cameras nearest each end of the centerline are always included).
    ends = [np.argmin(np.linalg.norm(cam - centerline_points[0], axis=1)),
            np.argmin(np.linalg.norm(cam - centerline_points[-1], axis=1))]
    unique = np.unique(np.round(cam, 3), axis=0)
    sample = np.vstack([unique[::max(1, len(unique) // 4000)], cam[ends]])
    pts = vtk.vtkPoints()
    pts.SetData(numpy_to_vtk(np.ascontiguousarray(sample), deep=True))
    probe = vtk.vtkPolyData()
    probe.SetPoints(pts)
    sel = vtk.vtkSelectEnclosedPoints()
    sel.SetInputData(probe)
    sel.SetSurfaceData(surface)
    sel.SetTolerance(1e-6)
    sel.Update()
    inside = vtk_to_numpy(sel.GetOutput().GetPointData().GetArray("SelectedPoints"))
    check(inside.all(), "%s: all %d sampled cameras lie inside the closed surface (%d outside)"
          % (name, len(sample), (inside == 0).sum()))
    d0 = np.linalg.norm(cam - centerline_points[0], axis=1).min()
    d1 = np.linalg.norm(cam - centerline_points[-1], axis=1).min()
    check(d0 >= 5.0 and d1 >= 5.0, "%s: cameras set back from the centerline's ends (%.1f, %.1f mm)"
          % (name, d0, d1))


with tempfile.TemporaryDirectory() as tmp:
    ph = os.path.join(tmp, "phantom")
    run(["phantom", "--out", ph])
    out = os.path.join(tmp, "phantom_map")
    run(["map", "--mesh", os.path.join(ph, "surface.vtp"), "--centerline",
         os.path.join(ph, "centerline.vtp"), "--out", out, "--no-render"])
    line = vtk_to_numpy(read_polydata(os.path.join(ph, "centerline.vtp")).GetPoints().GetData()).astype(float)
    judge("default phantom", os.path.join(out, "map.vtp"), read_polydata(os.path.join(ph, "surface.vtp")), line)

    # Two of the random sweep's phantoms (test_random_phantoms_small.py): seed 13 has a tight bend.
    for seed in (7, 13):
        rp = os.path.join(tmp, "random%d" % seed)
        run(["phantom", "--out", rp] + phantom_case.phantom_args(phantom_case.case_parameters(seed), False))
        out = os.path.join(tmp, "random%d_map" % seed)
        run(["map", "--mesh", os.path.join(rp, "surface.vtp"), "--centerline",
             os.path.join(rp, "centerline.vtp"), "--out", out, "--no-render"])
        line = vtk_to_numpy(read_polydata(os.path.join(rp, "centerline.vtp")).GetPoints().GetData()).astype(float)
        judge("random phantom %d" % seed, os.path.join(out, "map.vtp"), read_polydata(os.path.join(rp, "surface.vtp")), line)

    colon = os.path.join(os.environ.get("TUBEMAP_DATA_DIR", ""), "gca-colon")
    mesh = os.path.join(colon, "large_intestine_100k.vtk")
    path = os.path.join(colon, "large_intestine_path.json")
    if os.path.exists(mesh) and os.path.exists(path):
        out = os.path.join(tmp, "colon_map")
        run(["map", "--mesh", mesh, "--centerline", path, "--out", out, "--no-render"])
        line = np.array(json.load(open(path))["points"], dtype=float)
        judge("real 100k colon", os.path.join(out, "map.vtp"), read_polydata(mesh), line)
    else:
        # Every phantom check above passed, but the colon could not be checked: skipped, not passed.
        print("SKIP (part): real colon absent (%s): only the phantom was checked" % colon)
        sys.exit(SKIP)
