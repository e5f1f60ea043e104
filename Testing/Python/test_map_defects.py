"""No silent defect (issue 15): a map with flipped or zero-area triangles is written, marked
("valid": false and a "defects" list in report.json, Map.Valid = 0 in map.vtp) and the CLI ends
with exit code 4 and one stderr line naming each defect and its skeleton range; a valid map has
no defect by an independent count. The triangles are counted here from map.vtp's points and
cells, not by the code that reports them.

Cases: the coarse phantom with a centerline whose end doubles back on itself (a cusp: 1 flipped
triangle before the centerline check trimmed retraced ends, valid since), the clean phantom, and
the real TotalSegmentator CT from the CT alone (skipped without ../shared/data; 36 flipped and 29
zero-area triangles when this was written). Whatever the repairs do later, the report must agree
with the independent count, and the test says so when no case exercises the exit-4 path."""
import json
import os
import subprocess
import sys
import tempfile

import numpy as np
import vtk
from vtk.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from tubemap_testing import SKIP, check, polyline_data, read_polydata

TOOL = os.path.join(os.environ["TUBEMAP_BIN"], "tubemap")
DATA = os.environ.get("TUBEMAP_DATA_DIR", "")
ZERO_AREA_RELATIVE = 1e-8  # of the overall map/3D area ratio, as documented for "zero_area_triangles"


def independent_counts(map_path):
    """(flipped, zero-area) triangles of map.vtp: orientation against the majority's sign."""
    pd = read_polydata(map_path)
    p = vtk_to_numpy(pd.GetPoints().GetData()).astype(np.float64)[:, :2]
    t = vtk_to_numpy(pd.GetPolys().GetConnectivityArray()).astype(np.int64).reshape(-1, 3)
    a, b, c = p[t[:, 0]], p[t[:, 1]], p[t[:, 2]]
    area = 0.5 * ((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0]))
    sign = 1.0 if area.sum() >= 0 else -1.0
    x3 = vtk_to_numpy(pd.GetPointData().GetArray("Position3D")).astype(np.float64)
    area3 = 0.5 * np.linalg.norm(np.cross(x3[t[:, 1]] - x3[t[:, 0]], x3[t[:, 2]] - x3[t[:, 0]]), axis=1)
    zero = np.abs(area) <= ZERO_AREA_RELATIVE * (np.abs(area).sum() / area3.sum()) * area3
    flipped = (~zero) & (area * sign < 0)
    valid = pd.GetFieldData().GetArray("Map.Valid")
    return int(flipped.sum()), int(zero.sum()), (valid.GetValue(0) if valid else None)


