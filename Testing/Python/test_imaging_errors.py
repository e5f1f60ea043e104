"""Bad input to the imaging filters gives a clear error and an empty output, never a crash or a
wrong answer: an empty volume, a volume with no lumen air, a non-CT modality (set in the field data,
and a real MR series), NaN voxels, a mask with no foreground (surface and centerline), a seed far
from any lumen, end points outside the lumen, a CT on another grid; and abort stops a filter with an
empty output."""
import os
import sys

import numpy as np
import vtk
import tubemap
from vtk.util.numpy_support import numpy_to_vtk
from tubemap_testing import SKIP, ErrorCapture, check, phantom_source

SKIPPED_PARTS = []  # parts that could not run here: the test then exits as skipped (77)

errors = ErrorCapture()
vtk.vtkLogger.SetStderrVerbosity(vtk.vtkLogger.VERBOSITY_OFF)  # the messages are checked, not shown


def image(values, spacing=2.0, name="ImageScalars"):
    """A vtkImageData from a (z, y, x) numpy array."""
    img = vtk.vtkImageData()
    img.SetDimensions(values.shape[2], values.shape[1], values.shape[0])
    img.SetSpacing(spacing, spacing, spacing)
    arr = numpy_to_vtk(np.ascontiguousarray(values).ravel(), deep=True)
    arr.SetName(name)
    img.GetPointData().SetScalars(arr)
    return img


def expect_error(algorithm, fragment, what):
    errors.clear()
    algorithm.Update()
    out = algorithm.GetOutputDataObject(0)
    text = errors.text()
    empty = out.GetNumberOfPoints() == 0
    lines = [l for l in text.splitlines() if fragment in l]
    check(empty and lines, "%s: empty output and an error naming it: %s"
          % (what, lines[0].split("): ", 1)[-1].strip() if lines else "(no such error in: %r)" % text[-300:]))


def refused(cls, data, fragment, what):
    """A new `cls` filter on `data`: expect_error."""
    algorithm = cls()
    algorithm.SetInputData(data)
    expect_error(algorithm, fragment, what)


def body_with_air(air=True):
    """A soft-tissue block with an air tube inside, 2 mm voxels."""
    z, y, x = np.mgrid[0:40, 0:30, 0:30]
    v = np.full(z.shape, 40.0, dtype=np.float32)
    if air:
        v[((y - 15) ** 2 + (x - 15) ** 2 < 25) & (z > 5) & (z < 35)] = -1000.0
    return v


refused(tubemap.vtkTubeMapLumenSegmentation, vtk.vtkImageData(), "empty", "segmentation of an empty volume")

refused(tubemap.vtkTubeMapLumenSegmentation, image(body_with_air(air=False)), "no lumen air", "segmentation of a volume without air")

raw = image((body_with_air() + 1024.0).astype(np.uint16))  # unrescaled CT: no value below 0
refused(tubemap.vtkTubeMapLumenSegmentation, raw, "Hounsfield", "segmentation of raw (unrescaled) values")

mr = image(body_with_air())
modality = vtk.vtkStringArray()
modality.SetName("Modality")
modality.InsertNextValue("MR")
mr.GetFieldData().AddArray(modality)
refused(tubemap.vtkTubeMapLumenSegmentation, mr, "modality is 'MR'", "segmentation of an MR volume")

mr_dicom = os.path.join(os.environ.get("TUBEMAP_DATA_DIR", ""), "dicom-orientation")
series = sorted(d for d in os.listdir(mr_dicom)) if os.path.isdir(mr_dicom) else []
series = [os.path.join(mr_dicom, d) for d in series if os.path.isdir(os.path.join(mr_dicom, d))]
if series:
    reader = tubemap.vtkTubeMapDICOMSeriesReader()
    reader.SetDirectoryName(series[0])
    seg = tubemap.vtkTubeMapLumenSegmentation()
    seg.SetInputConnection(reader.GetOutputPort())
    expect_error(seg, "needs a CT", "segmentation of a real MR DICOM series (%s)" % os.path.basename(series[0]))
else:
    SKIPPED_PARTS.append("part")
    print("SKIP (part): no dicom-orientation series in the shared data")

