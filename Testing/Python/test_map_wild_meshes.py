"""`tubemap map` on meshes as other tools write them (issues 15 and 16): a quad-mesh tube, a tube
with n-gon caps and a triangle-strip tube are triangulated on the way in (exit 0, a valid map with
0 flipped triangles, report.json's input.cells_triangulated says how many cells); the real colon
decimated by vtkQuadricDecimation to 8k faces, which leaves a non-manifold edge, is repaired and
the repair reported (and at 2k faces, where an edge with four faces is split); a mesh with many
non-manifold edges (60 fins on the phantom; the colon through vtkQuadricClustering) is refused
with one clear line."""
import json
import math
import os
import subprocess
import tempfile
import time

import numpy as np
import vtk
from vtk.util.numpy_support import numpy_to_vtk

from tubemap_testing import check

TOOL = os.path.join(os.environ["TUBEMAP_BIN"], "tubemap")
DATA = os.environ.get("TUBEMAP_DATA_DIR", "")
TIMEOUT = 300


def run(args):
    t0 = time.time()
    res = subprocess.run([TOOL] + args, capture_output=True, text=True, timeout=TIMEOUT)
    check(res.returncode >= 0, "no crash (exit %d)" % res.returncode)
    return res, time.time() - t0


def write(poly, name):
    w = vtk.vtkXMLPolyDataWriter()
    w.SetFileName(name)
    w.SetInputData(poly)
    check(w.Write() == 1, "wrote %s" % os.path.basename(name))
    return name


def polydata(points, polys=None, strips=None, lines=None):
    pd = vtk.vtkPolyData()
    p = vtk.vtkPoints()
    p.SetDataTypeToDouble()
    p.SetData(numpy_to_vtk(np.ascontiguousarray(points, dtype=np.float64), deep=True))
    pd.SetPoints(p)
    for cells, setter in ((polys, pd.SetPolys), (strips, pd.SetStrips), (lines, pd.SetLines)):
        if cells is not None:
            a = vtk.vtkCellArray()
            for c in cells:
                a.InsertNextCell(len(c), [int(i) for i in c])
            setter(a)
    return pd


def arc_tube(caps, peanut=0.0):
    """A tube of radius 8 mm around a 100-degree arc of radius 60 mm (about 105 mm long), 24
    vertices per ring, rings 1.5 mm apart, side faces as quads. caps = "hemisphere": quad rings
    closed by a triangle fan at each pole; "ngon": one flat 24-gon at each end. peanut > 0.25
    makes the cross-section (radius 8 (1 - peanut cos 2a)) non-convex. Returns the surface, the
    centerline (1 mm points, ending 4 mm inside the ends) and the number of non-triangle cells."""
    R, r, around, angle = 60.0, 8.0, 24, math.radians(100.0)
    length = R * angle
    def frame(s):
        t = s / R
        c = np.array([R * math.cos(t), R * math.sin(t), 0.0])
        tangent = np.array([-math.sin(t), math.cos(t), 0.0])
        return c, tangent, np.array([math.cos(t), math.sin(t), 0.0]), np.array([0.0, 0.0, 1.0])
    rings = []  # (centre offset along the tangent from the end, ring radius, s)
    n_side = int(round(length / 1.5))
    side = [(0.0, r, length * i / n_side) for i in range(n_side + 1)]
    if caps == "hemisphere":
        k = 6
        start = [(-r * math.cos(math.pi / 2 * j / k), r * math.sin(math.pi / 2 * j / k), 0.0) for j in range(1, k)]
        end = [(r * math.cos(math.pi / 2 * j / k), r * math.sin(math.pi / 2 * j / k), length) for j in reversed(range(1, k))]
        rings = start + side + end
    else:
        rings = side
    pts, polys = [], []
    for off, rad, s in rings:
        c, tangent, u, v = frame(s)
        for j in range(around):
            a = 2 * math.pi * j / around
            pts.append(c + off * tangent + rad * (1.0 - peanut * math.cos(2 * a)) * (math.cos(a) * u + math.sin(a) * v))
    nr = len(rings)
    ring = lambda i, j: i * around + (j % around)
    for i in range(nr - 1):
        for j in range(around):
            polys.append([ring(i, j), ring(i, j + 1), ring(i + 1, j + 1), ring(i + 1, j)])
    non_triangles = len(polys)
    if caps == "hemisphere":
        for pole_s, off, first in ((0.0, -r, 0), (length, r, nr - 1)):
            c, tangent, _, _ = frame(pole_s)
            pts.append(c + off * tangent)
            p = len(pts) - 1
            for j in range(around):
                tri = [p, ring(first, j + 1), ring(first, j)]
                polys.append(tri if first == 0 else tri[::-1])
    else:
        polys.append([ring(0, j) for j in reversed(range(around))])
        polys.append([ring(nr - 1, j) for j in range(around)])
        non_triangles += 2
    cl = [frame(s)[0] for s in np.arange(4.0, length - 4.0 + 1e-9, 1.0)]
    return polydata(np.array(pts), polys=polys), polydata(np.array(cl), lines=[list(range(len(cl)))]), non_triangles


