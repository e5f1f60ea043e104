"""`tubemap map --whole-colon` (issue 24, item 2): every air segment of the colon on one map.

1. Collapsed phantoms (`tubemap phantom --collapse N`, 2.5 mm CT) mapped from the CT alone
   (the colon's course chained through the collapses, N = 1, 2, 3: issue 24 item 3) and, for
   N = 2, with a colon label made from the same phantom without its collapses (tubemap_testing's
   label_of_uncollapsed_phantom: its CT's air, independent of the code under test). For each:
   N + 1 segments, all mapped, in colon order, each fold-free (0 flipped triangles) and valid;
   N gaps, each gap's ends (gaps.vtp's Position3D, taken to the true centerline) within 5 mm of
   collapsed.csv, each gap as long on the map (gaps.vtp's 2D polyline) as along the course's
   centerline (1 mm) and as the true collapse (10 mm: two ends); map.vtp's ColonSegmentId on every point and cell; the
   navigation round trip per segment (vtkTubeMapMapNavigation: map point -> 3D wall point, whose
   nearest surface.vtp vertex is that segment's, -> the same map point; ColonSegmentId reported); map.png has the
   gaps' dashes (N = 2 rendered).
2. Bad input: a label over soft tissue only (no air in it), and --whole-colon with a mesh:
   the exit code and one "tubemap: error:" line naming the problem, nothing left
   in --out; the map filter's placed skeleton (port 3) with a mesh in metres, or of one point:
   refused before any work.
3. The real TotalSegmentator CT (example_ct_sm.nii.gz, label 20 of example_seg.nii.gz), when
   ../shared/data has it: every segment mapped, fold-free, mapped_length_fraction in report.json
   (printed; not skipped when absent, the phantom part carries the test)."""
import csv
import json
import os
import shutil
import subprocess
import tempfile

import numpy as np
import vtk
from vtk.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import tubemap
from tubemap_testing import ErrorCapture, check, label_of_uncollapsed_phantom, read_polydata, write_metaimage

tool = os.path.join(os.environ["TUBEMAP_BIN"], "tubemap")
BOUND = 5.0  # mm, issue 24
tmp = tempfile.mkdtemp(prefix="tubemap-whole-colon-")


def run(args):
    res = subprocess.run([tool] + args, capture_output=True, text=True, timeout=600)
    return res.returncode, [l for l in res.stderr.splitlines() if l.strip()]


def navigation(map_data, mode, points):
    pts = vtk.vtkPoints()
    pts.SetData(numpy_to_vtk(np.ascontiguousarray(points, dtype=float), deep=True))
    pd = vtk.vtkPolyData()
    pd.SetPoints(pts)
    nav = tubemap.vtkTubeMapMapNavigation()
    nav.SetInputData(0, map_data)
    nav.SetInputData(1, pd)
    nav.SetMode(mode)
    nav.Update()
    return nav.GetOutput()


label = label_of_uncollapsed_phantom(os.path.join(tmp, "uncollapsed"))
label_file = write_metaimage(label, os.path.join(tmp, "label.mha"), compression=True)

