"""`tubemap map --colon-label` (issue 24, item 1): the colon's air segments in colon order.

1. The collapsed phantom (`tubemap phantom --collapse 2`), its CT alone plus a colon label made
   here from the same phantom without collapses (its 3 mm CT below -500 HU: a grid of its own,
   as a TotalSegmentator label beside a finer CT; independent of the code under test): colon_segments lists 3 segments in colon
   order and 2 gaps; each gap, taken to the true centerline through its end points, matches
   collapsed.csv within 5 mm (the issue's bound); the mapped segment is the one covering the
   longest stretch and the map is fold-free; a warning line says the map is part of the colon.
2. The real TotalSegmentator CT (example_ct_sm.nii.gz with label 20 of example_seg.nii.gz and
   the binary example_seg_fast_colon.nii.gz, on its grid): two label pieces chained by one
   bridge, two air segments in order, the map fold-free, the mapped fraction of the label's
   length reported (and printed for the closing note). example_ct.nii.gz is not used with the
   label: its header's origin equals example_seg's although the label's voxels are its slices
   82-111 (see test_imaging_totalseg.py), so a label placed by world coordinates is 82 slices off.
3. Refusals: a label value with no voxel, --colon-label with --seed or with --mesh, a missing
   label file: the exit code and one error line naming the problem.
Skipped (exit 77) only when the real data is absent and the phantom part passed."""
import json
import os
import subprocess
import sys
import tempfile

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

import tubemap
from tubemap_testing import (SKIP, check, label_of_uncollapsed_phantom, phantom_collapses, true_arc_at,
                             write_metaimage)

tool = os.path.join(os.environ["TUBEMAP_BIN"], "tubemap")
GAP_BOUND = 5.0  # mm, issue 24
tmp = tempfile.mkdtemp(prefix="tubemap-colon-segments-")


def run(args):
    res = subprocess.run([tool] + args, capture_output=True, text=True, timeout=600)
    lines = [l for l in res.stderr.splitlines() if l.strip()]
    return res.returncode, lines


def report(out):
    with open(os.path.join(out, "report.json")) as f:
        return json.load(f)


# --- 1. The collapsed phantom -------------------------------------------------------------
ph = os.path.join(tmp, "phantom")
rc, lines = run(["phantom", "--out", ph, "--seed", "3", "--collapse", "2", "--spacing", "1.6",
                 "--rings", "3", "--ring-vertices", "24", "--quiet"])
check(rc == 0 and not lines, "collapsed phantom written (exit %d %r)" % (rc, lines[:2]))
label = label_of_uncollapsed_phantom(os.path.join(tmp, "phantom_uncollapsed"))
label_file = write_metaimage(label, os.path.join(tmp, "label.mha"), compression=True)
volume_ml = vtk_to_numpy(label.GetPointData().GetScalars()).sum() * 27.0 / 1000.0
check(volume_ml > 300.0, "the label from the uncollapsed phantom holds the lumen (%.0f mL)" % volume_ml)

out = os.path.join(tmp, "map_phantom")
rc, lines = run(["map", "--dicom", os.path.join(ph, "dicom"), "--colon-label", label_file + ":1",
                 "--out", out, "--quiet", "--no-render"])
check(rc == 0 and len(lines) == 1 and lines[0].startswith("tubemap: warning: the map shows colon segment"),
      "map from the collapsed CT with the label: exit 0, one warning line (%d %r)" % (rc, lines[:3]))
rep = report(out)
cs = rep["colon_segments"]
segs, gaps = cs["segments"], cs["gaps"]
print("phantom: colon %.1f mm, %d segments %s, gaps %s, mapped %s (%.2f of the length)" % (
    cs["colon_length_mm"], len(segs), [(round(s["start_arc_mm"]), round(s["end_arc_mm"])) for s in segs],
    [(round(g["start_arc_mm"]), round(g["end_arc_mm"])) for g in gaps], cs["mapped_segment"],
    cs["mapped_length_fraction"]))
check(len(segs) == 3 and len(gaps) == 2, "3 segments and 2 gaps (got %d, %d)" % (len(segs), len(gaps)))
check(all(segs[i]["end_arc_mm"] <= segs[i + 1]["start_arc_mm"] for i in range(2)),
      "segments in colon order, not overlapping")
longest = max(range(3), key=lambda i: segs[i]["length_mm"])
check(cs["mapped_segment"] == longest and segs[longest]["mapped"], "the longest segment is mapped")
check(rep["valid"] and rep["flipped_triangles"] == 0, "the map is valid, 0 flipped triangles")

