"""The phantom's collapsed segments (issue 24, item 3): with N collapses the CT's air (HU < -800,
the rule of tubemap's lumen segmentation) splits into exactly N + 1 large components, component
k holds the centerline between collapse k - 1 and collapse k, and the centerline has no air
exactly in the recorded collapses (within 2 mm at each end); `tubemap phantom --collapse N`
writes collapsed.csv with those intervals; without collapses nothing new is written; a count
above the rule is refused (exit 2, one line). Tagged-fluid pools (--fluid): recorded on the
centerline and in fluid.csv, fluid (> 200 HU) at the bottom of each pool, and the full pool
splits the air like a collapse (its closed stretch counted with the collapses in the messages). The components are computed here with VTK's image
connectivity on the thresholded volume, independently of tubemap's segmentation. The phantom
has no body outline (fat fills the box), so all of the volume's air is lumen."""
import csv
import os
import subprocess
import sys
import tempfile

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

import tubemap
from tubemap_testing import check, phantom_source

AIR_BELOW = -800.0   # HU, tubemap's lumen threshold
LARGE_MM3 = 1000.0   # a component of at least this volume counts (an air segment has > 20000)
TOLERANCE = 2.0      # mm, collapse ends against the centerline's air
SPACING = 1.0        # mm, CT voxels
POOL_TAPER = 8.0     # mm, PhantomParameters::PoolTaper
tool = os.path.join(os.environ["TUBEMAP_BIN"], "tubemap")
COLLAPSED = tubemap.arraynames.Collapsed
SITES = tubemap.arraynames.CollapsedSegments


def phantom(seed, collapses, pools=0):
    s = phantom_source(Seed=seed, CollapsedSegments=collapses, FluidPools=pools,
                       VolumeSpacing=SPACING)
    return s


def label_components(mask):
    """Face-connected components of a 3D boolean array: (labels of its True voxels in
    np.flatnonzero order, 0 .. m-1 by decreasing size; sizes). Union-find on numpy arrays: each
    pass hooks the larger root of every edge whose ends differ to the smaller one, then
    compresses paths (pointer jumping), until no edge joins two labels."""
    idx = np.flatnonzero(mask)
    u_parts, v_parts = [], []
    for axis in range(3):
        lead = [slice(None)] * 3
        lag = [slice(None)] * 3
        lead[axis] = slice(None, -1)
        lag[axis] = slice(1, None)
        both = mask[tuple(lead)] & mask[tuple(lag)]
        lower = np.ravel_multi_index(np.nonzero(both), mask.shape)
        stride = int(np.prod(mask.shape[axis + 1:]))
        u_parts.append(np.searchsorted(idx, lower))
        v_parts.append(np.searchsorted(idx, lower + stride))
    u = np.concatenate(u_parts)
    v = np.concatenate(v_parts)
    root = np.arange(len(idx))
    while True:
        ru, rv = root[u], root[v]
        diff = ru != rv
        if not diff.any():
            break
        np.minimum.at(root, np.maximum(ru[diff], rv[diff]), np.minimum(ru[diff], rv[diff]))
        while True:
            jumped = root[root]
            if np.array_equal(jumped, root):
                break
            root = jumped
    roots, inverse, sizes = np.unique(root, return_inverse=True, return_counts=True)
    order = np.argsort(-sizes, kind="stable")
    rank = np.empty_like(order)
    rank[order] = np.arange(len(order))
    return rank[inverse], sizes[order]


def air_components(volume):
    """(labels as a numpy array in VTK point order, sizes of the large components in voxels);
    label k (1, 2, ...) is the k-th largest component, 0 is not air or a small component."""
    dims = volume.GetDimensions()
    hu = vtk_to_numpy(volume.GetPointData().GetScalars()).reshape(dims[2], dims[1], dims[0])
    mask = hu < AIR_BELOW
    comp, sizes = label_components(mask)
    voxel = SPACING ** 3
    large = [int(n) for n in sizes if n * voxel >= LARGE_MM3]
    labels = np.zeros(mask.size, dtype=np.int64)
    labels[np.flatnonzero(mask)] = np.where(comp < len(large), comp + 1, 0)
    return labels, large


def centerline_labels(volume, labels, centerline):
    """The component label at each centerline point (its nearest voxel)."""
    dims = volume.GetDimensions()
    out = np.zeros(centerline.GetNumberOfPoints(), dtype=int)
    ijk = [0.0, 0.0, 0.0]
    for i in range(centerline.GetNumberOfPoints()):
        volume.TransformPhysicalPointToContinuousIndex(centerline.GetPoint(i), ijk)
        a, b, c = (int(round(v)) for v in ijk)
        if 0 <= a < dims[0] and 0 <= b < dims[1] and 0 <= c < dims[2]:
            out[i] = labels[a + dims[0] * (b + dims[1] * c)]
    return out