# The colon's course from the CT alone for N = 1, 2, 3 (item 3), and along the label for N = 2.
for n, source in ((1, "ct"), (2, "ct"), (3, "ct"), (2, "label")):
    tag = "N=%d %s" % (n, source)
    ph = os.path.join(tmp, "phantom%d" % n)
    if not os.path.isdir(ph):
        rc, lines = run(["phantom", "--out", ph, "--seed", "3", "--collapse", str(n), "--spacing", "2.5",
                         "--rings", "3", "--ring-vertices", "24", "--polyps", "none", "--quiet"])
        check(rc == 0 and not lines, "%s: collapsed phantom written (exit %d %r)" % (tag, rc, lines[:2]))
    out = os.path.join(tmp, "map%d%s" % (n, source))
    render = [] if source == "label" else ["--no-render"]
    course = ["--colon-label", label_file + ":1"] if source == "label" else []
    rc, lines = run(["map", "--dicom", os.path.join(ph, "dicom")] + course +
                    ["--whole-colon", "--faces", "8000", "--resolution", "400", "--out", out, "--quiet"]
                    + render)
    check(rc == 0 and not lines, "%s: whole-colon map, exit 0, no stderr line (%d %r)"
          % (tag, rc, lines[:3]))
    with open(os.path.join(out, "report.json")) as f:
        rep = json.load(f)
    segs, gaps = rep["segments"], rep["gaps"]
    print("%s: segments %s, gaps %s, mapped fraction %.3f" % (
        tag, [(round(s["start_arc_mm"]), round(s["end_arc_mm"]), s["flipped_triangles"]) for s in segs],
        [(round(g["start_arc_mm"]), round(g["end_arc_mm"]), round(g["map_length_mm"], 1)) for g in gaps],
        rep["whole_colon"]["mapped_length_fraction"]))
    check(len(segs) == n + 1 and all(s["mapped"] for s in segs) and [s["index"] for s in segs] == list(range(n + 1)),
          "%s: %d segments, all mapped" % (tag, n + 1))
    check(all(segs[i]["end_arc_mm"] <= segs[i + 1]["start_arc_mm"] for i in range(n)), "%s: in colon order" % tag)
    check(all(s["flipped_triangles"] == 0 and s["valid"] and s["area_mm2"] > 0 for s in segs) and rep["valid"],
          "%s: every segment fold-free and valid" % tag)
    check(all(set(s) >= {"index", "length_mm", "area_mm2", "flipped_triangles", "start_arc_mm", "end_arc_mm"}
              for s in segs) and all(set(g) >= {"start_arc_mm", "end_arc_mm", "length_mm"} for g in gaps),
          "%s: report.json segments and gaps carry their fields" % tag)
    check(len(gaps) == n, "%s: %d gaps (got %d)" % (tag, n, len(gaps)))
    check("colon_segments" in rep, "%s: colon_segments kept" % tag)

    # Gaps against the truth (the phantom's own centerline and collapsed.csv).
    truth = read_polydata(os.path.join(ph, "centerline.vtp"))
    tp = vtk_to_numpy(truth.GetPoints().GetData())
    ta = vtk_to_numpy(truth.GetPointData().GetArray("ArcLength"))
    with open(os.path.join(ph, "collapsed.csv")) as f:
        collapsed = sorted((float(r["start_arc_mm"]), float(r["end_arc_mm"])) for r in csv.DictReader(f))
    gap_lines = read_polydata(os.path.join(out, "gaps.vtp"))
    check(gap_lines.GetNumberOfCells() == n, "%s: gaps.vtp has one polyline per gap" % tag)
    g3 = vtk_to_numpy(gap_lines.GetPointData().GetArray("Position3D"))
    g2 = vtk_to_numpy(gap_lines.GetPoints().GetData())[:, :2]
    for c, (a, b) in enumerate(collapsed):
        ids = vtk.vtkIdList()
        gap_lines.GetCellPoints(c, ids)
        ids = [ids.GetId(i) for i in range(ids.GetNumberOfIds())]
        ends = [float(ta[np.argmin(np.linalg.norm(tp - g3[i], axis=1))]) for i in (ids[0], ids[-1])]
        ga, gb = min(ends), max(ends)
        check(abs(ga - a) <= BOUND and abs(gb - b) <= BOUND,
              "%s: gap %d at %.1f-%.1f mm of the true centerline, collapse %.1f-%.1f (within %g mm)"
              % (tag, c, ga, gb, a, b, BOUND))
        map_length = float(np.linalg.norm(np.diff(g2[ids], axis=0), axis=1).sum())
        # On the map the gap is as long as along the course's centerline (to the layout's 1 mm
        # resampling); against the true collapse, within twice BOUND: each end is within BOUND
        # (checked above), and the CT course's ends are up to a voxel (2.5 mm) outside each.
        check(abs(map_length - (b - a)) <= 2 * BOUND and abs(map_length - gaps[c]["length_mm"]) <= 1.0,
              "%s: gap %d is %.1f mm on the map, %.1f mm collapsed, %.1f mm along the label's centerline"
              % (tag, c, map_length, b - a, gaps[c]["length_mm"]))

    # Which segment each map point and cell shows, and navigation across the segments.
    m = read_polydata(os.path.join(out, "map.vtp"))
    cell_seg = vtk_to_numpy(m.GetCellData().GetArray("ColonSegmentId"))
    point_seg = vtk_to_numpy(m.GetPointData().GetArray("ColonSegmentId"))
    check(len(cell_seg) == m.GetNumberOfCells() and len(point_seg) == m.GetNumberOfPoints() and
          sorted(set(cell_seg.tolist())) == list(range(n + 1)),
          "%s: map.vtp's ColonSegmentId on every point and cell, every segment present" % tag)
    conn = vtk_to_numpy(m.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    uv = vtk_to_numpy(m.GetPoints().GetData())
    a, b, c = (uv[conn[:, i], :2] for i in range(3))
    signed = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])
    # One orientation over the whole map: every segment seen from inside the lumen, whichever way
    # its own centerline ran.
    check(len(set(np.sign(signed).tolist())) == 1,
          "%s: every triangle of every segment has the map's one orientation" % tag)
    surface = read_polydata(os.path.join(out, "surface.vtp"))
    sp = vtk_to_numpy(surface.GetPoints().GetData())
    ss = vtk_to_numpy(surface.GetPointData().GetArray("ColonSegmentId"))
    rng = np.random.default_rng(n)
    for k in range(n + 1):
        tri = rng.choice(np.flatnonzero(cell_seg == k), 20, replace=False)
        query = uv[conn[tri]].mean(axis=1)
        back = navigation(m, 2, query)  # MapToSurface
        wall = vtk_to_numpy(back.GetPointData().GetArray("SurfacePoint"))
        segment = vtk_to_numpy(back.GetPointData().GetArray("ColonSegmentId"))
        valid = vtk_to_numpy(back.GetPointData().GetArray("NavigationValid"))
        # Each wall point's nearest surface.vtp vertex is of segment k.
        owner = [int(ss[np.argmin(np.linalg.norm(sp - w, axis=1))]) for w in wall]
        again = navigation(m, 0, wall)  # SurfaceToMap
        err = np.linalg.norm(vtk_to_numpy(again.GetPointData().GetArray("MapPosition"))[:, :2] - query[:, :2], axis=1)
        check(valid.all() and (segment == k).all() and owner == [k] * len(owner) and err.max() < 0.01,
              "%s: segment %d: map -> wall -> map round trip (20 points, max %.2g mm), ColonSegmentId %d, "
              "the wall points on that segment's surface" % (tag, k, err.max(), k))
    expected = "colon label" if source == "label" else "ct course"
    check(rep["colon_segments"]["source"] == expected and
          all(sg["segmentation"]["kept_by"] == ("colon label" if source == "label" else "colon course")
              for sg in segs),
          "%s: the course is the %s's, each segment's lumen chosen by its seed" % (tag, expected))
    if source == "label":
        r = vtk.vtkPNGReader()
        r.SetFileName(os.path.join(out, "map.png"))
        r.Update()
        px = vtk_to_numpy(r.GetOutput().GetPointData().GetScalars())
        dashes = np.count_nonzero((px[:, 0] == 230) & (px[:, 1] == 40) & (px[:, 2] == 40))
        check(dashes > 20, "N=2: map.png has the gaps' dashes (%d pixels)" % dashes)

