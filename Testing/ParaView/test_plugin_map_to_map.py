# pvbatch: the plugin's TubeMap Map Navigation in its Map To Map mode on the supine_map.vtp of
# `tubemap register` (one phantom prone pair, both sides mapped). Queried at the map's own
# vertices, it gives back each vertex's own correspondence (RegisteredMapPosition,
# RegisteredPosition3D: barycentric weights (1, 0, 0) at a vertex), and its points lie at the
# prone map's (u, v). The numbers behind the correspondence: Testing/Python/test_register_maps.py.
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np
from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager
from vtk.util.numpy_support import vtk_to_numpy

LoadPlugin(os.environ["TUBEMAP_PLUGIN"], remote=False, ns=globals())
TOOL = os.path.join(os.environ["TUBEMAP_BIN"], "tubemap")


def check(cond, msg):
    print(("ok: " if cond else "FAIL: ") + msg)
    if not cond:
        sys.exit(1)


tmp = tempfile.mkdtemp(prefix="tubemap-pv-m2m-")
try:
    run = lambda *a: subprocess.run([TOOL] + list(a) + ["--quiet"], check=True)
    run("phantom", "--out", os.path.join(tmp, "pair"), "--seed", "2", "--prone-pair", "--no-dicom")
    for side in ("supine", "prone"):
        d = os.path.join(tmp, "pair", side)
        run("map", "--mesh", os.path.join(d, "surface.vtp"), "--centerline", os.path.join(d, "centerline.vtp"),
            "--out", os.path.join(tmp, side))
    run("register", "--supine", os.path.join(tmp, "supine"), "--prone", os.path.join(tmp, "prone"),
        "--out", os.path.join(tmp, "reg"))

    reader = XMLPolyDataReader(FileName=[os.path.join(tmp, "reg", "supine_map.vtp")])
    nav = TubeMapMapNavigation(Input=reader, Points=reader)
    nav.Mode = "Map To Map"
    nav.UpdatePipeline()
    out = servermanager.Fetch(nav)
    inp = servermanager.Fetch(reader)
    n = inp.GetNumberOfPoints()
    check(out.GetNumberOfPoints() == n, "one output point per query (%d)" % n)
    a = lambda d, name: vtk_to_numpy(d.GetPointData().GetArray(name))
    ok = (a(out, "RegistrationValid") == 1) & (a(inp, "RegistrationValid") == 1)
    d3 = np.linalg.norm(a(out, "RegisteredPosition3D")[ok] - a(inp, "RegisteredPosition3D")[ok], axis=1)
    d2 = np.linalg.norm(a(out, "RegisteredMapPosition")[ok] - a(inp, "RegisteredMapPosition")[ok], axis=1)
    check(ok.mean() > 0.95, "%.4f of the vertices carried" % ok.mean())
    check(np.percentile(d3, 99) < 1e-6 and np.percentile(d2, 99) < 1e-6,
          "at its own vertices Map To Map gives their correspondence back (99th percentile %.2g mm in 3D, "
          "%.2g mm on the map)" % (np.percentile(d3, 99), np.percentile(d2, 99)))
    check(np.allclose(vtk_to_numpy(out.GetPoints().GetData())[ok][:, :2], a(out, "RegisteredMapPosition")[ok][:, :2]),
          "the output points lie at the prone map's (u, v)")
finally:
    shutil.rmtree(tmp, ignore_errors=True)