def merge_full_pools(seed, src, sites, pools):
    """Checks the pools' records and content; returns the collapses plus the full pools' closed
    stretch (where the fluid level has passed the axis: f > 1/2, PoolTaper / 2 inside each end),
    in arc order: a full pool splits the air as a collapse does."""
    centerline = src.GetCenterline()
    table = centerline.GetFieldData().GetArray(tubemap.arraynames.FluidPools)
    check(table is not None and table.GetNumberOfTuples() == pools,
          "seed %d: the centerline records %d fluid pools" % (seed, pools))
    rows = [[table.GetComponent(k, c) for c in range(3)] for k in range(pools)]
    check(sum(1 for r in rows if r[2] == 1.0) == 1, "seed %d: one pool is full %s" % (seed, rows))
    fill = vtk_to_numpy(centerline.GetPointData().GetArray(tubemap.arraynames.FluidFill))
    arc = vtk_to_numpy(centerline.GetPointData().GetArray("ArcLength"))
    for a, b, f in rows:
        inside = (arc >= a) & (arc <= b)
        check(np.all(fill[~inside & (np.abs(arc - a) < 20) & (np.abs(arc - b) < 20)] == 0) and
              abs(fill[inside].max() - f) < 1e-9, "seed %d: FluidFill peaks at %.2f in [%.1f, %.1f]"
              % (seed, f, a, b))
        # Tagged fluid (> 200 HU, tubemap's fluid threshold) at the pool's middle, posterior.
        mid = np.argmin(np.abs(arc - 0.5 * (a + b)))
        c = np.array(centerline.GetPoint(int(mid)))
        R = centerline.GetPointData().GetArray("Radius").GetValue(int(mid))
        probe = [volume_hu(src.GetVolume(), c + np.array([0.0, h, 0.0])) for h in np.arange(0, R, 0.5)]
        check(max(probe) > 200.0, "seed %d: pool at %.0f mm holds fluid posterior (max %.0f HU)"
              % (seed, 0.5 * (a + b), max(probe)))
    half = 0.5 * POOL_TAPER
    closures = list(sites) + [(a + half, b - half) for a, b, f in rows if f == 1.0]
    return sorted(closures)


def volume_hu(volume, p):
    ijk = [0.0, 0.0, 0.0]
    volume.TransformPhysicalPointToContinuousIndex(list(p), ijk)
    dims = volume.GetDimensions()
    a, b, c = (int(round(v)) for v in ijk)
    return volume.GetPointData().GetScalars().GetValue(a + dims[0] * (b + dims[1] * c))