# The gaps against the truth: the colon label's centerline from the filter (the same code the
# CLI runs), its points at the gaps' ends taken to the true centerline's arc length.
seg_filter = tubemap.vtkTubeMapColonSegments()
ctr = tubemap.vtkTubeMapDICOMSeriesReader()
ctr.SetDirectoryName(os.path.join(ph, "dicom"))
seg_filter.SetInputConnection(0, ctr.GetOutputPort())
seg_filter.SetLabelData(label)
seg_filter.Update()
line = seg_filter.GetOutput()
lp = vtk_to_numpy(line.GetPoints().GetData())
la = vtk_to_numpy(line.GetPointData().GetArray("ArcLength"))
tp, ta, collapsed = phantom_collapses(ph)
for g, (a, b) in zip(gaps, collapsed):
    ga = true_arc_at(tp, ta, lp, la, g["start_arc_mm"])
    gb = true_arc_at(tp, ta, lp, la, g["end_arc_mm"])
    check(abs(ga - a) <= GAP_BOUND and abs(gb - b) <= GAP_BOUND,
          "gap %.1f-%.1f mm on the true centerline, collapse %.1f-%.1f (within %g mm)" % (ga, gb, a, b, GAP_BOUND))

# --- 3. Refusals --------------------------------------------------------------------------
def refused(args, code, phrase, what):
    o = os.path.join(tmp, "refused")
    rc, lines = run(args + ["--out", o, "--quiet"])
    check(rc == code and len(lines) == 1 and lines[0].startswith("tubemap: error: ") and phrase in lines[0]
          and not os.path.exists(o), "%s: exit %d, one line naming it (%d %r)" % (what, code, rc, lines[:2]))

dicom = ["map", "--dicom", os.path.join(ph, "dicom")]
refused(dicom + ["--colon-label", label_file + ":7"], 3, "colon label has no voxel", "a label value with no voxel")
refused(dicom + ["--colon-label", label_file, "--seed", "0,0,0"], 2, "not both", "--colon-label with --seed")
refused(["map", "--mesh", os.path.join(ph, "surface.vtp"), "--centerline", os.path.join(ph, "centerline.vtp"),
         "--colon-label", label_file], 2, "colon-label", "--colon-label with --mesh")
refused(dicom + ["--colon-label", os.path.join(tmp, "none.mha")], 3, "does not exist", "a missing label file")

# --- 2. The real TotalSegmentator CT ------------------------------------------------------
folder = os.path.join(os.environ.get("TUBEMAP_DATA_DIR", ""), "totalseg-ct")
if not os.path.exists(os.path.join(folder, "example_ct_sm.nii.gz")):
    print("SKIP: the TotalSegmentator data is absent (%s); the phantom and refusal parts passed" % folder)
    sys.exit(SKIP)
for name, value in (("example_seg.nii.gz", ":20"), ("example_seg_fast_colon.nii.gz", "")):
    out = os.path.join(tmp, "map_" + name.split(".")[0])
    rc, lines = run(["map", "--volume", os.path.join(folder, "example_ct_sm.nii.gz"), "--colon-label",
                     os.path.join(folder, name) + value, "--out", out, "--quiet"])
    check(rc == 0 and len(lines) == 1 and "warning" in lines[0], "%s: exit 0 with one warning (%d %r)" % (name, rc, lines[:2]))
    rep = report(out)
    cs = rep["colon_segments"]
    segs = cs["segments"]
    print("%s: colon %.0f mm in %d label pieces (%d bridge), segments %s, air over %.2f of the length, "
          "mapped segment %d: %.2f of the length; map centerline %.0f mm" % (
              name, cs["colon_length_mm"], cs["label_pieces"], len(cs["bridges"]),
              [(round(s["start_arc_mm"]), round(s["end_arc_mm"]), round(s["volume_ml"], 1)) for s in segs],
              cs["air_length_fraction"], cs["mapped_segment"], cs["mapped_length_fraction"], rep["centerline"]["length_mm"]))
    check(cs["label_pieces"] == 2 and len(cs["bridges"]) == 1, "two label pieces chained by one bridge")
    check(len(segs) == 2 and segs[0]["end_arc_mm"] <= segs[1]["start_arc_mm"], "two air segments in colon order")
    check(rep["valid"] and rep["flipped_triangles"] == 0, "the map is valid, 0 flipped triangles")
    check(0.2 < cs["mapped_length_fraction"] < cs["air_length_fraction"] <= 1.0,
          "mapped fraction below the air fraction, both reported")
print("ok: colon segments")
