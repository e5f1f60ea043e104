"""The threaded CT stages give the serial results (issue 21). On the coarse phantom's DICOM series:
the reader's slices decoded on 1 and on 3 threads are the same voxels, origin, spacing and
direction; `tubemap map --dicom`, which runs the surface and the centerline at once on two
threads, writes the same surface (points and faces) and the same centerline (points, Radius,
ArcLength) as the three filters run one after the other in this process, and its report has
each stage's seconds plus their wall time together (surface_and_centerline_total); with
--threads 1 they run one after the other, with the same files."""
import json
import os
import subprocess
import sys
import tempfile

import numpy as np
import vtk
import tubemap
from vtk.util.numpy_support import vtk_to_numpy
from tubemap_testing import check, imaging_chain, read_polydata

tool = os.path.join(os.environ["TUBEMAP_BIN"], "tubemap")
FACES = 10000

READ = r"""
import hashlib, sys, tubemap
from vtk.util.numpy_support import vtk_to_numpy
r = tubemap.vtkTubeMapDICOMSeriesReader(); r.SetDirectoryName(sys.argv[1]); r.Update(); o = r.GetOutput()
m = o.GetDirectionMatrix()
print(hashlib.sha1(vtk_to_numpy(o.GetPointData().GetScalars()).tobytes()).hexdigest(), o.GetDimensions(),
      o.GetOrigin(), o.GetSpacing(), [m.GetElement(i, j) for i in range(3) for j in range(3)])
"""


def read_with_threads(dicom, threads):
    env = dict(os.environ, VTK_SMP_MAX_THREADS=str(threads))
    res = subprocess.run([sys.executable, "-c", READ, dicom], capture_output=True, text=True, env=env)
    check(res.returncode == 0, "the reader runs on %d thread(s) (%s)" % (threads, res.stderr.strip()[-300:]))
    return res.stdout.strip()


with tempfile.TemporaryDirectory() as tmp:
    ph = os.path.join(tmp, "phantom")
    res = subprocess.run([tool, "phantom", "--out", ph, "--seed", "2", "--spacing", "1.5", "--rings", "6",
                          "--ring-vertices", "16", "--quiet"], capture_output=True, text=True)
    check(res.returncode == 0, "coarse phantom written (%s)" % res.stderr.strip())
    dicom = os.path.join(ph, "dicom")

    one, three = read_with_threads(dicom, 1), read_with_threads(dicom, 3)
    check(one == three and len(one) > 40,
          "slices decoded on 1 and 3 threads: the same voxels and geometry (%s)" % one[:60])

    out = os.path.join(tmp, "map")
    res = subprocess.run([tool, "map", "--dicom", dicom, "--out", out, "--faces", str(FACES), "--no-render",
                          "--quiet"], capture_output=True, text=True)
    check(res.returncode == 0, "tubemap map --dicom runs (%s)" % res.stderr.strip())
    rep = json.load(open(os.path.join(out, "report.json")))
    st = rep["stages"]
    check(all(k in st for k in ("surface", "centerline", "surface_and_centerline_total")),
          "report stages have surface, centerline and surface_and_centerline_total (%s)" % sorted(st))
    check(st["surface_and_centerline_total"] >= 0.99 * max(st["surface"], st["centerline"]),
          "the pair's wall time (%.2f s) covers each stage (%.2f, %.2f s)"
          % (st["surface_and_centerline_total"], st["surface"], st["centerline"]))
    check(sorted(rep["stage_peak_mib"]) == sorted(st), "stage_peak_mib has the same stages")

    # The same stages one after the other in this process.
    reader = tubemap.vtkTubeMapDICOMSeriesReader()
    reader.SetDirectoryName(dicom)
    _, surface, line = imaging_chain(port=reader.GetOutputPort(), target_faces=FACES)
    surface.Update()
    line.Update()

    def same(a, b):
        return a.shape == b.shape and np.array_equal(a, b)

    cli_surface = read_polydata(os.path.join(out, "surface.vtp"))
    ser_surface = surface.GetOutput()
    check(same(vtk_to_numpy(cli_surface.GetPoints().GetData()).astype(np.float64),
               vtk_to_numpy(ser_surface.GetPoints().GetData()).astype(np.float64))
          and same(vtk_to_numpy(cli_surface.GetPolys().GetConnectivityArray()),
                   vtk_to_numpy(ser_surface.GetPolys().GetConnectivityArray())),
          "the concurrent surface is the serial one (%d points, %d faces)"
          % (ser_surface.GetNumberOfPoints(), ser_surface.GetNumberOfPolys()))
    cli_line = read_polydata(os.path.join(out, "centerline.vtp"))
    ser_line = line.GetOutput()
    check(same(vtk_to_numpy(cli_line.GetPoints().GetData()).astype(np.float64),
               vtk_to_numpy(ser_line.GetPoints().GetData()).astype(np.float64)),
          "the concurrent centerline is the serial one (%d points)" % ser_line.GetNumberOfPoints())
    for name in ("Radius", "ArcLength"):
        check(same(vtk_to_numpy(cli_line.GetPointData().GetArray(name)),
                   vtk_to_numpy(ser_line.GetPointData().GetArray(name))),
              "the centerline's %s is the serial one" % name)

    # --threads 1: one after the other, the same files.
    out1 = os.path.join(tmp, "map1")
    res = subprocess.run([tool, "map", "--dicom", dicom, "--out", out1, "--faces", str(FACES), "--no-render",
                          "--quiet", "--threads", "1"], capture_output=True, text=True)
    check(res.returncode == 0, "tubemap map --dicom --threads 1 runs (%s)" % res.stderr.strip())
    st1 = json.load(open(os.path.join(out1, "report.json")))["stages"]
    check("surface_and_centerline_total" not in st1 and "surface" in st1 and "centerline" in st1,
          "--threads 1 runs the surface and the centerline one after the other (%s)" % sorted(st1))
    one_surface = read_polydata(os.path.join(out1, "surface.vtp"))
    one_line = read_polydata(os.path.join(out1, "centerline.vtp"))
    check(same(vtk_to_numpy(one_surface.GetPoints().GetData()), vtk_to_numpy(cli_surface.GetPoints().GetData()))
          and same(vtk_to_numpy(one_line.GetPoints().GetData()), vtk_to_numpy(cli_line.GetPoints().GetData())),
          "--threads 1 writes the same surface points and centerline")
