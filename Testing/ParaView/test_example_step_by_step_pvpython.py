# tubemap-test: render
# Examples/ParaView/step_by_step_pvpython.py builds the step chain as ParaView proxies and draws
# six intermediates in a 3 x 2 grid: the picture is written at 1500 x 800, and every one of its
# six cells shows something (at least 2 % of its pixels differ from the white background).
import os
import runpy
import sys
import tempfile

import numpy as np
from vtkmodules.vtkIOImage import vtkPNGReader
from vtk.util.numpy_support import vtk_to_numpy


def check(cond, msg):
    print(("ok: " if cond else "FAIL: ") + msg)
    if not cond:
        sys.exit(1)


script = os.path.join(os.environ["TUBEMAP_SOURCE_DIR"], "Examples", "ParaView", "step_by_step_pvpython.py")
with tempfile.TemporaryDirectory() as tmp:
    png = os.path.join(tmp, "steps.png")
    sys.argv = [script, "--out", png]
    runpy.run_path(script, run_name="__main__")
    check(os.path.exists(png), "the picture is written")
    r = vtkPNGReader()
    r.SetFileName(png)
    r.Update()
    img = r.GetOutput()
    w, h, _ = img.GetDimensions()
    check((w, h) == (1500, 800), "1500 x 800 pixels (%d x %d)" % (w, h))
    px = vtk_to_numpy(img.GetPointData().GetScalars())[:, :3].reshape(h, w, 3).astype(int)
    for row in range(2):
        for col in range(3):
            cell = px[row * h // 2 + 5:(row + 1) * h // 2 - 5, col * w // 3 + 5:(col + 1) * w // 3 - 5]
            drawn = (np.abs(cell - 255).sum(axis=2) > 30).mean()
            check(drawn > 0.02, "cell %d,%d shows its intermediate (%.0f %% drawn)" % (row, col, 100 * drawn))
