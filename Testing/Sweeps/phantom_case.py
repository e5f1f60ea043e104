"""One random phantom case end to end (issue #9), shared by sweep_random_phantoms.py and
Testing/Python/test_random_phantoms_small.py.

A case is fully determined by its seed: case_parameters(seed) draws the patient position, the
slice tilt, 1-3 polyp diameters and the CT spacing; the phantom's own shape, radii and folds come
from `tubemap phantom --seed` with the same seed. run_case() then
  1. writes two phantoms of that seed, with and without polyps (same surface and centerline,
     CTs that differ in the polyps and in their independent noise);
  2. maps the polyp-free surface + centerline with its CT (`tubemap map --dicom`), reads
     report.json (flipped triangles, self-intersections, shrink, distortion, ...);
  3. optionally maps it again with another --threads value and compares map.vtp points bit for bit;
  4. renders the map through both CTs (vtkTubeMapMapRayCaster) and checks that every polyp is
     visible at its predicted place, the predicted place being geometric and independent of the
     renderer: the pixels whose ray (CameraPosition -> Position3D interpolated from map.vtp, the
     rays the ray caster casts) enter the polyp's dome (PolypDome, the phantom's own definition)
     before their wall point; see judge_polyps() for the rule and README.md for why the old
     "centre-ray pixel" prediction drifted (a polyp seen at a grazing angle is met by the rays of
     pixels before theirs reach the wall, so its footprint is not centred on that pixel).
  5. optionally (control=True) runs the negative control: the same rule against the polyps moved
     +-3 mm along the centerline must fail.
It returns a dict of figures and a list of failures (strings naming the property that fails);
it never raises for a failing property, only for a broken environment.

Noise level of the difference image: median + 12 * max(MAD, 1) over the map, as in
test_render_phantom_polyps.py.
"""
import csv
import json
import math
import os
import random
import shutil
import sys
import time

import numpy as np
from scipy import ndimage
from scipy.spatial import cKDTree
import vtk
from vtk.util import numpy_support as ns

import tubemap

# The helpers shared with the ctest tests (Testing/Python/tubemap_testing.py).
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
from tubemap_testing import read_polydata, run_timed  # noqa: E402

POSITIONS = ["HFS", "HFP", "FFS", "FFP", "HFDL", "HFDR"]
MM_PER_PIXEL = 0.35
MAX_OFFSET_PX = 3.0  # old rule (centre-ray pixel), now only reported
# The footprint rule (judge_polyps): see README.md "Visible at its predicted place".
# The CT's reach around a polyp, derived from the renderer's stencil: the phantom's HU depend on the
# distance to the nearest lumen surface, so only voxels over the dome change; the Sobel gradient
# (tubemapMapVolume.h) takes trilinear samples at +-1 voxel on each index axis, each reading its
# cell's 8 voxels, so a hit point's shading reads voxels up to 2 voxels away per axis: 2*sqrt(3)
# voxels in 3D. (It was 2.0, "blur + central differences", under even central differences'
# sqrt(6); seed 34's 5 fringe pixels at 2.0-3.0 voxels from its 7.5 mm polyp showed it.)
DELTA_VOXELS = 2.0 * math.sqrt(3.0)
VISIBLE_Q = 1.0 - 0.1 ** 0.5  # V: where the dome rises at least 10 % of its height
MAX_CENTROID_MM = 2.0
MIN_COVERAGE = 0.5
MIN_VIEW_PX = 20      # a view of a polyp: at least this many pixels of V (2.5 mm^2)
MAX_CAMERA_JUMP_MM = 10.0  # issue 17.1: the largest camera jump along a map edge
SHIFT_MM = 3.0          # negative control: the same rule against polyps moved by +-3 mm along s
SURFACE = ["--rings", "3", "--ring-vertices", "32"]


def case_parameters(seed):
    """The random choices of one case (deterministic in the seed; Python's Mersenne twister)."""
    rng = random.Random(1000003 * seed + 17)
    n = rng.randint(1, 3)
    return {
        "seed": seed,
        "position": rng.choice(POSITIONS),
        "oblique": round(rng.uniform(0.0, 20.0), 1),
        "polyps": [round(rng.uniform(4.0, 10.0), 1) for _ in range(n)],
        "spacing": round(rng.uniform(1.0, 1.5), 2),
    }


def phantom_args(p, polyps=True):
    """The `tubemap phantom` options of a case (without --out)."""
    return (["--seed", str(p["seed"]), "--position", p["position"], "--oblique", str(p["oblique"]),
             "--spacing", str(p["spacing"]),
             "--polyps", ",".join("%g" % d for d in p["polyps"]) if polyps else "none"]
            + SURFACE + ["--quiet"])


