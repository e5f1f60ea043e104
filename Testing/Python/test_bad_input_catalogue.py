"""The bad-input catalogue (issue 9): every malformed input to `tubemap map` (and to the imaging
filters) gives its documented outcome, never a crash, a hang, a wrong answer or a partial file.

Each case builds its input in a temporary folder from a coarse phantom, runs the CLI
($TUBEMAP_BIN/tubemap) with a time limit, and asserts:
  - refusals: the exit code (`tubemap --help`: 1 computation failed, 2 bad command line,
    3 unusable input/output), exactly one non-empty line on stderr, starting "tubemap: error: "
    and containing the phrase stated for the case (case-insensitive), and no file left in --out;
  - documented repairs: exit 0, every output written, and the repair visible in report.json or
    in map.vtp (same vertex count as the clean input's map, handles counted, ...).
A negative exit code (a signal) or running past the time limit is always a failure.

Under the sanitizers (scripts/ci-sanitizers.sh runs this file against an ASan+UBSan build of the
CLI): a sanitizer report on stderr, or the sanitizers' exit code (the `exitcode=` the script sets
in ASAN_OPTIONS, chosen so it cannot be mistaken for the refusal codes 1-3), is always a failure,
whatever the case expected. The script sets TUBEMAP_SANITIZERS=1; the one case that loads the
tubemap Python package into this (uninstrumented) interpreter is then skipped.

Cases listed in KNOWN_DEFECTS are real defects (reported in issue 9): they are skipped with a
loud message so the run stays green while they are fixed; TUBEMAP_CATALOGUE_ALL=1 runs them too
(the way to check a fix). A case that fails and is not listed fails the test.
"""
import json
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import time

import numpy as np
import vtk
from vtk.util.numpy_support import numpy_to_vtk, vtk_to_numpy

from tubemap_testing import SKIP, CaseFailure, read_polydata, run_case, volume_image, write_metaimage

# Cases that expose a defect today: name -> what is wrong (see the report of issue 9).
KNOWN_DEFECTS = {
}

# A mesh refused by validation inside the map stage ("map: input mesh: ...") is, by the help
# text, a failed computation that names the stage: exit 1.
MESH_REFUSED = 1

TOOL = os.path.join(os.environ["TUBEMAP_BIN"], "tubemap")
DATA = os.environ.get("TUBEMAP_DATA_DIR", "")
RUN_ALL = os.environ.get("TUBEMAP_CATALOGUE_ALL", "") == "1"
TIMEOUT = 120  # seconds per CLI run: a coarse map takes a few seconds
SANITIZERS = os.environ.get("TUBEMAP_SANITIZERS", "") == "1"
# What ASan, LeakSanitizer and UBSan print first in a report (each on stderr).
SANITIZER_MARKERS = ("ERROR: AddressSanitizer", "ERROR: LeakSanitizer", "runtime error:")


def sanitizer_exit_code():
    """The exit code a sanitizer report ends the CLI with: `exitcode=` in ASAN_OPTIONS (set by
    scripts/ci-sanitizers.sh, which defines the value), or None when not set."""
    for opt in os.environ.get("ASAN_OPTIONS", "").replace(",", ":").split(":"):
        key, _, value = opt.partition("=")
        if key.strip() == "exitcode" and value.strip().lstrip("-").isdigit():
            return int(value)
    return None


SANITIZER_EXIT = sanitizer_exit_code()

def require(cond, message):
    if not cond:
        raise CaseFailure(message)


def check_sanitizers(res):
    """A sanitizer report fails the case before its exit code is compared with the expected one
    (a UBSan report would otherwise exit 1, an expected refusal code, without exitcode=)."""
    report = [l for l in res.stderr.splitlines() if any(m in l for m in SANITIZER_MARKERS)]
    if report or (SANITIZER_EXIT is not None and res.returncode == SANITIZER_EXIT):
        start = res.stderr.find(report[0]) if report else max(0, len(res.stderr) - 3000)
        raise CaseFailure("sanitizer report (exit %d): %s"
                          % (res.returncode, res.stderr[start:start + 3000]))


def run(args, timeout=TIMEOUT, prefix=()):
    """Runs the CLI (after `prefix`); returns (exit code, stderr lines, seconds). Crash, hang and
    sanitizer report raise CaseFailure."""
    t0 = time.time()
    try:
        res = subprocess.run(list(prefix) + [TOOL] + args, capture_output=True, text=True,
                             timeout=timeout, errors="replace")
    except subprocess.TimeoutExpired:
        raise CaseFailure("hang: no exit after %d s" % timeout)
    check_sanitizers(res)
    if res.returncode < 0:
        raise CaseFailure("crash: signal %d; stderr %r" % (-res.returncode, res.stderr[-500:]))
    lines = [l for l in res.stderr.splitlines() if l.strip()]
    return res.returncode, lines, time.time() - t0


def outputs(out):
    return sorted(os.listdir(out)) if os.path.isdir(out) else []


def expect_refusal(args, out, code, phrase):
    rc, lines, secs = run(args + ["--out", out, "--quiet"])
    require(rc == code, "exit %d, expected %d; stderr %r" % (rc, code, lines[-3:]))
    require(len(lines) == 1, "%d lines on stderr, expected one: %r" % (len(lines), lines[:4]))
    require(lines[0].startswith("tubemap: error: "), "stderr does not start 'tubemap: error: ': %r" % lines[0])
    phrases = phrase if isinstance(phrase, tuple) else (phrase,)
    require(any(p.lower() in lines[0].lower() for p in phrases),
            "the message lacks %s: %r" % (" or ".join(repr(p) for p in phrases), lines[0]))
    left = outputs(out)
    require(not left, "files left in the output folder: %s" % left)
    print("  exit %d: %s" % (rc, lines[0][:300]))
    return lines[0]


def expect_refusal_out(args, out, phrase, code=3):
    """A refusal where --out is itself the bad input (so it is not checked to be empty)."""
    rc, lines, secs = run(args + ["--out", out, "--quiet"])
    require(rc == code, "exit %d, expected %d; stderr %r" % (rc, code, lines[-3:]))
    require(len(lines) == 1 and lines[0].startswith("tubemap: error: ")
            and phrase.lower() in lines[0].lower(), "one error line with %r: %r" % (phrase, lines))
    print("  exit %d: %s" % (rc, lines[0][:300]))


