"""tubemap map from a CT alone (issue 8): the coarse phantom's DICOM series, with no mesh and no
centerline, gives the map (every output, the extracted surface and centerline beside it), a
report with zero skeleton and boundary self-intersections, the 2D skeleton as long as the 3D one,
the segmentation block and the segmentation/surface/centerline stages; the surface has the asked
face count and genus 0, the centerline is as long as the phantom's true one. The same CT as a
MetaImage volume, with a seed in the lumen, segments the same voxels. Bad input: a CT with no air,
an MR series, a truncated slice, and wrong option combinations each give one line on stderr and the
documented exit code; `tubemap help map` names every option and the exit codes."""
import json
import os
import subprocess
import tempfile

import numpy as np
import vtk
import tubemap
from vtk.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from tubemap_testing import check, read_polydata, volume_image, write_metaimage

tool = os.path.join(os.environ["TUBEMAP_BIN"], "tubemap")
FACES = 10000


def tubemap_run(*argv):
    return subprocess.run([tool] + list(argv), capture_output=True, text=True)


def one_line_error(res, code, what, fragment=""):
    lines = [l for l in res.stderr.splitlines() if l.strip()]
    ok = (res.returncode == code and len(lines) == 1 and lines[0].startswith("tubemap: error:")
          and fragment in lines[0])
    check(ok, "%s: exit %d and one line (%d: %r)" % (what, code, res.returncode, res.stderr.strip()[:300]))


def polyline_length(poly):
    p = vtk_to_numpy(poly.GetPoints().GetData()).astype(float)
    return float(np.linalg.norm(np.diff(p, axis=0), axis=1).sum())


