"""Helpers of the reading commands' tests (tubemap flythrough, tubemap coverage; issue 23): the
default phantom's map folder, the camera paths as arrays, and the bad-input refusal check of the
catalogue's conventions (exit code, one "tubemap: error:" line with a phrase, nothing in --out,
a time bound)."""
import os
import subprocess
import time

import numpy as np
from vtk.util.numpy_support import vtk_to_numpy

from tubemap_testing import read_polydata

TOOL = os.path.join(os.environ["TUBEMAP_BIN"], "tubemap")
TIMEOUT = 300


def tubemap(args, timeout=TIMEOUT):
    """Runs the CLI; returns (exit code, non-empty stderr lines, seconds). A signal or a hang
    raises AssertionError."""
    t0 = time.time()
    res = subprocess.run([TOOL] + args, capture_output=True, text=True, timeout=timeout)
    assert res.returncode >= 0, "crash: signal %d: %s" % (-res.returncode, res.stderr[-500:])
    return res.returncode, [l for l in res.stderr.splitlines() if l.strip()], time.time() - t0


def phantom_map(tmp):
    """`tubemap phantom` (default options, no CT) then `tubemap map` of it: the map folder."""
    ph, out = os.path.join(tmp, "phantom"), os.path.join(tmp, "map")
    rc, lines, _ = tubemap(["phantom", "--out", ph, "--no-dicom", "--quiet"])
    assert rc == 0, "phantom: %r" % lines
    rc, lines, secs = tubemap(["map", "--mesh", os.path.join(ph, "surface.vtp"), "--centerline",
                               os.path.join(ph, "centerline.vtp"), "--out", out, "--quiet", "--no-render"])
    assert rc == 0, "map: %r" % lines
    print("phantom map in %.1f s" % secs)
    return ph, out


def camera_path(path):
    """(positions, directions, ups, fov, arc length, clearance) of a fly-through .vtp."""
    pd = read_polydata(path)
    a = lambda n: vtk_to_numpy(pd.GetPointData().GetArray(n)).astype(np.float64)
    pts = vtk_to_numpy(pd.GetPoints().GetData()).astype(np.float64)
    return (pts, a("CameraDirection"), a("CameraUp"), a("CameraFieldOfView"), a("ArcLength"),
            a("CameraClearance"))


def refusal(args, out, code, phrase):
    """None when the run is refused as the catalogue requires, else what is wrong."""
    rc, lines, _ = tubemap(args + ["--out", out, "--quiet"], timeout=60)  # a hang guard only
    if rc != code:
        return "exit %d, expected %d: %r" % (rc, code, lines[-3:])
    if len(lines) != 1 or not lines[0].startswith("tubemap: error: "):
        return "not one 'tubemap: error:' line: %r" % lines[:4]
    if phrase.lower() not in lines[0].lower():
        return "the message lacks %r: %r" % (phrase, lines[0])
    if os.path.isdir(out) and os.listdir(out):
        return "files left in --out: %s" % sorted(os.listdir(out))
    print("  exit %d: %s" % (rc, lines[0]))
    return None


def check_refusals(cases, tmp, failures, label):
    """Runs each (args, exit code, phrase) case with its own --out under tmp (refusal above) and
    appends what is wrong to failures, each named by label(args)."""
    for k, (args, code, phrase) in enumerate(cases):
        why = refusal(args, os.path.join(tmp, "bad%d" % k), code, phrase)
        if why:
            failures.append("%s: %s" % (label(args), why))
