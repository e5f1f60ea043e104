"""The DICOM series reader on bad folders: two series (the largest is read, both are listed, one
is chosen by UID), missing PixelSpacing / ImageOrientationPatient (refused, not defaulted to 1 mm
and identity), a folder of non-DICOM files (refused)."""
import os
import shutil
import subprocess
import tempfile

import tubemap
from tubemap_testing import ErrorCapture, check, phantom_source

errors = ErrorCapture()
src = phantom_source(VolumeSpacing=4.0, NoiseSigma=0.0)
vol = src.GetVolume()


def write(folder, seed, z0=0):
    w = tubemap.vtkTubeMapDICOMSeriesWriter()
    w.SetInputData(vol)
    w.SetDirectoryName(folder)
    w.SetUIDSeed(seed)
    check(w.Write() == 1, "series %d written" % seed)
    return w.GetSeriesInstanceUID()


def read(folder, uid=None):
    errors.clear()
    r = tubemap.vtkTubeMapDICOMSeriesReader()
    r.SetDirectoryName(folder)
    if uid:
        r.SetSeriesInstanceUID(uid)
    r.Update()
    return r, r.GetOutput(), errors.text()


tmp = tempfile.mkdtemp(prefix="tubemap-baddicom-")
try:
    # Two series in one folder: a full one and one with slices removed.
    two = os.path.join(tmp, "two")
    a = os.path.join(tmp, "a")
    b = os.path.join(tmp, "b")
    uid_a = write(a, 11)
    uid_b = write(b, 12)
    os.makedirs(two)
    for f in os.listdir(a):
        shutil.copy(os.path.join(a, f), os.path.join(two, "a_" + f))
    for f in sorted(os.listdir(b))[:5]:
        shutil.copy(os.path.join(b, f), os.path.join(two, "b_" + f))
    r, img, err = read(two)
    check(r.GetNumberOfSeries() == 2, "two series listed (%d)" % r.GetNumberOfSeries())
    check(img.GetDimensions()[2] == vol.GetDimensions()[2], "the largest series is read by default")
    r, img, err = read(two, uid_b)
    check(img.GetDimensions()[2] == 5, "the other series is read by its SeriesInstanceUID (%d slices)" % img.GetDimensions()[2])
    r, img, err = read(two, "1.2.3.4.5")
    check(img.GetNumberOfPoints() == 0 and "is not in" in err, "an unknown SeriesInstanceUID is refused")

    # Missing geometry tags: refused instead of silently defaulted.
    for tag, name in (("0028,0030", "PixelSpacing"), ("0020,0037", "ImageOrientationPatient")):
        folder = os.path.join(tmp, "no_" + name)
        os.makedirs(folder)
        for f in os.listdir(a):
            subprocess.run(["gdcmanon", "--dumb", "--remove", tag, "-i", os.path.join(a, f),
                            "-o", os.path.join(folder, f)], check=True, capture_output=True)
        r, img, err = read(folder)
        check(img.GetNumberOfPoints() == 0 and name in err, "missing %s refused (%r)" % (name, err.strip()[-120:]))

    # Not DICOM at all.
    junk = os.path.join(tmp, "junk")
    os.makedirs(junk)
    for i in range(3):
        open(os.path.join(junk, "f%d.dcm" % i), "w").write("not dicom\n" * 10)
    r, img, err = read(junk)
    check(img.GetNumberOfPoints() == 0 and "no DICOM image series" in err, "a folder without DICOM is refused")
finally:
    shutil.rmtree(tmp, ignore_errors=True)
