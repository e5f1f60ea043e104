"""Determinism and invariance of `tubemap map` (issue 9), on a coarse phantom (3k faces) and
the real colon (5.):
  1. the same input twice with --threads 1: map.vtp points identical bit for bit;
  2. --threads 1 vs --threads 2: map.vtp points identical bit for bit (the figure printed is the
     largest difference relative to the map's extent, and whether the bits agree);
  3. mesh, centerline and Radius scaled by 1000 and by 0.001 (a colon read as micrometres or
     metres: the pipeline brings it into mm by that power of 1000 and scales the map back): the
     map divided by the factor equals the map of the original to 1e-6 relative to its extent;
  4. a rigid rotation of mesh and centerline with the view plane rotated alike (--view with the
     rotated right and up vectors): the same map to 1e-6 relative;
  5. 3 and 4 on the real colon (20k faces, skipped without the shared data).
Every comparison prints its figure. A comparison listed in KNOWN_DEFECTS is reported loudly
(with its figure) but does not fail the test while the defect is open; any other failure does.
TUBEMAP_INVARIANCE_STRICT=1 makes the known defects fail too.
"""
import json
import os
import shutil
import sys
import tempfile

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

from tubemap_testing import SKIP, read_polydata, run_timed, with_points

# Comparisons that fail today: name -> the defect (reported in issue 9, with the figures).
# Fixed: "scale x1000", "scale x0.001" and "rigid rotation" (round-off decided Dijkstra and
# nearest-vertex ties on the regular rings, the spacing relaxation amplified round-off to 1e-3
# of the extent, and the straight end edges of the boundary were collinear only to round-off,
# so the target triangulation differed; now 3e-14 .. 6e-14).
KNOWN_DEFECTS = {}

TOOL = os.path.join(os.environ["TUBEMAP_BIN"], "tubemap")
STRICT = os.environ.get("TUBEMAP_INVARIANCE_STRICT", "") == "1"
RELATIVE = 1e-6


def run(args, timeout=300):
    return run_timed([TOOL] + args + ["--quiet"], timeout)


def write_poly(path, pd, pts):
    out = with_points(pd, pts)
    w = vtk.vtkXMLPolyDataWriter()
    w.SetFileName(path)
    w.SetInputData(out)
    w.SetDataModeToBinary()
    assert w.Write() == 1
    return out


def points(pd):
    return vtk_to_numpy(pd.GetPoints().GetData()).astype(np.float64).copy()


failures, known = [], []


def verdict(name, ok, figure):
    if ok:
        print("ok: %s (%s)" % (name, figure))
    elif name in KNOWN_DEFECTS and not STRICT:
        print("KNOWN DEFECT (not failing): %s: %s -- %s" % (name, figure, KNOWN_DEFECTS[name]))
        known.append(name)
    else:
        print("FAIL: %s: %s" % (name, figure))
        failures.append(name)
    sys.stdout.flush()


def the_map(tmp, tag, mesh, centerline, extra, timeout=300):
    out = os.path.join(tmp, "map_" + tag)
    rc, err, secs = run(["map", "--mesh", mesh, "--centerline", centerline, "--out", out,
                         "--no-render"] + extra, timeout)
    if rc != 0:
        return None, "exit %s: %s (%.1f s)" % (rc, err[-300:], secs)
    pd = read_polydata(os.path.join(out, "map.vtp"))
    rep = json.load(open(os.path.join(out, "report.json")))
    ids = pd.GetPointData().GetArray("OriginalVertexId")
    ids = vtk_to_numpy(ids).astype(np.int64).copy() if ids is not None else None
    return (points(pd), rep, ids), "%.1f s" % secs


