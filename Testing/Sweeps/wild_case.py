"""Wild-corpus cases (issue 15, items 2 and 4), shared by sweep_wild_corpus.py, wild_items.py and
Testing/Python/test_wild_corpus_small.py.

What is counted, and by whom. `tubemap map` reports its own defects (report.json "valid" and
"defects", exit 4; Filters/Core/Pipeline/tubemapMapDefects.h). This module counts them again from
map.vtp alone, without TubeMap code: every map triangle's signed area from the points' (u, v);
flipped = non-degenerate triangles whose sign is opposite to the sign of the majority (by count);
zero-area = map area / 3D area (Position3D) <= 1e-8 x the map's overall ratio; unmapped = triangles with a non-finite vertex. A map
passes the zero-defect bar when `tubemap map` exits 0, report.json says valid with no defects and
flipped_triangles, skeleton_intersections, boundary_self_intersections 0, and the independent
count is 0. A map is *consistent* when report.json's verdict agrees with the independent count:
valid is false whenever the independent count is not 0, exit 4 exactly when valid is false, and
the report's flipped/zero-area counts equal the independent ones.

Centerline perturbations (issue 15 point 2), applied to a polyline with a Radius array:
  cusp          the last 15 mm (at most a third of the length) doubles back into the tube, moving
                0.25 r to one side within 3 mm (a turn of 120-135 degrees at the end)
  cusp180       (wild_items.py only) the same, 0.05 r to one side within 10 mm: a 175-178 degree
                turn, nearly back along itself
  loop          a small loop (radius 0.3 r, at most 4 mm) at a random interior point
  reversed      the points in the opposite order
  resample_0.2, resample_10   resampled by arc length at 0.2 mm and 10 mm
  jitter        every point moved by a uniform random vector in [-2, 2]^3 mm
  offset        moved towards the wall by a fraction (up to 0.5) of the local radius, the
                direction a fixed world direction projected onto the normal plane
  duplicates    about 15 % of the points repeated once or twice in place
"""
import json
import math
import os
import random
import shutil
import sys
import time

import numpy as np
import vtk
from vtk.util import numpy_support as ns

# The helpers shared with the ctest tests (Testing/Python/tubemap_testing.py).
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
from tubemap_testing import read_polydata, run_timed, with_points  # noqa: E402,F401

PERTURBATIONS = ["cusp", "loop", "reversed", "resample_0.2", "resample_10", "jitter", "offset",
                 "duplicates"]
KINDS = ["ct"] + PERTURBATIONS  # "ct": the phantom's CT through segmentation, surface, centerline
POSITIONS = ["HFS", "HFP", "FFS", "FFP", "HFDL", "HFDR"]
ZERO_AREA_RELATIVE = 1e-8
TRUE_SURFACE = ["--rings", "3", "--ring-vertices", "32"]  # the phantom's coarse true surface


# ---------------------------------------------------------------- independent defect count
read_poly = read_polydata  # the name the sweeps and tests use


def triangles(pd):
    """(T, 3) vertex ids of the polys; non-triangles are counted, not returned."""
    polys = pd.GetPolys()
    if polys is None or polys.GetNumberOfCells() == 0:
        return np.zeros((0, 3), dtype=np.int64), 0
    off = ns.vtk_to_numpy(polys.GetOffsetsArray()).astype(np.int64)
    conn = ns.vtk_to_numpy(polys.GetConnectivityArray()).astype(np.int64)
    sizes = np.diff(off)
    tri = sizes == 3
    starts = off[:-1][tri]
    t = np.stack([conn[starts], conn[starts + 1], conn[starts + 2]], axis=1)
    return t, int((~tri).sum())


