"""Geometry from the header, right or refused (issue 16, item 3).

DICOM, through `tubemap map` and vtkTubeMapDICOMSeriesReader:
  - a gantry-tilted series (each slice shifted in its plane, 20-25 degrees, GantryDetectorTilt
    set) is resampled onto an orthogonal grid: a blob placed at a known world point is found
    there within a voxel (it would be 30+ mm off if the shift were dropped), the slice spacing
    is the true one along the normal, and `tubemap map` from the tilted phantom CT gives the
    lumen of the untilted one;
  - a tilt of 60 degrees, and slices not on one straight line, are refused naming the tilt;
  - slices under one SeriesInstanceUID with another PatientID, StudyInstanceUID,
    FrameOfReferenceUID or image size (Rows/Columns) are refused naming the tag.
NIfTI, through vtkTubeMapVolumeReader and `tubemap map --volume`: nibabel's rule (sform if
sform_code > 0, else qform if qform_code > 0, else pixdim) for an identity sform with pixdim
3 x 3 x 6 (1 mm voxels; ITK refused it), a qform, pixdim alone, sform against qform; a sheared
sform, a zero axis, a file cut short and a dim[] asking for 27 TB refused in words;
scl_slope/scl_inter applied.
A midline JSON starting with a UTF-8 byte order mark maps (issue 16, item 5).

Refusals follow the bad-input catalogue's conventions: the exit code, exactly one stderr line
starting "tubemap: error: " with the phrase, nothing left in --out, the run within its bound.
The inputs are made here: DICOM with the project's writer, then header elements edited by a
small explicit-VR walker below (the writer's files have no sequences); NIfTI-1 written byte by
byte.
"""
import json
import math
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import time

import numpy as np
import tubemap
import vtk
from vtk.util.numpy_support import numpy_to_vtk, vtk_to_numpy

from tubemap_testing import ErrorCapture, check

errors = ErrorCapture()
vtk.vtkLogger.SetStderrVerbosity(vtk.vtkLogger.VERBOSITY_OFF)
TOOL = os.path.join(os.environ["TUBEMAP_BIN"], "tubemap")
REFUSAL_SECONDS = 30  # a refusal at the reading stage takes well under a second


# ---- DICOM element editing ------------------------------------------------------------------
LONG_VRS = {b"OB", b"OW", b"OF", b"OD", b"OL", b"OV", b"SQ", b"UT", b"UN", b"UC", b"UR"}


def elements(data):
    """(group, element, VR, offset, header length, value length) of each element after the
    preamble, explicit VR little endian (the writer's transfer syntax)."""
    out, at = [], 132
    while at + 8 <= len(data):
        group, elem = struct.unpack_from("<HH", data, at)
        vr = bytes(data[at + 4:at + 6])
        if vr in LONG_VRS:
            length, head = struct.unpack_from("<I", data, at + 8)[0], 12
        else:
            length, head = struct.unpack_from("<H", data, at + 6)[0], 8
        out.append((group, elem, vr, at, head, length))
        at += head + length
    return out


def set_element(path, group, elem, vr, text):
    """Replaces (or inserts, in tag order) a short-VR string element of a file."""
    data = bytearray(open(path, "rb").read())
    value = text.encode()
    if len(value) % 2:
        value += b"\0" if vr == b"UI" else b" "
    new = struct.pack("<HH", group, elem) + vr + struct.pack("<H", len(value)) + value
    for g, e, _, at, head, length in elements(data):
        if (g, e) == (group, elem):
            data[at:at + head + length] = new
            break
        if g != 2 and (g, e) > (group, elem):
            data[at:at] = new
            break
    open(path, "wb").write(bytes(data))


def get_element(path, group, elem):
    data = open(path, "rb").read()
    for g, e, _, at, head, length in elements(data):
        if (g, e) == (group, elem):
            return data[at + head:at + head + length].rstrip(b"\0 ").decode()
    return None


def write_series(image, folder, seed):
    w = tubemap.vtkTubeMapDICOMSeriesWriter()
    w.SetInputData(image)
    w.SetDirectoryName(folder)
    w.SetUIDSeed(seed)
    check(w.Write() == 1, "series written to %s" % os.path.basename(folder))
    return sorted(os.path.join(folder, f) for f in os.listdir(folder))


