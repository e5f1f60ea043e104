"""vtkTubeMapColonCourse (issue 24, item 1 from the CT alone): the colon's air segments in colon
order without a colon label, the air components chained through the collapsed stretches.

1. `tubemap phantom --collapse N`, N = 1, 2, 3 (2.5 mm voxels, seed 3): N + 1 segments in colon
   order and N gaps; each gap, taken to the true centerline (centerline.vtp) through its end
   points, matches collapsed.csv within 5 mm (the issue's bound); the phantom has no other air,
   so nothing is left out; the output has the arrays of vtkTubeMapColonSegments' output.
2. Refusals: a CT without air, a CT with one air component only, a non-CT modality: an empty
   output and an error naming the problem.
3. The real TotalSegmentator CTs (example_ct_sm.nii.gz, 30 slices of 3 mm, and example_ct.nii.gz,
   112 slices) beside the colon label (label 20 of example_seg.nii.gz or the binary
   example_seg_fast_colon.nii.gz, on example_ct_sm's grid, example_ct's slices 82-111; not an
   input): how many of the label's air segments the chain holds, how many chained components
   are not colon, the fraction of the label's centerline within 10 mm of the chain; printed for
   the closing note, and checked only for what holds today on example_ct_sm (every label air
   segment chained, nothing else).
Skipped (exit 77) only when the real data is absent and parts 1-2 passed."""
import os
import subprocess
import sys
import tempfile

import numpy as np
import vtk
from vtk.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import tubemap
from tubemap_testing import (SKIP, ErrorCapture, check, image_voxels, phantom_collapses, read_volume, true_arc_at,
                             volume_image)

tool = os.path.join(os.environ["TUBEMAP_BIN"], "tubemap")
GAP_BOUND = 5.0  # mm, issue 24
tmp = tempfile.mkdtemp(prefix="tubemap-colon-course-")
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
    tp, ta, collapsed = phantom_collapses(ph)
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
        ga, gb = true_arc_at(tp, ta, lp, la, g0), true_arc_at(tp, ta, lp, la, g1)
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
out, text = course(volume_image(one, (2.0, 2.0, 2.0)))
fd = out.GetFieldData()
check(out.GetNumberOfPoints() > 1 and fd.GetArray("ColonSegments.StartArc").GetNumberOfTuples() == 1
      and fd.GetArray("ColonSegments.GapStartArc").GetNumberOfTuples() == 0 and not text.strip(),
      "a CT with one air component: one segment, no gap, no error (%r)" % text.strip()[-80:])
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


def voxel_of(img, p):
    ijk, pc = [0, 0, 0], [0.0, 0.0, 0.0]
    img.ComputeStructuredCoordinates(p, ijk, pc)
    return tuple(int(round(ijk[a] + pc[a])) for a in (2, 1, 0))


def evaluate(name, ct, colon, slab):
    """The chain on `ct` against the colon label `colon` (bool, z y x, on ct's grid; known on
    the slices `slab` only). A chained segment's air component is the lumen segmentation's
    component at its seed point (no growth, no hole filling); it is colon when at least half of
    its voxels in the slab are in the label. A label air segment (vtkTubeMapColonSegments) is
    found when its seed lies in a chained segment's component. Coverage: the fraction of the
    label's centerline length within 10 mm of the chained centerline."""
    out, text = course(ct)
    check(out.GetNumberOfPoints() > 0, "%s: a chain (%r)" % (name, text.strip().splitlines()[-1:]))
    fd = out.GetFieldData()
    seeds = vtk_to_numpy(fd.GetArray("ColonSegments.SeedPoint")).reshape(-1, 3)
    masks = []
    for p in seeds:
        s = tubemap.vtkTubeMapLumenSegmentation()
        s.SetInputData(ct)
        s.UseSeedPointOn()
        s.SetSeedPoint(*p)
        s.SetGrowthIterations(0)
        s.FillHolesOff()
        s.Update()
        masks.append(image_voxels(s.GetOutput()) != 0)
    share = [float((m & colon).sum()) / max(1, m[slab].sum()) for m in masks]
    label = vtk.vtkImageData()
    label.CopyStructure(ct)
    values = numpy_to_vtk(colon.astype(np.uint8).ravel(), deep=True)
    values.SetName("label")
    label.GetPointData().SetScalars(values)
    lf = tubemap.vtkTubeMapColonSegments()
    lf.SetInputData(ct)
    lf.SetLabelData(label)
    lout, ltext = errors.update(lf)
    check(lout.GetNumberOfPoints() > 0, "%s: the label's segments (%r)" % (name, ltext.strip().splitlines()[-1:]))
    lseeds = vtk_to_numpy(lout.GetFieldData().GetArray("ColonSegments.SeedPoint")).reshape(-1, 3)
    found = sum(1 for q in lseeds if any(m[voxel_of(ct, q)] for m in masks))
    chain = vtk_to_numpy(out.GetPoints().GetData())
    line = vtk_to_numpy(lout.GetPoints().GetData())
    near = np.array([np.min(np.linalg.norm(chain - q, axis=1)) for q in line]) < 10.0
    steps = np.linalg.norm(np.diff(line, axis=0), axis=1)
    covered = float(np.sum(steps[near[1:] & near[:-1]]) / np.sum(steps))
    wrong = sum(1 for c in share if c < 0.5)
    print("%s: chain %.0f mm, %d segments %s mL (label share %s), %d left out (%.1f mL), %d small; the label's %d air "
          "segments: %d found; %d chained components not colon; the label's centerline (%.0f mm): %.2f within 10 mm "
          "of the chain" % (name, fd.GetArray("ColonSegments.ColonLength").GetValue(0), len(seeds),
                            [round(v / 1000.0, 1) for v in field(fd, "ColonSegments.Volume")], [round(c, 2) for c in share],
                            field(fd, "ColonSegments.LeftOutComponents")[0],
                            field(fd, "ColonSegments.LeftOutVolume")[0] / 1000.0,
                            field(fd, "ColonSegments.SmallComponents")[0], len(lseeds), found, wrong, np.sum(steps), covered))
    return found, len(lseeds), wrong, covered


sm = read_volume(os.path.join(folder, "example_ct_sm.nii.gz"))
seg = image_voxels(read_volume(os.path.join(folder, "example_seg.nii.gz")))
everywhere = np.s_[:]
found, total, wrong, covered = evaluate("example_ct_sm, label 20", sm, seg == 20, everywhere)
# Today: both of the label's air segments are chained and nothing else. Not an independent
# check: ColonCourseOptions::MinSegmentVolume (5 mL) was chosen on this CT, where 1 mL also
# chains a 3.1 mL stomach and a 1.7 mL duodenum pocket beside the transverse colon.
check(found == total and wrong == 0,
      "example_ct_sm: all %d of the label's air segments chained, %d non-colon components" % (total, wrong))
evaluate("example_ct_sm, example_seg_fast_colon", sm, image_voxels(read_volume(os.path.join(folder, "example_seg_fast_colon.nii.gz"))) != 0, everywhere)
# example_ct.nii.gz: the label's voxels are its slices 82-111 (test_colon_segments.py's note).
full = read_volume(os.path.join(folder, "example_ct.nii.gz"))
colon = np.zeros(image_voxels(full).shape, dtype=bool)
colon[82:112] = seg == 20
evaluate("example_ct, label 20 on slices 82-111", full, colon, np.s_[82:112])
print("ok: colon course")