def map_ok(what, mesh, centerline, out, triangulated=None):
    res, secs = run(["map", "--mesh", mesh, "--centerline", centerline, "--out", out, "--quiet", "--no-render"])
    check(res.returncode == 0, "%s: exit 0 (%s)" % (what, res.stderr.strip()[-300:]))
    rep = json.load(open(os.path.join(out, "report.json")))
    check(rep.get("valid", True) is True and not rep.get("defects"), "%s: the map is valid (%s)" % (what, rep.get("defects")))
    check(rep["flipped_triangles"] == 0, "%s: 0 flipped triangles (%s)" % (what, rep["flipped_triangles"]))
    check(rep["skeleton_intersections"] == 0 and rep["boundary_self_intersections"] == 0,
          "%s: simple skeleton and boundary" % what)
    if triangulated is not None:
        check(rep["input"]["cells_triangulated"] == triangulated,
              "%s: report.json says %s cells were triangulated (expected %d)"
              % (what, rep["input"]["cells_triangulated"], triangulated))
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(os.path.join(out, "map.vtp"))
    r.Update()
    fd = r.GetOutput().GetFieldData().GetArray("Map.InputCellsTriangulated")
    check(fd is not None and fd.GetValue(0) == rep["input"]["cells_triangulated"],
          "%s: map.vtp's field data Map.InputCellsTriangulated matches the report" % what)
    print("  %s: %.1f s, %d input faces, distortion mean %.3f" % (what, secs, rep["input"]["faces"],
                                                                rep["conformal_distortion_mean"]))
    return rep


