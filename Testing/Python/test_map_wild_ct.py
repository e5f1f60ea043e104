"""The real TotalSegmentator CT from the CT alone (issue 15 point 2, its first item): `tubemap map`
on example_ct.nii.gz (NIfTI) and on the DICOM series beside it, with TubeMap's own segmentation,
surface and centerline, must give a fold-free map: exit 0, report.json valid with no defects and
flipped_triangles 0, and an independent count from map.vtp's points alone (numpy here, no TubeMap
code) of 0 flipped, 0 zero-area (map area / 3D area <= 1e-8 x the map's overall ratio) and 0
unmapped triangles.

Before (issue 15's text): the NIfTI gave exit 0 with 30 flipped triangles (14 zero-area by an
independent count) and said nothing; at 1072a94 it said so (exit 4: 36 flipped, 29 zero-area). The
cause was the composition's repair: the local kernel repair pushed 66 interior vertices out of the
non-convex target polygon before the untangling ran, a protrusion crushed by phi1 to 1e-14 of the
mean area was not treated at all, and the untangling's work bound stopped it early
(tubemapSurfaceToTarget.cxx, tubemapFoldUntangling.h)."""
import json
import os
import subprocess
import sys
import tempfile

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

from tubemap_testing import SKIP, check

TOOL = os.path.join(os.environ["TUBEMAP_BIN"], "tubemap")
DATA = os.environ.get("TUBEMAP_DATA_DIR", "")


def independent_defects(path):
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    pd = r.GetOutput()
    p = vtk_to_numpy(pd.GetPoints().GetData()).astype(np.float64)[:, :2]
    t = vtk_to_numpy(pd.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    check(pd.GetPolys().GetNumberOfCells() == len(t), "%s has triangles only" % os.path.basename(path))
    q = p[t]
    finite = np.isfinite(q).all(axis=(1, 2))
    a, b = q[:, 1] - q[:, 0], q[:, 2] - q[:, 0]
    area = 0.5 * (a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0])
    x3 = vtk_to_numpy(pd.GetPointData().GetArray("Position3D")).astype(np.float64)
    area3 = 0.5 * np.linalg.norm(np.cross(x3[t[:, 1]] - x3[t[:, 0]], x3[t[:, 2]] - x3[t[:, 0]]), axis=1)
    ratio = np.abs(area[finite]).sum() / area3[finite].sum()
    zero = finite & (np.abs(area) <= 1e-8 * ratio * area3)  # crushed relative to its 3D area
    pos, neg = finite & ~zero & (area > 0), finite & ~zero & (area < 0)
    flipped = neg if pos.sum() >= neg.sum() else pos
    return int(flipped.sum()), int(zero.sum()), int((~finite).sum()), len(t)


def main():
    nifti = os.path.join(DATA, "totalseg-ct", "example_ct.nii.gz")
    dicom = os.path.join(DATA, "totalseg-ct", "dicom")
    if not os.path.exists(nifti) or not os.path.isdir(dicom):
        print("SKIP: shared data not found at %s" % os.path.join(DATA, "totalseg-ct"))
        sys.exit(SKIP)
    with tempfile.TemporaryDirectory() as tmp:
        for name, args in (("NIfTI", ["--volume", nifti]), ("DICOM series", ["--dicom", dicom])):
            out = os.path.join(tmp, name.split()[0])
            res = subprocess.run([TOOL, "map"] + args + ["--out", out, "--no-render", "--quiet"],
                                 capture_output=True, text=True, timeout=300)
            check(res.returncode == 0, "%s: exit 0 (got %d: %s)" % (name, res.returncode, res.stderr.strip()))
            with open(os.path.join(out, "report.json")) as f:
                rep = json.load(f)
            check(rep["valid"] is True and rep["defects"] == [], "%s: report.json valid, no defects" % name)
            check(rep["flipped_triangles"] == 0, "%s: report.json flipped_triangles 0" % name)
            flipped, zero, unmapped, n = independent_defects(os.path.join(out, "map.vtp"))
            print("%s: %d triangles; independent count: %d flipped, %d zero-area, %d unmapped" %
                  (name, n, flipped, zero, unmapped))
            check(flipped == 0 and zero == 0 and unmapped == 0,
                  "%s: independent count of flipped, zero-area and unmapped triangles is 0" % name)


if __name__ == "__main__":
    main()