def reproducer(p, tool="tubemap"):
    """Shell commands that rebuild a case by hand."""
    return ("%s phantom --out P %s && %s phantom --out C %s && %s map --mesh C/surface.vtp "
            "--centerline C/centerline.vtp --dicom C/dicom --out M --no-render --threads 1"
            % (tool, " ".join(phantom_args(p)), tool, " ".join(phantom_args(p, False)), tool))


def map_points(pd):
    return ns.vtk_to_numpy(pd.GetPoints().GetData()).astype(np.float64).copy()


def render(mesh, dicom):
    reader = tubemap.vtkTubeMapDICOMSeriesReader()
    reader.SetDirectoryName(dicom)
    r = tubemap.vtkTubeMapMapRayCaster()
    r.SetInputData(mesh)
    r.SetVolumeConnection(reader.GetOutputPort())
    r.SetMmPerPixel(MM_PER_PIXEL)
    r.Update()
    o = r.GetOutput()
    nx, ny, _ = o.GetDimensions()
    rgba = ns.vtk_to_numpy(o.GetPointData().GetScalars()).reshape(ny, nx, 4).astype(float)
    return o, rgba


def navigate(mesh, points, mode, directions=None):
    """vtkTubeMapMapNavigation on a list of 3D points; returns its output's point data."""
    pts = vtk.vtkPoints()
    for p in points:
        pts.InsertNextPoint(p)
    query = vtk.vtkPolyData()
    query.SetPoints(pts)
    if directions is not None:
        d = vtk.vtkDoubleArray()
        d.SetName("RayDirection")
        d.SetNumberOfComponents(3)
        for v in directions:
            d.InsertNextTuple(v)
        query.GetPointData().AddArray(d)
    nav = tubemap.vtkTubeMapMapNavigation()
    nav.SetInputData(0, mesh)
    nav.SetInputData(1, query)
    nav.SetMode(mode)
    nav.Update()
    return nav.GetOutput().GetPointData()


def predicted_map_positions(mesh, centres):
    """Per centre: (map uv of the pixel whose ray passes through it or None when the ray misses,
    uv of the nearest surface point, distance of the centre to the surface)."""
    near = navigate(mesh, centres, 0)
    cams = [near.GetArray("CameraPosition").GetTuple3(i) for i in range(len(centres))]
    dirs = [tuple(c - o for c, o in zip(p, cam)) for p, cam in zip(centres, cams)]
    hit = navigate(mesh, cams, 1, dirs)
    out = []
    for i in range(len(centres)):
        nearest = np.array(near.GetArray("MapPosition").GetTuple3(i)[:2])
        valid = hit.GetArray("NavigationValid").GetValue(i) == 1
        ray = np.array(hit.GetArray("MapPosition").GetTuple3(i)[:2]) if valid else None
        out.append((ray, nearest, near.GetArray("SurfaceDistance").GetValue(i)))
    return out


def _probe(mesh, u, v, valid=False):
    """CameraPosition and Position3D of the map interpolated at map points (u, v) (and, with
    valid=True, whether a triangle was found). The ray caster's rasterizer snaps vertices to
    1/256 pixel, so a pixel centre on the map's outer boundary can be rendered yet lie a hair
    outside every exact triangle (seed 195: one such pixel, whose probe gave (0, 0, 0) and so no
    ray): such a point takes the closest point of the map (within half a pixel)."""
    pts = vtk.vtkPoints()
    pts.SetData(ns.numpy_to_vtk(np.column_stack([u, v, np.zeros(len(u))]).astype(np.float64), deep=True))
    q = vtk.vtkPolyData()
    q.SetPoints(pts)
    probe = vtk.vtkProbeFilter()
    probe.SetInputData(q)
    probe.SetSourceData(mesh)
    probe.SetComputeTolerance(False)
    probe.SetTolerance(0.25 * MM_PER_PIXEL)
    probe.Update()
    pd = probe.GetOutput().GetPointData()
    cam = ns.vtk_to_numpy(pd.GetArray("CameraPosition")).astype(float)
    pos = ns.vtk_to_numpy(pd.GetArray("Position3D")).astype(float)
    ok = ns.vtk_to_numpy(pd.GetArray(probe.GetValidPointMaskArrayName())).astype(bool)
    if not ok.all():
        # Still outside: the closest point of the map (on its boundary), barycentric in its triangle.
        loc = vtk.vtkCellLocator()
        loc.SetDataSet(mesh)
        loc.BuildLocator()
        uv = map_points(mesh)[:, :2]
        mc = ns.vtk_to_numpy(mesh.GetPointData().GetArray("CameraPosition")).astype(float)
        mp = ns.vtk_to_numpy(mesh.GetPointData().GetArray("Position3D")).astype(float)
        for i in np.nonzero(~ok)[0]:
            cp, cell, sub, d2 = [0.0, 0.0, 0.0], vtk.reference(0), vtk.reference(0), vtk.reference(0.0)
            loc.FindClosestPoint([float(u[i]), float(v[i]), 0.0], cp, cell, sub, d2)
            if int(cell) < 0 or float(d2) > (0.5 * MM_PER_PIXEL) ** 2:
                continue
            ids = [mesh.GetCell(int(cell)).GetPointId(k) for k in range(3)]
            A = np.column_stack([uv[ids[1]] - uv[ids[0]], uv[ids[2]] - uv[ids[0]]])
            l1, l2 = np.clip(np.linalg.solve(A, np.array(cp[:2]) - uv[ids[0]]), 0, 1)
            w = np.array([1 - l1 - l2, l1, l2])
            cam[i], pos[i], ok[i] = w @ mc[ids], w @ mp[ids], True
    return (cam, pos, ok) if valid else (cam, pos)