def matched_difference(a, b):
    """When the vertex counts differ (the slicing cut differs): for every vertex of map a, the
    distance to the nearest vertex of map b with the same OriginalVertexId; the largest, relative
    to a's extent, and how many input vertices have a different number of copies."""
    pa, _, ia = a
    pb, _, ib = b
    if ia is None or ib is None:
        return None, None
    extent = float(np.abs(pa - pa.mean(axis=0)).max())
    by_id = {}
    for k, v in enumerate(ib):
        by_id.setdefault(int(v), []).append(k)
    worst, missing = 0.0, 0
    for k, v in enumerate(ia):
        cand = by_id.get(int(v))
        if not cand:
            missing += 1
            continue
        worst = max(worst, float(np.min(np.linalg.norm(pb[cand] - pa[k], axis=1))))
    counts_a = np.bincount(ia)
    counts_b = np.bincount(ib, minlength=len(counts_a))[: len(counts_a)]
    return worst / extent, int(np.count_nonzero(counts_a != counts_b)) + missing


def describe(ref, other):
    same, rel = compare(ref[0], other[0])
    if rel is not None:
        return same, rel, "bitwise %s, max relative difference %.3g" % (same, rel)
    m, differing = matched_difference(ref, other)
    text = "%d vs %d map points" % (len(ref[0]), len(other[0]))
    if m is not None:
        text += "; %d input vertices cut differently; matched by OriginalVertexId the largest " \
                "difference is %.3g relative" % (differing, m)
    return False, None, text


def compare(a, b):
    """(bitwise equal, max |a - b| relative to a's extent) or (False, None) on a size mismatch."""
    if a.shape != b.shape:
        return False, None
    extent = float(np.abs(a - a.mean(axis=0)).max())
    return bool(np.array_equal(a, b)), float(np.abs(a - b).max()) / extent


ROTATION_AXIS = np.array([1.0, 2.0, 3.0]) / np.sqrt(14.0)
ROTATION_ANGLE = np.radians(40.0)


def rotation():
    axis, angle = ROTATION_AXIS, ROTATION_ANGLE
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * k @ k


IDENTITY_VIEW = ["--view", "1,0,0,0,0,1"]  # explicit, so the rotated runs can rotate it alike


def write_transformed(tmp, tag, mpd, cpd, rmat, scale):
    """Mesh and centerline with every point p -> scale * rmat p (and the centerline's Radius,
    if any, times scale), and the view plane rotated alike. Returns (mesh, centerline, view)."""
    mesh, cl = os.path.join(tmp, tag + "_mesh.vtp"), os.path.join(tmp, tag + "_cl.vtp")
    write_poly(mesh, mpd, scale * (points(mpd) @ rmat.T))
    out = write_poly(cl, cpd, scale * (points(cpd) @ rmat.T))
    radius = out.GetPointData().GetArray("Radius")
    if radius is not None:
        for i in range(radius.GetNumberOfTuples()):
            radius.SetValue(i, radius.GetValue(i) * scale)
        w = vtk.vtkXMLPolyDataWriter()
        w.SetFileName(cl)
        w.SetInputData(out)
        w.SetDataModeToBinary()
        assert w.Write() == 1
    right, up = rmat @ np.array([1.0, 0, 0]), rmat @ np.array([0, 0, 1.0])
    return mesh, cl, ["--view", ",".join("%.17g" % v for v in np.concatenate([right, up]))]


def check_transforms(tmp, label, mpd, cpd, base, timeout):
    """Scaled x1000 and x0.001 (the pipeline brings the input into mm by that power of 1000 and
    scales the map back) and rigidly rotated with the view plane: the map (divided by the scale)
    equals `base` to RELATIVE of its extent."""
    for name, rmat, scale in (("scale x1000", np.eye(3), 1000.0),
                              ("scale x0.001", np.eye(3), 0.001),
                              ("rigid rotation", rotation(), 1.0)):
        name = label + name
        tag = name.replace(" ", "_")
        mesh, cl, view = write_transformed(tmp, tag, mpd, cpd, rmat, scale)
        got, info = the_map(tmp, tag, mesh, cl, view + ["--threads", "1"], timeout=timeout)
        if got is None:
            verdict(name, False, info)
            continue
        same, rel, text = describe(base, (got[0] / scale,) + got[1:])
        verdict(name, rel is not None and rel <= RELATIVE,
                "map / %g against the map: %s (tolerance %g), %s" % (scale, text, RELATIVE, info))


