"""The DICOM series reader on damaged series: an uncompressed slice cut inside its pixel data
(GDCM reads it without an error, the missing part as zeros), a slice cut before its pixel data,
a missing slice (uneven spacing), a real JPEG 2000 series with one slice cut short, with only its
sequence delimiter cut (the decoder does not notice), and with a corrupt codestream: each refused
with an error naming the file (or the gap), an empty output, never a crash and nothing GDCM prints
on stderr. A non-CT series (the MR orientation data) is refused with RequireCT and read without
it. The whole series still read the same after all the checks."""
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np
import tubemap
import vtk
from vtk.util.numpy_support import vtk_to_numpy
from tubemap_testing import ErrorCapture, check, vtk_error_messages, phantom_source

errors = ErrorCapture()
vtk.vtkLogger.SetStderrVerbosity(vtk.vtkLogger.VERBOSITY_OFF)


def read(folder, require_ct=False):
    r = tubemap.vtkTubeMapDICOMSeriesReader()
    r.SetDirectoryName(folder)
    r.SetRequireCT(require_ct)
    return errors.update(r)


def refused(folder, fragments, what):
    img, err = read(folder)
    lines = vtk_error_messages(err, "vtkTubeMapDICOMSeriesReader")
    ok = img.GetNumberOfPoints() == 0 and lines and all(f in lines[0] for f in fragments)
    check(ok, "%s: refused, the error names it: %s" % (what, lines[0] if lines else "(no error in %r)" % err[-300:]))


def copy(src, dst):
    shutil.copytree(src, dst)
    for f in os.listdir(dst):
        os.chmod(os.path.join(dst, f), 0o644)
    return sorted(os.path.join(dst, f) for f in os.listdir(dst))


def cut(path, nbytes):
    size = os.path.getsize(path)
    with open(path, "r+b") as f:
        f.truncate(size - nbytes)


tmp = tempfile.mkdtemp(prefix="tubemap-io-dicom-")
try:
    # --- Uncompressed: the phantom, coarse ------------------------------------------------------
    src = phantom_source(VolumeSpacing=4.0, NoiseSigma=0.0)
    good = os.path.join(tmp, "good")
    w = tubemap.vtkTubeMapDICOMSeriesWriter()
    w.SetInputData(src.GetVolume())
    w.SetDirectoryName(good)
    check(w.Write() == 1, "phantom series written")
    img, err = read(good, require_ct=True)
    check(img.GetDimensions() == src.GetVolume().GetDimensions() and err == "",
          "the whole series reads, RequireCT on (%s)" % (img.GetDimensions(),))
    reference = vtk_to_numpy(img.GetPointData().GetScalars()).copy()

    files = copy(good, os.path.join(tmp, "cut_pixels"))
    victim = files[len(files) // 2]
    cut(victim, 100)
    refused(os.path.dirname(victim), [os.path.basename(victim), "truncated", "pixel data needs"],
            "uncompressed slice cut 100 bytes inside its pixel data")

    files = copy(good, os.path.join(tmp, "cut_one_byte"))
    cut(files[3], 1)
    refused(os.path.dirname(files[3]), [os.path.basename(files[3]), "truncated"],
            "uncompressed slice one byte short")

    files = copy(good, os.path.join(tmp, "cut_header"))
    with open(files[5], "r+b") as f:
        data = f.read()
        at = data.find(b"\xe0\x7f\x10\x00")
        f.truncate(at + 6)
    refused(os.path.dirname(files[5]), [os.path.basename(files[5])],
            "slice cut inside its pixel data element header")

    files = copy(good, os.path.join(tmp, "gap"))
    os.remove(files[len(files) // 3])
    refused(os.path.dirname(files[0]), ["unevenly spaced", "missing"], "a slice missing from the series")

    # --- JPEG 2000: the real Siemens series ----------------------------------------------------
    data = os.environ.get("TUBEMAP_DATA_DIR", "")
    j2k = os.path.join(data, "totalseg-ct", "dicom")
    mr = os.path.join(data, "dicom-orientation", "HFS")
    if not (os.path.isdir(j2k) and os.path.isdir(mr)):
        print("SKIP: the JPEG 2000 and MR parts need %s and %s (shared data absent)" % (j2k, mr))
        sys.exit(77)
    img, err = read(j2k, require_ct=True)
    check(img.GetDimensions() == (512, 512, 20) and err == "", "the JPEG 2000 series reads whole")
    hu = vtk_to_numpy(img.GetPointData().GetScalars())
    check(hu.min() == -1024 and hu.max() == 1839, "HU range %g..%g" % (hu.min(), hu.max()))

    for nbytes, what in ((100, "cut 100 bytes (inside the last fragment)"),
                         (5000, "cut 5000 bytes"),
                         (2, "cut 2 bytes (inside the sequence delimiter only)")):
        files = copy(j2k, os.path.join(tmp, "j2k_cut%d" % nbytes))
        cut(files[9], nbytes)
        refused(os.path.dirname(files[9]), [os.path.basename(files[9]), "truncated"],
                "JPEG 2000 slice " + what)

    # Corrupt (not truncated): the codestream's size marker (SIZ) overwritten with noise.
    files = copy(j2k, os.path.join(tmp, "j2k_corrupt"))
    with open(files[4], "r+b") as f:
        data = bytearray(f.read())
        soc = data.find(b"\xff\x4f\xff\x51")
        check(soc > 0, "the JPEG 2000 codestream starts with SOC + SIZ")
        rng = np.random.default_rng(3)
        data[soc + 2:soc + 42] = rng.integers(0, 256, 40, dtype=np.uint8).tobytes()
        f.seek(0)
        f.write(bytes(data))
    refused(os.path.dirname(files[4]), [os.path.basename(files[4]), "cannot be decoded"],
            "JPEG 2000 slice with a corrupt codestream header")

    # --- Modality ------------------------------------------------------------------------------
    img, err = read(mr, require_ct=True)
    check(img.GetNumberOfPoints() == 0 and "modality 'MR'" in err and "not CT" in err,
          "an MR series is refused with RequireCT")
    img, err = read(mr, require_ct=False)
    check(img.GetNumberOfPoints() > 0, "an MR series reads without RequireCT (its geometry is used)")

    # The checks leave a good series as it was.
    img, err = read(good)
    check(np.array_equal(vtk_to_numpy(img.GetPointData().GetScalars()), reference),
          "the good series reads the same voxels again")

    # Nothing from GDCM on stderr: the refusals above print only through VTK (captured), so a
    # child process reading a damaged folder writes nothing to its stderr.
    script = ("import tubemap, vtk\n"
              "vtk.vtkOutputWindow.SetInstance(vtk.vtkStringOutputWindow())\n"
              "vtk.vtkLogger.SetStderrVerbosity(vtk.vtkLogger.VERBOSITY_OFF)\n"
              "r = tubemap.vtkTubeMapDICOMSeriesReader()\n"
              "r.SetDirectoryName(%r)\n"
              "r.Update()\n" % os.path.join(tmp, "j2k_corrupt"))
    res = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True)
    check(res.returncode == 0 and res.stderr.strip() == "",
          "GDCM's own messages stay off stderr (%r)" % res.stderr.strip()[:200])
finally:
    shutil.rmtree(tmp, ignore_errors=True)
