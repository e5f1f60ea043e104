"""The maps' correspondence of `tubemap register` (issue 22: "a correspondence array on both
maps"; "the navigation filter takes a point on one map to the other map and the other 3D
wall") on one phantom prone pair mapped on both sides:

- supine_map.vtp and prone_map.vtp are the two maps with RegisteredPosition3D,
  RegisteredMapPosition, RegisteredWallDistance and RegistrationValid added (every array of the
  map kept as it was, the folders' map.vtp unchanged byte for byte), valid for > 95 % of the
  vertices;
- supine -> prone -> supine through the maps (a supine vertex's RegisteredMapPosition taken
  back by vtkTubeMapMapNavigation's MapToMap mode on prone_map.vtp) returns near where it
  started: median <= 0.5 mm, 95th percentile <= 1.5 mm (see ROUND_TRIP below for why);
- the supine polyps, put on the supine map (SurfaceToMap) and carried by MapToMap, land
  within 1.5 mm + their radius of registration.json's predictions and, against the phantom's
  truth, within the issue's bounds (median <= 5 mm, 95th percentile <= 15 mm);
- MapToMap on a map without the correspondence is refused by name, with an empty output.
The correspondence's cost is printed as a ratio to the registration's (same run)."""
import hashlib
import json
import os
import shutil
import subprocess
import tempfile

import numpy as np
import vtk
import tubemap
from vtk.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from tubemap_testing import ErrorCapture, check, read_polydata, vtk_error_messages

TOOL = os.path.join(os.environ["TUBEMAP_BIN"], "tubemap")
SEED = 2
# Round trip bounds, mm. Prone -> supine is the exact inverse of the supine -> prone prediction
# (tubemapSupineProneRegistration.h; there and back in the core: median 0.000 mm, max 0.45 mm),
# so what remains is (1) each carried vertex moved to the nearest point of the other wall (the
# prediction lands on the wall's 1 mm x 10 degree binned profile: RegisteredWallDistance,
# median 0.03 mm, p95 0.1 mm here, more on a fold's flank), and that shift carried back, and
# (2) the barycentric interpolation inside a prone triangle of a correspondence that is smooth
# but not linear (chord error ~ h^2 / 8R: 0.03 mm for 2 mm edges on a 15 mm radius). Measured:
# median 0.06 mm, p95 0.16 mm, max 0.9 mm; the bounds leave room for other seeds' folds and
# would still catch a wrong inverse (a mismatched arc or angle costs millimetres at once).
ROUND_TRIP_MEDIAN = 0.5
ROUND_TRIP_P95 = 1.5


def md5(path):
    with open(path, "rb") as f:
        return hashlib.md5(f.read()).hexdigest()


def points(xyz):
    pd = vtk.vtkPolyData()
    p = vtk.vtkPoints()
    p.SetDataTypeToDouble()
    p.SetData(numpy_to_vtk(np.ascontiguousarray(xyz, dtype=float), deep=1))
    pd.SetPoints(p)
    return pd


def navigate(map_data, query, mode):
    f = tubemap.vtkTubeMapMapNavigation()
    f.SetInputData(0, map_data)
    f.SetPointsData(points(query))
    getattr(f, "SetModeTo" + mode)()
    f.Update()
    return f


def array(data, name):
    a = data.GetPointData().GetArray(name)
    return None if a is None else vtk_to_numpy(a)


