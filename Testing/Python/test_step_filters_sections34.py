"""The step filters of sections 3 and 4 that had no test, each on its own, each asserting a
property that fails when the step does not do its job:
- MeshValidation merges the duplicated points of a triangle soup back into the phantom's mesh
  (points, triangles, genus 0), and refuses an open mesh naming the open boundary;
- TopologyRepair makes a torus genus 0 (re-validated independently) and leaves the genus-0
  phantom exactly as it was;
- SurfaceSlicing cuts the phantom into a disk: Euler characteristic 1, one boundary loop, two
  faces removed, the cut path's vertices duplicated, corners 0..3 on the loop in order;
- BoundaryPlacement gives a simple polygon (no two edges cross, checked here by brute force)
  through the loop's vertices in order, never wider than the measured radius;
- SkeletonResampling: equal arc-length steps of L / round(L / spacing), end points kept;
- SkeletonLengthening: every 2D segment as long as its 3D segment;
- SkeletonUntangling: the phantom's lengthened skeleton crosses itself (3 intersections), the
  output crosses nowhere (counted here independently);
- SkeletonSmoothing: end points fixed, less bending (sum of squared second differences), no new
  crossing;
- SkeletonSpacing: the radius-segment violations go to 0 and the clearance rises;
and the six skeleton filters chained by hand reproduce vtkTubeMapSkeletonLayout's stages
(projected ... spaced) bit for bit."""
import numpy as np
import vtk
from vtk.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray, vtk_to_numpy
import tubemap

from tubemap_testing import ErrorCapture, check, phantom_source

errors = ErrorCapture()


def pts(data):
    return vtk_to_numpy(data.GetPoints().GetData()).astype(float)


def tris(data):
    conn = vtk_to_numpy(data.GetPolys().GetConnectivityArray())
    return conn.reshape(-1, 3)


def fig(data, name):
    a = data.GetFieldData().GetArray(name)
    check(a is not None, "field data %s is present" % name)
    return a.GetValue(0)


def ids(data, name):
    return vtk_to_numpy(data.GetFieldData().GetArray(name)).astype(int)


def polydata(points, triangles):
    pd = vtk.vtkPolyData()
    p = vtk.vtkPoints()
    p.SetData(numpy_to_vtk(np.ascontiguousarray(points, dtype=float), deep=True))
    pd.SetPoints(p)
    cells = vtk.vtkCellArray()
    offsets = np.arange(0, 3 * len(triangles) + 1, 3, dtype=np.int64)
    cells.SetData(numpy_to_vtkIdTypeArray(offsets, deep=True),
                  numpy_to_vtkIdTypeArray(np.ascontiguousarray(triangles, dtype=np.int64).ravel(), deep=True))
    pd.SetPolys(cells)
    return pd


def count_crossings(p):
    """Pairs of non-adjacent segments of the polyline p (n x 2) that intersect (brute force)."""
    a, b = p[:-1], p[1:]
    n = len(a)
    total = 0
    for i in range(n - 2):
        c, d = a[i + 2:], b[i + 2:]
        def orient(p0, p1, q):
            return np.sign((p1[..., 0] - p0[..., 0]) * (q[..., 1] - p0[..., 1]) -
                           (p1[..., 1] - p0[..., 1]) * (q[..., 0] - p0[..., 0]))
        o1 = orient(a[i], b[i], c)
        o2 = orient(a[i], b[i], d)
        o3 = orient(c, d, a[i])
        o4 = orient(c, d, b[i])
        hit = (o1 * o2 < 0) & (o3 * o4 < 0)
        if i == 0 and n > 2:
            hit[-1] = hit[-1] and not np.allclose(p[0], p[-1])
        total += int(hit.sum())
    return total


def update(alg, what):
    errors.clear()
    ok = alg.GetExecutive().Update()
    check(ok == 1, "%s runs (%s)" % (what, errors.text()[-300:]))
    return alg.GetOutputDataObject(0)


