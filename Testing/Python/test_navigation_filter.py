"""vtkTubeMapMapNavigation on the coarse phantom's map: the polyp centres go 3D -> map -> 3D
within 1 mm of the surface point they project to, a fly-through path (rays from the centerline
away from the seam) maps to a connected polyline on the map, points outside the map are flagged,
and bad input is refused with a message that names the problem."""
import math

import numpy as np
import vtk
import tubemap
from vtk.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from tubemap_testing import ErrorCapture, check

errors = ErrorCapture()
src = tubemap.vtkTubeMapColonPhantomSource()
src.SetSeed(2)
src.SetRingSpacing(4.0)  # coarse: the map takes a few seconds
src.SetVerticesPerRing(32)
src.SetGenerateVolume(False)
cpm = tubemap.vtkTubeMapContextPreservingMap()
cpm.SetInputConnection(0, src.GetOutputPort(0))
cpm.SetInputConnection(1, src.GetOutputPort(1))
cpm.Update()
m = cpm.GetOutput(0)
check(m.GetNumberOfCells() > 1000, "the map has %d triangles" % m.GetNumberOfCells())


def navigate(points, mode, update=True):
    """A navigation filter on the map with `points` (an output port or a data set) in `mode`
    (SurfaceToMap, MapToSurface or RayToMap); updated unless `update` is False."""
    f = tubemap.vtkTubeMapMapNavigation()
    f.SetInputConnection(0, cpm.GetOutputPort(0))
    if isinstance(points, vtk.vtkAlgorithmOutput):
        f.SetInputConnection(1, points)
    else:
        f.SetInputData(1, points)
    getattr(f, "SetModeTo" + mode)()
    if update:
        f.Update()
    return f


# Polyps: 3D -> map.
nav = navigate(src.GetOutputPort(2), "SurfaceToMap")
onmap = vtk.vtkPolyData()
onmap.DeepCopy(nav.GetOutput())
pd = onmap.GetPointData()
n = onmap.GetNumberOfPoints()
check(n == 3, "three polyps mapped (%d)" % n)
check(pd.GetArray("PolypId") is not None, "the input's point data (PolypId) is passed")
valid = vtk_to_numpy(pd.GetArray("NavigationValid"))
check(valid.min() == 1, "every polyp has a map position")
surf = vtk_to_numpy(pd.GetArray("SurfacePoint"))
dist = vtk_to_numpy(pd.GetArray("SurfaceDistance"))
inp = vtk_to_numpy(pd.GetArray("InputPoint"))
check(np.allclose(np.linalg.norm(surf - inp, axis=1), dist, atol=1e-9),
      "SurfaceDistance is the distance from the polyp centre to its surface point")
diam = vtk_to_numpy(pd.GetArray("PolypDiameter"))
check(np.all(dist < diam / 2), "each centre lies within its polyp's height of the surface (%s mm)" % np.round(dist, 2))
pts = vtk_to_numpy(onmap.GetPoints().GetData())
check(np.all(pts[:, 2] == 0), "the output points lie on the map plane")
b = m.GetBounds()
check(all(b[0] <= p[0] <= b[1] and b[2] <= p[1] <= b[3] for p in pts), "the map points lie inside the map's bounds")

# ... and back: map -> 3D.
back = navigate(onmap, "MapToSurface")
bo = back.GetOutput()
bpts = vtk_to_numpy(bo.GetPoints().GetData())
err = np.linalg.norm(bpts - surf, axis=1)
check(np.all(err < 1.0), "3D -> map -> 3D within 1 mm of the surface point (errors %s mm)" % err)
cam = vtk_to_numpy(bo.GetPointData().GetArray("CameraPosition"))
check(np.all(np.isfinite(cam)), "each map point has a camera")
check(np.all(vtk_to_numpy(bo.GetPointData().GetArray("MapDistance")) == 0), "the polyps' map points are inside the map")

# Fly-through: centerline points, rays perpendicular to the tangent pointing away from the seam.
# The two end points are left out: their rays graze the end caps, whose rims are the map's short
# sides (the last step there is 10 mm).
src.Update()
full = vtk_to_numpy(src.GetOutput(1).GetPoints().GetData())
c = np.ascontiguousarray(full[1:-1])
cl = vtk.vtkPolyData()
clp = vtk.vtkPoints()
clp.SetData(numpy_to_vtk(c, deep=True))
cl.SetPoints(clp)
line = vtk.vtkPolyLine()
line.GetPointIds().SetNumberOfIds(len(c))
for i in range(len(c)):
    line.GetPointIds().SetId(i, i)