with tempfile.TemporaryDirectory() as tmp:
    ph = os.path.join(tmp, "phantom")
    # Seed 2 at 1.5 mm: a coarse CT whose map is quick (about 5 s).
    res = tubemap_run("phantom", "--out", ph, "--seed", "2", "--spacing", "1.5", "--rings", "6",
                      "--ring-vertices", "16", "--quiet")
    check(res.returncode == 0, "coarse phantom written (%s)" % res.stderr.strip())
    dicom = os.path.join(ph, "dicom")

    # --- From the DICOM series alone ---------------------------------------------------------
    out = os.path.join(tmp, "map")
    res = tubemap_run("map", "--dicom", dicom, "--out", out, "--faces", str(FACES), "--resolution", "384",
                      "--quiet")
    check(res.returncode == 0, "tubemap map --dicom alone runs (%s)" % res.stderr.strip())
    names = sorted(os.listdir(out))
    check(names == ["centerline.vtp", "map.png", "map.vtp", "report.json", "skeleton.png", "straight.png",
                    "surface.vtp"], "all outputs written, no temporary left: %s" % names)
    rep = json.load(open(os.path.join(out, "report.json")))
    check(rep["input"]["source"] == "dicom" and rep["input"]["mesh"] is None, "report input names the DICOM source")
    check(rep["skeleton_intersections"] == 0, "no skeleton self-intersection")
    check(rep["boundary_self_intersections"] == 0, "the boundary polygon is simple")
    check(abs(rep["skeleton_length_2d"] - rep["skeleton_length_3d"]) < 1e-6 * rep["skeleton_length_3d"],
          "2D skeleton keeps the 3D length (%.6f vs %.6f)" % (rep["skeleton_length_2d"], rep["skeleton_length_3d"]))
    check(rep["input"]["genus"] == 0, "the extracted surface has genus 0")
    seg = rep.get("segmentation", {})
    for key in ("voxels", "threshold_hu", "components_kept", "seconds"):
        check(key in seg, "segmentation block has %s (%s)" % (key, seg.get(key)))
    check(seg["voxels"] > 10000 and seg["threshold_hu"] == -800 and seg["components_kept"] == 1
          and seg["kept_by"] == "largest", "segmentation: %d voxels at -800 HU, one component (the largest)" % seg["voxels"])
    for stage in ("segmentation", "surface", "centerline"):
        check(stage in rep["stages"] and rep["stages"][stage] > 0,
              "stage %s timed (%.2f s)" % (stage, rep["stages"].get(stage, -1)))
    faces = rep["surface"]["faces"]
    check(abs(faces - FACES) <= 0.02 * FACES and rep["input"]["faces"] == faces,
          "the surface decimated to %d faces (asked %d) is the map's input" % (faces, FACES))
    true_line = read_polydata(os.path.join(ph, "centerline.vtp"))
    true_length = polyline_length(true_line)
    true_radius = vtk_to_numpy(true_line.GetPointData().GetArray("Radius"))
    cl = read_polydata(os.path.join(out, "centerline.vtp"))
    length = polyline_length(cl)
    # The extracted path runs on into the end caps (up to a radius at each end) and wiggles a
    # little more than the true one.
    longest = 1.03 * true_length + true_radius[0] + true_radius[-1]
    check(0.98 * true_length < length < longest,
          "extracted centerline %.0f mm vs the true %.0f mm (between -2 %% and +3 %% plus the end radii: %.0f)"
          % (length, true_length, longest))
    check(cl.GetPointData().GetArray("Radius") is not None, "centerline.vtp has Radius")
    png = vtk.vtkPNGReader()
    png.SetFileName(os.path.join(out, "map.png"))
    png.Update()
    dims = png.GetOutput().GetDimensions()
    alpha = vtk_to_numpy(png.GetOutput().GetPointData().GetScalars())[:, 3]
    check(max(dims[0], dims[1]) == 384 and (alpha > 0).mean() > 0.05,
          "map.png rendered through the CT (%s, %.0f %% covered)" % (dims, 100 * (alpha > 0).mean()))

    # --- The same CT as a MetaImage volume, with a seed in the lumen ------------------------
    reader = tubemap.vtkTubeMapDICOMSeriesReader()
    reader.SetDirectoryName(dicom)
    reader.Update()
    ct = reader.GetOutput()
    check(all(ct.GetDirectionMatrix().GetElement(i, j) == (1.0 if i == j else 0.0) for i in range(3) for j in range(3)),
          "the HFS phantom's direction matrix is the identity (MetaImage keeps origin and spacing)")
    mha = write_metaimage(ct, os.path.join(tmp, "ct.mha"))
    seed = cl.GetPoint(cl.GetNumberOfPoints() // 2)
    out2 = os.path.join(tmp, "map_volume")
    res = tubemap_run("map", "--volume", mha, "--out", out2, "--faces", str(FACES), "--no-render",
                      "--seed", "%.3f,%.3f,%.3f" % seed, "--quiet")
    check(res.returncode == 0, "tubemap map --volume alone with --seed runs (%s)" % res.stderr.strip())
    rep2 = json.load(open(os.path.join(out2, "report.json")))
    check(rep2["input"]["source"] == "volume" and rep2["segmentation"]["kept_by"] == "seed"
          and rep2["segmentation"]["seed"] == [round(v, 3) for v in seed],
          "the seed is used and reported")
    check(rep2["segmentation"]["voxels"] == seg["voxels"],
          "the same CT as MetaImage, kept by the seed, segments the same voxels (%d vs %d)"
          % (rep2["segmentation"]["voxels"], seg["voxels"]))
    check(rep2["skeleton_intersections"] == 0 and rep2["boundary_self_intersections"] == 0,
          "the volume's map has no skeleton or boundary self-intersection")
    check(not os.path.exists(os.path.join(out2, "map.png")), "--no-render writes no map.png")
    for folder, what in ((out, "DICOM (HFS header's supine plane)"), (out2, "MetaImage (coronal plane of LPS)")):
        fd = read_polydata(os.path.join(folder, "map.vtp")).GetFieldData()
        right = [fd.GetArray("ViewRight").GetComponent(0, k) for k in range(3)]
        up = [fd.GetArray("ViewUp").GetComponent(0, k) for k in range(3)]
        check(np.allclose(right, [1, 0, 0], atol=1e-12) and np.allclose(up, [0, 0, 1], atol=1e-12),
              "%s: the map is seen in the patient's coronal plane, right %s, up %s" % (what, right, up))

    # --- Bad input ------------------------------------------------------------------------------
    z, y, x = np.mgrid[0:30, 0:30, 0:30]
    solid = volume_image(np.full((30, 30, 30), 40.0, dtype=np.float32), (2.0, 2.0, 2.0))
    no_air = write_metaimage(solid, os.path.join(tmp, "no_air.mha"), compression=True)
    res = tubemap_run("map", "--volume", no_air, "--out", os.path.join(tmp, "x"), "--quiet")
    one_line_error(res, 3, "a CT with no air", "no lumen air")
    check(not os.path.exists(os.path.join(tmp, "x")), "nothing written for the CT with no air")

    mr = os.path.join(os.environ.get("TUBEMAP_DATA_DIR", ""), "dicom-orientation", "HFS")
    if os.path.isdir(mr):
        res = tubemap_run("map", "--dicom", mr, "--out", os.path.join(tmp, "x"), "--quiet")
        one_line_error(res, 3, "an MR series", "modality 'MR'")
        check("--allow-non-ct" in res.stderr, "the MR refusal names --allow-non-ct")
    else:
        print("note: %s absent, MR refusal not checked" % mr)

    broken = os.path.join(tmp, "broken")
    os.makedirs(broken)
    for f in sorted(os.listdir(dicom)):
        with open(os.path.join(dicom, f), "rb") as s, open(os.path.join(broken, f), "wb") as d:
            d.write(s.read())
    victim = sorted(os.listdir(broken))[40]
    with open(os.path.join(broken, victim), "r+b") as f:
        f.truncate(os.path.getsize(os.path.join(broken, victim)) - 500)
    res = tubemap_run("map", "--dicom", broken, "--out", os.path.join(tmp, "x"), "--quiet")
    one_line_error(res, 3, "a truncated slice", victim)

    surface = os.path.join(ph, "surface.vtp")
    for argv, what in ((["map", "--out", out], "no input at all"),
                       (["map", "--mesh", surface, "--out", out], "--mesh without --centerline"),
                       (["map", "--dicom", dicom, "--seed", "1,2", "--out", out], "--seed with two numbers"),
                       (["map", "--dicom", dicom, "--faces", "5", "--out", out], "--faces 5"),
                       (["map", "--dicom", dicom, "--threshold", "200", "--out", out], "--threshold 200 HU"),
                       (["map", "--mesh", surface, "--centerline", surface, "--faces", "100", "--out", out],
                        "--faces with a given mesh"),
                       (["map", "--volume", mha, "--series", "1.2.3", "--out", out], "--series without --dicom")):
        one_line_error(tubemap_run(*(argv + ["--quiet"])), 2, what)

    res = tubemap_run("help", "map")
    check(res.returncode == 0, "tubemap help map")
    for option in ("--dicom", "--volume", "--mesh", "--centerline", "--out", "--threshold", "--seed",
                   "--tagged-fluid", "--faces", "--series", "--allow-non-ct", "--view", "--no-repair",
                   "--resolution", "--no-render", "--quiet", "--threads", "Exit codes"):
        check(option in res.stdout, "help map documents %s" % option)
    res = tubemap_run("--help")
    check(res.returncode == 0 and "tubemap map --dicom DIR" in res.stdout, "tubemap --help shows the CT-alone form")
