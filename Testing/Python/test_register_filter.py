"""vtkTubeMapSupineProneRegistration (issue 22) on a phantom pair of `tubemap phantom
--prone-pair`: the supine polyps land within the issue's 5 mm (median) of the prone ones, every
supine vertex gets a predicted prone position close to its true one (ProneCorrespondence), two
different colons are flagged low confidence, and bad input is refused with a message that names
the problem and empty outputs."""
import os
import shutil
import subprocess
import tempfile

import numpy as np
import vtk
import tubemap
from vtk.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from tubemap_testing import ErrorCapture, check, read_polydata

TOOL = os.path.join(os.environ["TUBEMAP_BIN"], "tubemap")
tmp = tempfile.mkdtemp(prefix="tubemap-regfilter-")
try:
    for seed in (2, 3):
        subprocess.run([TOOL, "phantom", "--out", os.path.join(tmp, str(seed)), "--seed", str(seed),
                        "--prone-pair", "--no-dicom", "--quiet"], check=True)

    def scan(seed, side):
        d = os.path.join(tmp, str(seed), side)
        polyps = np.loadtxt(os.path.join(d, "polyps.csv"), delimiter=",", skiprows=1, ndmin=2)
        return (read_polydata(os.path.join(d, "surface.vtp")),
                read_polydata(os.path.join(d, "centerline.vtp")), polyps)

    def points(xyz):
        pd = vtk.vtkPolyData()
        p = vtk.vtkPoints()
        p.SetData(numpy_to_vtk(np.ascontiguousarray(xyz, dtype=float), deep=1))
        pd.SetPoints(p)
        return pd

    def register(sup, pro, pts=None):
        f = tubemap.vtkTubeMapSupineProneRegistration()
        for port, data in enumerate((sup[0], sup[1], pro[0], pro[1])):
            f.SetInputData(port, data)
        if pts is not None:
            f.SetPointsData(pts)
        f.Update()
        return f

    errors = ErrorCapture()
    s2, p2 = scan(2, "supine"), scan(2, "prone")
    f = register(s2, p2, points(s2[2][:, 2:5]))
    out = f.GetOutput(0)
    pred = out.GetPointData().GetArray("ProneRegisteredPosition")
    check(pred is not None and pred.GetNumberOfComponents() == 3
          and pred.GetNumberOfTuples() == s2[0].GetNumberOfPoints(),
          "every supine vertex has a 3-component ProneRegisteredPosition")
    truth = vtk_to_numpy(s2[0].GetPointData().GetArray("ProneCorrespondence"))
    dense = np.linalg.norm(vtk_to_numpy(pred) - truth, axis=1)
    check(np.mean(dense) < 3.0, "dense wall error mean %.2f mm, p95 %.2f mm (< 3 mm mean)"
          % (np.mean(dense), np.percentile(dense, 95)))
    fd = out.GetFieldData()
    check(fd.GetArray("Registration.LowConfidence").GetValue(0) == 0 and not f.GetLowConfidence(),
          "one colon is not flagged (fold + radius cost %.3f)" % fd.GetArray("Registration.FoldRadiusCost").GetValue(0))
    moved = vtk_to_numpy(f.GetOutput(1).GetPoints().GetData())
    err = np.linalg.norm(moved - p2[2][:, 2:5], axis=1)
    check(np.median(err) <= 5.0, "polyp errors %s mm (median <= 5)" % np.round(err, 2))
    sp = f.GetOutput(1).GetPointData().GetArray("SupinePosition")
    check(sp is not None and np.allclose(vtk_to_numpy(sp), s2[2][:, 2:5]),
          "the moved points keep their supine position (SupinePosition)")

    errors.clear()
    g = register(s2, scan(3, "prone"))
    check(g.GetLowConfidence() and "low-confidence" in errors.text(),
          "two different colons are flagged, with a warning (%r)" % errors.text().strip()[-120:])

    # Bad input: an empty prone centerline, a two-point centerline.
    errors.clear()
    b = register(s2, (p2[0], vtk.vtkPolyData()))
    check("prone centerline input (port 3) is empty" in errors.text() and b.GetOutput(0).GetNumberOfPoints() == 0,
          "an empty prone centerline is refused by name (%r)" % errors.text().strip()[-160:])
    line = vtk.vtkLineSource()
    line.SetPoint1(0, 0, 0)
    line.SetPoint2(0, 0, 10)
    line.Update()
    errors.clear()
    b = register((s2[0], line.GetOutput()), p2)
    check("at least 3" in errors.text() and b.GetOutput(0).GetNumberOfPoints() == 0,
          "a two-point centerline is refused by name (%r)" % errors.text().strip()[-160:])
finally:
    shutil.rmtree(tmp, ignore_errors=True)