phantom = phantom_source(GenerateVolume=False)
surface = phantom.GetOutput(phantom.SurfacePort)
P, T = pts(surface), tris(surface)

# --- MeshValidation -------------------------------------------------------------------------
soup = polydata(P[T.ravel()], np.arange(3 * len(T)).reshape(-1, 3))
val = tubemap.vtkTubeMapMeshValidation()
val.SetInputData(soup)
out = update(val, "validation of the triangle soup")
check(out.GetNumberOfPoints() == len(P) and out.GetNumberOfCells() == len(T),
      "validation merges the soup's %d points back to the phantom's %d (got %d points, %d triangles)"
      % (3 * len(T), len(P), out.GetNumberOfPoints(), out.GetNumberOfCells()))
check(fig(out, "Validation.MergedPoints") == 3 * len(T) - len(P), "Validation.MergedPoints counts the merges")
check(fig(out, "Validation.Genus") == 0 and fig(out, "Validation.BoundaryEdges") == 0,
      "the merged mesh is closed and genus 0")
open_mesh = polydata(P, T[5:])
val2 = tubemap.vtkTubeMapMeshValidation()
val2.SetInputData(open_mesh)
errors.clear()
check(val2.GetExecutive().Update() == 0 and val2.GetOutput().GetNumberOfPoints() == 0,
      "an open mesh is refused with an empty output")
check("open boundary" in errors.text(), "the error names the open boundary (%r)" % errors.text()[-200:])

# --- TopologyRepair -------------------------------------------------------------------------
torus = vtk.vtkParametricTorus()
torus.SetRingRadius(30.0)
torus.SetCrossSectionRadius(10.0)
src = vtk.vtkParametricFunctionSource()
src.SetParametricFunction(torus)
src.SetUResolution(60)
src.SetVResolution(24)
src.SetScalarModeToNone()
src.GenerateTextureCoordinatesOff()
tri = vtk.vtkTriangleFilter()
tri.SetInputConnection(src.GetOutputPort())
v = tubemap.vtkTubeMapMeshValidation()
v.SetInputConnection(tri.GetOutputPort())
v.SetRequireGenusZero(False)
update(v, "validation of the torus")
check(fig(v.GetOutput(), "Validation.Genus") == 1, "the torus is genus 1")
rep = tubemap.vtkTubeMapTopologyRepair()
rep.SetInputConnection(v.GetOutputPort())
r = update(rep, "repair of the torus")
check(fig(r, "Repair.GenusBefore") == 1 and fig(r, "Repair.GenusAfter") == 0 and fig(r, "Repair.Handles") == 1,
      "the repair reports one handle removed, genus 1 -> 0")
again = tubemap.vtkTubeMapMeshValidation()
again.SetInputData(r)
again.SetRequireGenusZero(True)
a = update(again, "re-validation of the repaired torus")
check(fig(a, "Validation.Genus") == 0 and fig(a, "Validation.BoundaryEdges") == 0 and
      fig(a, "Validation.NonManifoldEdges") == 0, "an independent validation finds the repaired torus closed, manifold, genus 0")
rep2 = tubemap.vtkTubeMapTopologyRepair()
rep2.SetInputData(surface)
r2 = update(rep2, "repair of the phantom")
check(fig(r2, "Repair.Changed") == 0 and np.array_equal(pts(r2), P) and np.array_equal(tris(r2), T),
      "a genus-0 mesh passes through the repair unchanged")

# --- Skeleton layout (for the slicing and the boundary) -------------------------------------
layout = tubemap.vtkTubeMapSkeletonLayout()
layout.SetInputConnection(phantom.GetOutputPort(phantom.CenterlinePort))
update(layout, "skeleton layout")

# --- SurfaceSlicing -------------------------------------------------------------------------
sl = tubemap.vtkTubeMapSurfaceSlicing()
sl.SetInputData(0, surface)
sl.SetInputConnection(1, layout.GetOutputPort(1))
disk = update(sl, "slicing")
check(fig(disk, "Slicing.EulerCharacteristic") == 1 and fig(disk, "Slicing.BoundaryLoops") == 1,
      "the sliced phantom is a disk (Euler characteristic 1, one boundary loop)")