nan = body_with_air()
nan[3, 4, 5] = np.nan
refused(tubemap.vtkTubeMapLumenSegmentation, image(nan), "non-finite", "segmentation of a volume with NaN")

seg = tubemap.vtkTubeMapLumenSegmentation()
seg.SetInputData(image(body_with_air()))
seg.UseSeedPointOn()
seg.SetSeedPoint(500.0, 500.0, 500.0)
expect_error(seg, "seed point", "segmentation with a seed far from the lumen")

# A correct segmentation of the same block (the reference for what follows).
seg = tubemap.vtkTubeMapLumenSegmentation()
seg.SetInputData(image(body_with_air()))
seg.Update()
check(seg.GetOutput().GetPointData().GetScalars().GetRange()[1] == 1, "the block's air tube is segmented")

empty_mask = image(np.zeros((20, 20, 20), dtype=np.uint8), name="LumenMask")
refused(tubemap.vtkTubeMapLumenSurface, empty_mask, "no foreground", "surface of a mask with no foreground")
refused(tubemap.vtkTubeMapCenterlineExtraction, empty_mask, "no foreground", "centerline of a mask with no foreground")
refused(tubemap.vtkTubeMapCenterlineExtraction, vtk.vtkImageData(), "empty", "centerline of an empty volume")
ct_block = image(body_with_air())
refused(tubemap.vtkTubeMapCenterlineExtraction, ct_block, "not a binary mask", "centerline of a CT instead of a mask")
refused(tubemap.vtkTubeMapLumenSurface, ct_block, "not a binary mask", "surface of a CT instead of a mask")

speck = np.full((40, 30, 30), 40.0, dtype=np.float32)
speck[20, 15, 15] = -1000.0  # one noisy voxel below -800 HU: no colon
refused(tubemap.vtkTubeMapLumenSegmentation, image(speck), "MinLumenVolume", "segmentation of a body with one air voxel")

cl = tubemap.vtkTubeMapCenterlineExtraction()
cl.SetInputConnection(seg.GetOutputPort())
cl.UseGivenEndpointsOn()
cl.SetStartPoint(30.0, 30.0, 20.0)
cl.SetEndPoint(30.0, 30.0, 500.0)
expect_error(cl, "end point", "centerline with an end point outside the lumen")

surf = tubemap.vtkTubeMapLumenSurface()
surf.SetInputConnection(seg.GetOutputPort())
surf.SetIsosurfaceSource(surf.CT)
expect_error(surf, "no CT volume", "surface from the CT without a CT")
surf.SetInputData(1, image(body_with_air()[:, :, :20]))
expect_error(surf, "not on the mask's grid", "surface from a CT on another grid")

# Abort: the progress observer asks to stop; the output is empty and nothing is reported as an error.
src = phantom_source(VolumeSpacing=3.0)
for make in (tubemap.vtkTubeMapLumenSegmentation, tubemap.vtkTubeMapCenterlineExtraction,
             tubemap.vtkTubeMapLumenSurface):
    f = make()
    if make is tubemap.vtkTubeMapLumenSegmentation:
        f.SetInputData(src.GetVolume())
    else:
        f.SetInputConnection(seg_ph.GetOutputPort())
    calls = []

    def stop(caller, event, calls=calls):
        calls.append(caller.GetProgress())
        if caller.GetProgress() > 0.0:
            caller.SetAbortExecute(1)

    f.AddObserver(vtk.vtkCommand.ProgressEvent, stop)
    errors.clear()
    f.Update()
    check(f.GetOutputDataObject(0).GetNumberOfPoints() == 0 and "ERROR" not in errors.text().upper(),
          "%s: abort gives an empty output without an error (%d progress events)" % (make.__name__, len(calls)))
    if make is tubemap.vtkTubeMapLumenSegmentation:
        seg_ph = tubemap.vtkTubeMapLumenSegmentation()
        seg_ph.SetInputData(src.GetVolume())
        seg_ph.Update()

if SKIPPED_PARTS:
    # Every check that ran passed, but a part could not run: reported as skipped, not passed.
    sys.exit(SKIP)
