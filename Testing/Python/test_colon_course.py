"""vtkTubeMapColonCourse (issue 24, item 1 from the CT alone): the colon's air segments in colon
order without a colon label, the air components chained through the collapsed stretches.

1. `tubemap phantom --collapse N`, N = 1, 2, 3 (2.5 mm voxels, seed 3): N + 1 segments in colon
   order and N gaps; each gap, taken to the true centerline (centerline.vtp) through its end
   points, matches collapsed.csv within 5 mm (the issue's bound); the phantom has no other air,
   so nothing is left out; the output has the arrays of vtkTubeMapColonSegments' output.
2. Refusals: a CT without air, a CT with one air component only, a non-CT modality: an empty
   output and an error naming the problem.
3. The real TotalSegmentator CT (example_ct_sm.nii.gz, 30 slices of 3 mm) beside its colon
   label (label 20 of example_seg.nii.gz, on its grid; not an input): how many of the label's
   air segments the chain holds, how many chained components lie outside the label, the
   fraction of the label's centerline the chain covers; printed for the closing note, and
   checked only for what holds today (at least one label segment found).
Skipped (exit 77) only when the real data is absent and parts 1-2 passed."""
import csv
import os
import subprocess
import sys
import tempfile

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

import tubemap
from tubemap_testing import SKIP, ErrorCapture, check, read_polydata, volume_image

tool = os.path.join(os.environ["TUBEMAP_BIN"], "tubemap")
GAP_BOUND = 5.0  # mm, issue 24
tmp = tempfile.mkdtemp(prefix="tubemap-colon-course-")
names = tubemap.arraynames if hasattr(tubemap, "arraynames") else None
errors = ErrorCapture()


def field(fd, name):
    a = fd.GetArray(name)
    check(a is not None, "field data %s present" % name)
    return vtk_to_numpy(a).copy() if a.GetNumberOfTuples() else np.zeros(0)


def course(ct):
    f = tubemap.vtkTubeMapColonCourse()
    f.SetInputData(ct)
    out, text = errors.update(f)
    return out, text


def read_dicom(folder):
    r = tubemap.vtkTubeMapDICOMSeriesReader()
    r.SetDirectoryName(folder)
    r.Update()
    return r.GetOutput()


def nearest_arc(points, arc, p):
    return float(arc[np.argmin(np.linalg.norm(points - p, axis=1))])


# --- 1. The collapsed phantoms --------------------------------------------------------------
for n in (1, 2, 3):
    ph = os.path.join(tmp, "phantom%d" % n)
    res = subprocess.run([tool, "phantom", "--out", ph, "--seed", "3", "--collapse", str(n), "--spacing", "2.5",
                          "--rings", "3", "--ring-vertices", "24", "--polyps", "none", "--quiet"],
                         capture_output=True, text=True, timeout=300)
    check(res.returncode == 0, "phantom --collapse %d written (%r)" % (n, res.stderr[-200:]))
    out, text = course(read_dicom(os.path.join(ph, "dicom")))
    check(out.GetNumberOfPoints() > 100 and not text.strip(), "collapse %d: a chained centerline, no error (%r)" % (n, text[-300:]))
    fd = out.GetFieldData()
    start, end = field(fd, "ColonSegments.StartArc"), field(fd, "ColonSegments.EndArc")
    gs, ge = field(fd, "ColonSegments.GapStartArc"), field(fd, "ColonSegments.GapEndArc")
    bs, be = field(fd, "ColonSegments.BridgeStartArc"), field(fd, "ColonSegments.BridgeEndArc")
    left = field(fd, "ColonSegments.LeftOutComponents")[0]
    for a in ("Radius", "ArcLength", "ColonSegmentId"):
        check(out.GetPointData().GetArray(a) is not None, "point data %s" % a)
    lp = vtk_to_numpy(out.GetPoints().GetData())
    la = vtk_to_numpy(out.GetPointData().GetArray("ArcLength"))
    truth = read_polydata(os.path.join(ph, "centerline.vtp"))
    tp = vtk_to_numpy(truth.GetPoints().GetData())
    ta = vtk_to_numpy(truth.GetPointData().GetArray("ArcLength"))
    with open(os.path.join(ph, "collapsed.csv")) as f:
        collapsed = sorted((float(r["start_arc_mm"]), float(r["end_arc_mm"])) for r in csv.DictReader(f))
    print("collapse %d: chain %.0f mm (true %.0f), segments %s, gaps %s, bridges %s, left out %d; collapsed %s" % (
        n, la[-1], ta[-1], [(round(a), round(b)) for a, b in zip(start, end)],
        [(round(a), round(b)) for a, b in zip(gs, ge)], [(round(a), round(b)) for a, b in zip(bs, be)], left,
        [(round(a), round(b)) for a, b in collapsed]))
    check(len(collapsed) == n, "collapsed.csv lists %d collapses" % n)
    check(len(start) == n + 1 and len(gs) == n and len(bs) == n,
          "collapse %d: %d segments, %d gaps, %d bridges" % (n, len(start), len(gs), len(bs)))
    check(all(end[i] <= start[i + 1] for i in range(n)), "collapse %d: segments in colon order" % n)
    check(left == 0, "collapse %d: nothing left out (the phantom holds no other air)" % n)
    for (g0, g1), (a, b) in zip(zip(gs, ge), collapsed):
        ga = nearest_arc(tp, ta, lp[np.argmin(np.abs(la - g0))])
        gb = nearest_arc(tp, ta, lp[np.argmin(np.abs(la - g1))])
        check(abs(ga - a) <= GAP_BOUND and abs(gb - b) <= GAP_BOUND,
              "collapse %d: gap %.1f-%.1f mm on the true centerline, collapse %.1f-%.1f (within %g mm)"
              % (n, ga, gb, a, b, GAP_BOUND))