def shear_files(files, shift):
    """Adds k * shift (mm, world) to slice k's ImagePositionPatient (files in slice order) and
    sets GantryDetectorTilt, as a scanner with a tilted gantry writes them."""
    z = [float(get_element(f, 0x0020, 0x0032).split("\\")[2]) for f in files]
    order = np.argsort(z)
    step = (z[order[-1]] - z[order[0]]) / (len(files) - 1)
    tilt = math.degrees(math.atan2(np.linalg.norm(shift), step))
    for k, i in enumerate(order):
        p = [float(v) for v in get_element(files[i], 0x0020, 0x0032).split("\\")]
        q = [p[a] + k * shift[a] for a in range(3)]
        set_element(files[i], 0x0020, 0x0032, b"DS", "\\".join("%.6f" % v for v in q))
        set_element(files[i], 0x0018, 0x1120, b"DS", "%.2f" % tilt)
    return tilt


def image_from(values, spacing, origin, axes=None):
    """vtkImageData from a (z, y, x) array; `axes` the direction matrix (identity: axial HFS)."""
    img = vtk.vtkImageData()
    if axes is not None:
        m = vtk.vtkMatrix3x3()
        for r in range(3):
            for c in range(3):
                m.SetElement(r, c, axes[r][c])
        img.SetDirectionMatrix(m)
    img.SetDimensions(values.shape[2], values.shape[1], values.shape[0])
    img.SetSpacing(*spacing)
    img.SetOrigin(*origin)
    arr = numpy_to_vtk(np.ascontiguousarray(values, dtype=np.float32).ravel(), deep=True)
    arr.SetName("ImageScalars")
    img.GetPointData().SetScalars(arr)
    return img


def world_points(img):
    """World coordinates of every voxel (n x 3), in point order."""
    nx, ny, nz = img.GetDimensions()
    k, j, i = np.meshgrid(np.arange(nz), np.arange(ny), np.arange(nx), indexing="ij")
    ijk = np.stack([i.ravel(), j.ravel(), k.ravel()], axis=1) * np.array(img.GetSpacing())
    d = np.array([[img.GetDirectionMatrix().GetElement(r, c) for c in range(3)] for r in range(3)])
    return ijk @ d.T + np.array(img.GetOrigin())


def direction_of(img):
    return np.array([[img.GetDirectionMatrix().GetElement(r, c) for c in range(3)] for r in range(3)])


def read_dicom(folder):
    r = tubemap.vtkTubeMapDICOMSeriesReader()
    r.SetDirectoryName(folder)
    return (r,) + errors.update(r)


# ---- the CLI, by the catalogue's conventions --------------------------------------------------
def run(args, timeout):
    t0 = time.time()
    try:
        res = subprocess.run([TOOL] + args, capture_output=True, text=True, timeout=timeout,
                             errors="replace")
    except subprocess.TimeoutExpired:
        check(False, "no exit after %d s: %s" % (timeout, " ".join(args)))
    if res.returncode < 0:
        check(False, "crash: signal %d: %r" % (-res.returncode, res.stderr[-300:]))
    return res.returncode, [l for l in res.stderr.splitlines() if l.strip()], time.time() - t0


def refused(args, out, phrases, what, code=3):
    rc, lines, secs = run(args + ["--out", out, "--quiet"], REFUSAL_SECONDS)
    left = sorted(os.listdir(out)) if os.path.isdir(out) else []
    ok = (rc == code and len(lines) == 1 and lines[0].startswith("tubemap: error: ")
          and all(p.lower() in lines[0].lower() for p in phrases) and not left)
    check(ok, "%s: exit %d (expected %d) in %.1f s, %d stderr line(s), %s left in --out: %s"
          % (what, rc, code, secs, len(lines), left or "nothing", lines[:2]))
    return lines[0]


tmp = tempfile.mkdtemp(prefix="tubemap-headers-")
counter = [0]


def fresh(name):
    counter[0] += 1
    return os.path.join(tmp, "%02d_%s" % (counter[0], name))


