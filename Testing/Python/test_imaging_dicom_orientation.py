"""The phantom written as DICOM in HFS, FFS, HFP and with a 15 degree gantry tilt (1.5 mm voxels),
read back through ITK/GDCM, segmented and reduced to a centerline: the centerlines agree in world
(patient) coordinates to within two voxels (mean, both ways) and follow the true centerline, and
the reader's supine view plane is the same for every orientation (within 1e-6) and reaches the
centerline's field data. For the orientations whose direction matrix is not the identity (FFS, HFP,
oblique) the lumen surface is extracted too and must lie on the true surface in world coordinates
(the direction matrix applied to the contour). The oblique series is written by the `tubemap phantom` command, the
others in-process (source + vtkTubeMapDICOMSeriesWriter)."""
import os
import shutil
import subprocess
import tempfile
import time

import numpy as np
import vtk
import tubemap
from vtk.util.numpy_support import vtk_to_numpy
from tubemap_testing import check, distances_to_polyline, imaging_chain, phantom_source

SPACING = 1.5


def vector(fd, name):
    a = fd.GetArray(name)
    return None if a is None else np.array(a.GetTuple3(0))


def surface_distance(mesh, locator):
    closest = [0.0, 0.0, 0.0]
    cell, sub, d2 = vtk.reference(0), vtk.reference(0), vtk.reference(0.0)
    out = np.empty(mesh.GetNumberOfPoints())
    for i in range(mesh.GetNumberOfPoints()):
        locator.FindClosestPoint(mesh.GetPoint(i), closest, cell, sub, d2)
        out[i] = d2.get() ** 0.5
    return out


tmp = tempfile.mkdtemp(prefix="tubemap-imaging-dicom-")
try:
    truth = None
    locator = None
    results = {}
    for position, oblique in (("HFS", 0.0), ("FFS", 0.0), ("HFP", 0.0), ("HFS", 15.0)):
        tag = "%s%s" % (position, " oblique %g" % oblique if oblique else "")
        t = time.time()
        folder = os.path.join(tmp, "%s_%g" % (position, oblique))
        if oblique:
            tubemap_bin = os.path.join(os.environ.get("TUBEMAP_BIN", ""), "tubemap")
            if not os.path.exists(tubemap_bin):
                tubemap_bin = shutil.which("tubemap") or "tubemap"
            subprocess.run([tubemap_bin, "phantom", "--out", folder, "--spacing", str(SPACING),
                            "--position", position, "--oblique", str(oblique), "--quiet"], check=True)
            dicom = os.path.join(folder, "dicom")
        else:
            src = phantom_source(VolumeSpacing=SPACING, PatientPosition=position)
            if truth is None:
                truth = vtk_to_numpy(src.GetCenterline().GetPoints().GetData()).astype(float)
                true_surface = vtk.vtkPolyData()
                true_surface.DeepCopy(src.GetSurface())
                locator = vtk.vtkCellLocator()
                locator.SetDataSet(true_surface)
                locator.BuildLocator()
            w = tubemap.vtkTubeMapDICOMSeriesWriter()
            w.SetInputData(src.GetVolume())
            w.SetDirectoryName(folder)
            w.SetPatientPosition(position)
            check(w.Write() == 1, tag + ": series written")
            dicom = folder
        written = time.time() - t

        t = time.time()
        reader = tubemap.vtkTubeMapDICOMSeriesReader()
        reader.SetDirectoryName(dicom)
        _, surf, cl = imaging_chain(port=reader.GetOutputPort())
        cl.Update()
        line = cl.GetOutput()
        check(line.GetNumberOfPoints() > 1000, tag + ": centerline of %d points" % line.GetNumberOfPoints())
        ct = reader.GetOutput()
        d = ct.GetDirectionMatrix()
        print("%s: written in %.1f s; read, segmented, centerline in %.1f s; grid %s, direction rows %s"
              % (tag, written, time.time() - t, ct.GetDimensions(),
                 [[round(d.GetElement(i, j), 3) for j in range(3)] for i in range(3)]))
        if any(abs(d.GetElement(i, j) - (i == j)) > 1e-9 for i in range(3) for j in range(3)):
            surf.Update()
            dist = surface_distance(surf.GetOutput(), locator)
            check(surf.GetOutput().GetNumberOfPolys() > 1000 and dist.mean() < 0.5 * SPACING,
                  tag + ": the surface lies on the true surface in world coordinates (mean %.2f mm, max %.2f mm)"
                  % (dist.mean(), dist.max()))
        fd = ct.GetFieldData()
        results[tag] = {
            "points": vtk_to_numpy(line.GetPoints().GetData()).astype(float),
            "view": [vector(fd, n) for n in ("ViewRight", "ViewUp", "ViewNormal")],
            "line_view": [vector(line.GetFieldData(), n) for n in ("ViewRight", "ViewUp", "ViewNormal")],
        }

    ref = results["HFS"]
    for tag, r in results.items():
        check(all(v is not None for v in r["view"]), tag + ": the reader gives the view plane")
        err = max(np.abs(a - b).max() for a, b in zip(r["view"], ref["view"]))
        check(err <= 1e-6, tag + ": supine view plane equal to HFS's (max difference %.2g)" % err)
        err = max(np.abs(a - b).max() for a, b in zip(r["line_view"], r["view"]))
        check(err <= 1e-12, tag + ": the view plane reaches the centerline's field data")
        # Compare the curves, not the point order (the two ends may come out swapped).
        there = distances_to_polyline(r["points"], ref["points"]).mean()
        back = distances_to_polyline(ref["points"], r["points"]).mean()
        check(max(there, back) <= 2.0 * SPACING,
              tag + ": same centerline as HFS in world coordinates (mean %.2f / %.2f mm <= 2 voxels)"
              % (there, back))
        # The end voxels are the farthest of a breadth-first sweep: anywhere on the tip's cap, so
        # they move by a few mm with the grid; the direction must not change.
        first, last = r["points"][0], r["points"][-1]
        same = np.linalg.norm(first - ref["points"][0]) + np.linalg.norm(last - ref["points"][-1])
        swapped = np.linalg.norm(first - ref["points"][-1]) + np.linalg.norm(last - ref["points"][0])
        check(same < 20.0 and swapped > 200.0, tag + ": same direction as HFS (end points %.1f mm off in all, "
              "%.0f mm if reversed)" % (same, swapped))
        to_truth = distances_to_polyline(r["points"][40:-40], truth).mean()
        check(to_truth <= 1.5, tag + ": mean distance to the true centerline %.2f mm" % to_truth)
    check(np.allclose(ref["view"][0], [1, 0, 0]) and np.allclose(ref["view"][1], [0, 0, 1])
          and np.allclose(ref["view"][2], [0, -1, 0]), "the view plane is the coronal plane seen from the front")
finally:
    shutil.rmtree(tmp, ignore_errors=True)