# --- 2. Refusals -------------------------------------------------------------------------------
def refused(ct, fragment, what):
    out, text = course(ct)
    check(out.GetNumberOfPoints() == 0 and fragment in text,
          "%s: empty output and an error naming it (%r)" % (what, text.strip().splitlines()[-1:] if text.strip() else ""))


body = np.full((30, 24, 24), 40.0, dtype=np.float32)
refused(volume_image(body, (2.0, 2.0, 2.0)), "no voxel below -800 HU", "a CT without air")
one = body.copy()
one[5:25, 8:16, 8:16] = -1000.0
refused(volume_image(one, (2.0, 2.0, 2.0)), "only one air component", "a CT with one air component")
mr = volume_image(one, (2.0, 2.0, 2.0))
modality = vtk.vtkStringArray()
modality.SetName("Modality")
modality.InsertNextValue("MR")
mr.GetFieldData().AddArray(modality)
refused(mr, "modality", "an MR volume")

# --- 3. The real TotalSegmentator CT ----------------------------------------------------------
folder = os.path.join(os.environ.get("TUBEMAP_DATA_DIR", ""), "totalseg-ct")
if not os.path.exists(os.path.join(folder, "example_ct_sm.nii.gz")):
    print("SKIP: the TotalSegmentator data is absent (%s); parts 1-2 passed" % folder)
    sys.exit(SKIP)


def read_volume(name):
    r = tubemap.vtkTubeMapVolumeReader()
    r.SetFileName(os.path.join(folder, name))
    r.Update()
    return r.GetOutput()


ct = read_volume("example_ct_sm.nii.gz")
out, text = course(ct)
check(out.GetNumberOfPoints() > 0, "the real CT: a chain (%r)" % text[-300:])
# The label's segments (vtkTubeMapColonSegments with label 20) against the chain's: a chained
# segment is the label's when its seed point lies in the label's air segment mask, i.e. within
# the label (dilated by its margin, as vtkTubeMapColonSegments takes colon air).
labelled = tubemap.vtkTubeMapColonSegments()
labelled.SetInputData(ct)
seg = read_volume("example_seg.nii.gz")
labelled.SetLabelData(seg)
labelled.SetLabelValue(20)
lout, ltext = errors.update(labelled)
check(lout.GetNumberOfPoints() > 0, "the label's segments (%r)" % ltext[-200:])
dims = seg.GetDimensions()
lab = vtk_to_numpy(seg.GetPointData().GetScalars()).reshape(dims[2], dims[1], dims[0]) == 20
grow = vtk.vtkImageData()
d = 1  # voxels: the label's 3 mm margin on its grid


def in_label(p):
    ijk = [0, 0, 0]
    pc = [0.0, 0.0, 0.0]
    if seg.ComputeStructuredCoordinates(p, ijk, pc) == 0:
        return False
    i, j, k = [int(round(ijk[a] + pc[a])) for a in range(3)]
    return bool(lab[max(0, k - d):k + d + 1, max(0, j - d):j + d + 1, max(0, i - d):i + d + 1].any())


fd, lfd = out.GetFieldData(), lout.GetFieldData()
seeds = vtk_to_numpy(fd.GetArray("ColonSegments.SeedPoint")).reshape(-1, 3)
lseeds = vtk_to_numpy(lfd.GetArray("ColonSegments.SeedPoint")).reshape(-1, 3)
volumes = field(fd, "ColonSegments.Volume") / 1000.0
inside = [in_label(p) for p in seeds]
# A label segment is found when a chained segment's seed lies in the same air component: its
# seed is within the chained segment's volume, so compare their nearest air seeds by distance
# along the chain's and the label's centerlines: the label segment's seed within 15 mm of a
# chained segment in the label.
lp = vtk_to_numpy(out.GetPoints().GetData())
found = sum(1 for q in lseeds if any(inside[s] and np.min(np.linalg.norm(lp - q, axis=1)) < 15.0
                                     for s in range(len(seeds))))
# Coverage: label centerline points within 10 mm of a chained point in an air segment or crossing.
lcl = vtk_to_numpy(lout.GetPoints().GetData())
near = np.array([np.min(np.linalg.norm(lp - q, axis=1)) for q in lcl])
llen = lfd.GetArray("ColonSegments.ColonLength").GetValue(0)
steps = np.linalg.norm(np.diff(lcl, axis=0), axis=1)
covered = float(np.sum(steps[(near[1:] < 10.0) & (near[:-1] < 10.0)]) / llen) if llen > 0 else 0.0
left = field(fd, "ColonSegments.LeftOutComponents")[0]
print("example_ct_sm: chain %.0f mm, %d segments (%s mL), %d in the label, %d outside it; %d left out "
      "(%.0f mL); the label's %d air segments: %d found; label centerline %.0f mm, %.2f within 10 mm of the chain"
      % (field(fd, "ColonSegments.ColonLength")[0], len(seeds), [round(v, 1) for v in volumes], sum(inside),
         len(seeds) - sum(inside), left, field(fd, "ColonSegments.LeftOutVolume")[0] / 1000.0, len(lseeds), found,
         llen, covered))
check(found >= 1, "at least one of the label's air segments is in the chain")
print("ok: colon course")