def colon_checks(tmp):
    """The real colon (GCA, 20k faces, its midline without radius): rotated, x1000 and x0.001
    against the original to 1e-6 of the extent (issue 9). Before the boundary polygon was put on
    a grid, one Steiner point of the target triangulation differed and the maps were 2.2e-3 of
    the extent apart in all three; measured after: 4.6e-13 rotated, 2.6e-16 x1000, 2.3e-13
    x0.001."""
    data = os.environ.get("TUBEMAP_DATA_DIR", "")
    mesh_file = os.path.join(data, "gca-colon", "large_intestine_20k.vtk")
    midline = os.path.join(data, "gca-colon", "large_intestine_path.json")
    if not (data and os.path.exists(mesh_file) and os.path.exists(midline)):
        print("skipped: the real colon (no gca-colon under TUBEMAP_DATA_DIR)")
        return
    import tubemap  # the midline JSON reader
    r = vtk.vtkPolyDataReader()
    r.SetFileName(mesh_file)
    r.Update()
    j = tubemap.vtkTubeMapMidlineJSONReader()
    j.SetFileName(midline)
    j.Update()
    # The reference as the others: written by write_transformed (double points), identity view.
    mesh, cl, view = write_transformed(tmp, "colon", r.GetOutput(), j.GetOutput(), np.eye(3), 1.0)
    ref, info = the_map(tmp, "colon", mesh, cl, view + ["--threads", "1"], timeout=120)
    if ref is None:
        verdict("colon reference map", False, info)
        return
    print("colon reference map: %d points, %s" % (len(ref[0]), info))
    check_transforms(tmp, "colon ", read_polydata(mesh), read_polydata(cl), ref, timeout=120)


def main():
    if not os.path.exists(TOOL):
        print("SKIP: %s not built" % TOOL)
        sys.exit(SKIP)
    tmp = tempfile.mkdtemp(prefix="tubemap-invariance-")
    try:
        ph = os.path.join(tmp, "phantom")
        rc, err, _ = run(["phantom", "--out", ph, "--rings", "12", "--ring-vertices", "12",
                          "--no-dicom", "--polyps", "none"])
        if rc != 0:
            print("FAIL: phantom: %s" % err)
            sys.exit(1)
        mesh, cl = os.path.join(ph, "surface.vtp"), os.path.join(ph, "centerline.vtp")
        view = IDENTITY_VIEW

        base, info = the_map(tmp, "t1a", mesh, cl, view + ["--threads", "1"])
        if base is None:
            print("FAIL: the reference map: %s" % info)
            sys.exit(1)
        ref = base[0]
        print("reference map: %d points, %s" % (len(ref), info))

        def identical(name, tag, threads):
            """The map of the same input with --threads `threads` equals the reference bit for bit."""
            other, info = the_map(tmp, tag, mesh, cl, view + ["--threads", threads])
            if other is None:
                verdict(name, False, info)
            else:
                same, rel, text = describe(base, other)
                verdict(name, same, text)

        # 1. Same input twice.
        identical("same input twice", "t1b", "1")
        # 2. One thread against two.
        identical("--threads 1 vs 2", "t2", "2")

        # 3. Scaled by 1000 and by 0.001; 4. rigidly rotated, the view plane rotated alike. The
        # x1000 colon is 1.5 km long at the default 1 mm resampling: bounded, a slow run is a
        # finding too.
        check_transforms(tmp, "", read_polydata(mesh), read_polydata(cl), base, timeout=30)

        # 5. The same on the real colon.
        colon_checks(tmp)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    if known:
        print("KNOWN DEFECTS still open (%d): %s" % (len(known), "; ".join(known)))
    if failures:
        print("FAIL: %s" % "; ".join(failures))
        sys.exit(1)


if __name__ == "__main__":
    main()