with tempfile.TemporaryDirectory() as tmp:
    # Quad mesh with hemispherical caps of quad rings and triangle fans at the poles.
    mesh, cl, quads = arc_tube("hemisphere")
    clf = write(cl, os.path.join(tmp, "arc_centerline.vtp"))
    map_ok("quad-mesh tube", write(mesh, os.path.join(tmp, "quads.vtp")), clf, os.path.join(tmp, "quads"), quads)

    # Flat n-gon caps (non-convex 24-gons: the cross-section is a peanut) on a tube whose sides
    # are already triangles.
    mesh, cl, _ = arc_tube("ngon", peanut=0.35)
    # Split the side quads in two here, keep the two caps as polygons.
    polys = mesh.GetPolys()
    ids = vtk.vtkIdList()
    cells = []
    polys.InitTraversal()
    while polys.GetNextCell(ids):
        cells.append([ids.GetId(i) for i in range(ids.GetNumberOfIds())])
    split = []
    for c in cells:
        split += [[c[0], c[1], c[2]], [c[0], c[2], c[3]]] if len(c) == 4 else [c]
    pts = np.array([mesh.GetPoint(i) for i in range(mesh.GetNumberOfPoints())])
    ngon = polydata(pts, polys=split)
    check(sum(1 for c in split if len(c) > 3) == 2, "the n-gon tube has two 24-gon caps")
    map_ok("tube with n-gon caps", write(ngon, os.path.join(tmp, "ngon.vtp")), clf, os.path.join(tmp, "ngon"), 2)
    # The non-convex caps were triangulated inside the polygons: every map triangle on a cap
    # (its three vertices in the cap's plane: the long-edge refinement adds vertices on the cap's
    # long diagonals, so OriginalVertexId alone no longer finds them) has the same orientation in
    # 3D, and together they cover no more than the polygon (a fan from one vertex of a non-convex
    # polygon folds over itself; the slicing removes one face at each end of its path, so less is
    # fine).
    from vtk.util.numpy_support import vtk_to_numpy
    rd = vtk.vtkXMLPolyDataReader()
    rd.SetFileName(os.path.join(tmp, "ngon", "map.vtp"))
    rd.Update()
    m = rd.GetOutput()
    p3 = vtk_to_numpy(m.GetPointData().GetArray("Position3D"))
    faces = vtk_to_numpy(m.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    for cap in [c for c in split if len(c) > 3]:
        q = pts[cap]
        normal = np.cross(q, np.roll(q, -1, axis=0)).sum(axis=0)
        area = 0.5 * np.linalg.norm(normal)
        normal /= np.linalg.norm(normal)
        height = (p3 - q.mean(axis=0)) @ normal
        on = np.abs(height) < 1e-6
        signed = [0.5 * np.dot(np.cross(p3[f[1]] - p3[f[0]], p3[f[2]] - p3[f[0]]), normal)
                  for f in faces if on[f].all()]
        same = all(a > 0 for a in signed) or all(a < 0 for a in signed)
        check(len(signed) >= len(cap) - 3 and same and sum(abs(a) for a in signed) <= area * (1 + 1e-9),
              "cap of %d points: %d triangles, one orientation, %.4f of its %.4f mm^2 covered"
              % (len(cap), len(signed), sum(abs(a) for a in signed), area))

    # Triangle strips: the phantom's surface through vtkStripper.
    ph = os.path.join(tmp, "phantom")
    res, _ = run(["phantom", "--out", ph, "--rings", "6", "--ring-vertices", "24", "--spacing", "2",
                  "--noise", "0", "--polyps", "none", "--quiet"])
    check(res.returncode == 0, "phantom written (%s)" % res.stderr.strip())
    rd = vtk.vtkXMLPolyDataReader()
    rd.SetFileName(os.path.join(ph, "surface.vtp"))
    stripper = vtk.vtkStripper()
    stripper.SetInputConnection(rd.GetOutputPort())
    stripper.SetMaximumLength(64)
    stripper.Update()
    strips = vtk.vtkPolyData()
    strips.ShallowCopy(stripper.GetOutput())
    n_strips, n_polys = strips.GetNumberOfStrips(), strips.GetNumberOfPolys()
    check(n_strips > 10, "vtkStripper made %d strips (%d triangles left as polygons)" % (n_strips, n_polys))
    map_ok("triangle-strip phantom", write(strips, os.path.join(tmp, "strips.vtp")),
           os.path.join(ph, "centerline.vtp"), os.path.join(tmp, "strips"), n_strips)
    # The validation filter (ParaView's first step) takes the strips too: the phantom's triangles.
    import tubemap
    val = tubemap.vtkTubeMapMeshValidation()
    val.SetInputData(strips)
    val.Update()
    vfd = val.GetOutput().GetFieldData()
    n_tri = rd.GetOutput().GetNumberOfPolys()
    check(vfd.GetArray("Validation.Triangles") is not None and vfd.GetArray("Validation.Triangles").GetValue(0) == n_tri
          and vfd.GetArray("Validation.Genus").GetValue(0) == 0,
          "vtkTubeMapMeshValidation of the strips: the phantom's %d triangles, genus 0" % n_tri)

    # Many non-manifold edges (a fin on each of 60 edges far apart): refused in one line,
    # nothing written.
    rd.Update()
    s = rd.GetOutput()
    pts = [s.GetPoint(i) for i in range(s.GetNumberOfPoints())]
    tris = [[s.GetCell(i).GetPointId(k) for k in range(3)] for i in range(s.GetNumberOfCells())]
    for f in range(0, 60 * 20, 20):
        a, b = tris[f][0], tris[f][1]
        pts.append(tuple(0.5 * (np.array(pts[a]) + np.array(pts[b])) + [0.0, 0.0, 3.0]))
        tris.append([a, b, len(pts) - 1])
    bad = write(polydata(np.array(pts), polys=tris), os.path.join(tmp, "fins.vtp"))
    out = os.path.join(tmp, "fins")
    res, _ = run(["map", "--mesh", bad, "--centerline", os.path.join(ph, "centerline.vtp"), "--out", out, "--quiet"])
    lines = [l for l in res.stderr.splitlines() if l.strip()]
    check(res.returncode == 1 and len(lines) == 1 and lines[0].startswith("tubemap: error: ")
          and "non-manifold edges: 60 of" in lines[0] and "re-meshing" in lines[0],
          "60 non-manifold edges: exit 1, one line naming them (%d: %r)" % (res.returncode, lines[:3]))
    check(not os.path.exists(out) or not os.listdir(out), "nothing left in --out")

    # The real colon decimated by vtkQuadricDecimation to 8k faces (issue 15: one edge with a
    # third, dangling face), mapped against its midline.
    colon = os.path.join(DATA, "gca-colon", "large_intestine_100k.vtk")
    midline = os.path.join(DATA, "gca-colon", "large_intestine_path.json")
    if not (DATA and os.path.exists(colon) and os.path.exists(midline)):
        print("SKIP: the real colon (no gca-colon under TUBEMAP_DATA_DIR): the decimated colon is not checked")
        raise SystemExit(77)
    r = vtk.vtkPolyDataReader()
    r.SetFileName(colon)
    r.Update()
    def decimated(faces):
        d = vtk.vtkQuadricDecimation()
        d.SetInputData(r.GetOutput())
        d.SetTargetReduction(1.0 - float(faces) / r.GetOutput().GetNumberOfPolys())
        d.Update()
        return write(d.GetOutput(), os.path.join(tmp, "colon%d.vtp" % faces)), d.GetOutput().GetNumberOfPolys()
    # At 2k faces the two loops that form the colon's handle touch along an edge (4 faces on
    # it, with VTK 9.2): split apart, which also removes the handle.
    dec, faces = decimated(2000)
    rep = map_ok("real colon decimated to %d faces" % faces, dec, midline, os.path.join(tmp, "colon2k"), 0)
    print("  repair block: %s" % rep["repair"])
    dec, faces = decimated(8000)
    rep = map_ok("real colon decimated to %d faces" % faces, dec, midline, os.path.join(tmp, "colon8k"), 0)
    rp = rep["repair"]
    print("  repair block: %s" % rp)
    check(rp["non_manifold_edges"] >= 1 and rp["fin_triangles_removed"] + rp["vertices_split"] >= 1,
          "the decimated colon's non-manifold edge was repaired and reported (%d edges, %d fin triangles "
          "removed, %d vertices split)" % (rp["non_manifold_edges"], rp["fin_triangles_removed"], rp["vertices_split"]))
    check(rp["handles"] >= 1, "and its handle removed (%d)" % rp["handles"])
    # Without repair it is refused as before.
    res, _ = run(["map", "--mesh", dec, "--centerline", midline, "--out", os.path.join(tmp, "norepair"),
                  "--quiet", "--no-render", "--no-repair"])
    check(res.returncode == 1 and "non-manifold edges: 1" in res.stderr,
          "--no-repair refuses it (%r)" % res.stderr.strip()[-200:])

    # vtkQuadricClustering leaves hundreds of non-manifold edges on the colon (423 of 11669 at
    # 40^3 bins with VTK 9.2): refused in one line naming them, nothing written.
    q = vtk.vtkQuadricClustering()
    q.SetInputData(r.GetOutput())
    q.SetNumberOfDivisions(40, 40, 40)
    q.Update()
    clustered = write(q.GetOutput(), os.path.join(tmp, "clustered.vtp"))
    out = os.path.join(tmp, "clustered")
    res, secs = run(["map", "--mesh", clustered, "--centerline", midline, "--out", out, "--quiet"])
    lines = [l for l in res.stderr.splitlines() if l.strip()]
    check(res.returncode == 1 and len(lines) == 1 and lines[0].startswith("tubemap: error: ")
          and "non-manifold edges: " in lines[0] and "re-meshing" in lines[0],
          "the quadric-clustered colon is refused in one line (%d: %r)" % (res.returncode, lines[:3]))
    check(not os.path.exists(out) or not os.listdir(out), "nothing left in --out")
