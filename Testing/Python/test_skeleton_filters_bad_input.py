"""The skeleton filters refuse bad centerlines with a clear error and an empty output: two
polylines, 2 points, a NaN coordinate, repeated points only, a zero view direction; and the
automatic view reports its chosen plane and score."""
import math

import vtk
import tubemap
from tubemap_testing import ErrorCapture, check

errors = ErrorCapture()


def polyline(points, cells=None):
    pd = vtk.vtkPolyData()
    pts = vtk.vtkPoints()
    for p in points:
        pts.InsertNextPoint(p)
    lines = vtk.vtkCellArray()
    for cell in cells or [list(range(len(points)))]:
        lines.InsertNextCell(len(cell))
        for i in cell:
            lines.InsertCellPoint(i)
    pd.SetPoints(pts)
    pd.SetLines(lines)
    return pd


def message(err):
    """The filter's own line of VTK's error text."""
    lines = [l for l in err.splitlines() if "vtkTubeMap" in l and "): " in l]
    return lines[0].split("): ", 1)[1] if lines else err.strip()[:150]


def run(f, data):
    errors.clear()
    f.SetInputData(data)
    f.Update()
    return f.GetOutput().GetNumberOfPoints(), errors.text()


curve = [(10 * math.cos(t / 10.0), 10 * math.sin(t / 10.0), t * 0.5) for t in range(60)]
for name, data, word in (
        ("two polylines", polyline(curve, [list(range(30)), list(range(30, 60))]), "2 polylines"),
        ("two points", polyline(curve[:2]), "point"),
        ("a NaN coordinate", polyline(curve[:10] + [(float("nan"), 0, 0)] + curve[11:]), "finite"),
        ("repeated points only", polyline([(1, 2, 3)] * 10), "length")):
    n, err = run(tubemap.vtkTubeMapSkeletonLayout(), data)
    check(n == 0 and word in err, "layout refuses %s (%r)" % (name, message(err)))

p = tubemap.vtkTubeMapSkeletonProjection()
p.SetViewMode(p.Direction)
p.SetViewDirection(0, 0, 0)
n, err = run(p, polyline(curve))
check(n == 0 and err.strip() != "", "projection refuses a zero view direction (%r)" % message(err))

p = tubemap.vtkTubeMapSkeletonProjection()
p.SetViewMode(p.Automatic)
n, err = run(p, polyline(curve))
fd = p.GetOutput().GetFieldData()
check(n == len(curve) and fd.GetArray("ViewNormal") is not None and fd.GetArray("Projection.Intersections") is not None,
      "automatic view reports its plane and score (%d intersections)" % fd.GetArray("Projection.Intersections").GetValue(0))

# FromInput: without a connected volume the plane is missing (named error); with one, the
# volume's ViewRight/ViewUp field data is the plane (the same code serves the projection, the
# layout and the one-step map filter).
volume = vtk.vtkImageData()
for name, v in ((tubemap.arraynames.ViewRight, (0, 1, 0)), (tubemap.arraynames.ViewUp, (0, 0, 1))):
    a = vtk.vtkDoubleArray()
    a.SetName(name)
    a.SetNumberOfComponents(3)
    a.InsertNextTuple(v)
    volume.GetFieldData().AddArray(a)
for cls in (tubemap.vtkTubeMapSkeletonProjection, tubemap.vtkTubeMapSkeletonLayout):
    f = cls()
    f.SetViewMode(f.FromInput)
    n, err = run(f, polyline(curve))
    check(n == 0 and "ViewRight/ViewUp" in err, "%s FromInput without a volume refused (%r)" % (cls.__name__, message(err)))
    errors.clear()
    f.SetInputData(1, volume)
    f.Update()
    right = f.GetOutputDataObject(0).GetFieldData().GetArray(tubemap.arraynames.ViewRight)
    check(right is not None and max(abs(a - b) for a, b in zip(right.GetTuple(0), (0, 1, 0))) < 1e-12
          and f.GetOutputDataObject(0).GetNumberOfPoints() > 0,
          "%s FromInput takes the volume's plane" % cls.__name__)