def check_case(seed, n, pools=0):
    src = phantom(seed, n, pools)
    centerline = src.GetCenterline()
    sites_array = centerline.GetFieldData().GetArray(SITES)
    check(sites_array is not None and sites_array.GetNumberOfTuples() == n,
          "seed %d: the centerline records %d collapses" % (seed, n))
    sites = [(sites_array.GetComponent(k, 0), sites_array.GetComponent(k, 1)) for k in range(n)]
    check(all(a < b for a, b in sites) and all(sites[k][1] < sites[k + 1][0] for k in range(n - 1)),
          "seed %d, %d collapses: ordered and disjoint %s" % (seed, n,
                                                             [(round(a, 1), round(b, 1)) for a, b in sites]))
    arc = vtk_to_numpy(centerline.GetPointData().GetArray("ArcLength"))
    flag = vtk_to_numpy(centerline.GetPointData().GetArray(COLLAPSED))
    inside = np.zeros(len(arc), dtype=bool)
    for a, b in sites:
        inside |= (arc >= a) & (arc <= b)
    check(np.array_equal(flag.astype(bool), inside),
          "seed %d, %d collapses: the Collapsed array is 1 exactly in the recorded intervals" % (seed, n))

    volume = src.GetVolume()
    if pools:
        sites = merge_full_pools(seed, src, sites, pools)
        n = len(sites)
    labels, large = air_components(volume)
    check(len(large) == n + 1, "seed %d, %d collapses: %d large air components (%s voxels), "
          "expected %d" % (seed, n, len(large), large, n + 1))
    at = centerline_labels(volume, labels, centerline)
    # Component of each open interval: every centerline point there in one component, distinct.
    bounds = [-1.0] + [v for ab in sites for v in ab] + [arc[-1] + 1.0]
    seen = []
    for k in range(n + 1):
        lo, hi = bounds[2 * k], bounds[2 * k + 1]
        core = (arc > lo + TOLERANCE) & (arc < hi - TOLERANCE)
        ids = sorted(set(at[core].tolist()))
        check(len(ids) == 1 and ids[0] != 0 and ids[0] not in seen,
              "seed %d, %d collapses: the centerline in (%.1f, %.1f) mm lies in one air component "
              "of its own (labels %s)" % (seed, n, lo, hi, ids))
        seen.append(ids[0])
        # ... and that component reaches the centerline nowhere else.
        elsewhere = (at == ids[0]) & ~((arc > lo - TOLERANCE) & (arc < hi + TOLERANCE))
        check(not elsewhere.any(), "seed %d, %d collapses: air component %d holds no centerline "
              "point outside (%.1f, %.1f) mm" % (seed, n, ids[0], lo, hi))
    # The centerline's closed runs against the recorded collapses.
    closed = at == 0
    worst = 0.0
    for a, b in sites:
        near = (arc > a - 15.0) & (arc < b + 15.0)
        run = arc[near & closed]
        check(len(run) > 0, "seed %d: the centerline has no air in [%.1f, %.1f]" % (seed, a, b))
        worst = max(worst, abs(run.min() - a), abs(run.max() - b))
        check(np.all(closed[(arc >= run.min()) & (arc <= run.max())]),
              "seed %d: the closed run [%.1f, %.1f] mm is one run" % (seed, run.min(), run.max()))
    far = np.ones(len(arc), dtype=bool)
    for a, b in sites:
        far &= (arc < a - 15.0) | (arc > b + 15.0)
    check(not closed[far].any(), "seed %d, %d collapses: the centerline is in air away from the "
          "collapses" % (seed, n))
    check(worst <= TOLERANCE, "seed %d, %d collapses: collapse ends match the centerline's air "
          "within %.1f mm (worst %.2f mm)" % (seed, n, TOLERANCE, worst))
    return worst


worst = 0.0
for seed, n in ((3, 1), (3, 2), (3, 3), (7, 1), (7, 2), (7, 3)):
    worst = max(worst, check_case(seed, n))
print("figure: worst collapse end error %.2f mm" % worst)
# Tagged fluid: one collapse and two pools (one full) split the air into 3 pieces.
worst = 0.0
for seed in (3, 7):
    worst = max(worst, check_case(seed, 1, pools=2))
print("figure: worst closure end error with fluid %.2f mm" % worst)