tmp = tempfile.mkdtemp(prefix="tubemap-regmaps-")
try:
    run = lambda *a: subprocess.run([TOOL] + list(a) + ["--quiet"], check=True)
    run("phantom", "--out", os.path.join(tmp, "pair"), "--seed", str(SEED), "--prone-pair", "--no-dicom")
    folders = {}
    for side in ("supine", "prone"):
        d = os.path.join(tmp, "pair", side)
        m = os.path.join(tmp, "map_" + side)
        run("map", "--mesh", os.path.join(d, "surface.vtp"), "--centerline", os.path.join(d, "centerline.vtp"),
            "--out", m)
        shutil.copy(os.path.join(d, "polyps.csv"), m)
        folders[side] = m
    before = {s: md5(os.path.join(m, "map.vtp")) for s, m in folders.items()}
    out = os.path.join(tmp, "reg")
    run("register", "--supine", folders["supine"], "--prone", folders["prone"], "--out", out)
    doc = json.load(open(os.path.join(out, "registration.json")))
    check(all(md5(os.path.join(m, "map.vtp")) == before[s] for s, m in folders.items()),
          "the folders' map.vtp are unchanged byte for byte")

    maps, regs = {}, {}
    for side in ("supine", "prone"):
        maps[side] = read_polydata(os.path.join(folders[side], "map.vtp"))
        regs[side] = read_polydata(os.path.join(out, side + "_map.vtp"))
        a, b = maps[side], regs[side]
        same = (np.array_equal(vtk_to_numpy(a.GetPoints().GetData()), vtk_to_numpy(b.GetPoints().GetData()))
                and np.array_equal(vtk_to_numpy(a.GetPolys().GetConnectivityArray()),
                                   vtk_to_numpy(b.GetPolys().GetConnectivityArray())))
        for k in range(a.GetPointData().GetNumberOfArrays()):
            name = a.GetPointData().GetArrayName(k)
            same = same and np.array_equal(array(a, name), array(b, name), equal_nan=True)
        check(same, "%s_map.vtp keeps the map's points, triangles and %d point arrays as they are"
              % (side, a.GetPointData().GetNumberOfArrays()))
        shapes = {n: (None if array(b, n) is None else array(b, n).shape) for n in
                  ("RegisteredPosition3D", "RegisteredMapPosition", "RegisteredWallDistance", "RegistrationValid")}
        n = b.GetNumberOfPoints()
        check(shapes == {"RegisteredPosition3D": (n, 3), "RegisteredMapPosition": (n, 3),
                         "RegisteredWallDistance": (n,), "RegistrationValid": (n,)},
              "%s_map.vtp has the correspondence arrays, one tuple per vertex (%s)" % (side, shapes))
        valid = array(b, "RegistrationValid") == 1
        fraction = valid.mean()
        wall = array(b, "RegisteredWallDistance")[valid]
        check(fraction > 0.95 and abs(fraction - doc["map_correspondence"][side + "_valid_fraction"]) < 1e-9
              and abs(b.GetFieldData().GetArray("Registration.ValidFraction").GetValue(0) - fraction) < 1e-9,
              "%s -> other: %.4f of %d vertices valid (> 0.95); carried to the other wall within "
              "median %.2f mm, p95 %.2f mm" % (side, fraction, n, np.median(wall), np.percentile(wall, 95)))
        check(np.all(np.isnan(array(b, "RegisteredPosition3D")[~valid])) and
              np.all(np.isfinite(array(b, "RegisteredPosition3D")[valid])),
              "%s: invalid vertices are NaN, valid ones finite" % side)

    # Supine -> prone -> supine through the prone map's MapToMap mode.
    s, p = regs["supine"], regs["prone"]
    sv = np.flatnonzero(array(s, "RegistrationValid") == 1)[::5]
    uv = array(s, "RegisteredMapPosition")[sv]
    f = navigate(p, uv, "MapToMap")
    o = f.GetOutput()
    ok = array(o, "RegistrationValid") == 1
    back = np.linalg.norm(array(o, "RegisteredPosition3D")[ok] - array(s, "Position3D")[sv][ok], axis=1)
    # The prone point the query lands on is the supine vertex's RegisteredPosition3D.
    there = np.linalg.norm(array(o, "SurfacePoint")[ok] - array(s, "RegisteredPosition3D")[sv][ok], axis=1)
    check(ok.mean() > 0.95 and np.percentile(there, 95) < 0.01,
          "MapToMap on prone_map.vtp: %d of %d supine vertices' prone positions carried back; each at its "
          "prone wall point (p95 %.2g mm)" % (ok.sum(), len(sv), np.percentile(there, 95)))
    med, p95 = np.median(back), np.percentile(back, 95)
    check(med <= ROUND_TRIP_MEDIAN and p95 <= ROUND_TRIP_P95,
          "supine -> prone -> supine returns within median %.2f mm (<= %.1f), p95 %.2f mm (<= %.1f), max %.1f mm; "
          "%d across the supine map's cut" % (med, ROUND_TRIP_MEDIAN, p95, ROUND_TRIP_P95, back.max(),
                                               array(o, "RegistrationAcrossCut").sum()))
    check(np.allclose(vtk_to_numpy(o.GetPoints().GetData())[ok][:, :2], array(o, "RegisteredMapPosition")[ok][:, :2]),
          "MapToMap's points are at the other map's (u, v)")
    # Its (u, v) and its 3D point agree: the supine map at that (u, v) is that wall point, also
    # for the triangles across the supine map's cut (their heaviest corner's (u, v)).
    cut = array(o, "RegistrationAcrossCut")[ok] == 1
    there = array(navigate(regs["supine"], array(o, "RegisteredMapPosition")[ok], "MapToSurface").GetOutput(),
                  "SurfacePoint")
    gap = np.linalg.norm(there - array(o, "RegisteredPosition3D")[ok], axis=1)
    check(np.median(gap) < 0.2 and np.percentile(gap, 95) < 1.0 and cut.sum() > 0 and gap[cut].max() < 3.0,
          "the supine map at MapToMap's (u, v) is its RegisteredPosition3D: median %.3f mm, p95 %.3f mm; "
          "across the cut (%d points) max %.2f mm (< 3: an edge)" % (np.median(gap), np.percentile(gap, 95),
                                                                   cut.sum(), gap[cut].max() if cut.any() else 0))

    # The supine polyps: on the supine map, then to the prone wall through the map.
    polyps = {int(e["id"]): e for e in doc["polyps"]}
    ids = sorted(polyps)
    centre = np.array([polyps[i]["supine_lps"] for i in ids])
    predicted = np.array([polyps[i]["prone_predicted_lps"] for i in ids])
    truth = np.array([polyps[i]["prone_true_lps"] for i in ids])
    rows = np.loadtxt(os.path.join(folders["supine"], "polyps.csv"), delimiter=",", skiprows=1, ndmin=2)
    radius = np.array([rows[rows[:, 0] == i][0, 1] / 2.0 for i in ids])
    on_map = navigate(s, centre, "SurfaceToMap").GetOutput()
    carried = navigate(s, array(on_map, "MapPosition"), "MapToMap").GetOutput()
    check(np.all(array(carried, "RegistrationValid") == 1), "every supine polyp has a registered counterpart")
    prone3d = array(carried, "RegisteredPosition3D")
    vs_json = np.linalg.norm(prone3d - predicted, axis=1)
    vs_truth = np.linalg.norm(prone3d - truth, axis=1)
    check(np.all(vs_json <= radius + 1.5),
          "the map route agrees with registration.json's predictions: %s mm (<= radius + 1.5: the map "
          "route ends on the wall, the prediction at the centre)" % np.round(vs_json, 2))
    check(np.median(vs_truth) <= 5.0 and np.percentile(vs_truth, 95) <= 15.0,
          "the map route's prone polyps vs the truth: %s mm (median %.2f <= 5, p95 %.2f <= 15)"
          % (np.round(vs_truth, 2), np.median(vs_truth), np.percentile(vs_truth, 95)))

    t = doc["timing"]
    print("timing: registration %.3f s, both maps' correspondence %.3f s (ratio %.2f), %d + %d vertices; load %s"
          % (t["register_s"], t["correspondence_s"], t["correspondence_s"] / t["register_s"],
             s.GetNumberOfPoints(), p.GetNumberOfPoints(), os.getloadavg()))

    # Bad input: MapToMap on a map without the correspondence; a Valid array of 3 components.
    errors = ErrorCapture()
    said = lambda: " | ".join(vtk_error_messages(errors.text(), "vtkTubeMapMapNavigation"))
    errors.clear()
    f = navigate(maps["supine"], uv[:3], "MapToMap")
    check("MapToMap needs the map's point arrays RegisteredPosition3D" in said()
          and f.GetOutput().GetNumberOfPoints() == 0,
          "MapToMap on a map without the correspondence is refused by name (%r)" % said())
    broken = vtk.vtkPolyData()
    broken.ShallowCopy(s)
    bad = vtk.vtkDoubleArray()
    bad.SetName("RegistrationValid")
    bad.SetNumberOfComponents(3)
    bad.SetNumberOfTuples(s.GetNumberOfPoints())
    bad.Fill(1)
    broken.GetPointData().AddArray(bad)
    errors.clear()
    f = navigate(broken, uv[:3], "MapToMap")
    check("RegistrationValid array needs 1 component" in said() and f.GetOutput().GetNumberOfPoints() == 0,
          "a 3-component RegistrationValid is refused by name (%r)" % said())
finally:
    shutil.rmtree(tmp, ignore_errors=True)
