# tubemap-test: render
"""Examples/Cxx/TubeMapViewer (built in the tree as $TUBEMAP_BIN/TubeMapViewer) builds the whole
pipeline and shows the map beside the 3D surface: rendered offscreen to a PNG, both halves of
the window have content (pixels other than the background), the map half shows the map's
colours; the polyps are placed on the map; bad arguments exit 2 with one line."""
import os
import subprocess
import tempfile

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy
from tubemap_testing import check, real_colon

viewer = os.path.join(os.environ["TUBEMAP_BIN"], "TubeMapViewer")
check(os.path.exists(viewer), "the viewer is built (%s)" % viewer)
runs = [("phantom", ["--rings", "4", "--ring-vertices", "32", "--volume-spacing", "1.5"])]
colon = real_colon("only the phantom is shown")
if colon:
    runs.append(("real colon", ["--mesh", colon[0], "--centerline", colon[1]]))
background = np.array([0.1, 0.1, 0.12]) * 255

with tempfile.TemporaryDirectory() as tmp:
    for name, extra in runs:
        png = os.path.join(tmp, "viewer.png")
        res = subprocess.run([viewer, "--offscreen", png, "--size", "1000x500", "--resolution", "512"] + extra,
                             capture_output=True, text=True, timeout=300)
        check(res.returncode == 0, "%s: the viewer runs (%s)" % (name, res.stderr.strip()[-300:]))
        r = vtk.vtkPNGReader()
        r.SetFileName(png)
        r.Update()
        img = r.GetOutput()
        w, h = img.GetDimensions()[:2]
        check((w, h) == (1000, 500), "%s: the window image is 1000x500 (%dx%d)" % (name, w, h))
        px = vtk_to_numpy(img.GetPointData().GetScalars())[:, :3].reshape(h, w, 3).astype(float)
        content = np.abs(px - background).max(axis=2) > 12
        left, right = content[:, : w // 2].mean(), content[:, w // 2:].mean()
        check(left > 0.05, "%s: the 3D half has content (%.1f %% of its pixels)" % (name, 100 * left))
        check(right > 0.05, "%s: the map half has content (%.1f %% of its pixels)" % (name, 100 * right))
        # The map half shows the map's wall colour (reddish: red above blue), not just markers.
        rp = px[:, w // 2:][content[:, w // 2:]]
        check((rp[:, 0] > rp[:, 2] + 20).mean() > 0.5, "%s: the map half is wall-coloured" % name)
        if name == "phantom":
            placed = [l for l in res.stdout.splitlines() if l.startswith("polyp ")]
            check(len(placed) == 3, "phantom: the three polyps are placed on the map (%s)" % placed)

    res = subprocess.run([viewer, "--mesh", "only.vtk"], capture_output=True, text=True)
    lines = [l for l in res.stderr.splitlines() if l.strip()]
    check(res.returncode == 2 and lines[0].startswith("TubeMapViewer: error:"),
          "--mesh without --centerline: exit 2 with a message (%r)" % res.stderr.strip()[:120])
    res = subprocess.run([viewer, "--mesh", "/nonexistent.vtk", "--centerline", "/nonexistent.json",
                          "--offscreen", os.path.join(tmp, "x.png")], capture_output=True, text=True)
    lines = [l for l in res.stderr.splitlines() if l.strip()]
    check(res.returncode == 1 and len(lines) == 1 and "nonexistent" in lines[0],
          "a missing mesh: exit 1, one line naming the file (%r)" % res.stderr.strip()[:200])