def expect_map(args, out):
    """A successful map: exit 0, nothing on stderr, every output; returns report.json."""
    rc, lines, secs = run(args + ["--out", out, "--quiet", "--no-render"])
    require(rc == 0, "exit %d, expected 0: %r" % (rc, lines[-3:]))
    require(not lines, "stderr not empty on success: %r" % lines[:3])
    names = outputs(out)
    require(names == ["map.vtp", "report.json", "skeleton.png"], "outputs %s" % names)
    rep = json.load(open(os.path.join(out, "report.json")))
    require(rep["skeleton_intersections"] == 0, "skeleton intersections %s" % rep["skeleton_intersections"])
    require(rep["boundary_self_intersections"] == 0, "boundary self-intersections %s" % rep["boundary_self_intersections"])
    return rep


# ---- input builders -------------------------------------------------------------------------
def mesh_arrays(pd):
    pts = vtk_to_numpy(pd.GetPoints().GetData()).astype(np.float64)
    conn = vtk_to_numpy(pd.GetPolys().GetConnectivityArray()).astype(np.int64)
    return pts.copy(), conn.reshape(-1, 3).copy()


def write_poly(path, pts, tris=None, lines=None, point_arrays=None):
    pd = vtk.vtkPolyData()
    p = vtk.vtkPoints()
    p.SetDataTypeToDouble()
    p.SetData(numpy_to_vtk(np.ascontiguousarray(pts, dtype=np.float64), deep=True))
    pd.SetPoints(p)
    if tris is not None:
        cells = vtk.vtkCellArray()
        for t in tris:
            cells.InsertNextCell(len(t), [int(i) for i in t])
        pd.SetPolys(cells)
    if lines is not None:
        cells = vtk.vtkCellArray()
        for l in lines:
            cells.InsertNextCell(len(l), [int(i) for i in l])
        pd.SetLines(cells)
    for name, values in (point_arrays or {}).items():
        a = numpy_to_vtk(np.ascontiguousarray(values, dtype=np.float64), deep=True)
        a.SetName(name)
        pd.GetPointData().AddArray(a)
    w = vtk.vtkXMLPolyDataWriter()
    w.SetFileName(path)
    w.SetInputData(pd)
    w.SetDataModeToBinary()
    require(w.Write() == 1, "could not write the test input %s" % path)
    return path


def write_centerline(path, pts, radius=None):
    arrays = {"Radius": radius} if radius is not None else None
    return write_poly(path, pts, lines=[list(range(len(pts)))], point_arrays=arrays)


def centerline_arrays(path):
    pd = read_polydata(path)
    pts = vtk_to_numpy(pd.GetPoints().GetData()).astype(np.float64).copy()
    r = pd.GetPointData().GetArray("Radius")
    return pts, (vtk_to_numpy(r).astype(np.float64).copy() if r is not None else None)


def tetra(center, size):
    c = np.asarray(center, dtype=np.float64)
    pts = c + size * np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=np.float64)
    tris = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    return pts, tris


def edge_faces(tris):
    faces = {}
    for f, t in enumerate(tris):
        for k in range(3):
            e = tuple(sorted((int(t[k]), int(t[(k + 1) % 3]))))
            faces.setdefault(e, []).append(f)
    return faces