def run_case(name, args, out):
    res = subprocess.run([TOOL, "map"] + args + ["--out", out, "--quiet", "--no-render"],
                         capture_output=True, text=True, timeout=300)
    lines = [l for l in res.stderr.splitlines() if l.strip()]
    # A CT whose largest air component leaves another large one out gets one warning line
    # (issue 24: part of the colon may be missing); it is not a defect of the map.
    warnings = [l for l in lines if l.startswith("tubemap: warning: ") and "part of the colon may be missing" in l]
    lines = [l for l in lines if l not in warnings]
    check(res.returncode in (0, 4), "%s: exit %d is 0 or 4 (%r)" % (name, res.returncode, lines[-2:]))
    rep = json.load(open(os.path.join(out, "report.json")))
    flipped, zero, valid_field = independent_counts(os.path.join(out, "map.vtp"))
    kinds = {d["kind"]: d for d in rep["defects"]}
    check(kinds.get("flipped_triangles", {}).get("count", 0) == flipped,
          "%s: reported flipped triangles %s = independent count %d"
          % (name, kinds.get("flipped_triangles", {}).get("count", 0), flipped))
    check(kinds.get("zero_area_triangles", {}).get("count", 0) == zero,
          "%s: reported zero-area triangles %s = independent count %d"
          % (name, kinds.get("zero_area_triangles", {}).get("count", 0), zero))
    # The quality figure counts exactly collapsed triangles as flipped too, so it is at least the
    # independent count of properly flipped ones.
    check(rep["flipped_triangles"] >= flipped,
          "%s: report's flipped_triangles %s >= independent count %d" % (name, rep["flipped_triangles"], flipped))
    defective = flipped + zero > 0 or bool(rep["defects"])
    check(rep["valid"] == (not defective) and valid_field == (0 if defective else 1),
          "%s: valid %s, Map.Valid %s, %d defects" % (name, rep["valid"], valid_field, len(rep["defects"])))
    if defective:
        check(res.returncode == 4, "%s: a defective map ends with exit 4 (got %d)" % (name, res.returncode))
        check(len(lines) == 1 and lines[0].startswith("tubemap: error: the map is defective: "),
              "%s: one stderr line naming the defects: %r" % (name, lines))
        for d in rep["defects"]:
            check(d["message"] in lines[0], "%s: stderr names %r" % (name, d["message"]))
            if d["kind"] in ("flipped_triangles", "zero_area_triangles"):
                lo, hi = d["arc_length_mm"]
                check(0.0 <= lo <= hi <= rep["skeleton_length_3d"] + 1e-6,
                      "%s: %s located on the skeleton (%.1f-%.1f mm of %.1f)"
                      % (name, d["kind"], lo, hi, rep["skeleton_length_3d"]))
        check({"map.vtp", "report.json", "skeleton.png"} <= set(os.listdir(out)),
              "%s: the defective map is still written" % name)
    else:
        check(res.returncode == 0 and not lines, "%s: a valid map ends with exit 0 and no stderr" % name)
    return defective


def write_centerline(path, pts, radius):
    pd = polyline_data(pts, radius)
    w = vtk.vtkXMLPolyDataWriter()
    w.SetFileName(path)
    w.SetInputData(pd)
    check(w.Write() == 1, "wrote %s" % path)


def main():
    defective = []
    skipped = False
    with tempfile.TemporaryDirectory() as tmp:
        ph = os.path.join(tmp, "phantom")
        res = subprocess.run([TOOL, "phantom", "--out", ph, "--rings", "12", "--ring-vertices", "12",
                              "--spacing", "4", "--noise", "0", "--polyps", "none", "--quiet"],
                             capture_output=True, text=True)
        check(res.returncode == 0, "phantom written (%s)" % res.stderr.strip())
        pd = read_polydata(os.path.join(ph, "centerline.vtp"))
        pts = vtk_to_numpy(pd.GetPoints().GetData()).astype(np.float64)
        rad = vtk_to_numpy(pd.GetPointData().GetArray("Radius")).astype(np.float64)
        # The last 30 points walked back again: a 180-degree cusp at the end.
        cl = os.path.join(tmp, "cusp.vtp")
        write_centerline(cl, np.vstack([pts, pts[-2:-32:-1]]), np.concatenate([rad, rad[-2:-32:-1]]))
        if run_case("phantom with a cusp", ["--mesh", os.path.join(ph, "surface.vtp"), "--centerline", cl],
                    os.path.join(tmp, "cusp")):
            defective.append("phantom with a cusp")
        if run_case("clean phantom", ["--mesh", os.path.join(ph, "surface.vtp"), "--centerline",
                                      os.path.join(ph, "centerline.vtp")], os.path.join(tmp, "clean")):
            defective.append("clean phantom")
        ct = os.path.join(DATA, "totalseg-ct", "example_ct.nii.gz")
        if os.path.exists(ct):
            if run_case("TotalSegmentator CT", ["--volume", ct], os.path.join(tmp, "ct")):
                defective.append("TotalSegmentator CT")
        else:
            print("SKIP (case): shared data not found at %s" % ct)
            skipped = True
    check("clean phantom" not in defective, "the clean phantom's map is valid")
    if not defective:
        print("NOTE: no case is defective any more; the exit-4 path went untested here "
              "(core.MapDefects still covers the defect list)")
    else:
        print("defective path exercised by: %s" % ", ".join(defective))
    if skipped:
        sys.exit(SKIP)  # the real-CT case could not run: reported as skipped, not passed


if __name__ == "__main__":
    main()
