"""The DICOM reader on real series: a JPEG 2000 CT, and one MR slice stack in four patient
positions whose supine view plane must agree."""
import tubemap
from tubemap_testing import check, data_path

ct_dir = data_path("totalseg-ct", "dicom")
r = tubemap.vtkTubeMapDICOMSeriesReader()
r.SetDirectoryName(ct_dir)
r.Update()
img = r.GetOutput()
check(img.GetDimensions() == (512, 512, 20), "JPEG 2000 series is 512x512x20 (%s)" % (img.GetDimensions(),))
lo, hi = img.GetScalarRange()
check(lo == -1024.0 and hi == 1839.0, "HU range is -1024..1839 (%g..%g)" % (lo, hi))
check(abs(img.GetSpacing()[0] - 0.9765625) < 1e-6 and abs(img.GetSpacing()[2] - 2.0) < 1e-6,
      "spacing 0.977 x 0.977 x 2 mm (%s)" % (img.GetSpacing(),))
check(r.GetPatientPosition() == "HFS" and r.GetModality() == "CT", "HFS CT")

planes = {}
for pos in ("HFS", "HFP", "HFDL", "HFDR"):
    r = tubemap.vtkTubeMapDICOMSeriesReader()
    r.SetDirectoryName(data_path("dicom-orientation", pos))
    r.Update()
    fd = r.GetOutput().GetFieldData()
    check(r.GetPatientPosition() == pos, "PatientPosition %s read" % pos)
    check(fd.GetAbstractArray("ImageOrientationPatient").GetValue(0) == "0\\1\\0\\0\\0\\-1",
          "%s: ImageOrientationPatient kept" % pos)
    planes[pos] = [fd.GetArray(n).GetTuple3(0) for n in ("ViewRight", "ViewUp", "ViewNormal")]
for pos, p in planes.items():
    same = all(abs(a - b) < 1e-6 for v, w in zip(p, planes["HFS"]) for a, b in zip(v, w))
    check(same, "%s: the supine plane equals the HFS one (it is anatomical)" % pos)

# Refusals: the MR series with RequireCT, a folder without DICOM, a missing folder.
import tempfile
from tubemap_testing import ErrorCapture
errors = ErrorCapture()
r = tubemap.vtkTubeMapDICOMSeriesReader()
r.SetDirectoryName(data_path("dicom-orientation", "HFS"))
r.RequireCTOn()
r.Update()
check(r.GetOutput().GetNumberOfPoints() == 0 and "modality 'MR', not CT" in errors.text(),
      "non-CT refused when RequireCT is on")
errors.clear()
with tempfile.TemporaryDirectory() as empty:
    r = tubemap.vtkTubeMapDICOMSeriesReader()
    r.SetDirectoryName(empty)
    r.Update()
    check("no DICOM image series found" in errors.text(), "empty folder refused")
errors.clear()
r = tubemap.vtkTubeMapDICOMSeriesReader()
r.SetDirectoryName("/nonexistent/folder")
r.Update()
check("does not exist" in errors.text(), "missing folder refused")
