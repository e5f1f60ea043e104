"""`tubemap flythrough --frames N` (issue 23, the optional endoluminal views): on the phantom
with its CT (coarse, 1.5 mm voxels) N views per direction are written, evenly spaced along each
path, of --frame-size pixels, showing the lit wall (most pixels hit it; the shading varies, except at a path's end: the
camera at the centre of the phantom's spherical end sees it face-on everywhere);
without a CT in the map folder, or with a bad --frame-size, it is refused and nothing written."""
import os
import shutil
import tempfile

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

from tubemap_reading_testing import check_refusals, phantom_map, tubemap
from tubemap_testing import finish

tmp = tempfile.mkdtemp(prefix="tubemap-frames-")
failures = []
try:
    ph = os.path.join(tmp, "ph")
    rc, lines, _ = tubemap(["phantom", "--out", ph, "--spacing", "1.5", "--quiet"])
    assert rc == 0, lines
    mapdir = os.path.join(tmp, "map")
    rc, lines, _ = tubemap(["map", "--mesh", os.path.join(ph, "surface.vtp"), "--centerline",
                            os.path.join(ph, "centerline.vtp"), "--dicom", os.path.join(ph, "dicom"),
                            "--out", mapdir, "--quiet", "--no-render"])
    assert rc == 0, lines
    out = os.path.join(tmp, "fly")
    rc, lines, secs = tubemap(["flythrough", "--map", mapdir, "--out", out, "--frames", "3", "--frame-size", "96"])
    print("flythrough --frames 3 in %.1f s: %s" % (secs, lines))
    names = sorted(os.listdir(out)) if rc == 0 else []
    pngs = [n for n in names if n.endswith(".png")]
    if rc != 0 or len(pngs) != 6:
        failures.append("exit %d, files %s" % (rc, names))
    for n in pngs:
        r = vtk.vtkPNGReader()
        r.SetFileName(os.path.join(out, n))
        r.Update()
        dims = r.GetOutput().GetDimensions()
        img = vtk_to_numpy(r.GetOutput().GetPointData().GetScalars()).reshape(-1, 4).astype(float)
        lit = (img[:, :3].sum(1) > 0).mean()
        spread = img[img[:, 0] > 0, 0].std() if lit > 0 else 0
        print("%s: %s, %.0f %% of pixels on the wall, red spread %.1f" % (n, dims[:2], 100 * lit, spread))
        if dims[:2] != (96, 96):
            failures.append("%s is %s, expected 96 x 96" % (n, dims[:2]))
        if lit < 0.6:
            failures.append("%s: %.0f %% of pixels on the wall: not an endoluminal view" % (n, 100 * lit))
        # The shading varies with the wall's angle to the rays; not at the paths' last cameras,
        # which sit at the centre of the phantom's spherical ends (every ray meets it face-on).
        last = n.endswith("_%04d.png" % max(int(m[-8:-4]) for m in pngs if m[:3] == n[:3]))
        if not last and spread < 5:
            failures.append("%s: shading spread %.1f: a flat picture" % (n, spread))
    for n in ("antegrade_0000.png", "retrograde_0000.png"):
        if n not in pngs:
            failures.append("%s missing: the first camera of each path is a frame" % n)
    # Refusals.
    _, nodicom = phantom_map(os.path.join(tmp, "noct"))
    check_refusals([
        (["flythrough", "--map", nodicom, "--frames", "2"], 3, "names none"),
        (["flythrough", "--map", mapdir, "--frames", "2", "--frame-size", "10"], 2, "--frame-size"),
        (["flythrough", "--map", mapdir, "--frames", "-1"], 2, "--frames")],
        tmp, failures, lambda args: " ".join(args[3:]))
finally:
    shutil.rmtree(tmp, ignore_errors=True)
finish(failures, "tubemap flythrough --frames: endoluminal views through the CT; refusals")