def count_map_defects(map_path):
    """Flipped, zero-area and unmapped map triangles of map.vtp, counted from the points only."""
    pd = read_poly(map_path)
    if pd.GetPoints() is None:
        return {"error": "map.vtp has no points"}
    p = ns.vtk_to_numpy(pd.GetPoints().GetData()).astype(np.float64)
    t, non_tri = triangles(pd)
    a, b, c = p[t[:, 0]], p[t[:, 1]], p[t[:, 2]]
    area = 0.5 * ((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0]))
    finite = np.isfinite(area)
    # Crushed: map area / 3D area at most 1e-8 of the map's overall ratio (a triangle that is a
    # sliver in 3D already is no defect). The 3D positions are map.vtp's Position3D.
    x3 = ns.vtk_to_numpy(pd.GetPointData().GetArray("Position3D")).astype(np.float64)
    area3 = 0.5 * np.linalg.norm(np.cross(x3[t[:, 1]] - x3[t[:, 0]], x3[t[:, 2]] - x3[t[:, 0]]), axis=1)
    ok = finite & np.isfinite(area3)
    ratio = np.abs(area[ok]).sum() / area3[ok].sum() if ok.any() and area3[ok].sum() > 0 else 0.0
    zero = finite & (np.abs(area) <= ZERO_AREA_RELATIVE * ratio * area3)
    pos = finite & ~zero & (area > 0)
    neg = finite & ~zero & (area < 0)
    flipped = neg if pos.sum() >= neg.sum() else pos
    arc = pd.GetPointData().GetArray("SkeletonParameter")

    def arc_range(mask):
        if arc is None or not mask.any():
            return None
        s = ns.vtk_to_numpy(arc).astype(np.float64)[t[mask].ravel()]
        s = s[np.isfinite(s)]
        return [round(float(s.min()), 1), round(float(s.max()), 1)] if s.size else None

    return {"triangles": int(len(t)), "non_triangles": non_tri,
            "flipped": int(flipped.sum()), "zero_area": int(zero.sum()),
            "unmapped": int((~finite).sum()),
            "flipped_arc_mm": arc_range(flipped), "zero_area_arc_mm": arc_range(zero)}


def independent_total(ind):
    return ind["flipped"] + ind["zero_area"] + ind["unmapped"] if "flipped" in ind else None


# ---------------------------------------------------------------- centerlines
def read_centerline(path):
    pd = read_poly(path)
    pts = ns.vtk_to_numpy(pd.GetPoints().GetData()).astype(np.float64)
    # The polyline's point order (the cells' order, not the point ids').
    lines = pd.GetLines()
    if lines is not None and lines.GetNumberOfCells() == 1:
        conn = ns.vtk_to_numpy(lines.GetConnectivityArray()).astype(np.int64)
    else:
        conn = np.arange(len(pts))
    r = pd.GetPointData().GetArray("Radius")
    rad = ns.vtk_to_numpy(r).astype(np.float64)[conn] if r is not None else None
    return pts[conn], rad


def write_centerline(path, pts, rad):
    pd = vtk.vtkPolyData()
    p = vtk.vtkPoints()
    p.SetDataTypeToDouble()
    p.SetData(ns.numpy_to_vtk(np.ascontiguousarray(pts, dtype=np.float64), deep=True))
    pd.SetPoints(p)
    line = vtk.vtkCellArray()
    line.InsertNextCell(len(pts), list(range(len(pts))))
    pd.SetLines(line)
    if rad is not None:
        a = ns.numpy_to_vtk(np.ascontiguousarray(rad, dtype=np.float64), deep=True)
        a.SetName("Radius")
        pd.GetPointData().AddArray(a)
    w = vtk.vtkXMLPolyDataWriter()
    w.SetFileName(path)
    w.SetInputData(pd)
    if w.Write() != 1:
        raise RuntimeError("cannot write %s" % path)
    return path


def _arc(pts):
    return np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))])


def _tangents(pts):
    t = np.gradient(pts, axis=0)
    n = np.linalg.norm(t, axis=1, keepdims=True)
    return t / np.maximum(n, 1e-12)


def _normal_towards(t, d):
    """A unit vector normal to t, towards d (any normal when d is parallel to t)."""
    n = d - np.dot(d, t) * t
    if np.linalg.norm(n) < 1e-6:
        n = np.cross(t, [1.0, 0.0, 0.0])
        if np.linalg.norm(n) < 1e-6:
            n = np.cross(t, [0.0, 1.0, 0.0])
    return n / np.linalg.norm(n)


def resample(pts, rad, step):
    s = _arc(pts)
    keep = np.concatenate([[True], np.diff(s) > 0])  # interpolation needs increasing arc length
    s, pts = s[keep], pts[keep]
    rad = rad[keep] if rad is not None else None
    n = max(2, int(math.floor(s[-1] / step)) + 1)
    q = np.linspace(0.0, s[-1], n) if s[-1] / step < 2 else np.append(np.arange(0.0, s[-1], step), s[-1])
    if len(q) > 2 and q[-1] - q[-2] < 0.5 * step:
        q = np.delete(q, -2)
    out = np.stack([np.interp(q, s, pts[:, k]) for k in range(3)], axis=1)
    return out, (np.interp(q, s, rad) if rad is not None else None)