try:
    # ---- a gantry tilt, resampled ------------------------------------------------------------
    # A blob at a known world point, sampled at the sheared voxel positions a scanner with a
    # tilted gantry records: slice k of the stored stack lies at origin + k * (shift + step n).
    nx, ny, nz = 40, 40, 24
    dxy, dz = 2.0, 5.5
    origin = np.array([-40.0, -60.0, 100.0])
    blob = np.array([-2.3, 10.7, 100.0 + 17 * dz])  # in slice 17, 34 mm or more shifted
    hfs, hfp = np.eye(3), np.diag([-1.0, -1.0, 1.0])  # head first supine / prone axes
    # One pixel per slice along y (exact), 1.3 pixels (interpolated), and prone axes with a
    # shift in x and y.
    for name, axes, shift in (("hfs_y2", hfs, (0.0, 2.0, 0.0)), ("hfs_y2.6", hfs, (0.0, 2.6, 0.0)),
                              ("hfp_xy", hfp, (1.0, -2.2, 0.0))):
        shift = np.array(shift)
        o = origin if axes is hfs else np.array([38.0, 70.0, 100.0])
        sheared = image_from(np.zeros((nz, ny, nx)), (dxy, dxy, dz), o, axes)
        pts = world_points(sheared) + np.repeat(np.arange(nz), ny * nx)[:, None] * shift
        values = -1000.0 + 2000.0 * np.exp(-np.sum((pts - blob) ** 2, axis=1) / (2 * 4.0 ** 2))
        sheared = image_from(values.reshape(nz, ny, nx), (dxy, dxy, dz), o, axes)
        folder = fresh("tilt_" + name)
        tilt = shear_files(write_series(sheared, folder, 40), shift)
        r, img, err = read_dicom(folder)
        check(img.GetNumberOfPoints() > 0 and err == "", "%s: tilted series (%.1f degrees) read: %r" % (name, tilt, err[-200:]))
        check(abs(r.GetGantryTilt() - tilt) < 0.05, "GetGantryTilt() %.2f = %.2f degrees" % (r.GetGantryTilt(), tilt))
        check(abs(img.GetSpacing()[2] - dz) < 1e-3 and abs(img.GetSpacing()[0] - dxy) < 1e-6,
              "spacing %s: the slice step along the normal, not the %.3f mm between slice origins"
              % (img.GetSpacing(), math.hypot(dz, np.linalg.norm(shift))))
        check(np.allclose(direction_of(img), axes), "the slice axes kept as the grid's axes")
        hu = vtk_to_numpy(img.GetPointData().GetScalars())
        xyz = world_points(img)
        w = np.clip(hu - 0.0, 0, None)  # the blob's upper half
        found = (xyz * w[:, None]).sum(axis=0) / w.sum()
        err_mm = np.linalg.norm(found - blob)
        check(err_mm < min(dxy, dz) / 2,
              "the blob is at its world point within half a voxel: %.2f mm off (%s vs %s)"
              % (err_mm, np.round(found, 2), blob))
        hu_, hv_ = (nz - 1) * shift @ axes[:, 0], (nz - 1) * shift @ axes[:, 1]
        grown = (nx + math.ceil(abs(hu_) / dxy - 1e-6), ny + math.ceil(abs(hv_) / dxy - 1e-6), nz)
        check(img.GetDimensions() == grown, "the grid widened to hold every shifted slice (%s)" % (img.GetDimensions(),))
        # Slice 0 lies at one edge of the widened grid: the opposite corner is in no slice.
        corner = hu.reshape(img.GetDimensions()[::-1])[0, 0 if hv_ < 0 else -1, 0 if hu_ < 0 else -1]
        check(corner == hu.min() == -1000, "what no slice covers is the lowest value (%g), not 0" % corner)

    # Not a gantry tilt: 60 degrees, and one slice off the line.
    folder = fresh("tilt_60")
    files = write_series(image_from(np.full((8, 10, 10), -1000.0), (2, 2, 2), (0, 0, 0)), folder, 41)
    shear_files(files, (0.0, 2 * math.tan(math.radians(60)), 0.0))
    refused(["map", "--dicom", folder], fresh("out"), ("sheared", "degrees", "GantryDetectorTilt"),
            "a 60-degree shear is refused naming the tilt")
    folder = fresh("kinked")
    files = write_series(image_from(np.full((8, 10, 10), -1000.0), (2, 2, 2), (0, 0, 0)), folder, 42)
    shear_files(files[4:], (0.0, 1.0, 0.0))  # the upper half tilted, the lower not
    refused(["map", "--dicom", folder], fresh("out"), ("not stacked in a straight line",),
            "slices off one straight line are refused")

    # The tilted phantom CT maps like the untilted one: the coarse phantom's CT sheared by
    # -1.2 mm per slice along y (16.7 degrees), sampled by linear interpolation along y.
    ph = fresh("phantom")
    rc, lines, _ = run(["phantom", "--out", ph, "--rings", "12", "--ring-vertices", "12", "--spacing", "4",
                        "--noise", "0", "--polyps", "none", "--quiet"], 120)
    check(rc == 0, "coarse phantom written (%s)" % lines[:1])
    r, vol, err = read_dicom(os.path.join(ph, "dicom"))
    vx, vy, vz = vol.GetDimensions()
    sp = vol.GetSpacing()
    check(np.allclose(direction_of(vol), np.eye(3)) and np.allclose(sp, sp[0]), "the phantom CT is axial, isotropic")
    v = vtk_to_numpy(vol.GetPointData().GetScalars()).reshape(vz, vy, vx).astype(np.float64)
    step = -1.2
    pad = int(math.ceil((vz - 1) * abs(step) / sp[1])) + 1
    base = np.full((vz, vy + pad, vx), -1024.0)
    base[:, :vy, :] = v  # room on +y: slice k's grid starts k * 1.2 mm lower
    tilted = np.empty_like(base)
    yy = np.arange(vy + pad, dtype=np.float64)
    for k in range(vz):
        # Stored pixel j of slice k lies at y0 + j * sp + k * step: sample the volume there.
        src_y = yy + k * step / sp[1]
        for i in range(vx):
            tilted[k, :, i] = np.interp(src_y, yy, base[k, :, i], left=-1024.0, right=-1024.0)
    o = vol.GetOrigin()
    straight_folder = fresh("phantom_straight")
    write_series(image_from(base, sp, o), straight_folder, 43)
    tilted_folder = fresh("phantom_tilted")
    tilt = shear_files(write_series(image_from(tilted, sp, o), tilted_folder, 44), (0, step, 0))
    r, img, err = read_dicom(tilted_folder)
    check(abs(r.GetGantryTilt() - tilt) < 0.05, "the phantom CT tilted by %.1f degrees" % tilt)
    r, img, err = read_dicom(straight_folder)
    check(r.GetGantryTilt() == 0 and img.GetDimensions() == (vx, vy + pad, vz), "the untilted one is read as it is")
    reports = {}
    for name, folder in (("straight", straight_folder), ("tilted", tilted_folder)):
        out = fresh("out_" + name)
        rc, lines, secs = run(["map", "--dicom", folder, "--out", out, "--quiet", "--no-render"], 300)
        check(rc == 0 and not lines, "map from the %s phantom CT: exit %d in %.0f s %s" % (name, rc, secs, lines[:2]))
        reports[name] = json.load(open(os.path.join(out, "report.json")))
    a, b = reports["straight"], reports["tilted"]
    print("segmentation: straight %s\n              tilted   %s" % (a.get("segmentation"), b.get("segmentation")))
    va = a["segmentation"]["volume_ml"]
    vb = b["segmentation"]["volume_ml"]
    # Dropping the shift would stretch z by 1 / cos(16.7 degrees), +4.4 % (the old reading).
    check(abs(vb - va) / va < 0.02, "the tilted CT's lumen volume %.2f ml is the untilted one's %.2f ml within 2 %%" % (vb, va))
    la, lb = a["centerline"]["length_mm"], b["centerline"]["length_mm"]
    check(abs(lb - la) / la < 0.03, "the centerline length %.1f mm is the untilted one's %.1f mm within 3 %%" % (lb, la))

    # ---- one series, one patient ---------------------------------------------------------------
    small = image_from(np.full((8, 12, 12), -1000.0), (3, 3, 3), (0, 0, 0))
    for tag, (group, elem), vr in (("PatientID", (0x0010, 0x0020), b"LO"),
                                   ("StudyInstanceUID", (0x0020, 0x000D), b"UI"),
                                   ("FrameOfReferenceUID", (0x0020, 0x0052), b"UI")):
        folder = fresh("mixed_" + tag)
        files = write_series(small, folder, 50)
        for f in files[::2]:
            set_element(f, group, elem, vr, "OTHER" if vr == b"LO" else "1.2.826.0.1.3680043.99.1")
        refused(["map", "--dicom", folder], fresh("out"), ("mixes slices", tag),
                "slices with another %s under one SeriesInstanceUID are refused naming it" % tag)
    # Two patients' series of different image sizes under one SeriesInstanceUID.
    folder = fresh("mixed_size")
    files = write_series(small, folder, 51)
    other = fresh("other_size")
    bigger = write_series(image_from(np.full((10, 16, 14), -1000.0), (2, 2, 2), (0, 0, 300)), other, 52)
    for f in bigger:
        for (group, elem), vr in (((0x0020, 0x000E), b"UI"), ((0x0020, 0x000D), b"UI"),
                                  ((0x0020, 0x0052), b"UI"), ((0x0010, 0x0020), b"LO")):
            set_element(f, group, elem, vr, get_element(files[0], group, elem))
        shutil.move(f, os.path.join(folder, "b_" + os.path.basename(f)))
    line = refused(["map", "--dicom", folder], fresh("out"), ("mixes slices", "Rows"),
                   "two image sizes under one SeriesInstanceUID are refused naming Rows")
    check("b_slice" in line, "the message names a file of the other part")

    # ---- NIfTI ------------------------------------------------------------------------------
    def nifti(path, values, pixdim, qform_code=0, sform_code=0, srow=None, quatern=(0, 0, 0),
              qoffset=(0, 0, 0), qfac=1.0, slope=0.0, inter=0.0):
        """A NIfTI-1 file (.nii) of int16 voxels, values indexed (z, y, x)."""
        nz_, ny_, nx_ = values.shape
        h = bytearray(348)
        struct.pack_into("<i", h, 0, 348)
        struct.pack_into("<8h", h, 40, 3, nx_, ny_, nz_, 1, 1, 1, 1)
        struct.pack_into("<hh", h, 70, 4, 16)  # DT_INT16
        struct.pack_into("<8f", h, 76, qfac, *pixdim, 0, 0, 0, 0)
        struct.pack_into("<fff", h, 108, 352.0, slope, inter)
        h[123] = 2  # mm
        struct.pack_into("<hh", h, 252, qform_code, sform_code)
        struct.pack_into("<6f", h, 256, *quatern, *qoffset)
        if srow is not None:
            struct.pack_into("<12f", h, 280, *np.asarray(srow, dtype=np.float64).ravel())
        h[344:348] = b"n+1\0"
        open(path, "wb").write(bytes(h) + b"\0" * 4 + values.astype("<i2").tobytes())
        return path

    def read_volume(path):
        r = tubemap.vtkTubeMapVolumeReader()
        r.SetFileName(path)
        return (r,) + errors.update(r)

    ramp = (np.arange(6 * 7 * 8).reshape(6, 7, 8) - 100).astype(np.int16)
    identity = [[1, 0, 0, 10], [0, 1, 0, 20], [0, 0, 1, 30]]
    f = nifti(os.path.join(tmp, "identity_sform.nii"), ramp, (3, 3, 6), sform_code=1, srow=identity)
    r, img, err = read_volume(f)
    check(img.GetNumberOfPoints() == 6 * 7 * 8 and err == "", "identity sform, pixdim 3 x 3 x 6: read (%r)" % err[-200:])
    check(np.allclose(img.GetSpacing(), (1, 1, 1)) and np.allclose(img.GetOrigin(), (-10, -20, 30))
          and np.allclose(direction_of(img), np.diag([-1, -1, 1])),
          "by nibabel's rule the sform decides: 1 mm voxels, origin (-10, -20, 30) in LPS (%s, %s)"
          % (img.GetSpacing(), img.GetOrigin()))
    check(r.GetGeometrySource().startswith("sform"), "the geometry source is named: %s" % r.GetGeometrySource())
    check(np.array_equal(vtk_to_numpy(img.GetPointData().GetScalars()), ramp.ravel().astype(np.float32)),
          "voxels in x-fastest order, unchanged")

    # The CLI reads it (for rendering a given mesh) instead of refusing it.
    mesh_args = ["map", "--mesh", os.path.join(ph, "surface.vtp"), "--centerline", os.path.join(ph, "centerline.vtp")]
    out = fresh("out")
    rc, lines, secs = run(mesh_args + ["--volume", f, "--out", out, "--quiet", "--no-render"], 120)
    check(rc == 0 and not lines, "tubemap map --volume with the identity-sform NIfTI: exit %d %s" % (rc, lines[:1]))

    # sform (code 2) against qform (code 1): the sform wins.
    rot = [[0, -2, 0, 5], [2, 0, 0, 6], [0, 0, 3, 7]]  # 90 degrees about z, 2 x 2 x 3 mm
    f = nifti(os.path.join(tmp, "sform_vs_qform.nii"), ramp, (1, 1, 1), qform_code=1, sform_code=2,
              srow=rot, qoffset=(100, 100, 100))
    r, img, err = read_volume(f)
    check(np.allclose(img.GetSpacing(), (2, 2, 3)) and np.allclose(img.GetOrigin(), (-5, -6, 7))
          and np.allclose(direction_of(img), [[0, 1, 0], [-1, 0, 0], [0, 0, 1]], atol=1e-6),
          "sform_code 2 beats qform_code 1 (%s, %s)" % (img.GetSpacing(), img.GetOrigin()))
    # The qform alone: a quaternion for 90 degrees about z, pixdim 2 x 2 x 3.
    s = math.sqrt(0.5)
    f = nifti(os.path.join(tmp, "qform.nii"), ramp, (2, 2, 3), qform_code=1, quatern=(0, 0, s), qoffset=(5, 6, 7))
    r, img, err = read_volume(f)
    check(r.GetGeometrySource().startswith("qform") and np.allclose(img.GetSpacing(), (2, 2, 3), atol=1e-5)
          and np.allclose(img.GetOrigin(), (-5, -6, 7), atol=1e-5)
          and np.allclose(direction_of(img), [[0, 1, 0], [-1, 0, 0], [0, 0, 1]], atol=1e-5),
          "the qform when sform_code is 0 (%s, %s, %s)" % (r.GetGeometrySource(), img.GetSpacing(), img.GetOrigin()))
    # Neither: pixdim alone, origin 0, RAS axes (as niftilib and ITK read it).
    f = nifti(os.path.join(tmp, "pixdim.nii"), ramp, (0.5, 0.75, 2.5), slope=2.0, inter=-1000.0)
    r, img, err = read_volume(f)
    check(r.GetGeometrySource().startswith("pixdim") and np.allclose(img.GetSpacing(), (0.5, 0.75, 2.5))
          and np.allclose(img.GetOrigin(), (0, 0, 0)) and np.allclose(direction_of(img), np.diag([-1, -1, 1])),
          "pixdim alone when both codes are 0 (%s, %s)" % (img.GetSpacing(), img.GetOrigin()))
    check(np.allclose(vtk_to_numpy(img.GetPointData().GetScalars()), ramp.ravel() * 2.0 - 1000.0),
          "scl_slope 2, scl_inter -1000 applied")

    # Refused in words: a sheared sform, a zero axis.
    sheared = [[1, 0.5, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]
    f = nifti(os.path.join(tmp, "sheared_sform.nii"), ramp, (1, 1, 1), sform_code=1, srow=sheared)
    refused(mesh_args + ["--volume", f], fresh("out"), ("sform", "sheared", "degrees"),
            "a sheared sform is refused in words")
    flat = [[1, 0, 0, 0], [0, 0, 0, 0], [0, 0, 1, 0]]
    f = nifti(os.path.join(tmp, "zero_axis.nii"), ramp, (1, 1, 1), sform_code=1, srow=flat)
    refused(mesh_args + ["--volume", f], fresh("out"), ("sform", "length of 0"),
            "an sform with a zero axis is refused in words")
    # Truncated voxels, and a damaged dim[] asking for 27 TB: refused before allocating.
    f = nifti(os.path.join(tmp, "cut.nii"), ramp, (1, 1, 1), sform_code=1, srow=identity)
    with open(f, "r+b") as fh:
        fh.truncate(os.path.getsize(f) - 100)
    refused(mesh_args + ["--volume", f], fresh("out"), ("truncated", "needs 672 bytes"),
            "a NIfTI cut short is refused naming the bytes")
    f = nifti(os.path.join(tmp, "huge.nii"), ramp, (1, 1, 1), sform_code=1, srow=identity)
    with open(f, "r+b") as fh:
        fh.seek(42)
        fh.write(struct.pack("<3h", 30000, 30000, 30000))
    refused(mesh_args + ["--volume", f], fresh("out"), ("truncated",),
            "a header asking for 30000^3 voxels is refused at once")

    # ---- a midline JSON with a UTF-8 byte order mark (issue 16, item 5) ---------------------
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(ph, "centerline.vtp"))
    reader.Update()
    points = vtk_to_numpy(reader.GetOutput().GetPoints().GetData()).tolist()
    f = os.path.join(tmp, "centerline_bom.json")
    open(f, "wb").write(b"\xef\xbb\xbf" + json.dumps({"n": len(points), "points": points}).encode())
    out = fresh("out")
    rc, lines, secs = run(["map", "--mesh", os.path.join(ph, "surface.vtp"), "--centerline", f,
                           "--out", out, "--quiet", "--no-render"], 120)
    check(rc == 0 and not lines and os.path.exists(os.path.join(out, "map.vtp")),
          "a midline JSON starting with a byte order mark maps: exit %d %s" % (rc, lines[:1]))
finally:
    shutil.rmtree(tmp, ignore_errors=True)