dup = ids(disk, "CutPathDuplicate")
check(disk.GetNumberOfPoints() == len(P) + len(dup) and len(dup) > 10,
      "the cut path's %d vertices are duplicated (%d + %d = %d points)" % (len(dup), len(P), len(dup), disk.GetNumberOfPoints()))
check(disk.GetNumberOfCells() == len(T) - 2, "one face is removed at each end (%d triangles)" % disk.GetNumberOfCells())
# Independent check of the disk: boundary edges (used by one triangle) form one loop, and it is
# the BoundaryLoop field data.
DT = tris(disk)
edges = np.sort(np.concatenate([DT[:, [0, 1]], DT[:, [1, 2]], DT[:, [2, 0]]]), axis=1)
uniq, cnt = np.unique(edges, axis=0, return_counts=True)
loop = ids(disk, "BoundaryLoop")
check(set(map(tuple, uniq[cnt == 1])) == set(tuple(sorted((loop[i], loop[(i + 1) % len(loop)]))) for i in range(len(loop))),
      "the BoundaryLoop field data is the disk's boundary, %d edges" % len(loop))
corners = ids(disk, "Corners")
cid = vtk_to_numpy(disk.GetPointData().GetArray("CornerId"))
pos = [int(np.where(loop == c)[0][0]) for c in corners]
check(list(cid[corners]) == [0, 1, 2, 3] and (sorted(pos) == pos or sorted(pos) == pos[1:] + pos[:1] or
      sorted(pos) == pos[2:] + pos[:2] or sorted(pos) == pos[3:] + pos[:3]),
      "corners 0..3 lie on the loop in cyclic order (positions %s)" % pos)

# --- BoundaryPlacement ----------------------------------------------------------------------
bp = tubemap.vtkTubeMapBoundaryPlacement()
bp.SetInputConnection(0, sl.GetOutputPort())
bp.SetInputConnection(1, layout.GetOutputPort(1))
bp.SetInputConnection(2, layout.GetOutputPort(0))
update(bp, "boundary placement")
poly = bp.GetOutput(1)
B = pts(poly)[:, :2]
check(len(B) == len(loop) and np.array_equal(vtk_to_numpy(poly.GetPointData().GetArray("VertexId")), loop),
      "the polygon runs through the disk's %d loop vertices in order" % len(loop))
closed = np.vstack([B, B[:1]])
check(count_crossings(closed) == 0, "the boundary polygon is simple (no crossing edges, brute force)")
sk = bp.GetOutput(2)
rad = vtk_to_numpy(sk.GetPointData().GetArray("Radius"))
est = vtk_to_numpy(sk.GetPointData().GetArray("EstimatedRadius"))
check(np.all(rad <= est * (1 + 1e-12)) and np.all(rad > 0), "the boundary's half-width never exceeds the measured radius")
check(0 < fig(poly, "Boundary.MinShrinkFactor") <= 1, "Boundary.MinShrinkFactor is in (0, 1]")

# --- Skeleton filters -----------------------------------------------------------------------
centerline = phantom.GetOutput(phantom.CenterlinePort)
res = tubemap.vtkTubeMapSkeletonResampling()
res.SetInputData(centerline)
res.SetSpacing(2.5)
R = update(res, "resampling")
C = pts(centerline)
L = np.linalg.norm(np.diff(C, axis=0), axis=1).sum()
m = max(2, int(round(L / 2.5)))
chord = np.linalg.norm(np.diff(pts(R), axis=0), axis=1)
check(R.GetNumberOfPoints() == m + 1, "resampling gives round(L / 2.5) + 1 = %d points (%d)" % (m + 1, R.GetNumberOfPoints()))
# Points at equal arc-length steps h = L / m of the input: each chord is at most h (a chord is
# never longer than its arc) and, the phantom's centerline bending slowly, within 0.1 % of it.
check(chord.max() <= (L / m) * (1 + 1e-12) and chord.min() >= 0.999 * (L / m),
      "equal arc-length steps of L / m = %.4f mm (chords %.4f .. %.4f)" % (L / m, chord.min(), chord.max()))