# --- 2. Bad input ---------------------------------------------------------------------------
dicom = ["map", "--dicom", os.path.join(tmp, "phantom1", "dicom"), "--whole-colon"]


def refused(args, code, phrase, what):
    out = os.path.join(tmp, "refused")
    rc, lines = run(args + ["--out", out, "--quiet"])
    check(rc == code and len(lines) == 1 and lines[0].startswith("tubemap: error:") and phrase in lines[0]
          and not os.path.exists(out),
          "%s: exit %d, one error line naming it, nothing in --out (%d %r)" % (what, code, rc, lines[:2]))


tissue = vtk.vtkImageData()
tissue.DeepCopy(label)
values = vtk_to_numpy(tissue.GetPointData().GetScalars())
dims = tissue.GetDimensions()
grid = values.reshape(dims[2], dims[1], dims[0])
grid[:] = 0
# A slab of voxels at the edge of the body, where the phantom's CT has soft tissue and no air.
grid[dims[2] // 2 - 8:dims[2] // 2 + 8, 2:8, dims[0] // 2 - 8:dims[0] // 2 + 8] = 1
tissue.Modified()
tissue_file = write_metaimage(tissue, os.path.join(tmp, "tissue.mha"))
refused(dicom + ["--colon-label", tissue_file], 3, "colon label", "a label that covers no air")
refused(["map", "--mesh", os.path.join(tmp, "uncollapsed", "surface.vtp"), "--centerline",
         os.path.join(tmp, "uncollapsed", "centerline.vtp"), "--whole-colon"], 2, "--whole-colon",
        "--whole-colon with a mesh instead of a CT")

# An uncollapsed colon from the CT alone: one segment, no gap, a valid map.
out = os.path.join(tmp, "uncollapsed_map")
rc, lines = run(["map", "--dicom", os.path.join(tmp, "uncollapsed", "dicom"), "--whole-colon",
                 "--faces", "8000", "--no-render", "--out", out, "--quiet"])
rep = json.load(open(os.path.join(out, "report.json"))) if rc == 0 else {}
check(rc == 0 and not lines and len(rep["segments"]) == 1 and not rep["gaps"] and rep["valid"]
      and rep["segments"][0]["flipped_triangles"] == 0,
      "an uncollapsed colon: one segment, no gap, a valid map (exit %d %r)" % (rc, lines[:2]))

# The map filter's placed skeleton (port 3) refused where it cannot be placed: a mesh in metres
# (the filter would scale it, not the skeleton), a skeleton of one point. Before any work.
errors = ErrorCapture()
uncollapsed = os.path.join(tmp, "uncollapsed")
for what, scale, skeleton, phrase in (
        ("a mesh in metres", 0.001, [(0, 0, 0), (100, 0, 0)], "the mesh must be in mm"),
        ("a skeleton of one point", 1.0, [(0, 0, 0)], "at least 2 points")):
    parts = []
    for name in ("surface.vtp", "centerline.vtp"):
        pd = read_polydata(os.path.join(uncollapsed, name))
        pts = vtk_to_numpy(pd.GetPoints().GetData()) * scale
        pd.GetPoints().SetData(numpy_to_vtk(np.ascontiguousarray(pts), deep=True))
        pd.GetPointData().RemoveArray("Radius")
        parts.append(pd)
    line = vtk.vtkPolyData()
    line_points = vtk.vtkPoints()
    for p in skeleton:
        line_points.InsertNextPoint(p)
    line.SetPoints(line_points)
    f = tubemap.vtkTubeMapContextPreservingMap()
    f.SetInputData(0, parts[0])
    f.SetInputData(1, parts[1])
    f.SetInputData(3, line)
    out, err = errors.update(f)
    check(out.GetNumberOfPoints() == 0 and phrase in err,
          "map filter with a placed skeleton, %s: refused ('%s'), empty output" % (what, phrase))

# --- 3. The real CT -------------------------------------------------------------------------
real = os.path.join(os.environ.get("TUBEMAP_DATA_DIR", ""), "totalseg-ct")
if os.path.exists(os.path.join(real, "example_seg.nii.gz")):
    out = os.path.join(tmp, "real")
    rc, lines = run(["map", "--volume", os.path.join(real, "example_ct_sm.nii.gz"), "--colon-label",
                     os.path.join(real, "example_seg.nii.gz") + ":20", "--whole-colon", "--no-render",
                     "--out", out, "--quiet"])
    check(rc == 0 and not lines, "real CT: whole-colon map, exit 0 (%d %r)" % (rc, lines[:2]))
    with open(os.path.join(out, "report.json")) as f:
        rep = json.load(f)
    w = rep["whole_colon"]
    print("real CT: %d of %d segments mapped, flips %s, %.3f of the label's %.0f mm mapped" % (
        w["segments_mapped"], w["segments_total"], [s["flipped_triangles"] for s in rep["segments"]],
        w["mapped_length_fraction"], w["colon_length_mm"]))
    check(w["segments_mapped"] == w["segments_total"] >= 2 and all(s["flipped_triangles"] == 0 for s in rep["segments"]),
          "real CT: every segment mapped, fold-free")
    check(0.5 < w["mapped_length_fraction"] <= 1.0 and
          rep["colon_segments"]["mapped_length_fraction"] == w["mapped_length_fraction"],
          "real CT: mapped_length_fraction %.3f in report.json" % w["mapped_length_fraction"])
else:
    print("note: the real TotalSegmentator CT is absent (%s); its part is not run" % real)

shutil.rmtree(tmp, ignore_errors=True)
print("ok: whole-colon map")
