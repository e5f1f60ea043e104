"""The step filters chained by hand (Examples/Python/step_by_step.py's build_chain: validation,
topology repair, centerline fit, centerline radius, skeleton layout, slicing, skeletal
correspondence, skeleton radius, boundary placement, then the
section-5 filters: surface Ricci flow, target triangulation, target Ricci flow, harmonic map,
composition, cameras) give the one-step vtkTubeMapContextPreservingMap's map bit for bit:
the same points and the same point and cell arrays (values and types), with no array missing or
extra; and the intermediates the one-step filter shows on its other ports (the rectangle D1,
the straight strip, the boundary polygon, the target triangulation) are the chain's too. On
the phantom, then on the real 100k colon with its midline (radius measured on the surface);
also on the phantom with a centerline whose tails run 40 mm past the caps (trimmed) and with a
zigzag one (smoothed); the colon part is skipped (exit 77 after the phantom's checks) when
../shared/data is absent."""
import os
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy
import tubemap

from tubemap_testing import SKIP, check, polyline_data, phantom_source

sys.path.insert(0, os.path.join(os.environ["TUBEMAP_SOURCE_DIR"], "Examples", "Python"))
import step_by_step  # noqa: E402

errors = vtk.vtkStringOutputWindow()
vtk.vtkOutputWindow.SetInstance(errors)


def points(data):
    return vtk_to_numpy(data.GetPoints().GetData())


def cells(data):
    return vtk_to_numpy(data.GetPolys().GetConnectivityArray())


def same_arrays(name, what, chained, one):
    """Every array of one in chained, equal bit for bit (NaN where NaN), same type; no extra."""
    for attr in ("GetPointData", "GetCellData"):
        a, b = getattr(chained, attr)(), getattr(one, attr)()
        names_a = sorted(a.GetArrayName(i) for i in range(a.GetNumberOfArrays()))
        names_b = sorted(b.GetArrayName(i) for i in range(b.GetNumberOfArrays()))
        check(names_a == names_b, "%s: %s %s arrays are the one-step's (%s vs %s)"
              % (name, what, attr[3:], names_a, names_b))
        for n in names_b:
            x, y = a.GetArray(n), b.GetArray(n)
            check(x.GetDataType() == y.GetDataType() and x.GetNumberOfComponents() == y.GetNumberOfComponents(),
                  "%s: %s %s has the one-step's type" % (name, what, n))
            X, Y = vtk_to_numpy(x), vtk_to_numpy(y)
            check(np.array_equal(X, Y, equal_nan=X.dtype.kind == "f"),
                  "%s: %s %s equals the one-step's bit for bit" % (name, what, n))