def far_apart_faces(tris, count, gap=40):
    """`count` faces no two of which share a vertex (spread along the face list)."""
    chosen, used = [], set()
    step = max(1, len(tris) // (count + 1))
    f = step // 2
    while len(chosen) < count and f < len(tris):
        if not used.intersection(int(i) for i in tris[f]):
            chosen.append(f)
            used.update(int(i) for i in tris[f])
            f += step
        else:
            f += 1
    return chosen


def add_handles(pts, tris, count):
    """Adds `count` handles: for each, two nearby faces are removed and their holes joined by a
    triangular prism (consistently oriented), raising the genus by one each."""
    tris = [list(t) for t in tris]
    centroids = pts[np.array(tris)].mean(axis=1)
    removed = set()
    n = len(tris)
    out_handles = 0
    edge = float(np.mean(np.linalg.norm(pts[np.array(tris)[:, 0]] - pts[np.array(tris)[:, 1]], axis=1)))
    for k in range(count):
        f1 = (k + 1) * n // (count + 2)
        # a face 3 mean edge lengths away on the surface: the prism is a short handle, like two
        # bowel walls fused where loops touch
        d = np.linalg.norm(centroids - centroids[f1], axis=1)
        f2 = None
        for cand in np.argsort(d):
            cand = int(cand)
            if d[cand] > 3.0 * edge and not set(tris[cand]) & set(tris[f1]) and cand not in removed:
                f2 = cand
                break
        if f2 is None:
            continue
        verts = set(tris[f1]) | set(tris[f2])
        if f1 in removed or f2 in removed or len(verts) != 6:
            continue
        a, b, c = tris[f1]
        dd, e, f = tris[f2]
        removed.update((f1, f2))
        # The removed faces held a->b->c and d->e->f; the prism's faces take those half-edges.
        for q in ((a, b, e, f), (b, c, dd, e), (c, a, f, dd)):
            tris.append([q[0], q[1], q[2]])
            tris.append([q[0], q[2], q[3]])
        out_handles += 1
    tris = [t for i, t in enumerate(tris) if i not in removed]
    require(out_handles == count, "could only build %d of %d handles" % (out_handles, count))
    return np.array(tris)


def copy_folder(src, dst, count=None):
    """Copies the files of a folder (not their modes: the shared data is read-only)."""
    os.makedirs(dst)
    names = sorted(os.listdir(src))[:count]
    for f in names:
        shutil.copyfile(os.path.join(src, f), os.path.join(dst, f))
    return names


def minimal_dicom_remove(src_dir, dst_dir, tag):
    """The first 8 slices with `tag` removed (enough for a volume; gdcmanon runs per file).
    Returns False (the case is skipped) when GDCM's gdcmanon is not installed."""
    if shutil.which("gdcmanon") is None:
        skip_case("gdcmanon (libgdcm-tools) not found")
        return False
    os.makedirs(dst_dir)
    for f in sorted(os.listdir(src_dir))[:8]:
        subprocess.run(["gdcmanon", "--dumb", "--remove", tag, "-i", os.path.join(src_dir, f),
                        "-o", os.path.join(dst_dir, f)], check=True, capture_output=True)
    return True


# ---- the cases ------------------------------------------------------------------------------
CASES = []
SKIPPED_CASES = []  # cases that could not run here: the whole test is then reported as skipped


def skip_case(why):
    """A case that cannot run here (a tool or shared data missing): recorded, so that ctest
    reports the test as skipped (exit 77) instead of counting the case as passed."""
    SKIPPED_CASES.append(why)
    print("  SKIP: " + why)


def case(name):
    def register(fn):
        CASES.append((name, fn))
        return fn
    return register


class Context:
    pass


C = Context()


def setup(tmp):
    C.tmp = tmp
    ph = os.path.join(tmp, "phantom")
    rc, lines, _ = run(["phantom", "--out", ph, "--rings", "12", "--ring-vertices", "12",
                        "--spacing", "4", "--noise", "0", "--polyps", "none", "--quiet"])
    require(rc == 0, "phantom: %r" % lines)
    C.mesh = os.path.join(ph, "surface.vtp")
    C.centerline = os.path.join(ph, "centerline.vtp")
    C.dicom = os.path.join(ph, "dicom")
    C.pts, C.tris = mesh_arrays(read_polydata(C.mesh))
    C.cl, C.radius = centerline_arrays(C.centerline)
    C.n = 0
    C.baseline = None


def path(name):
    C.n += 1
    return os.path.join(C.tmp, "%02d_%s" % (C.n, name))


def outdir():
    return path("out")


def baseline():
    """The clean coarse phantom's map (points of map.vtp), computed once."""
    if C.baseline is None:
        out = path("baseline")
        expect_map(["map", "--mesh", C.mesh, "--centerline", C.centerline], out)
        C.baseline = vtk_to_numpy(read_polydata(os.path.join(out, "map.vtp")).GetPoints().GetData()).copy()
    return C.baseline


def map_points(out):
    return vtk_to_numpy(read_polydata(os.path.join(out, "map.vtp")).GetPoints().GetData()).copy()


def expect_clean_map(mesh_file):
    """The defects of mesh_file are repaired away: a successful map with the clean map's points."""
    out = outdir()
    expect_map(["map", "--mesh", mesh_file, "--centerline", C.centerline], out)
    m = map_points(out)
    require(m.shape == baseline().shape, "map has %d points, the clean map %d" % (len(m), len(baseline())))


def mesh_case(pts, tris, code, phrase, extra=None):
    f = write_poly(path("mesh.vtp"), pts, tris)
    return expect_refusal(["map", "--mesh", f, "--centerline", C.centerline] + (extra or []),
                          outdir(), code, phrase)


@case("empty file")
def _():
    f = path("empty.vtp")
    open(f, "wb").close()
    expect_refusal(["map", "--mesh", f, "--centerline", C.centerline], outdir(), 3, "could not be parsed")


@case("not a mesh file (text named .vtp)")
def _():
    f = path("text.vtp")
    open(f, "w").write("this is not a VTK file\n" * 20)
    expect_refusal(["map", "--mesh", f, "--centerline", C.centerline], outdir(), 3, "could not be parsed")


@case("not a mesh file (random bytes named .stl)")
def _():
    f = path("noise.stl")
    open(f, "wb").write(bytes(np.random.RandomState(1).randint(0, 256, 5000).astype(np.uint8)))
    expect_refusal(["map", "--mesh", f, "--centerline", C.centerline], outdir(), 3, "surface file")


@case("unknown mesh extension")
def _():
    f = path("mesh.xyz")
    shutil.copy(C.mesh, f)
    expect_refusal(["map", "--mesh", f, "--centerline", C.centerline], outdir(), 3, "unknown extension")


@case("legacy .vtk holding an unstructured grid")
def _():
    f = path("grid.vtk")
    open(f, "w").write("# vtk DataFile Version 3.0\ngrid\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                       "POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\n")
    expect_refusal(["map", "--mesh", f, "--centerline", C.centerline], outdir(), 3, "does not hold polydata")


@case("empty mesh (valid file, no points)")
def _():
    mesh_case(np.zeros((0, 3)), [], 3, "no points")


@case("mesh of lines only (no triangles)")
def _():
    f = write_poly(path("lines.vtp"), C.pts, lines=[[0, 1, 2, 3]])
    expect_refusal(["map", "--mesh", f, "--centerline", C.centerline], outdir(), MESH_REFUSED, "no polygons")


@case("NaN coordinates")
def _():
    pts = C.pts.copy()
    pts[[5, 50, 500]] = np.nan
    mesh_case(pts, C.tris, 3, "point 5 has a non-finite coordinate")


@case("infinite coordinates")
def _():
    pts = C.pts.copy()
    pts[7, 1] = np.inf
    pts[70, 2] = -np.inf
    mesh_case(pts, C.tris, 3, "point 7 has a non-finite coordinate")


def fin_mesh():
    """The phantom with a third, dangling face on one edge (what decimators leave)."""
    t = C.tris[100]
    a, b = int(t[0]), int(t[1])
    pts = np.vstack([C.pts, C.pts[[a, b]].mean(axis=0) + [0.0, 0.0, 5.0]])
    return pts, np.vstack([C.tris, [[a, b, len(C.pts)]]])


@case("non-manifold edge (a fin on an edge, removed)")
def _():
    out = outdir()
    pts, tris = fin_mesh()
    rep = expect_map(["map", "--mesh", write_poly(path("fin.vtp"), pts, tris), "--centerline", C.centerline], out)
    rp = rep["repair"]
    require(rp["non_manifold_edges"] == 1 and rp["fin_triangles_removed"] == 1 and rp["vertices_split"] == 0,
            "report: %s (expected 1 non-manifold edge, 1 fin triangle removed)" % rp)
    m, b = map_points(out), baseline()
    require(m.shape == b.shape and np.abs(m - b).max() <= 1e-6 * np.abs(b - b.mean(axis=0)).max(),
            "without its fin the mesh maps like the clean phantom")


@case("non-manifold edge with --no-repair")
def _():
    pts, tris = fin_mesh()
    mesh_case(pts, tris, MESH_REFUSED, "non-manifold edges: 1", ["--no-repair"])


def touching_tetra():
    """The phantom with a tetrahedron touching it at vertex 200."""
    v = 200
    tp, tt = tetra(C.pts[v], 3.0)
    tp[0] = C.pts[v]
    pts = np.vstack([C.pts, tp[1:]])
    m = {0: v, 1: len(C.pts), 2: len(C.pts) + 1, 3: len(C.pts) + 2}
    return pts, np.vstack([C.tris, [[m[int(i)] for i in t] for t in tt]])


@case("non-manifold vertex (a tetrahedron touching at one vertex)")
def _():
    # The repair splits the vertex; what is left is two surfaces, which no tube map can take.
    pts, tris = touching_tetra()
    mesh_case(pts, tris, MESH_REFUSED, "2 components after the non-manifold repair")


@case("non-manifold vertex with --no-repair")
def _():
    pts, tris = touching_tetra()
    mesh_case(pts, tris, MESH_REFUSED, "non-manifold vertices: 1", ["--no-repair"])


@case("many non-manifold edges (40 fins)")
def _():
    pts, tris = list(C.pts), list(C.tris)
    for f in range(0, 40 * 25, 25):
        a, b = int(C.tris[f][0]), int(C.tris[f][1])
        pts.append(C.pts[[a, b]].mean(axis=0) + [0.0, 0.0, 5.0])
        tris.append([a, b, len(pts) - 1])
    mesh_case(np.array(pts), np.array(tris), MESH_REFUSED, "non-manifold edges: 40 of")


@case("open boundary, 1 loop")
def _():
    mesh_case(C.pts, np.delete(C.tris, [300], axis=0), MESH_REFUSED, "open boundary with 1 loop")


@case("open boundary, 3 loops")
def _():
    drop = far_apart_faces(C.tris, 3)
    mesh_case(C.pts, np.delete(C.tris, drop, axis=0), MESH_REFUSED, "open boundary with 3 loops")


@case("two components")
def _():
    tp, tt = tetra(C.pts.max(axis=0) + 100.0, 10.0)
    mesh_case(np.vstack([C.pts, tp]), np.vstack([C.tris, tt + len(C.pts)]), MESH_REFUSED, "2 components")


def genus_mesh(g):
    tris = add_handles(C.pts, C.tris, g)
    return write_poly(path("genus%d.vtp" % g), C.pts, tris)


@case("genus 2 with --no-repair")
def _():
    expect_refusal(["map", "--mesh", genus_mesh(2), "--centerline", C.centerline, "--no-repair"],
                   outdir(), MESH_REFUSED, "genus 2")


@case("genus 3 with --no-repair")
def _():
    expect_refusal(["map", "--mesh", genus_mesh(3), "--centerline", C.centerline, "--no-repair"],
                   outdir(), MESH_REFUSED, "genus 3")


@case("genus 2 repaired")
def _():
    rep = expect_map(["map", "--mesh", genus_mesh(2), "--centerline", C.centerline], outdir())
    require(rep["input"]["genus"] == 2 and rep["repair"]["handles"] == 2,
            "report: input genus %s, handles %s (expected 2, 2)" % (rep["input"]["genus"], rep["repair"]["handles"]))


@case("genus 3 repaired")
def _():
    rep = expect_map(["map", "--mesh", genus_mesh(3), "--centerline", C.centerline], outdir())
    require(rep["input"]["genus"] == 3 and rep["repair"]["handles"] == 3,
            "report: input genus %s, handles %s (expected 3, 3)" % (rep["input"]["genus"], rep["repair"]["handles"]))


@case("inconsistently oriented patch (reoriented)")
def _():
    tris = C.tris.copy()
    patch = list(range(400, 440))
    tris[patch] = tris[patch][:, ::-1]
    out = outdir()
    expect_map(["map", "--mesh", write_poly(path("patch.vtp"), C.pts, tris), "--centerline", C.centerline], out)
    m, b = map_points(out), baseline()
    require(m.shape == b.shape, "the reoriented mesh's map has %d points, the clean map %d" % (len(m), len(b)))
    extent = np.abs(b - b.mean(axis=0)).max()
    rel = np.abs(m - b).max() / extent
    require(rel <= 1e-6, "the reoriented mesh's map differs from the clean map by %.3g mm, %.3g "
            "relative to its extent (tolerance 1e-6)" % (np.abs(m - b).max(), rel))


@case("quads and triangle strips (triangulated and reported)")
def _():
    # Adjacent triangle pairs (a, b, c) + (a, c, d) merged into quads (a, b, c, d), greedily.
    owner = {}
    for i, (a, b, c) in enumerate(C.tris.tolist()):
        for e in ((a, b), (b, c), (c, a)):
            owner[e] = i
    used, cells = set(), []
    for i, (a, b, c) in enumerate(C.tris.tolist()):
        if i in used:
            continue
        for x, y, z in ((a, b, c), (b, c, a), (c, a, b)):
            j = owner.get((x, z))  # the neighbour across edge (z, x) runs x -> z
            if j is not None and j not in used and j != i:
                d = [v for v in C.tris[j].tolist() if v not in (x, z)][0]
                cells.append([x, y, z, d])
                used.update((i, j))
                break
        else:
            cells.append([a, b, c])
            used.add(i)
    quads = sum(1 for c in cells if len(c) == 4)
    require(quads > len(C.tris) // 10, "only %d quads made of %d triangles" % (quads, len(C.tris)))
    rep = expect_map(["map", "--mesh", write_poly(path("quads.vtp"), C.pts, cells), "--centerline", C.centerline], outdir())
    require(rep["input"]["cells_triangulated"] == quads and rep["valid"],
            "cells_triangulated %s (%d quads), valid %s" % (rep["input"]["cells_triangulated"], quads, rep["valid"]))
    # The same surface as triangle strips (vtkStripper).
    pd = read_polydata(C.mesh)
    st = vtk.vtkStripper()
    st.SetInputData(pd)
    st.Update()
    require(st.GetOutput().GetNumberOfStrips() > 0, "vtkStripper made no strips")
    w = vtk.vtkXMLPolyDataWriter()
    w.SetFileName(path("strips.vtp"))
    w.SetInputData(st.GetOutput())
    require(w.Write() == 1, "could not write the strips")
    rep = expect_map(["map", "--mesh", w.GetFileName(), "--centerline", C.centerline], outdir())
    require(rep["input"]["cells_triangulated"] > 0 and rep["valid"] and rep["flipped_triangles"] == 0,
            "strips: cells_triangulated %s, valid %s" % (rep["input"]["cells_triangulated"], rep["valid"]))


@case("inward normals (whole mesh flipped, reoriented)")
def _():
    out = outdir()
    expect_map(["map", "--mesh", write_poly(path("inward.vtp"), C.pts, C.tris[:, ::-1]), "--centerline", C.centerline], out)
    require(map_points(out).shape == baseline().shape, "the flipped mesh's map has %d points, the clean %d"
            % (len(map_points(out)), len(baseline())))


@case("duplicate points (merged)")
def _():
    n = len(C.pts)
    pts = np.vstack([C.pts, C.pts])
    tris = C.tris.copy()
    tris[::2] += n  # every other face uses the copies: merging restores the clean mesh
    expect_clean_map(write_poly(path("dup.vtp"), pts, tris))


@case("zero-area triangles (dropped)")
def _():
    extra_pts, extra_tris = [], []
    n = len(C.pts)
    for k, f in enumerate(range(0, len(C.tris), 97)):
        a, b, c = (int(i) for i in C.tris[f])
        extra_tris.append([a, a, b])  # repeated index
        extra_pts.append(0.5 * (C.pts[a] + C.pts[b]))  # a sliver on the edge a-b
        extra_tris.append([a, b, n + k])
    pts = np.vstack([C.pts, np.array(extra_pts)])
    tris = np.vstack([C.tris, np.array(extra_tris)])
    expect_clean_map(write_poly(path("slivers.vtp"), pts, tris))


@case("4-triangle mesh (tetrahedron)")
def _():
    tp, tt = tetra(C.cl[0] - 5.0, 10.0)
    f = write_poly(path("tet.vtp"), tp, tt)
    cl = write_centerline(path("tet_cl.vtp"), np.array([C.cl[0] - 4, C.cl[0] - 3.5, C.cl[0] - 3]) + [0.5, 0.5, 0.5])
    expect_refusal(["map", "--mesh", f, "--centerline", cl], outdir(), 1,
                   ("too short for this surface", "covers only"))


@case("mesh and centerline in metres (the map scales by 1/1000)")
def _():
    f = write_poly(path("metres.vtp"), C.pts / 1000.0, C.tris)
    cl = write_centerline(path("metres_cl.vtp"), C.cl / 1000.0, C.radius / 1000.0)
    out = outdir()
    expect_map(["map", "--mesh", f, "--centerline", cl], out)
    m = map_points(out) * 1000.0
    b = baseline()
    require(m.shape == b.shape, "map has %d points, the mm map %d" % (len(m), len(b)))
    err = np.abs(m - b).max() / np.abs(b).max()
    require(err < 1e-6, "map in metres x 1000 differs from the mm map by %.3g relative" % err)


@case("mesh and centerline in metres, radius array left in mm (folded the map)")
def _():
    f = write_poly(path("m_mesh_r.vtp"), C.pts / 1000.0, C.tris)
    cl = write_centerline(path("m_cl_mm_r.vtp"), C.cl / 1000.0, C.radius)
    expect_refusal(["map", "--mesh", f, "--centerline", cl], outdir(), 1,
                   ("radius array", "factor of 1000"))


@case("centerline outside the mesh")
def _():
    cl = write_centerline(path("outside.vtp"), C.cl + [0.0, 0.0, 800.0], C.radius)
    expect_refusal(["map", "--mesh", C.mesh, "--centerline", cl], outdir(), 1, "from the surface")


# ---- issue 16: a centerline that does not belong to the surface, and inputs that hung --------
# Each is refused by the centerline check (tubemapCenterlineFit.h) before any stage that assumed
# a centerline inside the tube from end to end; the message names the likely cause.
@case("mesh in metres, centerline in mm (hung in untangling)")
def _():
    f = write_poly(path("m_mesh.vtp"), C.pts / 1000.0, C.tris)
    cl = write_centerline(path("mm_cl.vtp"), C.cl, C.radius)
    expect_refusal(["map", "--mesh", f, "--centerline", cl], outdir(), 1,
                   ("factor of 1000", "different units"))


@case("mesh in mm, centerline in metres")
def _():
    cl = write_centerline(path("m_cl.vtp"), C.cl / 1000.0, C.radius / 1000.0)
    expect_refusal(["map", "--mesh", C.mesh, "--centerline", cl], outdir(), 1, "different units")


@case("centerline points in random order (hung in untangling)")
def _():
    order = np.random.RandomState(5).permutation(len(C.cl))
    cl = write_centerline(path("shuffled.vtp"), C.cl[order], C.radius[order])
    expect_refusal(["map", "--mesh", C.mesh, "--centerline", cl], outdir(), 1, "not in order")


def scanner_frame():
    """The phantom moved into a scanner-like frame (away from the origin in x and y)."""
    shift = np.array([310.0, 240.0, -150.0])
    return write_poly(path("frame.vtp"), C.pts + shift, C.tris), C.cl + shift


@case("centerline in LPS, mesh in RAS (mirrored in x and y)")
def _():
    f, cl = scanner_frame()
    c = write_centerline(path("lps.vtp"), cl * [-1.0, -1.0, 1.0], C.radius)
    expect_refusal(["map", "--mesh", f, "--centerline", c], outdir(), 1, "RAS against LPS")


@case("centerline of another body (rotated over this one)")
def _():
    m = C.cl.mean(axis=0)
    rot = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    cl = write_centerline(path("other.vtp"), (C.cl - m) @ rot.T + m + [0.0, 0.0, 40.0], C.radius)
    expect_refusal(["map", "--mesh", C.mesh, "--centerline", cl], outdir(), 1,
                   "does not belong to this surface")


@case("centerline whose second half drifts out through the wall")
def _():
    pts = C.cl.copy()
    k = len(pts) // 2
    pts[k:, 1] += np.linspace(0.0, 4.0 * C.radius.max(), len(pts) - k)
    cl = write_centerline(path("drift.vtp"), pts, C.radius)
    expect_refusal(["map", "--mesh", C.mesh, "--centerline", cl], outdir(), 1, "outside the surface")


@case("3-point centerline cutting through the walls")
def _():
    k = len(C.cl) // 2
    cl = write_centerline(path("three.vtp"), C.cl[[0, k, -1]] + [0.0, 3.0 * C.radius.max(), 0.0])
    expect_refusal(["map", "--mesh", C.mesh, "--centerline", cl], outdir(), 1, "outside the surface")


@case("centerline covering only the middle 40 % of the tube")
def _():
    n = len(C.cl)
    a, b = int(0.3 * n), int(0.7 * n)
    cl = write_centerline(path("middle.vtp"), C.cl[a:b], C.radius[a:b])
    expect_refusal(["map", "--mesh", C.mesh, "--centerline", cl], outdir(), 1, "covers only")


@case("centerline running 150 mm past both ends of the tube (the tails are trimmed)")
def _():
    d0 = C.cl[0] - C.cl[3]
    d1 = C.cl[-1] - C.cl[-4]
    d0, d1 = d0 / np.linalg.norm(d0), d1 / np.linalg.norm(d1)
    steps = np.arange(1, 151, 2.0)[:, None]
    pts = np.vstack([(C.cl[0] + steps * d0)[::-1], C.cl, C.cl[-1] + steps * d1])
    cl = write_centerline(path("longer.vtp"), pts)
    rep = expect_map(["map", "--mesh", C.mesh, "--centerline", cl], outdir())
    fit = rep["centerline_fit"]
    # 149 mm added at each end; the part outside the surface begins where the extension leaves
    # the tube (the phantom's ends reach up to 45 mm past its centerline).
    for key in ("trimmed_start", "trimmed_end"):
        require(90.0 < fit[key] < 150.0, "%s %s mm (90-149 expected)" % (key, fit[key]))
    require(rep["valid"], "defects: %r" % rep["defects"])


@case("centerline with a cusp at its end (the retraced part is trimmed)")
def _():
    # The last 40 points walked back the way they came (a skeletonization's blunt end): folded
    # the map before (1 flipped triangle with 30 points).
    pts = np.vstack([C.cl, C.cl[-2:-42:-1]])
    r = np.concatenate([C.radius, C.radius[-2:-42:-1]])
    cl = write_centerline(path("cusp.vtp"), pts, r)
    rep = expect_map(["map", "--mesh", C.mesh, "--centerline", cl], outdir())
    back = np.linalg.norm(np.diff(C.cl[-41:], axis=0), axis=1).sum()
    fit = rep["centerline_fit"]
    require(abs(fit["retraced_end"] - back) < 3.0 and fit["retraced_start"] == 0,
            "retraced %s / %s mm (%.1f mm walked back)" % (fit["retraced_start"], fit["retraced_end"], back))
    require(rep["valid"] and rep["flipped_triangles"] == 0, "defects: %r" % rep["defects"])


@case("centerline jittered by +-2 mm per point (smoothed, length kept)")
def _():
    pts = C.cl + np.random.RandomState(15).uniform(-2.0, 2.0, C.cl.shape)
    cl = write_centerline(path("jitter.vtp"), pts)  # no Radius: measured on the surface
    rep = expect_map(["map", "--mesh", C.mesh, "--centerline", cl], outdir())
    true_length = np.linalg.norm(np.diff(C.cl, axis=0), axis=1).sum()
    fit = rep["centerline_fit"]
    require(fit["smoothing_passes"] > 0 and fit["length_before_smoothing"] > 1.5 * true_length,
            "smoothing: %s passes, %s mm before (true %.1f)" % (fit["smoothing_passes"],
                                                               fit["length_before_smoothing"], true_length))
    require(abs(rep["skeleton_length_3d"] / true_length - 1.0) < 0.05,
            "skeleton %.1f mm, true centerline %.1f mm" % (rep["skeleton_length_3d"], true_length))
    require(rep["valid"], "defects: %r" % rep["defects"])


@case("centerline running 600 mm past one end (too much to trim)")
def _():
    d1 = C.cl[-1] - C.cl[-4]
    d1 = d1 / np.linalg.norm(d1)
    steps = np.arange(1, 601, 2.0)[:, None]
    cl = write_centerline(path("much_longer.vtp"), np.vstack([C.cl, C.cl[-1] + steps * d1]))
    expect_refusal(["map", "--mesh", C.mesh, "--centerline", cl], outdir(), 1, "past the tube's end")


@case("mesh and centerline 1e8 mm from the origin (mapped in a local frame)")
def _():
    shift = np.array([1e8, -3e8, 2e8])
    f = write_poly(path("far.vtp"), C.pts + shift, C.tris)
    cl = write_centerline(path("far_cl.vtp"), C.cl + shift, C.radius)
    out = outdir()
    rep = expect_map(["map", "--mesh", f, "--centerline", cl], out)
    require(rep["flipped_triangles"] == 0, "%s flipped triangles" % rep["flipped_triangles"])
    # The same map as near the origin, up to the supine projection (x, z) of the shift: the same
    # figures, the same extent. (Not vertex for vertex: the coarse phantom's rings have exact
    # ties, which the 1e-8 mm rounding at 1e8 mm may break the other way.)
    m = map_points(out)[:, :2] - [shift[0], shift[2]]
    b = baseline()[:, :2]
    require(m.shape == b.shape, "map has %d points, the near-origin map %d" % (len(m), len(b)))
    err = max(np.abs(m.min(axis=0) - b.min(axis=0)).max(), np.abs(m.max(axis=0) - b.max(axis=0)).max())
    require(err < 0.5, "the far map's extent, moved back, differs from the near-origin one by %.3g mm" % err)


@case("reversed centerline (works)")
def _():
    cl = write_centerline(path("reversed.vtp"), C.cl[::-1], C.radius[::-1])
    rep = expect_map(["map", "--mesh", C.mesh, "--centerline", cl], outdir())
    require(abs(rep["skeleton_length_2d"] - rep["skeleton_length_3d"]) < 1e-6 * rep["skeleton_length_3d"],
            "2D length %s vs 3D %s" % (rep["skeleton_length_2d"], rep["skeleton_length_3d"]))


@case("2-point centerline")
def _():
    cl = write_centerline(path("two.vtp"), C.cl[[0, -1]])
    expect_refusal(["map", "--mesh", C.mesh, "--centerline", cl], outdir(), 1, "at least 3")


@case("centerline with a NaN point")
def _():
    pts = C.cl.copy()
    pts[10, 0] = np.nan
    cl = write_centerline(path("nan_cl.vtp"), pts, C.radius)
    expect_refusal(["map", "--mesh", C.mesh, "--centerline", cl], outdir(), 3, "point 10 has a non-finite coordinate")


@case("centerline with a negative radius")
def _():
    r = C.radius.copy()
    r[20] = -1.0
    cl = write_centerline(path("negr_cl.vtp"), C.cl, r)
    expect_refusal(["map", "--mesh", C.mesh, "--centerline", cl], outdir(), 1, "radius")


@case("self-touching centerline (retraces itself)")
def _():
    k = len(C.cl) // 2
    pts = np.vstack([C.cl[:k], C.cl[k - 20:k][::-1], C.cl[k - 20:]])  # back 20 points, then on
    r = np.concatenate([C.radius[:k], C.radius[k - 20:k][::-1], C.radius[k - 20:]])
    cl = write_centerline(path("retrace.vtp"), pts, r)
    expect_map(["map", "--mesh", C.mesh, "--centerline", cl], outdir())


def midline_case(text, phrase):
    f = path("midline.json")
    open(f, "w").write(text)
    expect_refusal(["map", "--mesh", C.mesh, "--centerline", f], outdir(), 3, phrase)


def midline_points():
    return json.dumps([[float(x) for x in p] for p in C.cl[::5]])


@case("midline JSON with a UTF-8 byte order mark (accepted)")
def _():
    f = path("bom.json")
    open(f, "wb").write(b"\xef\xbb\xbf" + json.dumps({"points": [[float(x) for x in p] for p in C.cl]}).encode())
    rep = expect_map(["map", "--mesh", C.mesh, "--centerline", f], outdir())
    require(rep["valid"], "defects: %r" % rep["defects"])


@case("midline JSON: wrong types (points as strings)")
def _():
    midline_case('{"points": [["1", "2", "3"], ["4", "5", "6"], ["7", "8", "9"]]}', "must contain numbers")


@case("midline JSON: wrong types (n is a string)")
def _():
    midline_case('{"n": "3", "points": %s}' % midline_points(), '"n"')


@case("midline JSON: missing points key")
def _():
    midline_case('{"n": 3, "tangents": [[1, 0, 0]]}', 'no "points"')


@case("midline JSON: truncated")
def _():
    text = '{"n": %d, "points": %s}' % (len(C.cl[::5]), midline_points())
    midline_case(text[: len(text) // 2], "truncated")


@case("midline JSON: NaN in a point")
def _():
    midline_case('{"points": [[1, 2, 3], [4, NaN, 6], [7, 8, 9]]}', "must contain numbers only")


@case("midline JSON: duplicate key")
def _():
    midline_case('{"points": %s, "points": %s}' % (midline_points(), midline_points()),
                 'duplicate key "points"')


@case("midline JSON: nesting deeper than the limit")
def _():
    midline_case('{"comment": %s, "points": %s}' % ("[" * 100 + "]" * 100, midline_points()),
                 "nesting deeper than 64")


@case("midline JSON: ill-formed UTF-8 in a string")
def _():
    f = path("midline.json")
    open(f, "wb").write(b'{"comment": "\xc3\x28", "points": ' + midline_points().encode() + b"}")
    expect_refusal(["map", "--mesh", C.mesh, "--centerline", f], outdir(), 3, "invalid UTF-8")


@case("midline JSON: not JSON (binary)")
def _():
    f = path("midline.json")
    open(f, "wb").write(b"\x00\xff\xfe binary \x01" * 10)
    expect_refusal(["map", "--mesh", C.mesh, "--centerline", f], outdir(), 3, "midline JSON")


def dicom_case(folder, code, phrase, extra=None):
    expect_refusal(["map", "--mesh", C.mesh, "--centerline", C.centerline, "--dicom", folder] + (extra or []),
                   outdir(), code, phrase)


@case("DICOM folder missing PixelSpacing")
def _():
    d = path("no_spacing")
    if minimal_dicom_remove(C.dicom, d, "0028,0030"):
        dicom_case(d, 3, "PixelSpacing")


@case("DICOM folder missing ImageOrientationPatient")
def _():
    d = path("no_iop")
    if minimal_dicom_remove(C.dicom, d, "0020,0037"):
        dicom_case(d, 3, "ImageOrientationPatient")


@case("mixed series, unknown --series UID")
def _():
    d = path("mixed")
    copy_folder(C.dicom, d)
    other = path("phantom2")
    rc, lines, _ = run(["phantom", "--out", other, "--rings", "12", "--ring-vertices", "12",
                        "--spacing", "5", "--seed", "2", "--polyps", "none", "--quiet"])
    require(rc == 0, "second phantom: %r" % lines)
    for f in sorted(os.listdir(os.path.join(other, "dicom")))[:4]:
        shutil.copy(os.path.join(other, "dicom", f), os.path.join(d, "other_" + f))
    C.mixed = d
    dicom_case(d, 3, "is not in", ["--series", "1.2.3.4.5.6.7"])


@case("mixed series, the largest is read (works)")
def _():
    if not hasattr(C, "mixed"):
        raise CaseFailure("needs the previous case's folder")
    expect_map(["map", "--mesh", C.mesh, "--centerline", C.centerline, "--dicom", C.mixed], outdir())


@case("truncated uncompressed slice")
def _():
    d = path("truncated")
    copy_folder(C.dicom, d)
    f = os.path.join(d, sorted(os.listdir(d))[3])
    size = os.path.getsize(f)
    with open(f, "r+b") as h:
        h.truncate(size - 1000)
    dicom_case(d, 3, "truncated")


def totalseg_slice(name):
    """A copy `name` of the TotalSegmentator DICOM series and the path of its 8th slice (to
    corrupt), or None with the case skipped when the shared data is absent."""
    src = os.path.join(DATA, "totalseg-ct", "dicom")
    if not os.path.isdir(src):
        skip_case("no totalseg-ct/dicom in the shared data")
        return None
    d = path(name)
    return d, os.path.join(d, copy_folder(src, d)[7])


@case("corrupt JPEG 2000 slice (truncated)")
def _():
    got = totalseg_slice("j2k_truncated")
    if got is None:
        return
    d, f = got
    with open(f, "r+b") as h:
        h.truncate(os.path.getsize(f) * 2 // 3)
    dicom_case(d, 3, "truncated")


@case("corrupt JPEG 2000 slice (codestream overwritten)")
def _():
    got = totalseg_slice("j2k_garbage")
    if got is None:
        return
    d, f = got
    data = bytearray(open(f, "rb").read())
    soc = data.find(b"\xff\x4f\xff\x51")  # JPEG 2000 codestream start (SOC, SIZ)
    require(soc > 0, "no JPEG 2000 codestream found in %s" % f)
    rng = np.random.RandomState(3)
    start = soc + 200  # inside the first fragment (about 150 kB), item tags untouched
    data[start:start + 4000] = bytes(rng.randint(0, 256, 4000).astype(np.uint8))
    open(f, "wb").write(bytes(data))
    dicom_case(d, 3, ("cannot be decoded", "corrupt"))


@case("non-CT modality (MR series)")
def _():
    src = os.path.join(DATA, "dicom-orientation", "HFS")
    if not os.path.isdir(src):
        skip_case("no dicom-orientation/HFS in the shared data")
        return
    dicom_case(src, 3, "not CT")


def no_air_image():
    """A CT of soft tissue only (40 HU, 30 x 30 x 40 voxels of 2 mm): no lumen air."""
    return volume_image(np.full((40, 30, 30), 40.0, dtype=np.float32), (2.0, 2.0, 2.0))


@case("CT volume with no lumen air (CLI, from the CT)")
def _():
    f = write_metaimage(no_air_image(), path("noair.mha"))
    expect_refusal(["map", "--volume", f], outdir(), 3, "no lumen air")


@case("CT volume with no lumen air (vtkTubeMapLumenSegmentation)")
def _():
    if SANITIZERS:
        # The instrumented Python package could only load into this interpreter with the ASan
        # runtime preloaded; the CLI case above runs the same filter under the sanitizers.
        print("  not under the sanitizers: in-process Python filter; the CLI case above runs the same filter")
        return
    import tubemap
    from tubemap_testing import ErrorCapture
    errors = ErrorCapture()
    vtk.vtkLogger.SetStderrVerbosity(vtk.vtkLogger.VERBOSITY_OFF)  # checked, not shown
    seg = tubemap.vtkTubeMapLumenSegmentation()
    seg.SetInputData(no_air_image())
    errors.clear()
    seg.Update()
    text = errors.text()
    require(seg.GetOutput().GetNumberOfPoints() == 0, "the output is not empty")
    require("no lumen air" in text, "no error naming it: %r" % text[-300:])


@case("output folder cannot be created (parent is a file)")
def _():
    blocker = path("a_file")
    open(blocker, "w").write("x")
    out = os.path.join(blocker, "out")
    rc, lines, secs = run(["map", "--mesh", C.mesh, "--centerline", C.centerline, "--out", out,
                           "--quiet", "--no-render"])
    require(rc == 3, "exit %d, expected 3: %r" % (rc, lines[-3:]))
    require(len(lines) == 1 and lines[0].startswith("tubemap: error: ") and "cannot" in lines[0],
            "one error line with 'cannot': %r" % lines)
    require(open(blocker).read() == "x", "the blocking file was changed")


@case("output path is an existing file")
def _():
    out = path("out_file")
    open(out, "w").write("x")
    # An open mesh, which the map stage would refuse: the --out error shows that the folder is
    # checked before the computation (it used to run the whole map and fail on the rename),
    # without timing the run.
    open_mesh = write_poly(path("open_for_out.vtp"), C.pts, C.tris[:-1])
    rc, lines, secs = run(["map", "--mesh", open_mesh, "--centerline", C.centerline, "--out", out,
                           "--quiet", "--no-render"])
    require(rc == 3, "exit %d, expected 3: %r" % (rc, lines[-3:]))
    require(len(lines) == 1 and lines[0].startswith("tubemap: error: "), "one error line: %r" % lines)
    require(open(out).read() == "x", "the file was overwritten")
    require("exists and is not a folder" in lines[0], "the message does not say why: %r" % lines[0])


@case("phantom --out an existing file")
def _():
    out = path("phantom_out_file")
    open(out, "w").write("x")
    expect_refusal_out(["phantom", "--rings", "12", "--ring-vertices", "12", "--spacing", "4"], out,
                       "exists and is not a folder")
    require(open(out).read() == "x", "the file was overwritten")


@case("output folder not writable (map and phantom)")
def _():
    # As root every folder is writable: the runs then drop to user nobody (setpriv), in a
    # folder nobody may enter.
    as_root = hasattr(os, "geteuid") and os.geteuid() == 0
    prefix = []
    if as_root:
        setpriv = shutil.which("setpriv")
        if not setpriv:
            print("  (root and no setpriv: not checked)")
            return
        prefix = [setpriv, "--reuid=65534", "--regid=65534", "--clear-groups"]
    base = tempfile.mkdtemp(prefix="tubemap-catalogue-ro-")
    try:
        os.chmod(base, 0o755)
        ro = os.path.join(base, "ro")
        os.mkdir(ro, 0o555)
        os.chmod(ro, 0o555)
        mesh = os.path.join(base, "mesh.vtp")
        centerline = os.path.join(base, "centerline.vtp")
        # An open mesh: a --out refusal (not the map stage's) shows the folder is checked first.
        write_poly(mesh, C.pts, C.tris[:-1])
        shutil.copy(C.centerline, centerline)
        for args in (["map", "--mesh", mesh, "--centerline", centerline, "--no-render"],
                     ["phantom", "--rings", "12", "--ring-vertices", "12", "--spacing", "4"]):
            for out, phrase in ((ro, "not writable"), (os.path.join(ro, "a", "b"), "not writable")):
                rc, lines, secs = run(args + ["--out", out, "--quiet"], prefix=prefix)
                require(rc == 3, "%s --out %s: exit %d, expected 3: %r"
                        % (args[0], out, rc, lines[-3:]))
                require(len(lines) == 1 and lines[0].startswith("tubemap: error: ")
                        and phrase in lines[0], "one error line with %r: %r" % (phrase, lines))
                require(not os.listdir(ro), "files left in the read-only folder: %s" % os.listdir(ro))
        print("  exit 3: %s" % lines[0])
    finally:
        os.chmod(os.path.join(base, "ro"), 0o755)
        shutil.rmtree(base, ignore_errors=True)


@case("--view with a zero vector")
def _():
    expect_refusal(["map", "--mesh", C.mesh, "--centerline", C.centerline, "--view", "0,0,0,0,0,1"],
                   outdir(), 1, "zero")


@case("--view with non-numbers")
def _():
    expect_refusal(["map", "--mesh", C.mesh, "--centerline", C.centerline, "--view", "1,0,x,0,0,1"],
                   outdir(), 2, "--view")


@case("--threads -1")
def _():
    expect_refusal(["map", "--mesh", C.mesh, "--centerline", C.centerline, "--threads", "-1"],
                   outdir(), 2, "--threads")


@case("--ribbon-width out of [1, pi] or not a number")
def _():
    # Issue 21: the ribbon's half-width in radii; 'pi' is accepted, anything else outside
    # [1, pi] (just above pi included) is a usage error before any work.
    for value in ("0.5", "3.1416", "-1", "nan", "inf", "wide"):
        expect_refusal(["map", "--mesh", C.mesh, "--centerline", C.centerline, "--ribbon-width", value],
                       outdir(), 2, "--ribbon-width")


@case("--boundary-slide negative or not a number")
def _():
    # Issue 21: the bound of the boundary correspondence's slide in local radii, >= 0.
    for value in ("-0.5", "nan", "inf", "far"):
        expect_refusal(["map", "--mesh", C.mesh, "--centerline", C.centerline, "--boundary-slide", value],
                       outdir(), 2, "--boundary-slide")


def main():
    if not os.path.exists(TOOL):
        print("SKIP: %s not built" % TOOL)
        sys.exit(SKIP)
    only = os.environ.get("TUBEMAP_CATALOGUE_ONLY", "")
    tmp = tempfile.mkdtemp(prefix="tubemap-catalogue-")
    failed, skipped, passed = [], [], 0
    t_start = time.time()
    try:
        setup(tmp)
        for name, fn in CASES:
            if only and only.lower() not in name.lower():
                continue
            if name in KNOWN_DEFECTS and not RUN_ALL:
                print("KNOWN DEFECT (skipped): %s: %s" % (name, KNOWN_DEFECTS[name]))
                skipped.append(name)
                continue
            if run_case(name, fn, "FAIL (known defect)" if name in KNOWN_DEFECTS else "FAIL"):
                passed += 1
            elif name not in KNOWN_DEFECTS:
                failed.append(name)
            sys.stdout.flush()
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print("%d cases: %d passed, %d failed, %d known defects skipped, %.1f s"
          % (len(CASES), passed, len(failed), len(skipped), time.time() - t_start))
    if skipped:
        print("KNOWN DEFECTS still open (%d): %s" % (len(skipped), "; ".join(skipped)))
    if failed:
        print("FAIL: %s" % "; ".join(failed))
        sys.exit(1)
    if SKIPPED_CASES or skipped:
        print("SKIP: %d case(s) could not run here: %s" % (len(SKIPPED_CASES) + len(skipped),
                                                          "; ".join(SKIPPED_CASES + skipped)))
        sys.exit(SKIP)


if __name__ == "__main__":
    main()
