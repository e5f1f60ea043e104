"""The phantom's DICOM series read back through ITK/GDCM gives the same HU values and geometry
(origin, spacing, direction within 1e-4 mm) for HFS, FFS, HFP and an oblique orientation, and
gdcmdump shows the tags the writer promises."""
import os
import shutil
import subprocess
import tempfile

import numpy as np
import tubemap
from vtk.util.numpy_support import vtk_to_numpy
from tubemap_testing import check, phantom_source

tmp = tempfile.mkdtemp(prefix="tubemap-dicom-")
try:
    for position, oblique in (("HFS", 0.0), ("FFS", 0.0), ("HFP", 0.0), ("HFS", 20.0)):
        # coarse: the test is about geometry and values
        src = phantom_source(Seed=5, VolumeSpacing=2.5, NoiseSigma=10.0, PatientPosition=position,
                             ObliqueAngle=oblique)
        vol = src.GetVolume()
        folder = os.path.join(tmp, "%s_%g" % (position, oblique))
        w = tubemap.vtkTubeMapDICOMSeriesWriter()
        w.SetInputData(vol)
        w.SetDirectoryName(folder)
        w.SetPatientPosition(position)
        check(w.Write() == 1, "%s %g: series written" % (position, oblique))

        r = tubemap.vtkTubeMapDICOMSeriesReader()
        r.SetDirectoryName(folder)
        r.RequireCTOn()
        r.Update()
        back = r.GetOutput()
        tag = "%s oblique %g" % (position, oblique)
        check(back.GetDimensions() == vol.GetDimensions(), tag + ": dimensions %s" % (back.GetDimensions(),))
        o_err = max(abs(a - b) for a, b in zip(back.GetOrigin(), vol.GetOrigin()))
        s_err = max(abs(a - b) for a, b in zip(back.GetSpacing(), vol.GetSpacing()))
        d_err = max(abs(back.GetDirectionMatrix().GetElement(i, j) - vol.GetDirectionMatrix().GetElement(i, j))
                    for i in range(3) for j in range(3))
        check(o_err < 1e-4 and s_err < 1e-4 and d_err < 1e-4,
              tag + ": origin/spacing/direction within 1e-4 (%.2g, %.2g, %.2g)" % (o_err, s_err, d_err))
        a = vtk_to_numpy(vol.GetPointData().GetScalars())
        b = vtk_to_numpy(back.GetPointData().GetScalars())
        # The writer stores round-half-up(HU + 1024) as unsigned 16 bits.
        expected = np.clip(np.floor(a.astype(np.float64) + 1024.0 + 0.5), 0, 65535) - 1024.0
        check(np.max(np.abs(b - expected)) <= 0.5, tag + ": HU values equal after rounding (max diff %g)"
              % np.max(np.abs(b - expected)))
        check(r.GetPatientPosition() == position, tag + ": PatientPosition read back")
        # World position of the same voxel agrees: the anatomy did not move.
        for ijk in ((0, 0, 0), tuple(d - 1 for d in vol.GetDimensions())):
            p1 = [0.0] * 3
            p2 = [0.0] * 3
            vol.TransformIndexToPhysicalPoint(*ijk, p1)
            back.TransformIndexToPhysicalPoint(*ijk, p2)
            check(max(abs(x - y) for x, y in zip(p1, p2)) < 1e-4, tag + ": voxel %s at the same place" % (ijk,))

        if position == "HFS" and oblique == 0.0:
            files = sorted(os.listdir(folder))
            dump = subprocess.run(["gdcmdump", os.path.join(folder, files[1])], capture_output=True,
                                  text=True, check=True).stdout
            for t, name in (("(0020,0032)", "ImagePositionPatient"), ("(0020,0037)", "ImageOrientationPatient"),
                            ("(0028,0030)", "PixelSpacing"), ("(0018,0050)", "SliceThickness"),
                            ("(0018,5100)", "PatientPosition"), ("(0028,1052)", "RescaleIntercept"),
                            ("(0028,1053)", "RescaleSlope"), ("(0020,000e)", "SeriesInstanceUID"),
                            ("(0008,0060)", "Modality")):
                check(t in dump, "gdcmdump shows %s %s" % (t, name))
            check("HFS" in dump and "-1024" in dump, "gdcmdump shows HFS and intercept -1024")
            uids = set()
            for f in files[:3]:
                d = subprocess.run(["gdcmdump", os.path.join(folder, f)], capture_output=True, text=True).stdout
                uids.update(l for l in d.splitlines() if l.startswith("(0020,000e)"))
            check(len(uids) == 1, "one SeriesInstanceUID across the slices")
finally:
    shutil.rmtree(tmp, ignore_errors=True)