# The command line: collapsed.csv as the centerline records it; nothing new without collapses.
with tempfile.TemporaryDirectory() as tmp:
    out = os.path.join(tmp, "c2")
    res = subprocess.run([tool, "phantom", "--out", out, "--seed", "7", "--collapse", "2",
                          "--no-dicom", "--quiet"], capture_output=True, text=True, timeout=120)
    check(res.returncode == 0, "tubemap phantom --collapse 2 exits 0 (%s)" % res.stderr.strip())
    with open(os.path.join(out, "collapsed.csv")) as f:
        rows = list(csv.DictReader(f))
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(out, "centerline.vtp"))
    reader.Update()
    cl = reader.GetOutput()
    sites_array = cl.GetFieldData().GetArray(SITES)
    check(len(rows) == 2 and sites_array.GetNumberOfTuples() == 2, "collapsed.csv has 2 rows")
    keys = ["start_arc_mm", "end_arc_mm", "start_x", "start_y", "start_z", "end_x", "end_y", "end_z"]
    ok = all(abs(float(rows[k][key]) - sites_array.GetComponent(k, c)) < 1e-6
             for k in range(2) for c, key in enumerate(keys))
    check(ok and [r["id"] for r in rows] == ["0", "1"],
          "collapsed.csv matches the centerline's CollapsedSegments")
    # Start and end points lie on the centerline at their arc lengths.
    arc = vtk_to_numpy(cl.GetPointData().GetArray("ArcLength"))
    pts = vtk_to_numpy(cl.GetPoints().GetData())
    for r in rows:
        for side in ("start", "end"):
            s = float(r[side + "_arc_mm"])
            p = np.array([float(r[side + "_" + a]) for a in "xyz"])
            q = np.array([np.interp(s, arc, pts[:, c]) for c in range(3)])
            check(np.linalg.norm(p - q) < 0.05, "collapse %s %s point on the centerline at %.1f mm"
                  % (r["id"], side, s))

    plain = os.path.join(tmp, "c0")
    res = subprocess.run([tool, "phantom", "--out", plain, "--seed", "7", "--collapse", "0",
                          "--no-dicom", "--quiet"], capture_output=True, text=True, timeout=120)
    check(res.returncode == 0, "tubemap phantom --collapse 0 exits 0")
    check(sorted(os.listdir(plain)) == ["centerline.vtp", "polyps.csv", "surface.vtp"],  # no csv
          "--collapse 0 writes the files of a phantom without collapses (%s)" % sorted(os.listdir(plain)))
    reader.SetFileName(os.path.join(plain, "centerline.vtp"))
    reader.Update()
    check(reader.GetOutput().GetPointData().GetArray(COLLAPSED) is None and
          reader.GetOutput().GetFieldData().GetArray(SITES) is None,
          "--collapse 0: the centerline has no collapse arrays")
    for name in ("surface.vtp", "centerline.vtp"):
        with open(os.path.join(plain, name), "rb") as a, open(os.path.join(out, name), "rb") as b:
            same = a.read() == b.read()
        # The surface is the whole lumen either way; the centerline gains the collapse arrays.
        check(same == (name == "surface.vtp"), "%s %s with collapses" % (
            name, "identical" if same else "differs"))

    # Bad counts: exit 2, one line naming the option, nothing written.
    for value in ("6", "-1", "two"):
        bad = os.path.join(tmp, "bad" + value)
        res = subprocess.run([tool, "phantom", "--out", bad, "--collapse", value, "--no-dicom"],
                             capture_output=True, text=True, timeout=60)
        lines = res.stderr.strip().splitlines()
        check(res.returncode == 2 and len(lines) == 1 and lines[0].startswith("tubemap: error:")
              and "--collapse" in lines[0] and not os.path.exists(bad),
              "--collapse %s refused: exit %d, %r" % (value, res.returncode, res.stderr.strip()))
    for args, phrase in ((["--fluid", "4"], "--fluid"), (["--fluid", "1", "--position", "HFP"], "supine"),
                         (["--fluid", "1", "--fluid-hu", "50"], "--fluid-hu")):
        bad = os.path.join(tmp, "badfluid")
        res = subprocess.run([tool, "phantom", "--out", bad, "--no-dicom"] + args,
                             capture_output=True, text=True, timeout=60)
        lines = res.stderr.strip().splitlines()
        check(res.returncode == 2 and len(lines) == 1 and phrase in lines[0] and not os.path.exists(bad),
              "%s refused: exit %d, %r" % (" ".join(args), res.returncode, res.stderr.strip()))
    fl = os.path.join(tmp, "fl")
    res = subprocess.run([tool, "phantom", "--out", fl, "--seed", "7", "--collapse", "1", "--fluid", "2",
                          "--no-dicom", "--quiet"], capture_output=True, text=True, timeout=120)
    with open(os.path.join(fl, "fluid.csv")) as f:
        rows = list(csv.DictReader(f))
    reader.SetFileName(os.path.join(fl, "centerline.vtp"))
    reader.Update()
    table = reader.GetOutput().GetFieldData().GetArray(tubemap.arraynames.FluidPools)
    check(res.returncode == 0 and len(rows) == 2 and
          all(abs(float(rows[k][key]) - table.GetComponent(k, c)) < 1e-6 for k in range(2)
              for c, key in enumerate(["start_arc_mm", "end_arc_mm", "fill", "start_x"])),
          "fluid.csv matches the centerline's FluidPools")
    res = subprocess.run([tool, "phantom", "--out", os.path.join(tmp, "pp"), "--collapse", "1",
                          "--prone-pair", "--no-dicom"], capture_output=True, text=True, timeout=60)
    check(res.returncode == 2 and "--prone-pair" in res.stderr,
          "--collapse with --prone-pair refused (exit %d)" % res.returncode)

# The source refuses a bad count with the rule, not a silent clamp.
from tubemap_testing import ErrorCapture
errors = ErrorCapture()
src = tubemap.vtkTubeMapColonPhantomSource()
src.SetCollapsedSegments(6)
src.SetGenerateVolume(False)
out, text = errors.update(src)
check(out.GetNumberOfPoints() == 0 and "CollapsedSegments = 6 is outside [0, 5]" in text,
      "the source refuses 6 collapses: %r" % text.strip().splitlines()[-1:])
print("ok: collapsed segments")
