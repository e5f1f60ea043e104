"""vtkTubeMapVolumeReader: a MetaImage volume written by VTK reads back with the same voxels,
origin and spacing and carries the coronal view plane of patient LPS (right +x, up +z, normal -y);
the real TotalSegmentator NIfTI reads in LPS (ITK flips NIfTI's RAS) with its 3 mm spacing; a
garbage .nii.gz (without niftilib's own message on stderr), a 2D image, an unknown extension and a missing file are refused with an error
naming the file and an empty output."""
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np
import vtk
import tubemap
from vtk.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from tubemap_testing import ErrorCapture, check, volume_image, vtk_error_messages, write_metaimage

errors = ErrorCapture()
vtk.vtkLogger.SetStderrVerbosity(vtk.vtkLogger.VERBOSITY_OFF)


def read(path):
    r = tubemap.vtkTubeMapVolumeReader()
    r.SetFileName(path)
    return errors.update(r)


def refused(path, fragment, what):
    img, err = read(path)
    lines = vtk_error_messages(err, "vtkTubeMapVolumeReader")
    check(img.GetNumberOfPoints() == 0 and lines and os.path.basename(path) in lines[0] and fragment in lines[0],
          "%s refused: %s" % (what, lines[0] if lines else "(no error in %r)" % err[-200:]))


tmp = tempfile.mkdtemp(prefix="tubemap-io-volume-")
try:
    values = np.random.default_rng(1).normal(0.0, 300.0, (12, 10, 8)).astype(np.float32)  # z, y, x
    img = volume_image(values, (0.7, 0.8, 2.5), (-120.5, 33.25, -400.0))
    mha = write_metaimage(img, os.path.join(tmp, "ct.mha"))
    back, err = read(mha)
    check(back.GetDimensions() == (8, 10, 12), "MetaImage dimensions %s" % (back.GetDimensions(),))
    check(np.allclose(back.GetSpacing(), (0.7, 0.8, 2.5), atol=1e-6) and np.allclose(back.GetOrigin(), (-120.5, 33.25, -400.0), atol=1e-6),
          "MetaImage origin and spacing kept (%s, %s)" % (back.GetOrigin(), back.GetSpacing()))
    check(np.array_equal(vtk_to_numpy(back.GetPointData().GetScalars()), values.ravel()), "MetaImage voxels equal")
    fd = back.GetFieldData()
    plane = [tuple(fd.GetArray(n).GetTuple3(0)) for n in ("ViewRight", "ViewUp", "ViewNormal")]
    check(plane == [(1, 0, 0), (0, 0, 1), (0, -1, 0)], "view plane: the coronal plane of patient LPS %s" % plane)

    nifti = os.path.join(os.environ.get("TUBEMAP_DATA_DIR", ""), "totalseg-ct", "example_ct_sm.nii.gz")
    if os.path.exists(nifti):
        ct, err = read(nifti)
        check(ct.GetDimensions() == (122, 101, 30) and np.allclose(ct.GetSpacing(), (3, 3, 3), atol=1e-3),
              "TotalSegmentator NIfTI: 122 x 101 x 30 at 3 mm (%s, %s)" % (ct.GetDimensions(), ct.GetSpacing()))
        d = np.array([[ct.GetDirectionMatrix().GetElement(i, j) for j in range(3)] for i in range(3)])
        check(np.allclose(np.abs(np.linalg.det(d)), 1.0, atol=1e-6), "its direction matrix is orthonormal")
        # A CT: air near -1000 HU and bone above +300 HU.
        hu = vtk_to_numpy(ct.GetPointData().GetScalars())
        check(hu.min() < -900 and hu.max() > 300, "HU values (%g .. %g)" % (hu.min(), hu.max()))
    else:
        print("note: %s absent, real NIfTI not checked" % nifti)

    garbage = os.path.join(tmp, "garbage.nii.gz")
    open(garbage, "wb").write(b"this is not a NIfTI file\n" * 20)
    refused(garbage, "cannot read volume", "a garbage .nii.gz")
    script = ("import tubemap, vtk\n"
              "vtk.vtkOutputWindow.SetInstance(vtk.vtkStringOutputWindow())\n"
              "vtk.vtkLogger.SetStderrVerbosity(vtk.vtkLogger.VERBOSITY_OFF)\n"
              "r = tubemap.vtkTubeMapVolumeReader()\nr.SetFileName(%r)\nr.Update()\n" % garbage)
    res = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True)
    check(res.returncode == 0 and res.stderr.strip() == "", "niftilib's message stays off stderr (%r)" % res.stderr[:120])
    flat = volume_image(np.zeros((1, 10, 8), dtype=np.float32), (1.0, 1.0, 1.0), name=None)
    flat_path = write_metaimage(flat, os.path.join(tmp, "flat.mha"), compression=True)
    refused(flat_path, "a 3D volume is needed", "a 2D image")
    unknown = os.path.join(tmp, "ct.raw")
    open(unknown, "wb").write(b"\0" * 64)
    refused(unknown, "unknown extension", "an unknown extension")
    refused(os.path.join(tmp, "missing.nii"), "does not exist", "a missing file")
finally:
    shutil.rmtree(tmp, ignore_errors=True)
