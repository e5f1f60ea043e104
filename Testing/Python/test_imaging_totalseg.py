"""The real TotalSegmentator CT (example_ct.nii.gz, 3 mm): the segmentation removes the outside air
and the lung bases, keeps the largest gas-filled piece of the colon, and overlaps the colon label
(20) of example_seg.nii.gz: the Dice against the label's voxels below -500 HU is reported and must
be >= 0.80 (0.84 when written; the rest of this colon's gas lies in pockets cut off by stool,
which the largest-component rule leaves out). The surface is repaired to genus 0 and the
centerline stays in the lumen. The 20 real DICOM slices (JPEG 2000) are segmented too.

Note on the data: example_seg.nii.gz (and example_ct_sm.nii.gz) have 30 slices and the same
header origin as the 112-slice example_ct.nii.gz, but their voxels are slices 82-111 of it
(example_ct_sm equals those slices exactly); the test finds that offset by matching
example_ct_sm against example_ct and compares voxel to voxel, and falls back to the headers'
world coordinates when example_ct_sm is absent."""
import os
import sys

import numpy as np
import vtk
import tubemap
from vtk.util.numpy_support import vtk_to_numpy
from tubemap_testing import SKIP, check, data_path, image_voxels, read_volume

SKIPPED_PARTS = []  # parts that could not run here: the test then exits as skipped (77)

DICE_BOUND = 0.80
folder = os.path.dirname(data_path("totalseg-ct", "example_ct.nii.gz"))


def read(name):
    return read_volume(os.path.join(folder, name))


voxels = image_voxels


ct_image = read("example_ct.nii.gz")
ct = voxels(ct_image)
seg = tubemap.vtkTubeMapLumenSegmentation()
seg.SetInputData(ct_image)
seg.Update()
mask_image = seg.GetOutput()
fd = mask_image.GetFieldData()
summary = fd.GetAbstractArray("LumenSegmentation.Summary").GetValue(0)
print("segmentation: " + summary)
check(mask_image.GetNumberOfPoints() == ct_image.GetNumberOfPoints(), "a mask on the CT's grid")
mask = voxels(mask_image) != 0
air = np.count_nonzero(ct < -800)
check(fd.GetArray("LumenSegmentation.OutsideAirVoxels").GetValue(0) > 0.9 * air,
      "most air (%d voxels) is outside the body and removed" % air)
check(fd.GetArray("LumenSegmentation.LungComponents").GetValue(0) >= 1, "the lung bases are found and removed")
check(mask.sum() > 5000, "a lumen of %d voxels (%.0f mL)" % (mask.sum(),
      fd.GetArray("LumenSegmentation.LumenVolume").GetValue(0) / 1000.0))
d = mask.shape
lateral = mask[:, 0, :].any() or mask[:, -1, :].any() or mask[:, :, 0].any() or mask[:, :, -1].any()
check(not lateral, "the lumen does not touch the sides of the volume (outside air)")

seg_path = os.path.join(folder, "example_seg.nii.gz")
if not os.path.exists(seg_path):
    SKIPPED_PARTS.append("part")
    print("SKIP (part): %s is absent; the Dice against the colon label is not measured" % seg_path)
else:
    labels_image = read("example_seg.nii.gz")
    labels = voxels(labels_image)
    nz = labels.shape[0]
    offset = None
    if os.path.exists(os.path.join(folder, "example_ct_sm.nii.gz")):
        small = voxels(read("example_ct_sm.nii.gz"))
        matches = [k for k in range(ct.shape[0] - small.shape[0] + 1) if np.array_equal(ct[k:k + small.shape[0]], small)]
        check(len(matches) == 1, "example_ct_sm.nii.gz is slices %s of example_ct.nii.gz" % matches)
        offset = matches[0]
        part_mask, part_ct = mask[offset:offset + nz], small
    else:
        # World coordinates from the headers: resample the mask at the label voxels' centres.
        print("note: example_ct_sm.nii.gz absent; aligning by the headers' world coordinates")
        probe = vtk.vtkProbeFilter()
        probe.SetInputData(labels_image)
        probe.SetSourceData(mask_image)
        probe.Update()
        part_mask = voxels(probe.GetOutput()) != 0
        probe.SetSourceData(ct_image)
        probe.Update()
        part_ct = voxels(probe.GetOutput())
    colon_air = (labels == 20) & (part_ct < -500)
    both = np.count_nonzero(part_mask & colon_air)
    dice = 2.0 * both / (np.count_nonzero(part_mask) + np.count_nonzero(colon_air))
    print("colon label 20: %d voxels, %d below -500 HU; mask in these slices: %d voxels, %d of them in the label"
          % (np.count_nonzero(labels == 20), np.count_nonzero(colon_air), np.count_nonzero(part_mask), both))
    check(dice >= DICE_BOUND, "Dice against the colon label's air %.3f >= %.2f" % (dice, DICE_BOUND))
    lungs = np.isin(labels, [10, 11, 12, 13, 14])  # TotalSegmentator's lung lobes
    check(not np.any(part_mask & lungs), "no lumen voxel in the lung labels")