def perturb(kind, pts, rad, rng, offset_fraction=None):
    """The perturbed centerline (points, radius) and a dict of the parameters drawn."""
    pts = np.array(pts, dtype=np.float64)
    r = np.array(rad, dtype=np.float64) if rad is not None else np.full(len(pts), 10.0)
    info = {}
    if kind == "reversed":
        return pts[::-1].copy(), r[::-1].copy(), info
    if kind.startswith("resample_"):
        step = float(kind.split("_")[1])
        p2, r2 = resample(pts, r, step)
        info["points"] = len(p2)
        return p2, r2, info
    if kind == "jitter":
        return pts + np.array([[rng.uniform(-2.0, 2.0) for _ in range(3)] for _ in pts]), r, info
    if kind == "offset":
        f = offset_fraction if offset_fraction is not None else round(rng.uniform(0.25, 0.5), 2)
        d = np.array([rng.gauss(0, 1) for _ in range(3)])
        d /= np.linalg.norm(d)
        t = _tangents(pts)
        off = np.array([_normal_towards(t[i], d) * f * r[i] for i in range(len(pts))])
        info.update(fraction=f, direction=[round(float(x), 3) for x in d])
        # The wall is r away: the offset centerline's radius is what is left.
        return pts + off, r * (1.0 - f), info
    if kind == "duplicates":
        out_p, out_r, dup = [], [], 0
        for i in range(len(pts)):
            k = 1
            if rng.random() < 0.15:
                k = rng.choice([2, 3])
                dup += k - 1
            out_p += [pts[i]] * k
            out_r += [r[i]] * k
        info["duplicates"] = dup
        return np.array(out_p), np.array(out_r), info
    s = _arc(pts)
    if kind in ("cusp", "cusp180"):
        # cusp: back 0.25 r to one side within 3 mm (a turn of 120-135 degrees); cusp180: 0.05 r
        # within 10 mm (175-178 degrees, nearly back along itself).
        side_frac, ramp_mm = (0.25, 3.0) if kind == "cusp" else (0.05, 10.0)
        L = min(15.0, s[-1] / 3.0)
        end = rng.choice(["first", "last"])
        if end == "first":
            pts, r = pts[::-1].copy(), r[::-1].copy()
            s = _arc(pts)
        back = np.where(s >= s[-1] - L)[0][:-1][::-1]  # the last L mm, walked backwards
        t = _tangents(pts)[-1]
        side = _normal_towards(t, np.array([0.0, 0.0, 1.0]))
        ramp = np.minimum(1.0, (s[-1] - s[back]) / ramp_mm)[:, None]
        extra = pts[back] + ramp * side_frac * r[back][:, None] * side
        p2 = np.concatenate([pts, extra])
        r2 = np.concatenate([r, r[back]])
        if end == "first":
            p2, r2 = p2[::-1].copy(), r2[::-1].copy()
        info.update(end=end, length_mm=round(L, 1), points=len(back))
        return p2, r2, info
    if kind == "loop":
        i = rng.randint(len(pts) // 5, max(len(pts) // 5, 4 * len(pts) // 5))
        rho = min(0.3 * r[i], 4.0)
        t = _tangents(pts)[i]
        n = _normal_towards(t, np.array([rng.gauss(0, 1) for _ in range(3)]))
        m = max(12, int(2 * math.pi * rho / 0.5))
        th = np.linspace(0.0, 2 * math.pi, m + 1)[1:-1]
        loop = pts[i] + rho * (np.sin(th)[:, None] * t + (1 - np.cos(th))[:, None] * n)
        p2 = np.concatenate([pts[:i + 1], loop, pts[i:]])
        r2 = np.concatenate([r[:i + 1], np.full(len(loop), r[i]), r[i:]])
        info.update(at_mm=round(float(s[i]), 1), radius_mm=round(rho, 2))
        return p2, r2, info
    raise ValueError("unknown perturbation %r" % kind)


# ---------------------------------------------------------------- running tubemap
def run_tool(tool, args, timeout):
    rc, err, seconds = run_timed([tool] + args, timeout)
    return {"rc": rc, "stderr": err, "seconds": round(seconds, 2)}


def judge_map(out, run):
    """The outcome of one `tubemap map` run into `out` (see the module doc)."""
    res = {"rc": run["rc"], "seconds": run["seconds"]}
    err = run["stderr"].splitlines()
    res["stderr"] = err[-1][:400] if err else ""
    res["stderr_lines"] = len(err)
    rc = run["rc"]
    if rc is None:  # over the case's time limit (killed): a hang, or a slow fine CT
        res["outcome"] = "timeout"
        return res
    if rc < 0 or rc > 128 and rc not in (130, 143, 129):
        res["outcome"] = "crash"
        return res
    rep_path = os.path.join(out, "report.json")
    map_path = os.path.join(out, "map.vtp")
    if rc not in (0, 4):
        res["outcome"] = "refused"
        res["left_output"] = os.path.exists(map_path) or os.path.exists(rep_path)
        return res
    if not (os.path.exists(rep_path) and os.path.exists(map_path)):
        res["outcome"] = "inconsistent"
        res["why"] = "exit %d without report.json and map.vtp" % rc
        return res
    rep = json.load(open(rep_path))
    ind = count_map_defects(map_path)
    res["independent"] = ind
    res["valid"] = rep.get("valid")
    res["defects"] = [{k: d.get(k) for k in ("kind", "count", "arc_length_mm")} for d in rep.get("defects", [])]
    for k in ("flipped_triangles", "skeleton_intersections", "boundary_self_intersections",
              "conformal_distortion_mean", "conformal_distortion_max", "boundary_min_shrink_factor"):
        res[k] = rep.get(k)
    res["faces"] = ind.get("triangles")
    rep_in = rep.get("repair") or {}
    res["repair"] = {k: v for k, v in rep_in.items()
                     if isinstance(v, (int, float)) and not isinstance(v, bool) and v}
    total = independent_total(ind)
    why = []
    if total is None:
        why.append("map.vtp unreadable: %s" % ind.get("error"))
    else:
        if total > 0 and rep.get("valid") is not False:
            why.append("independent count %d but valid %s" % (total, rep.get("valid")))
        if (rc == 4) != (rep.get("valid") is False):
            why.append("exit %d with valid %s" % (rc, rep.get("valid")))
        if rep.get("valid") is False and not rep.get("defects"):
            why.append("valid false with an empty defects list")
        if rep.get("valid") is True and rep.get("defects"):
            why.append("valid true with defects listed")
        by_kind = {d.get("kind"): d.get("count") for d in rep.get("defects", [])}
        for kind, mine in (("flipped_triangles", ind["flipped"]), ("zero_area_triangles", ind["zero_area"])):
            if int(by_kind.get(kind) or 0) != mine:
                why.append("report %s %s, independent %d" % (kind, by_kind.get(kind, 0), mine))
    res["consistent"] = not why
    if why:
        res["why"] = why
        res["outcome"] = "inconsistent"
    elif rc == 0 and total == 0 and not res["defects"] and not any(
            res.get(k) for k in ("flipped_triangles", "skeleton_intersections", "boundary_self_intersections")):
        res["outcome"] = "clean"
    else:
        res["outcome"] = "defective"
    return res


def case_parameters(seed):
    """The random choices of one sweep case (deterministic in the seed)."""
    rng = random.Random(7919 * seed + 101)
    kind = rng.choice(KINDS)
    # Voxel size 0.5-3 mm: fine CTs (0.5-1 mm) cost 10-60 times a 2 mm one (volume ~ 1/h^3,
    # 4 GB at 0.5 mm), so they are drawn for 15 % of the cases, 1-3 mm for the rest.
    spacing = round(rng.uniform(0.5, 1.0) if rng.random() < 0.15 else rng.uniform(1.0, 3.0), 2)
    noise = 0.0 if rng.random() < 0.25 else round(rng.uniform(5.0, 80.0), 1)
    faces = int(round(math.exp(rng.uniform(math.log(5000), math.log(60000))), -2))
    surface = "extracted" if kind == "ct" or rng.random() < 0.5 else "true"
    return {"seed": seed, "kind": kind, "surface": surface, "position": rng.choice(POSITIONS),
            "oblique": round(rng.uniform(0.0, 10.0), 1), "spacing": spacing, "noise": noise,
            "faces": faces, "perturb_seed": rng.randrange(1 << 30)}


def phantom_args(p):
    a = ["--seed", str(p["seed"]), "--position", p["position"], "--oblique", str(p["oblique"]),
         "--spacing", str(p["spacing"]), "--noise", str(p["noise"]), "--polyps", "none"] + TRUE_SURFACE + ["--quiet"]
    if p["surface"] == "true":
        a.append("--no-dicom")
    return a


def reproducer(p, tool="tubemap"):
    cmds = ["%s phantom --out X %s" % (tool, " ".join(phantom_args(p)))]
    if p["surface"] == "extracted":
        cmds.append("%s map --dicom X/dicom --out Y --faces %d --no-render --threads 1" % (tool, p["faces"]))
    if p["kind"] != "ct":
        mesh = "X/surface.vtp" if p["surface"] == "true" else "Y/surface.vtp"
        cmds.append("/usr/bin/python3 Testing/Sweeps/wild_case.py perturb %s X/centerline.vtp C.vtp %d && "
                    "%s map --mesh %s --centerline C.vtp --out Z --no-render --threads 1"
                    % (p["kind"], p["perturb_seed"], tool, mesh))
    return " && ".join(cmds)


def run_case(tool, seed, workdir, timeout=240.0, keep=False, params=None):
    """One sweep case; returns a JSON-able dict (never raises for a failing property)."""
    p = params or case_parameters(seed)
    res = {"seed": seed, "params": p, "reproducer": reproducer(p), "maps": {}, "failures": [], "seconds": {}}
    t0 = time.time()
    os.makedirs(workdir, exist_ok=True)
    X, Y, Z = (os.path.join(workdir, n) for n in "XYZ")
    try:
        ph = run_tool(tool, ["phantom", "--out", X] + phantom_args(p), timeout)
        res["seconds"]["phantom"] = ph["seconds"]
        if ph["rc"] != 0:
            res["failures"].append("tubemap phantom: rc %s, %s" % (ph["rc"], ph["stderr"][-300:]))
            return res
        if p["surface"] == "extracted":
            left = max(10.0, timeout - (time.time() - t0))
            r = judge_map(Y, run_tool(tool, ["map", "--dicom", os.path.join(X, "dicom"), "--out", Y, "--faces",
                                             str(p["faces"]), "--no-render", "--threads", "1", "--quiet"], left))
            res["maps"]["ct"] = r
        if p["kind"] != "ct":
            mesh = os.path.join(X, "surface.vtp") if p["surface"] == "true" else os.path.join(Y, "surface.vtp")
            if not os.path.exists(mesh):
                res["maps"]["centerline"] = {"outcome": "not_run", "why": "no extracted surface"}
            else:
                pts, rad = read_centerline(os.path.join(X, "centerline.vtp"))
                q, qr, info = perturb(p["kind"], pts, rad, random.Random(p["perturb_seed"]))
                res["perturbation"] = info
                cl = write_centerline(os.path.join(workdir, "C.vtp"), q, qr)
                left = max(10.0, timeout - (time.time() - t0))
                r = judge_map(Z, run_tool(tool, ["map", "--mesh", mesh, "--centerline", cl, "--out", Z,
                                                 "--no-render", "--threads", "1", "--quiet"], left))
                res["maps"]["centerline"] = r
        for name, r in res["maps"].items():
            if r["outcome"] != "clean":
                res["failures"].append("%s map: %s (rc %s%s)" % (name, r["outcome"], r.get("rc"),
                                       ": " + r["stderr"] if r.get("stderr") else ""))
            if r["outcome"] in ("crash", "timeout", "inconsistent"):
                res["broken"] = True
            if r.get("why"):
                res["failures"].append("%s map: %s" % (name, "; ".join(r["why"]) if isinstance(r["why"], list) else r["why"]))
        return res
    except Exception as e:  # a broken case is a failure of the case, not of the sweep
        res["failures"].append("exception: %r" % (e,))
        res["broken"] = True
        return res
    finally:
        res["seconds"]["case"] = round(time.time() - t0, 2)
        if not keep:
            shutil.rmtree(workdir, ignore_errors=True)


if __name__ == "__main__":
    # python3 wild_case.py perturb KIND IN.vtp OUT.vtp SEED [OFFSET_FRACTION]   (the reproducers'
    #     perturbation step)
    # python3 wild_case.py count map.vtp                        (the independent defect count)
    import sys
    if len(sys.argv) in (6, 7) and sys.argv[1] == "perturb":
        pts, rad = read_centerline(sys.argv[3])
        q, qr, info = perturb(sys.argv[2], pts, rad, random.Random(int(sys.argv[5])),
                              offset_fraction=float(sys.argv[6]) if len(sys.argv) == 7 else None)
        write_centerline(sys.argv[4], q, qr)
        print(json.dumps(info))
    elif len(sys.argv) == 3 and sys.argv[1] == "count":
        print(json.dumps(count_map_defects(sys.argv[2])))
    else:
        print(__doc__)
        sys.exit(2)