def compare(name, mesh_port, centerline_port, other_ports=True):
    chain = step_by_step.build_chain(mesh_port, centerline_port)
    for step, alg in chain.items():
        check(alg.GetExecutive().Update() == 1, "%s: step %s runs (%s)" % (name, step, errors.GetOutput()[-300:]))
    one = tubemap.vtkTubeMapContextPreservingMap()
    one.SetInputConnection(0, mesh_port)
    one.SetInputConnection(1, centerline_port)
    one.Update()
    m1 = one.GetOutput(one.MapPort)
    m = chain["output_frame"].GetOutput(0)
    check(m1.GetNumberOfCells() > 5000, "%s: the one-step map has %d triangles" % (name, m1.GetNumberOfCells()))
    check(m.GetNumberOfPoints() == m1.GetNumberOfPoints() and m.GetNumberOfCells() == m1.GetNumberOfCells(),
          "%s: the chained map has the one-step's %d points and %d triangles"
          % (name, m1.GetNumberOfPoints(), m1.GetNumberOfCells()))
    check(np.array_equal(points(m), points(m1)), "%s: map points equal bit for bit" % name)
    check(np.array_equal(cells(m), cells(m1)), "%s: map triangles equal" % name)
    same_arrays(name, "map", m, m1)
    # The one-step filter's other ports against the chain's intermediates (points: the arrays
    # of those ports are the map's, checked above).
    # (Only for inputs in mm near the origin: the chain's intermediates stay in the frame.)
    for port, step, out in () if not other_ports else ((one.RectanglePort, "ricci_surface", 1), (one.StraightPort, "cameras", 1),
                            (one.BoundaryPort, "boundary", 1), (one.TargetPort, "triangulation", 0)):
        a, b = chain[step].GetOutputDataObject(out), one.GetOutput(port)
        check(a.GetNumberOfPoints() == b.GetNumberOfPoints() > 0 and np.array_equal(points(a), points(b)),
              "%s: one-step port %d equals %s's output %d (%d points)" % (name, port, step, out, b.GetNumberOfPoints()))
    # The boundary placement used the correspondence and radius steps' outputs, and the old
    # one-filter use (correspondence and radius computed inside it) gives the same polygon and
    # radius bit for bit.
    bfd = chain["boundary"].GetOutputDataObject(1).GetFieldData()
    check(bfd.GetArray("Boundary.CorrespondenceGiven").GetValue(0) == 1
          and bfd.GetArray("Boundary.RadiusGiven").GetValue(0) == 1,
          "%s: the boundary placement read the correspondence and radius steps' outputs" % name)
    alone = tubemap.vtkTubeMapBoundaryPlacement()
    alone.SetInputConnection(0, chain["slicing"].GetOutputPort())
    alone.SetInputConnection(1, chain["layout"].GetOutputPort(1))
    alone.SetInputConnection(2, chain["layout"].GetOutputPort(0))
    alone.Update()
    check(alone.GetOutputDataObject(1).GetFieldData().GetArray("Boundary.CorrespondenceGiven").GetValue(0) == 0,
          "%s: the boundary placement alone computes its own correspondence" % name)
    for port, arr in ((1, "SkeletonParameter"), (2, "EstimatedRadius"), (2, "Radius")):
        a, b = alone.GetOutputDataObject(port), chain["boundary"].GetOutputDataObject(port)
        check(np.array_equal(points(a), points(b)) and np.array_equal(
            vtk_to_numpy(a.GetPointData().GetArray(arr)), vtk_to_numpy(b.GetPointData().GetArray(arr)), equal_nan=True),
              "%s: boundary placement alone = with the step filters (port %d points, %s)" % (name, port, arr))
    fd = m.GetFieldData()
    fd1 = m1.GetFieldData()
    # Map.Valid and the defect list of the chain's defect step are the one-step filter's.
    check(fd.GetArray("Map.Valid") is not None and fd.GetArray("Map.Valid").GetValue(0) == fd1.GetArray("Map.Valid").GetValue(0),
          "%s: Map.Valid is the one-step's (%g)" % (name, fd1.GetArray("Map.Valid").GetValue(0)))
    for n in ("Map.Defects", "Map.DefectKinds"):
        a, b = fd.GetAbstractArray(n), fd1.GetAbstractArray(n)
        check(a is not None and [a.GetValue(i) for i in range(a.GetNumberOfValues())] ==
              [b.GetValue(i) for i in range(b.GetNumberOfValues())], "%s: %s is the one-step's" % (name, n))
    for n in ("Map.DefectCounts", "Map.DefectArcLength"):
        a, b = fd.GetArray(n), fd1.GetArray(n)
        check(a is not None and np.array_equal(vtk_to_numpy(a), vtk_to_numpy(b)), "%s: %s is the one-step's" % (name, n))
    check(fd.GetArray("RicciFlow.Modulus").GetValue(0) == fd1.GetArray("Map.ModulusSurface").GetValue(0),
          "%s: the surface flow's modulus is the one-step's" % name)
    check(fd.GetArray("Composition.FlippedTriangles").GetValue(0) == fd1.GetArray("Map.FlippedTriangles").GetValue(0),
          "%s: the flipped-triangle count is the one-step's (%d)" % (name, fd1.GetArray("Map.FlippedTriangles").GetValue(0)))
    return chain


phantom = phantom_source(GenerateVolume=False)
first = compare("phantom", phantom.GetOutputPort(phantom.SurfacePort), phantom.GetOutputPort(phantom.CenterlinePort))

