"""vtkTubeMapWallCoverage (issue 23) from Python, against `tubemap coverage` on the same map and
the same cameras: the filter reads map.vtp at its 3D positions with its seam joined, so its
Visibility per face, its coverage fractions and its UnseenPatches output (area, wall point, map
position, camera of each patch) must equal the CLI's coverage.vtp and coverage.json exactly (both run the one core function; the core's own correctness is checked by
TestWallCoverage, TestAnnularFold and test_coverage_phantom's independent ray test). A larger
View Distance sees at least as much; bad input (a path without the camera arrays, no antegrade
camera, a wall of quads) is refused with a message naming the problem and an empty output."""
import json
import os
import shutil
import tempfile

import numpy as np
import vtk
import tubemap
from vtk.util.numpy_support import vtk_to_numpy
from tubemap_reading_testing import phantom_map, tubemap as run_tubemap
from tubemap_testing import ErrorCapture, check, read_polydata

errors = ErrorCapture()
tmp = tempfile.mkdtemp(prefix="tubemap-coverage-filter-")
try:
    _, mapdir = phantom_map(os.path.join(tmp, "ph"))
    out = os.path.join(tmp, "cov")
    rc, lines, _ = run_tubemap(["coverage", "--map", mapdir, "--out", out, "--min-patch", "5", "--quiet"])
    check(rc == 0, "tubemap coverage ran (exit %d %r)" % (rc, lines[-2:]))
    ref = json.load(open(os.path.join(out, "coverage.json")))
    ref_vis = vtk_to_numpy(read_polydata(os.path.join(out, "coverage.vtp")).GetCellData().GetArray("Visibility"))

    wall = read_polydata(os.path.join(mapdir, "map.vtp"))
    ante = read_polydata(os.path.join(out, "antegrade.vtp"))
    retro = read_polydata(os.path.join(out, "retrograde.vtp"))
    f = tubemap.vtkTubeMapWallCoverage()
    f.SetInputData(0, wall)
    f.SetInputData(1, ante)
    f.SetInputData(2, retro)
    f.SetMinPatchArea(5.0)
    o, err = errors.update(f)
    check(not err, "no error on the phantom map: %r" % err[:300])
    vis = vtk_to_numpy(o.GetCellData().GetArray("Visibility"))
    pid = vtk_to_numpy(o.GetCellData().GetArray("UnseenPatchId"))
    check(o.GetNumberOfCells() == wall.GetNumberOfCells() and o.GetNumberOfPoints() == wall.GetNumberOfPoints(),
          "the output is the map, cell for cell")
    check(np.array_equal(vis, ref_vis), "Visibility equals the CLI's coverage.vtp face for face (%d faces, "
          "%d differ)" % (len(vis), int((vis != ref_vis).sum()) if vis.shape == ref_vis.shape else -1))
    fd = o.GetFieldData()
    fig = lambda n: fd.GetArray(n).GetValue(0)
    for name, key in (("Coverage.Antegrade", "coverage_antegrade"), ("Coverage.Retrograde", "coverage_retrograde"),
                      ("Coverage.Both", "coverage_both")):
        check(abs(fig(name) - ref[key]) < 1e-12, "%s %.6f equals coverage.json's %s %.6f"
              % (name, fig(name), key, ref[key]))
    check(int(fig("Coverage.UnseenPatches")) == len(ref["unseen_patches"]) == int(pid.max()) + 1,
          "%d unseen patches, as in coverage.json (%d)" % (int(fig("Coverage.UnseenPatches")), len(ref["unseen_patches"])))
    check(np.all(vis[pid >= 0] == 0), "every face of a numbered patch is unseen")

    # Output 1: one point per patch, what coverage.json's unseen_patches lists, in its order.
    pp = f.GetOutput(1)
    pa = lambda n: vtk_to_numpy(pp.GetPointData().GetArray(n)).astype(np.float64)
    rp = ref["unseen_patches"]
    check(pp.GetNumberOfPoints() == len(rp) == pp.GetNumberOfVerts(), "UnseenPatches: one vertex per patch (%d)"
          % pp.GetNumberOfPoints())
    pos = vtk_to_numpy(pp.GetPoints().GetData()).astype(np.float64)
    for name, got, key in ((("position", pos, lambda q: q["position_3d"])),
                           ("area", pa("UnseenPatchArea"), lambda q: q["area_mm2"]),
                           ("map position", pa("MapPosition")[:, :2], lambda q: q["map_xy"]),
                           ("faces", pa("UnseenPatchFaceCount"), lambda q: q["faces"]),
                           ("camera", pa("CameraPosition"), lambda q: q["camera"]["position"]),
                           ("direction", pa("CameraDirection"), lambda q: q["camera"]["direction"]),
                           ("up", pa("CameraUp"), lambda q: q["camera"]["up"]),
                           ("field of view", pa("CameraFieldOfView"), lambda q: q["camera"]["fov_deg"]),
                           ("line of sight", pa("UnseenPatchLineOfSight"), lambda q: float(q["camera"]["line_of_sight"])),
                           ("path", pa("UnseenPatchAntegrade"), lambda q: float(q["camera"]["path"] == "antegrade"))):
        want = np.array([key(q) for q in rp], dtype=np.float64)
        check(got.shape == want.shape and np.allclose(got, want, rtol=0, atol=1e-9),
              "UnseenPatches: %s equals coverage.json's, patch for patch" % name)
    check(np.all(pid[pa("UnseenPatchFace").astype(int)] == np.arange(len(rp))),
          "UnseenPatches: each patch's face carries its UnseenPatchId")
    check(fig("Coverage.Both") >= max(fig("Coverage.Antegrade"), fig("Coverage.Retrograde")),
          "both directions cover at least either")

    # A larger view distance sees at least as much (monotone), and re-executes.
    f.SetViewDistance(120.0)
    o2, err = errors.update(f)
    check(not err and o2.GetFieldData().GetArray("Coverage.Both").GetValue(0) >= fig("Coverage.Both") - 1e-12,
          "view distance 120 mm covers at least what 60 mm does")

    # Bad input: the message names the problem and the output is empty.
    def refused(setup, phrase, what):
        g = tubemap.vtkTubeMapWallCoverage()
        setup(g)
        o, err = errors.update(g)
        check(phrase in err and o.GetNumberOfCells() == 0, "%s: refused naming '%s' (%r)" % (what, phrase, err[:200]))

    bare = vtk.vtkPolyData()
    bare.SetPoints(ante.GetPoints())
    refused(lambda g: (g.SetInputData(0, wall), g.SetInputData(1, bare)), "CameraDirection", "a path without the arrays")
    refused(lambda g: (g.SetInputData(0, wall), g.SetInputData(1, vtk.vtkPolyData())), "no camera", "an empty antegrade path")
    quads = vtk.vtkPolyData()
    qp = vtk.vtkPoints()
    for x in ((0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1)):
        qp.InsertNextPoint(x)
    quads.SetPoints(qp)
    qc = vtk.vtkCellArray()
    qc.InsertNextCell(4, (0, 1, 2, 3))
    qc.InsertNextCell(3, (0, 1, 4))
    quads.SetPolys(qc)
    refused(lambda g: (g.SetInputData(0, quads), g.SetInputData(1, ante)), "other than triangles", "a wall with a quad")
finally:
    shutil.rmtree(tmp, ignore_errors=True)
print("OK: vtkTubeMapWallCoverage: the CLI's coverage face for face; monotone in view distance; bad input named")