cells = vtk.vtkCellArray()
cells.InsertNextCell(line)
cl.SetLines(cells)
side = vtk_to_numpy(m.GetPointData().GetArray("SideLabel"))
seam = vtk_to_numpy(m.GetPointData().GetArray("Position3D"))[side == 1]
t = np.gradient(c, axis=0)
t /= np.linalg.norm(t, axis=1)[:, None]
d2 = ((c[:, None, :] - seam[None, :, :]) ** 2).sum(axis=2)
away = c - seam[np.argmin(d2, axis=1)]
away -= (away * t).sum(axis=1)[:, None] * t
away /= np.linalg.norm(away, axis=1)[:, None]
path = vtk.vtkPolyData()
path.DeepCopy(cl)
rd = numpy_to_vtk(np.ascontiguousarray(away), deep=True)
rd.SetName("RayDirection")
path.GetPointData().AddArray(rd)
fly = navigate(path, "RayToMap")
fo = fly.GetOutput()
check(fo.GetNumberOfLines() == 1, "the path stays one polyline on the map")
fv = vtk_to_numpy(fo.GetPointData().GetArray("NavigationValid"))
check(fv.min() == 1, "every ray from inside the lumen hits the wall (%d of %d)" % (fv.sum(), len(fv)))
fp = vtk_to_numpy(fo.GetPoints().GetData())
sp = vtk_to_numpy(fo.GetPointData().GetArray("SurfacePoint"))
steps = np.linalg.norm(np.diff(fp, axis=0), axis=1)
steps3 = np.linalg.norm(np.diff(sp, axis=0), axis=1)
cont = steps3 < 5.0  # where the 3D path is continuous; elsewhere a ray passed a fold's rim
print("fly-through on the map: %d points, step mean %.2f mm, max %.2f mm where continuous in 3D; "
      "%d 3D jumps, map/3D ratio up to %.2f" % (len(fp), steps.mean(), steps[cont].max(), (~cont).sum(),
                                                (steps[~cont] / steps3[~cont]).max() if (~cont).any() else 0))
check(steps[cont].max() < 8.0, "the map path is connected: consecutive points within 8 mm where the 3D path is (max %.2f)" % steps[cont].max())
check(steps.mean() < 2.0, "mean map step %.2f mm for 1 mm centerline steps" % steps.mean())
check((~cont).sum() <= 5 and np.all(steps[~cont] < steps3[~cont]),
      "the %d jumps of the 3D path (rays passing a fold's rim) are shorter on the map" % (~cont).sum())

# A point outside the map: flagged, NaN, a warning; a point 0.5 mm outside snaps.
outside = vtk.vtkPolyData()
op = vtk.vtkPoints()
op.InsertNextPoint(b[1] + 500, b[3] + 500, 0)
op.InsertNextPoint(pts[0][0], pts[0][1], 0)
outside.SetPoints(op)
errors.clear()
back.SetInputData(1, outside)
back.Update()
ov = vtk_to_numpy(back.GetOutput().GetPointData().GetArray("NavigationValid"))
check(list(ov) == [0, 1], "the far point is flagged invalid, the polyp's map point is valid (%s)" % list(ov))
check(math.isnan(back.GetOutput().GetPoint(0)[0]), "the invalid point's output is NaN")
check(back.GetNumberOfInvalidPoints() == 1, "NumberOfInvalidPoints is 1")
check("could not be mapped" in errors.text(), "a warning counts the unmapped points (%r)" % errors.text()[-200:])

# Bad input: a map without Position3D / CameraPosition, the ray mode without directions.
bare = vtk.vtkPolyData()
bare.DeepCopy(m)
bare.GetPointData().RemoveArray("Position3D")
errors.clear()
bad = tubemap.vtkTubeMapMapNavigation()
bad.SetInputData(0, bare)
bad.SetInputConnection(1, src.GetOutputPort(2))
bad.Update()
check("Position3D" in errors.text() and bad.GetOutput().GetNumberOfPoints() == 0,
      "a map without Position3D is refused by name (%r)" % errors.text().strip()[-160:])
errors.clear()
nodir = navigate(src.GetOutputPort(2), "RayToMap")
check("RayDirection" in errors.text() and nodir.GetOutput().GetNumberOfPoints() == 0,
      "the ray mode without directions is refused by name (%r)" % errors.text().strip()[-160:])

# Abort: the filter stops and leaves an empty output.
ab = navigate(path, "RayToMap", update=False)
ab.AddObserver("ProgressEvent", lambda o, e: o.SetAbortExecute(1))
ab.Update()
check(ab.GetOutput().GetNumberOfPoints() == 0, "an aborted run leaves an empty output")