# The defect step sees a broken map: one interior vertex of the map thrown across it flips its
# triangles; Map.Valid = 0 and the defects are listed (the chain's map above is valid).
broken = vtk.vtkPolyData()
broken.DeepCopy(first["cameras"].GetOutput(0))
P2 = vtk_to_numpy(broken.GetPoints().GetData())
interior = int(np.flatnonzero(vtk_to_numpy(broken.GetPointData().GetArray("CornerId")) < 0)[len(P2) // 2])
P2[interior, :2] += 40.0 * (P2[:, :2].max(axis=0) - P2[:, :2].min(axis=0)) / len(P2) ** 0.5
broken.GetPoints().Modified()
defects = tubemap.vtkTubeMapMapDefects()
defects.SetInputData(0, broken)
for port, (step, out) in enumerate((("layout", 0), ("boundary", 1), ("harmonic", 0)), start=1):
    defects.SetInputConnection(port, first[step].GetOutputPort(out))
defects.Update()
dfd = defects.GetOutput().GetFieldData()
check(dfd.GetArray("Map.Valid").GetValue(0) == 0 and dfd.GetAbstractArray("Map.Defects").GetNumberOfValues() > 0,
      "the defect step marks a map with a vertex thrown across it invalid (%s)"
      % (dfd.GetAbstractArray("Map.Defects").GetValue(0) if dfd.GetAbstractArray("Map.Defects").GetNumberOfValues() else "-"))
check(first["defects"].GetOutput().GetFieldData().GetArray("Map.Valid").GetValue(0) == 1,
      "the phantom's chained map is valid")

# Centerlines the centerline step changes: tails 40 mm past both caps (trimmed) and a zigzag
# one (jitter of 0.6 mm: smoothed). The chain's vtkTubeMapCenterlineFit does what the one-step
# filter does, so the maps agree here too.
from vtk.util.numpy_support import numpy_to_vtk  # noqa: E402

line = phantom.GetOutput(phantom.CenterlinePort)
P = vtk_to_numpy(line.GetPoints().GetData()).astype(float)
R = vtk_to_numpy(line.GetPointData().GetArray("Radius")).astype(float)
d0 = (P[0] - P[1]) / np.linalg.norm(P[0] - P[1])
d1 = (P[-1] - P[-2]) / np.linalg.norm(P[-1] - P[-2])


def polyline(points, radius):
    pd = polyline_data(points, radius)
    producer = vtk.vtkTrivialProducer()
    producer.SetOutput(pd)
    return producer


tails = polyline(np.vstack([[P[0] + d0 * k for k in range(40, 0, -1)], P, [P[-1] + d1 * k for k in range(1, 41)]]),
                 np.concatenate([[R[0]] * 40, R, [R[-1]] * 40]))
zigzag = polyline(P + np.random.default_rng(1).normal(0.0, 0.6, P.shape), R)
for name, producer, figure in (("phantom, tails outside", tails, "CenterlineFit.TrimmedStart"),
                               ("phantom, zigzag centerline", zigzag, "CenterlineFit.SmoothingPasses")):
    chain = compare(name, phantom.GetOutputPort(phantom.SurfacePort), producer.GetOutputPort())
    fd = chain["fit"].GetOutput().GetFieldData()
    check(fd.GetArray(figure).GetValue(0) > 0 and fd.GetArray("CenterlineFit.Changed").GetValue(0) == 1,
          "%s: the centerline step changed it (%s = %g)" % (name, figure, fd.GetArray(figure).GetValue(0)))


# Inputs that need the one-step filter's other steps: the phantom in metres (unit scaling), far
# from the origin (local frame), and with a dangling fin triangle (non-manifold repair). The
# chain's vtkTubeMapInputFrame / vtkTubeMapOutputFrame and the validation's RepairNonManifold run
# the same core functions, so the maps agree bit for bit here too.
surface = phantom.GetOutput(phantom.SurfacePort)


def transformed(poly, scale=1.0, offset=(0.0, 0.0, 0.0), radius=True):
    out = vtk.vtkPolyData()
    out.DeepCopy(poly)
    X = vtk_to_numpy(poly.GetPoints().GetData()).astype(float) * scale + np.array(offset)
    pts = vtk.vtkPoints()
    pts.SetData(numpy_to_vtk(np.ascontiguousarray(X), deep=True))
    out.SetPoints(pts)
    if radius and poly.GetPointData().GetArray("Radius"):
        a = numpy_to_vtk(vtk_to_numpy(poly.GetPointData().GetArray("Radius")).astype(float) * scale, deep=True)
        a.SetName("Radius")
        out.GetPointData().AddArray(a)
    producer = vtk.vtkTrivialProducer()
    producer.SetOutput(out)
    return producer


def with_fin(poly):
    """poly plus one triangle on an existing edge to a new point outside: a non-manifold edge."""
    out = vtk.vtkPolyData()
    out.DeepCopy(poly)
    ids = vtk.vtkIdList()
    out.GetCellPoints(0, ids)
    a, b = ids.GetId(0), ids.GetId(1)
    pa, pb = np.array(out.GetPoint(a)), np.array(out.GetPoint(b))
    c = out.GetPoints().InsertNextPoint(*(0.5 * (pa + pb) + np.array([0.0, 0.0, 3.0])))
    out.GetPolys().InsertNextCell(3, [a, b, c])
    producer = vtk.vtkTrivialProducer()
    producer.SetOutput(out)
    return producer


keep = []
for name, mesh_p, line_p, figure in (
        ("phantom in metres", transformed(surface, 1e-3), transformed(line, 1e-3), ("frame", 1, "Frame.Exponent", 1)),
        ("phantom 20 km from the origin", transformed(surface, offset=(2e7, -1e7, 5e6)),
         transformed(line, offset=(2e7, -1e7, 5e6)), ("frame", 1, "Frame.UnitScale", 1)),
        ("phantom with a fin", with_fin(surface), transformed(line), ("validation", 0, "Validation.NonManifoldRepaired", 1))):
    keep += [mesh_p, line_p]
    chain = compare(name, mesh_p.GetOutputPort(), line_p.GetOutputPort(), other_ports=False)
    step, port, key, value = figure
    got = chain[step].GetOutputDataObject(port).GetFieldData().GetArray(key).GetValue(0)
    check(got == value, "%s: the chain's %s step did its part (%s = %g)" % (name, step, key, got))
    if "origin" in name:
        o = chain["frame"].GetOutputDataObject(1).GetFieldData().GetArray("Frame.Origin").GetTuple3(0)
        check(np.linalg.norm(o) > 1e7, "%s: the chain moved the input to a local frame (origin %s)" % (name, o))

colon = os.path.join(os.environ.get("TUBEMAP_DATA_DIR", ""), "gca-colon")
mesh_file = os.path.join(colon, "large_intestine_100k.vtk")
if not os.path.exists(mesh_file):
    print("SKIP: the real colon is absent (%s); only the phantom was compared" % mesh_file)
    sys.exit(SKIP)
mesh = tubemap.vtkTubeMapSurfaceReader()
mesh.SetFileName(mesh_file)
midline = tubemap.vtkTubeMapMidlineJSONReader()
midline.SetFileName(os.path.join(colon, "large_intestine_path.json"))
chain = compare("real colon", mesh.GetOutputPort(), midline.GetOutputPort())
fd = chain["radius"].GetOutput().GetFieldData()
check(fd.GetArray("CenterlineRadius.Measured").GetValue(0) == 1, "real colon: the midline's radius was measured")
check(chain["repair"].GetOutput().GetFieldData().GetArray("Repair.Handles").GetValue(0) >= 1,
      "real colon: the chain repaired the handle (genus 1 input)")
split = chain["refinement"].GetOutput().GetFieldData().GetArray("Refinement.EdgesSplit").GetValue(0)
check(split > 0, "real colon: the chain bisected the decimator's %d long edges, as the one-step map does" % split)
