"""vtkTubeMapFlyThroughPath (issue 23) from Python: on a straight tube with a bend-free axis the
two outputs are polylines along the axis, one each way, with the frame arrays (unit directions
along the axis, up perpendicular, the field of view set, the clearance the tube's apothem); a
parameter change re-executes; bad input (no line, two polylines, a centerline on the wall) is
refused with a message naming the problem and empty outputs."""
import math

import numpy as np
import vtk
import tubemap
from vtk.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from tubemap_testing import ErrorCapture, check, polyline_data, vtk_error_messages

errors = ErrorCapture()


def tube(radius=10.0, length=100.0, rings=51, per_ring=48):
    pts, tris = [], []
    for k in range(rings):
        z = length * k / (rings - 1)
        for j in range(per_ring):
            a = 2 * math.pi * j / per_ring
            pts.append((radius * math.cos(a), radius * math.sin(a), z))
    for k in range(rings - 1):
        for j in range(per_ring):
            a, b = k * per_ring + j, k * per_ring + (j + 1) % per_ring
            tris += [(a, b, b + per_ring), (a, b + per_ring, a + per_ring)]
    pd = vtk.vtkPolyData()
    p = vtk.vtkPoints()
    p.SetData(numpy_to_vtk(np.array(pts, dtype=np.float64), deep=True))
    pd.SetPoints(p)
    cells = vtk.vtkCellArray()
    for t in tris:
        cells.InsertNextCell(3, t)
    pd.SetPolys(cells)
    return pd


axis = polyline_data(np.array([[0.0, 0.0, z] for z in np.linspace(2, 98, 49)]))
f = tubemap.vtkTubeMapFlyThroughPath()
f.SetInputData(0, axis)
f.SetWallData(tube())
f.SetFieldOfView(100)
f.SetStep(2.0)
out, err = errors.update(f)
check(not err, "no error on a straight tube: %r" % err[:300])
for port, sign in ((0, 1.0), (1, -1.0)):
    o = f.GetOutput(port)
    n = o.GetNumberOfPoints()
    check(n == 49 and o.GetNumberOfLines() == 1, "port %d: one polyline of %d cameras (49)" % (port, n))
    a = lambda name: vtk_to_numpy(o.GetPointData().GetArray(name))
    d, up = a("CameraDirection"), a("CameraUp")
    check(np.allclose(d, [0, 0, sign]), "port %d: every camera looks along %+d z" % (port, sign))
    check(np.abs((d * up).sum(1)).max() < 1e-12 and np.allclose(np.linalg.norm(up, axis=1), 1),
          "port %d: up is unit and perpendicular" % port)
    check(np.all(a("CameraFieldOfView") == 100), "port %d: field of view 100" % port)
    clearance = a("CameraClearance")
    check(np.allclose(clearance, 10 * math.cos(math.pi / 48), atol=1e-9),
          "port %d: clearance is the apothem (min %.4f)" % (port, clearance.min()))
    pos = vtk_to_numpy(o.GetPoints().GetData())
    check(np.allclose(vtk_to_numpy(o.GetPointData().GetArray("ArcLength")), pos[:, 2] - 2),
          "port %d: ArcLength from the centerline's first point" % port)
    fd = o.GetFieldData()
    check(fd.GetArray("FlyThrough.Antegrade").GetValue(0) == (1 if port == 0 else 0),
          "port %d: FlyThrough.Antegrade" % port)
f.SetStep(1.0)
f.Update()
check(f.GetOutput(0).GetNumberOfPoints() == 97, "a new step re-executes (97 cameras)")

# Bad input.
def refused(centerline, wall, phrase):
    g = tubemap.vtkTubeMapFlyThroughPath()
    g.SetInputData(0, centerline)
    if wall is not None:
        g.SetWallData(wall)
    _, text = errors.update(g)
    msgs = vtk_error_messages(text, "vtkTubeMapFlyThroughPath")
    check(any(phrase in m for m in msgs) and g.GetOutput(0).GetNumberOfPoints() == 0
          and g.GetOutput(1).GetNumberOfPoints() == 0, "refused with %r: %r" % (phrase, msgs[:2]))

no_line = vtk.vtkPolyData()
no_line.SetPoints(axis.GetPoints())
refused(no_line, None, "line")
two = vtk.vtkAppendPolyData()
two.AddInputData(axis)
two.AddInputData(polyline_data(np.array([[1.0, 0, 0], [1.0, 0, 50]])))
two.Update()
refused(two.GetOutput(), None, "polyline")
refused(polyline_data(np.array([[10.0, 0, 10], [10.0, 0, 90]])), tube(), "within")