check(np.array_equal(pts(R)[0], C[0]) and np.array_equal(pts(R)[-1], C[-1]), "the end points are the input's")

res.SetSpacing(1.0)
pro = tubemap.vtkTubeMapSkeletonProjection()
pro.SetInputConnection(res.GetOutputPort())
le = tubemap.vtkTubeMapSkeletonLengthening()
le.SetInputConnection(pro.GetOutputPort())
Lg = update(le, "lengthening")
p3 = vtk_to_numpy(pro.GetOutput().GetPointData().GetArray("Position3D"))
d3 = np.linalg.norm(np.diff(p3, axis=0), axis=1)
d2 = np.linalg.norm(np.diff(pts(Lg)[:, :2], axis=0), axis=1)
dp = np.linalg.norm(np.diff(pts(pro.GetOutput())[:, :2], axis=0), axis=1)
check(np.allclose(d2, d3, rtol=1e-9, atol=1e-12), "every lengthened segment is as long as its 3D segment")
check(dp.sum() < 0.99 * d3.sum(), "the projection alone was shorter (%.1f vs %.1f mm): lengthening did something"
      % (dp.sum(), d3.sum()))

un = tubemap.vtkTubeMapSkeletonUntangling()
un.SetInputConnection(le.GetOutputPort())
U = update(un, "untangling")
before = count_crossings(pts(Lg)[:, :2])
check(before > 0, "the lengthened phantom skeleton crosses itself (%d crossings counted here)" % before)
check(count_crossings(pts(U)[:, :2]) == 0 and fig(U, "Untangling.FinalIntersections") == 0,
      "the untangled skeleton crosses nowhere (counted here and reported)")

sm = tubemap.vtkTubeMapSkeletonSmoothing()
sm.SetInputConnection(un.GetOutputPort())
S = update(sm, "smoothing")


def bending(p):
    return float((np.diff(p[:, :2], n=2, axis=0) ** 2).sum())


check(np.array_equal(pts(S)[0], pts(U)[0]) and np.array_equal(pts(S)[-1], pts(U)[-1]), "smoothing keeps the end points")
check(bending(pts(S)) < 0.5 * bending(pts(U)), "smoothing reduces the bending (%.4g -> %.4g)" % (bending(pts(U)), bending(pts(S))))
check(count_crossings(pts(S)[:, :2]) == 0, "smoothing creates no crossing")

sp = tubemap.vtkTubeMapSkeletonSpacing()
sp.SetInputConnection(sm.GetOutputPort())
Sp = update(sp, "spacing")
vb, va = fig(Sp, "Spacing.ViolationsBefore"), fig(Sp, "Spacing.ViolationsAfter")
check(vb > 0 and va == 0, "spacing removes the %d radius-segment violations (%d left)" % (vb, va))
check(fig(Sp, "Spacing.MinClearanceAfter") > fig(Sp, "Spacing.MinClearanceBefore"), "spacing raises the clearance")
check(count_crossings(pts(Sp)[:, :2]) == 0, "spacing creates no crossing")

# The chain of single filters is the layout's (same core functions, same defaults).
stages = layout.GetOutput(2)
stage = vtk_to_numpy(stages.GetCellData().GetArray("Stage"))
sp_pts = pts(stages)
cell_ids = vtk.vtkIdList()
for k, (f, name) in enumerate(((pro, "projected"), (le, "lengthened"), (un, "untangled"), (sm, "smoothed"), (sp, "spaced"))):
    stages.GetCellPoints(k, cell_ids)
    ref = sp_pts[[cell_ids.GetId(i) for i in range(cell_ids.GetNumberOfIds())]]
    check(stage[k] == k and np.array_equal(ref, pts(f.GetOutput())),
          "the hand-chained %s skeleton equals the layout's stage %d bit for bit" % (name, k))