surface = tubemap.vtkTubeMapLumenSurface()
surface.SetInputData(mask_image)
surface.Update()
mesh = surface.GetOutput()
sfd = mesh.GetFieldData()
print("surface: %d faces; %s" % (mesh.GetNumberOfPolys(), sfd.GetAbstractArray("LumenSurface.Repair").GetValue(0)))
cells = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
edges = np.sort(np.concatenate([cells[:, [0, 1]], cells[:, [1, 2]], cells[:, [2, 0]]]), axis=1)
_, counts = np.unique(edges, axis=0, return_counts=True)
chi = mesh.GetNumberOfPoints() - len(counts) + len(cells)
check(np.all(counts == 2) and chi == 2, "surface closed, manifold, Euler characteristic %d (genus 0)" % chi)
check(sfd.GetArray("LumenSurface.GenusAfter").GetValue(0) == 0, "reported genus 0 (before repair: %d)"
      % sfd.GetArray("LumenSurface.GenusBefore").GetValue(0))

cl = tubemap.vtkTubeMapCenterlineExtraction()
cl.SetInputData(mask_image)
cl.Update()
line = cl.GetOutput()
pts = vtk_to_numpy(line.GetPoints().GetData()).astype(float)
radius = vtk_to_numpy(line.GetPointData().GetArray("Radius"))
inside = 0
for p in pts:
    pc = [0.0, 0.0, 0.0]
    mask_image.TransformPhysicalPointToContinuousIndex(p, pc)
    i, j, k = (int(round(c)) for c in pc)
    inside += bool(0 <= k < d[0] and 0 <= j < d[1] and 0 <= i < d[2] and mask[k, j, i])
check(len(pts) > 100, "centerline of %d points, %.0f mm" % (len(pts), line.GetFieldData().GetArray(
    "CenterlineExtraction.Length").GetValue(0)))
check(inside >= 0.98 * len(pts), "%d of %d centerline points lie in lumen voxels" % (inside, len(pts)))
check(np.all(radius > 0), "Radius > 0 everywhere (median %.1f mm)" % np.median(radius))

dicom = os.path.join(folder, "dicom")
if os.path.isdir(dicom):
    reader = tubemap.vtkTubeMapDICOMSeriesReader()
    reader.SetDirectoryName(dicom)
    s2 = tubemap.vtkTubeMapLumenSegmentation()
    s2.SetInputConnection(reader.GetOutputPort())
    s2.Update()
    out = s2.GetOutput()
    check(out.GetNumberOfPoints() == 512 * 512 * 20, "the 20 JPEG 2000 slices are segmented")
    f2 = out.GetFieldData()
    print("DICOM slices: " + f2.GetAbstractArray("LumenSegmentation.Summary").GetValue(0))
    check(f2.GetArray("LumenSegmentation.OutsideAirVoxels").GetValue(0)
          > 0.95 * f2.GetArray("LumenSegmentation.AirVoxels").GetValue(0), "their outside air is removed")
    check(out.GetFieldData().GetAbstractArray("Modality").GetValue(0) == "CT", "Modality CT passes through")

if SKIPPED_PARTS:
    # Every check that ran passed, but a part could not run: reported as skipped, not passed.
    sys.exit(SKIP)
