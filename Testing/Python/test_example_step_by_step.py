"""Examples/Python/step_by_step.py builds the map filter by filter and writes every intermediate;
its DIR/map.vtp equals `tubemap map`'s map.vtp for the same mesh and centerline (same points,
same point and cell arrays, bit for bit): on the phantom's surface and centerline (written to
files first), and on the real 20k colon with its midline JSON when ../shared/data has it. A
missing input file is one clear error line and a non-zero exit."""
import json
import os
import subprocess
import sys
import tempfile

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy
import tubemap

from tubemap_testing import check, read_polydata, real_colon

script = os.path.join(os.environ["TUBEMAP_SOURCE_DIR"], "Examples", "Python", "step_by_step.py")
cli = os.path.join(os.environ["TUBEMAP_BIN"], "tubemap")
check(os.path.exists(cli), "the tubemap command is built (%s)" % cli)


def same_map(name, a, b):
    check(a.GetNumberOfPoints() == b.GetNumberOfPoints() > 1000 and a.GetNumberOfCells() == b.GetNumberOfCells(),
          "%s: map.vtp has the CLI's %d points and %d triangles" % (name, b.GetNumberOfPoints(), b.GetNumberOfCells()))
    check(np.array_equal(vtk_to_numpy(a.GetPoints().GetData()), vtk_to_numpy(b.GetPoints().GetData())),
          "%s: map.vtp's points equal the CLI's bit for bit" % name)
    for attr in ("GetPointData", "GetCellData"):
        da, db = getattr(a, attr)(), getattr(b, attr)()
        names = sorted(db.GetArrayName(i) for i in range(db.GetNumberOfArrays()))
        check(sorted(da.GetArrayName(i) for i in range(da.GetNumberOfArrays())) == names,
              "%s: map.vtp has the CLI's %s arrays %s" % (name, attr[3:], names))
        for n in names:
            check(np.array_equal(vtk_to_numpy(da.GetArray(n)), vtk_to_numpy(db.GetArray(n))),
                  "%s: %s equals the CLI's bit for bit" % (name, n))


with tempfile.TemporaryDirectory() as tmp:
    phantom = tubemap.vtkTubeMapColonPhantomSource()
    phantom.SetGenerateVolume(False)
    phantom.Update()
    files = {}
    for what, port in (("surface", phantom.SurfacePort), ("centerline", phantom.CenterlinePort)):
        files[what] = os.path.join(tmp, what + ".vtp")
        w = vtk.vtkXMLPolyDataWriter()
        w.SetInputData(phantom.GetOutput(port))
        w.SetFileName(files[what])
        w.Write()
    runs = [("phantom", files["surface"], files["centerline"])]
    colon = real_colon("only the phantom is compared")
    if colon:
        runs.append(("real colon",) + colon)

    for name, mesh, centerline in runs:
        out = os.path.join(tmp, name.replace(" ", "_"))
        res = subprocess.run([sys.executable, script, "--mesh", mesh, "--centerline", centerline, "--out", out],
                             capture_output=True, text=True)
        check(res.returncode == 0, "%s: the example runs (%s)" % (name, res.stderr.strip()[-300:]))
        rep = json.loads(res.stdout.strip().splitlines()[-1])
        for f in rep["files"]:
            d = read_polydata(os.path.join(out, f))
            check(d.GetNumberOfPoints() > 0, "%s: %s is written (%d points)" % (name, f, d.GetNumberOfPoints()))
        check(len(rep["files"]) >= 14 and "surface_rectangle.vtp" in rep["files"] and "deformed_target.vtp" in rep["files"],
              "%s: every intermediate is written (%d files)" % (name, len(rep["files"])))
        cli_out = os.path.join(tmp, name.replace(" ", "_") + "_cli")
        res = subprocess.run([cli, "map", "--mesh", mesh, "--centerline", centerline, "--out", cli_out,
                              "--no-render", "--quiet"], capture_output=True, text=True)
        check(res.returncode == 0, "%s: tubemap map runs (%s)" % (name, res.stderr.strip()[-300:]))
        same_map(name, read_polydata(os.path.join(out, "map.vtp")), read_polydata(os.path.join(cli_out, "map.vtp")))

    res = subprocess.run([sys.executable, script, "--mesh", "/nonexistent.vtp", "--centerline", files["centerline"],
                          "--out", os.path.join(tmp, "bad")], capture_output=True, text=True)
    lines = [l for l in res.stderr.splitlines() if l.strip()]
    check(res.returncode != 0 and len(lines) == 1 and "does not exist" in lines[0],
          "a missing mesh is one error line naming it (%r)" % res.stderr.strip())
    check(not os.path.exists(os.path.join(tmp, "bad")), "nothing is written for a missing input")