# --- The polyps' predicted footprints on the map (geometric, independent of the renderer) -----

class PolypDome:
    """One phantom polyp as Filters/Core/Phantom/tubemapPhantomWall.cxx defines it: the lumen
    radius r(s, theta) lowered by h = H (1 - q)^2 where q = (ds^2 + (rp dtheta)^2) / D^2 < 1,
    H = D / 2, ds and dtheta measured from the polyp in centerline coordinates (s: arc length of
    the normal plane through the point, the plane-crossing inversion the phantom's volume uses;
    theta: angle about the centerline; rp: the centerline radius at the polyp), centre halfway
    between base and apex. On the inner side of a tight bend a polyp is much shorter in 3D than D
    along s, so a 3D sphere is no model for it. From polyps.csv (centre, diameter) and the
    phantom's centerline.vtp (1 mm samples, Radius, ArcLength); shift_mm moves the polyp along s
    (negative control)."""

    def __init__(self, P, arc, R, centre, diameter, shift_mm=0.0):
        self.P, self.arc = P, arc
        T = np.gradient(P, axis=0)  # 1 mm samples: central differences ~ the spline's tangents
        self.T = T / np.linalg.norm(T, axis=1)[:, None]
        self.D, self.H = float(diameter), 0.5 * float(diameter)
        c = np.asarray(centre, float)
        k = int(np.argmin(np.linalg.norm(P - c, axis=1)))
        # Centerline window: wide enough for the bend compression of s (up to ~3x, see above).
        n = int(np.ceil(3 * (1.2 * self.D + 1.0))) + 3
        self.W = np.arange(max(0, k - n), min(len(P) - 1, k + n))
        self.tree = cKDTree(P[self.W])
        s, o, t = self._frame(c[None])
        if not np.isfinite(s[0]):
            raise ValueError("polyp centre %s has no normal plane on the centerline" % (c,))
        u = c - o[0]
        u -= u.dot(t[0]) * t[0]
        self.u0 = u / np.linalg.norm(u)
        self.s0 = float(s[0]) + shift_mm
        self.rp = float(np.interp(self.s0, arc, R))
        self.centre = c + shift_mm * t[0]  # only to pick the rays that can meet the dome
        self.base_radius = float(np.linalg.norm(u)) + 0.5 * self.H

    def _frame(self, x):
        """Per point: s, origin and unit tangent of its normal plane (s nan: none found), the
        crossing f_j = (x - P_j).T_j >= 0 > f_j+1 nearest the closest centerline sample."""
        _, j0 = self.tree.query(x)
        J = np.clip(j0[:, None] + np.arange(-5, 6)[None], 0, len(self.W) - 1)
        I = self.W[J]
        f = np.einsum("mwk,mwk->mw", x[:, None, :] - self.P[I], self.T[I])
        cross = (f[:, :-1] >= 0) & (f[:, 1:] < 0) & (J[:, 1:] > J[:, :-1])
        rank = np.where(cross, np.abs(np.arange(-5, 5))[None], 99)
        c = np.argmin(rank, axis=1)
        m = np.arange(len(x))
        ok = rank[m, c] < 99
        fj, fj1 = f[m, c], f[m, c + 1]
        t = np.where(ok, fj / np.where(ok, fj - fj1, 1.0), 0.0)
        i = I[m, c]
        s = np.where(ok, self.arc[i] + t * (self.arc[i + 1] - self.arc[i]), np.nan)
        o = self.P[i] + t[:, None] * (self.P[i + 1] - self.P[i])
        tan = self.T[i] + t[:, None] * (self.T[i + 1] - self.T[i])
        tan /= np.linalg.norm(tan, axis=1)[:, None]
        return s, o, tan

    def coords(self, x, chunk=20000):
        """q (inf off the window), radial distance and outward radial unit vector of points x."""
        q, r, e = np.empty(len(x)), np.empty(len(x)), np.empty((len(x), 3))
        for a in range(0, len(x), chunk):
            xs = x[a:a + chunk]
            s, o, tan = self._frame(xs)
            y = xs - o
            y -= np.einsum("mk,mk->m", y, tan)[:, None] * tan
            u = self.u0 - (tan @ self.u0)[:, None] * tan
            u /= np.linalg.norm(u, axis=1)[:, None]
            th = np.arctan2(np.einsum("mk,mk->m", y, np.cross(tan, u)), np.einsum("mk,mk->m", y, u))
            qq = ((s - self.s0) ** 2 + (self.rp * th) ** 2) / self.D ** 2
            qq[~np.isfinite(qq)] = np.inf
            rr = np.linalg.norm(y, axis=1)
            q[a:a + chunk], r[a:a + chunk] = qq, rr
            e[a:a + chunk] = y / np.maximum(rr, 1e-12)[:, None]
        return q, r, e

    def footprint(self, cam, wall, delta_mm, steps=64, chunk=20000):
        """The map's rays cam -> wall (one per pixel). Returns (q_entry, near): q where the ray
        enters the dome before its wall point (nan when it misses: the pixel shows the polyp-free
        wall), and whether the ray comes within delta_mm (3D) of the dome's surface (the CT's
        blur and the renderer's gradient stencil reach that far). The polyp-free wall radius
        under the dome is the radial distance of the rays' own wall points (the map samples the
        wall densely, 0.35 mm)."""
        n = len(cam)
        q_entry, near = np.full(n, np.nan), np.zeros(n, bool)
        dvec = wall - cam
        reach = 1.2 * self.D + 1.0 + 0.5 * self.H + delta_mm

        def closest(a, b):
            d = b - a
            t = np.clip(np.einsum("ij,ij->i", self.centre - a, d) /
                        np.maximum(np.einsum("ij,ij->i", d, d), 1e-12), 0, 1)
            return np.linalg.norm(a + t[:, None] * d - self.centre, axis=1)

        cand = np.nonzero(closest(cam, wall) <= reach)[0]
        if len(cand) == 0:
            return q_entry, near
        qw, rw, ew = self.coords(wall[cand])
        # The dome's surface, sampled where the map sees the wall under it.
        under = qw < 1
        cloud = wall[cand][under] - (self.H * (1 - qw[under]) ** 2)[:, None] * ew[under]
        # Only the last part of a ray, where its radial distance (growing about linearly from the
        # camera on the skeleton) can reach rwall - H - delta, can meet the dome; the factor 1.5
        # covers skeleton curvature and oblique rays.
        t0 = np.clip(1.0 - 1.5 * (self.H + 1.0 + delta_mm) / np.maximum(rw, 1e-6), 0.0, 1.0)
        a0 = cam[cand] + t0[:, None] * dvec[cand]
        keep = closest(a0, wall[cand]) <= reach
        cand, rw, t0, a0 = cand[keep], rw[keep], t0[keep], a0[keep]
        if len(cand) == 0 or len(cloud) == 0:
            return q_entry, near
        tree = cKDTree(cloud)
        frac = np.linspace(0.0, 1.0, steps)
        per = max(1, chunk // steps)
        for a in range(0, len(cand), per):
            cs = cand[a:a + per]
            x = a0[a:a + per, None, :] + frac[None, :, None] * (wall[cs] - a0[a:a + per])[:, None, :]
            q, r, _ = self.coords(x.reshape(-1, 3))
            q, r = q.reshape(len(cs), steps), r.reshape(len(cs), steps)
            h = self.H * (1 - np.minimum(q, 1)) ** 2
            inside = (q < 1) & (h > 0) & (r >= rw[a:a + per, None] - h)
            hit = inside.any(axis=1)
            first = np.argmax(inside, axis=1)
            q_entry[cs[hit]] = q[np.arange(len(cs)), first][hit]
            dist, _ = tree.query(x.reshape(-1, 3), distance_upper_bound=delta_mm)
            near[cs] = np.isfinite(dist).reshape(len(cs), steps).any(axis=1) | hit
        return q_entry, near


def read_centerline(path):
    """Points, ArcLength and Radius of a phantom's centerline.vtp."""
    pd = read_polydata(path)
    arr = pd.GetPointData()
    return (map_points(pd), ns.vtk_to_numpy(arr.GetArray(tubemap.arraynames.ArcLength)).astype(float),
            ns.vtk_to_numpy(arr.GetArray(tubemap.arraynames.Radius)).astype(float))

def polyp_footprints(mesh, inside, origin, spacing, centerline, rows, delta_mm, shift_mm=0.0):
    """Per polyp (rows of polyps.csv): q_entry and near images (see PolypDome.footprint) over
    the pixels inside the map, whose rays are the map's: CameraPosition -> Position3D
    interpolated from map.vtp at the pixel centre, as the ray caster casts them. Only pixels of
    map triangles with a vertex ray near a polyp are probed (a pixel's ray is the barycentric
    mix of its triangle's vertex rays, so it lies within the triangle's 3D size of one of them)."""
    pd = mesh.GetPointData()
    cam_v = ns.vtk_to_numpy(pd.GetArray("CameraPosition")).astype(float)
    pos_v = ns.vtk_to_numpy(pd.GetArray("Position3D")).astype(float)
    uv = map_points(mesh)[:, :2]
    cells = ns.vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    tri_size = np.max(np.linalg.norm(pos_v[cells] - pos_v[cells[:, [1, 2, 0]]], axis=2), axis=1)
    ny, nx = inside.shape
    domes, probe_mask = [], np.zeros(inside.shape, bool)
    for row in rows:
        dome = PolypDome(*centerline, [float(row[k]) for k in ("x", "y", "z")],
                         float(row["diameter_mm"]), shift_mm)
        domes.append(dome)
        reach = 1.2 * dome.D + 1.0 + 0.5 * dome.H + delta_mm
        d = pos_v - cam_v
        t = np.clip(np.einsum("ij,ij->i", dome.centre - cam_v, d) / np.maximum(np.einsum("ij,ij->i", d, d), 1e-12), 0, 1)
        close = np.linalg.norm(cam_v + t[:, None] * d - dome.centre, axis=1)
        tri = np.nonzero((close[cells] <= reach + tri_size[:, None]).any(axis=1))[0]
        for c in cells[tri]:
            lo = np.floor((uv[c].min(axis=0) - origin[:2]) / spacing).astype(int) - 1
            hi = np.ceil((uv[c].max(axis=0) - origin[:2]) / spacing).astype(int) + 2
            probe_mask[max(lo[1], 0):min(hi[1], ny), max(lo[0], 0):min(hi[0], nx)] = True
    probe_mask &= inside
    ys, xs = np.nonzero(probe_mask)
    out = []
    if len(ys):
        cam, wall, ok = _probe(mesh, origin[0] + xs * spacing, origin[1] + ys * spacing, valid=True)
        # A rendered pixel without a map triangle even at a quarter pixel has no ray to judge:
        # it is left out of the footprints and counted (polyp_footprints.unprobed).
        polyp_footprints.unprobed = int((~ok).sum())
        ys, xs, cam, wall = ys[ok], xs[ok], cam[ok], wall[ok]
    else:
        polyp_footprints.unprobed = 0
    for dome in domes:
        q_img = np.full(inside.shape, np.nan)
        n_img = np.zeros(inside.shape, bool)
        if len(ys):
            q_img[ys, xs], n_img[ys, xs] = dome.footprint(cam, wall, delta_mm)
        out.append((q_img, n_img))
    return out


def judge_polyps(diff, above, feet, diameters, spacing):
    """The visibility rule on the difference image. Per polyp i, F_i = pixels whose ray enters
    its dome, V_i = those entering it where it rises at least 10 % of its height, N_i = pixels
    whose ray comes within the CT's reach (delta) of it (N_i includes F_i). A polyp can show in
    several places of the map (across the cut, or a fold seen from two skeleton points): each
    8-connected part of N_i with at least MIN_VIEW_PX pixels of V_i is one view. Visible at its
    predicted place: in every view, the above-level pixels O are not empty, their centroid lies in
    F_i (1 px tolerance for the rounding) and within MAX_CENTROID_MM of that view's V_i centroid;
    and at least MIN_COVERAGE of V_i is above the level. Stray: above-level pixels in no N_i.
    Returns (per-polyp figures, failure strings, stray mask)."""
    infos, fails = [], []
    claimed = np.zeros(diff.shape, bool)
    eight = np.ones((3, 3), dtype=int)
    for (q_img, n_img), d in zip(feet, diameters):
        F = ~np.isnan(q_img)
        V = F & (q_img <= VISIBLE_Q)
        claimed |= n_img
        info = {"diameter_mm": d, "footprint_px": int(F.sum()), "visible_px": int(V.sum()),
                "observed_px": int((above & n_img).sum()), "views": 0}
        infos.append(info)
        if V.sum() < MIN_VIEW_PX:
            fails.append("%g mm polyp: the map's rays meet it in %d pixels only (predicted footprint < %d)"
                         % (d, V.sum(), MIN_VIEW_PX))
            continue
        info["coverage"] = round(float((V & above).sum()) / V.sum(), 3)
        if info["coverage"] < MIN_COVERAGE:
            fails.append("%g mm polyp: only %.2f of its predicted footprint is above the noise level (< %g)"
                         % (d, info["coverage"], MIN_COVERAGE))
        labels, nl = ndimage.label(n_img, structure=eight)
        offsets = []
        for k in range(1, nl + 1):
            part = labels == k
            Vk = V & part
            if Vk.sum() < MIN_VIEW_PX:
                continue
            info["views"] += 1
            O = above & part
            if not O.any():
                fails.append("%g mm polyp not visible: nothing above the noise level in its predicted footprint"
                             " (%d px)" % (d, Vk.sum()))
                continue
            yy, xx = np.nonzero(O)
            # Unweighted: the shading difference is larger on the side facing the camera, which
            # would pull a weighted centroid off a polyp seen at a grazing angle.
            com = np.array([xx.mean(), yy.mean()])
            vy, vx = np.nonzero(Vk)
            off = float(np.hypot(com[0] - vx.mean(), com[1] - vy.mean())) * spacing
            offsets.append(off)
            cx, cy = int(round(com[0])), int(round(com[1]))
            if not (F & part)[max(0, cy - 1):cy + 2, max(0, cx - 1):cx + 2].any():
                fails.append("%g mm polyp: the difference's centroid (%.1f, %.1f) is outside its predicted "
                             "footprint" % (d, com[0], com[1]))
            if off > MAX_CENTROID_MM:
                fails.append("%g mm polyp: the difference's centroid is %.2f mm from its predicted footprint's "
                             "(> %g)" % (d, off, MAX_CENTROID_MM))
        info["centroid_offset_mm"] = round(max(offsets), 3) if offsets else None
        info["iou"] = round(float((V & above).sum()) / float((V | (above & n_img)).sum()), 3)
    return infos, fails, above & ~claimed

def camera_jump_max(mesh):
    """The largest distance (mm) between the CameraPosition values of a map edge's two ends."""
    cam = ns.vtk_to_numpy(mesh.GetPointData().GetArray("CameraPosition")).astype(float)
    cells = ns.vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    edges = np.concatenate([cells[:, [0, 1]], cells[:, [1, 2]], cells[:, [2, 0]]])
    return float(np.linalg.norm(cam[edges[:, 0]] - cam[edges[:, 1]], axis=1).max())


def _centroid_mm(foot_a, spacing, foot_b):
    """The map distance (mm) between the centroids of two predicted footprints' V (the pixels
    entering a polyp's dome where it rises at least 10 % of its height); None when either is
    empty."""
    cents = []
    for q_img, _ in (foot_a, foot_b):
        V = ~np.isnan(q_img) & (q_img <= VISIBLE_Q)
        if not V.any():
            return None
        yy, xx = np.nonzero(V)
        cents.append(np.array([xx.mean(), yy.mean()]))
    return float(np.linalg.norm(cents[0] - cents[1])) * spacing


REPORT_KEYS = ["flipped_triangles", "skeleton_intersections", "boundary_self_intersections",
               "boundary_min_shrink_factor", "boundary_mean_shrink_factor",
               "conformal_distortion_mean", "conformal_distortion_max", "target_min_angle_deg",
               "modulus_surface", "modulus_target", "map_aspect"]


def run_case(tool, seed, workdir, threads_check=None, timeout=600, keep=False, control=False):
    """Runs case `seed` in workdir (created, removed afterwards unless keep). threads_check: a
    --threads value (e.g. 2) to map a second time and compare with the --threads 1 map bit for
    bit, or None. Returns a dict: params, figures (report.json keys, polyp offsets, ...),
    seconds per step, failures (list of strings), reproducer."""
    p = case_parameters(seed)
    res = {"seed": seed, "params": p, "failures": [], "seconds": {}, "reproducer": reproducer(p)}
    fail = res["failures"].append
    os.makedirs(workdir, exist_ok=True)
    t_case = time.time()
    try:
        wp, wc, wm = (os.path.join(workdir, n) for n in ("polyps", "clean", "map"))
        for tag, out, args in (("phantom_polyps", wp, phantom_args(p)),
                               ("phantom_clean", wc, phantom_args(p, False))):
            rc, err, secs = run_timed([tool] + ["phantom", "--out", out] + args, timeout)
            res["seconds"][tag] = round(secs, 2)
            if rc != 0:
                fail("%s: exit %s: %s" % (tag, rc, err[-300:]))
                return res
        map_args = ["map", "--mesh", os.path.join(wc, "surface.vtp"), "--centerline",
                    os.path.join(wc, "centerline.vtp"), "--dicom", os.path.join(wc, "dicom"),
                    "--no-render", "--quiet"]
        rc, err, secs = run_timed([tool] + map_args + ["--out", wm, "--threads", "1"], timeout)
        res["seconds"]["map"] = round(secs, 2)
        if rc != 0:
            fail("map: exit %s: %s" % (rc, err[-300:]))
            return res
        rep = json.load(open(os.path.join(wm, "report.json")))
        fig = {k: rep.get(k) for k in REPORT_KEYS}
        fig["faces"] = rep.get("input", {}).get("faces")
        fig["map_total_s"] = rep.get("stages", {}).get("map_total")
        res["figures"] = fig
        for k in ("flipped_triangles", "skeleton_intersections", "boundary_self_intersections"):
            if fig[k] is None or fig[k] != 0:
                fail("%s = %s (must be 0)" % (k, fig[k]))
        for k in REPORT_KEYS:
            v = fig[k]
            if v is None or not np.isfinite(float(v)):
                fail("report.json %s is %s" % (k, v))
        mesh = read_polydata(os.path.join(wm, "map.vtp"))
        # Issue 17.1: the camera field is continuous: no map edge joins cameras more than
        # MAX_CAMERA_JUMP_MM apart (measured here from map.vtp, independently of the C++ bound).
        fig["camera_jump_max_mm"] = round(camera_jump_max(mesh), 3)
        if not fig["camera_jump_max_mm"] <= MAX_CAMERA_JUMP_MM:
            fail("a map edge joins cameras %.2f mm apart (> %g mm)" % (fig["camera_jump_max_mm"], MAX_CAMERA_JUMP_MM))
        if threads_check is not None:
            w2 = os.path.join(workdir, "map_t%d" % threads_check)
            rc, err, secs = run_timed([tool] + map_args + ["--out", w2, "--threads", str(threads_check)], timeout)
            res["seconds"]["map_threads_%d" % threads_check] = round(secs, 2)
            if rc != 0:
                fail("map --threads %d: exit %s: %s" % (threads_check, rc, err[-300:]))
            else:
                a, b = map_points(mesh), map_points(read_polydata(os.path.join(w2, "map.vtp")))
                same = a.shape == b.shape and bool(np.array_equal(a, b))
                res["threads_bitwise_identical"] = same
                if not same:
                    rel = (float(np.abs(a - b).max() / np.abs(a - a.mean(axis=0)).max())
                           if a.shape == b.shape else None)
                    fail("map.vtp points differ between --threads 1 and --threads %d (%s)"
                         % (threads_check, "%d vs %d points" % (len(a), len(b)) if rel is None
                            else "max relative difference %.3g" % rel))
        t0 = time.time()
        img_p, a = render(mesh, os.path.join(wp, "dicom"))
        img_c, b = render(mesh, os.path.join(wc, "dicom"))
        res["seconds"]["render"] = round(time.time() - t0, 2)
        inside = (a[..., 3] > 0) & (b[..., 3] > 0)
        if inside.sum() == 0:
            fail("the rendered map is empty")
            return res
        diff = np.abs(a[..., :3] - b[..., :3]).sum(axis=2) * inside
        background = float(np.median(diff[inside]))
        mad = float(np.median(np.abs(diff[inside] - background)))
        level = background + 12 * max(mad, 1.0)
        fig["noise_level"] = level
        ox, oy, _ = img_p.GetOrigin()
        s = img_p.GetSpacing()[0]
        ny, nx = diff.shape
        rows = list(csv.DictReader(open(os.path.join(wp, "polyps.csv"))))
        if len(rows) != len(p["polyps"]):
            fail("polyps.csv has %d polyps, %d asked" % (len(rows), len(p["polyps"])))
        diameters = [float(r["diameter_mm"]) for r in rows]
        above = inside & (diff > level)
        t0 = time.time()
        centerline = read_centerline(os.path.join(wp, "centerline.vtp"))
        delta = DELTA_VOXELS * p["spacing"]
        feet = polyp_footprints(mesh, inside, (ox, oy), s, centerline, rows, delta)
        polyps, polyp_fails, stray = judge_polyps(diff, above, feet, diameters, s)
        res["seconds"]["footprints"] = round(time.time() - t0, 2)
        fig["unprobed_pixels"] = polyp_footprints.unprobed
        for f in polyp_fails:
            fail(f)
        # The old prediction, for comparison only: the pixel whose ray passes through the centre.
        centres = [[float(r[k]) for k in ("x", "y", "z")] for r in rows]
        for info, (q_img, _), (uv, uv_near, dist) in zip(polyps, feet, predicted_map_positions(mesh, centres)):
            info["surface_distance_mm"] = round(dist, 3)
            if uv is not None:
                px = np.array([(uv[0] - ox) / s, (uv[1] - oy) / s])
                ix, iy = int(round(px[0])), int(round(px[1]))
                info["centre_ray_px"] = [round(float(px[0]), 1), round(float(px[1]), 1)]
                info["centre_ray_in_footprint"] = bool(0 <= ix < nx and 0 <= iy < ny and
                                                       not np.isnan(q_img[iy, ix]))
        fig["stray_pixels"] = int(stray.sum())
        fig["stray_max_over_level"] = round(float((diff * stray).max() / level), 3)
        fig["polyp_views_max"] = max([q["views"] for q in polyps], default=0)
        res["stray"] = [{"px": [int(x), int(y)], "value": round(float(diff[y, x]), 1)}
                        for y, x in list(zip(*np.nonzero(stray)))[:20]]
        if stray.any():
            fail("%d pixels above the noise level away from every polyp's predicted footprint (max %.1f vs "
                 "level %.1f)" % (stray.sum(), (diff * stray).max(), level))
        res["polyps"] = polyps
        offs = [q["centroid_offset_mm"] for q in polyps if q.get("centroid_offset_mm") is not None]
        covs = [q["coverage"] for q in polyps if q.get("coverage") is not None]
        fig["worst_centroid_offset_mm"] = max(offs) if offs else None
        fig["worst_coverage"] = min(covs) if covs else None
        if control:
            # Negative control: the same rule against polyps moved along s must fail.
            t0 = time.time()
            ctl = {}
            for shift in (SHIFT_MM, -SHIFT_MM):
                feet_c = polyp_footprints(mesh, inside, (ox, oy), s, centerline, rows, delta, shift)
                ci, cf, cs = judge_polyps(diff, above, feet_c, diameters, s)
                # The rule accepts an observed centroid within MAX_CENTROID_MM of the predicted
                # one. Where the shift moves a polyp's predicted footprint (V's centroid) in the
                # map by no more than that plus the polyp's own observed offset, the rule accepts
                # the moved prediction by design (the map compresses s on the inner side of a
                # bend: seed 31 moves 1.5-1.9 mm for 3 mm; seed 61, 2.4 mm with an own offset of
                # 0.4 mm), and within the reach of 2 sqrt(3) voxels the true polyp's pixels lie
                # in the moved one's N: such a shift is reported as not applicable, not failed.
                moved = [_centroid_mm(fo, s, fc) for fo, fc in zip(feet, feet_c)]
                applicable = any(m is None or m > MAX_CENTROID_MM + (q.get("centroid_offset_mm") or 0.0)
                                 for m, q in zip(moved, polyps))
                ctl["%+g" % shift] = {"polyp_failures": len(cf), "stray_pixels": int(cs.sum()),
                                      "centroid_offsets_mm": [q.get("centroid_offset_mm") for q in ci],
                                      "footprint_moved_mm": [None if m is None else round(m, 3) for m in moved],
                                      "applicable": applicable}
                if applicable and not cf and not cs.any():
                    fail("negative control: with the polyps moved %+g mm along the centerline the rule still "
                         "passes (too weak)" % shift)
            res["control"] = ctl
            res["seconds"]["control"] = round(time.time() - t0, 2)
        return res
    except Exception as e:  # a broken case is a failure of the case, not of the sweep
        fail("exception: %r" % (e,))
        return res
    finally:
        res["seconds"]["case"] = round(time.time() - t_case, 2)
        if not keep:
            shutil.rmtree(workdir, ignore_errors=True)
