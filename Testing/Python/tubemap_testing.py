"""Helpers shared by TubeMap's Python tests (run by ctest with /usr/bin/python3)."""
import os
import subprocess
import sys
import time

SKIP = 77  # ctest SKIP_RETURN_CODE


def data_path(*parts):
    """Path of a file in ../shared/data; exits as skipped (77) with a message when absent."""
    root = os.environ.get("TUBEMAP_DATA_DIR", "")
    path = os.path.join(root, *parts)
    if not os.path.exists(path):
        print("SKIP: shared data not found at %s" % path)
        sys.exit(SKIP)
    return path


def real_colon(note):
    """The real 20k colon's (surface, midline JSON) paths in ../shared/data, or None, after
    printing "note: the real colon is absent (<folder>); <note>", when it is absent."""
    colon = os.path.join(os.environ.get("TUBEMAP_DATA_DIR", ""), "gca-colon")
    mesh = os.path.join(colon, "large_intestine_20k.vtk")
    if not os.path.exists(mesh):
        print("note: the real colon is absent (%s); %s" % (colon, note))
        return None
    return mesh, os.path.join(colon, "large_intestine_path.json")


def check(condition, message):
    """Fails the test with a message naming the property that does not hold."""
    if not condition:
        print("FAIL: " + message)
        sys.exit(1)
    print("ok: " + message)


def finish(failures, ok_message):
    """Ends a test that collects its failures: prints each as FAIL and exits 1, or prints ok."""
    for f in failures:
        print("FAIL: " + f)
    if failures:
        sys.exit(1)
    print("ok: " + ok_message)


class CaseFailure(Exception):
    """A case of a catalogue test (a list of named cases) that does not hold."""


def run_case(name, fn, fail_tag="FAIL"):
    """Runs one case of a catalogue: True when fn() returns, False (printed with `fail_tag`) when
    it raises CaseFailure; each outcome printed with its time."""
    t0 = time.time()
    try:
        fn()
    except CaseFailure as e:
        print("%s: %s: %s (%.1f s)" % (fail_tag, name, e, time.time() - t0))
        return False
    print("ok: %s (%.1f s)" % (name, time.time() - t0))
    return True


def phantom_source(**settings):
    """An updated vtkTubeMapColonPhantomSource, Set<Name>(value) called for each setting
    (phantom_source(Seed=2, GenerateVolume=False))."""
    import tubemap
    source = tubemap.vtkTubeMapColonPhantomSource()
    for name, value in settings.items():
        getattr(source, "Set" + name)(value)
    source.Update()
    return source


def distances_to_polyline(points, line):
    """Distance from each point (n x 3) to the polyline `line` (segments between consecutive
    points), in blocks of 256 points to bound the memory."""
    import numpy as np
    a, b = line[:-1], line[1:]
    ab = b - a
    l2 = np.maximum((ab * ab).sum(1), 1e-300)
    out = np.empty(len(points))
    for s in range(0, len(points), 256):
        p = points[s:s + 256, None, :]
        t = np.clip(((p - a) * ab).sum(2) / l2, 0.0, 1.0)
        out[s:s + 256] = np.linalg.norm(a + t[..., None] * ab - p, axis=2).min(1)
    return out


def read_polydata(path):
    """The vtkPolyData in `path`: XML (.vtp) or, for any other ending, legacy VTK."""
    import vtk
    reader = vtk.vtkXMLPolyDataReader() if path.endswith(".vtp") else vtk.vtkPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def read_volume(path):
    """The vtkImageData of a volume file (NIfTI, MetaImage, ...) read by vtkTubeMapVolumeReader."""
    import tubemap
    reader = tubemap.vtkTubeMapVolumeReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def image_voxels(image):
    """The one-component point scalars of a vtkImageData as a numpy array indexed z, y, x."""
    from vtk.util.numpy_support import vtk_to_numpy
    d = image.GetDimensions()
    return vtk_to_numpy(image.GetPointData().GetScalars()).reshape(d[2], d[1], d[0])


def phantom_collapses(folder):
    """The truth of a `tubemap phantom --collapse N` folder: its centerline's points and ArcLength
    (centerline.vtp, through the collapses) and collapsed.csv's (start, end) arcs, sorted."""
    import csv
    from vtk.util.numpy_support import vtk_to_numpy
    truth = read_polydata(os.path.join(folder, "centerline.vtp"))
    with open(os.path.join(folder, "collapsed.csv")) as f:
        collapsed = sorted((float(r["start_arc_mm"]), float(r["end_arc_mm"])) for r in csv.DictReader(f))
    return (vtk_to_numpy(truth.GetPoints().GetData()), vtk_to_numpy(truth.GetPointData().GetArray("ArcLength")),
            collapsed)


def true_arc_at(truth_points, truth_arc, line_points, line_arc, a):
    """The true arc length at arc `a` of an extracted centerline (line_points, line_arc): that of
    the true centerline's point nearest the line's point nearest to arc a."""
    import numpy as np
    p = line_points[np.argmin(np.abs(line_arc - a))]
    return float(truth_arc[np.argmin(np.linalg.norm(truth_points - p, axis=1))])


def imaging_chain(port=None, data=None, target_faces=None):
    """The CT-to-mesh filters chained as `tubemap map --dicom` chains them, on an image given as
    an output port or as data: (segmentation, surface, centerline), not yet updated."""
    import tubemap
    seg = tubemap.vtkTubeMapLumenSegmentation()
    if port is not None:
        seg.SetInputConnection(port)
    else:
        seg.SetInputData(data)
    surface = tubemap.vtkTubeMapLumenSurface()
    surface.SetInputConnection(seg.GetOutputPort())
    if target_faces:
        surface.SetTargetFaces(target_faces)
    line = tubemap.vtkTubeMapCenterlineExtraction()
    line.SetInputConnection(seg.GetOutputPort())
    return seg, surface, line


def volume_image(values, spacing, origin=None, name="ImageScalars"):
    """A vtkImageData with `values` (a numpy array indexed z, y, x) as its point scalars, named
    `name` (unnamed when None)."""
    import numpy as np
    import vtk
    from vtk.util.numpy_support import numpy_to_vtk
    img = vtk.vtkImageData()
    img.SetDimensions(*reversed(values.shape))
    img.SetSpacing(*spacing)
    if origin is not None:
        img.SetOrigin(*origin)
    a = numpy_to_vtk(np.ascontiguousarray(values).ravel(), deep=True)
    if name is not None:
        a.SetName(name)
    img.GetPointData().SetScalars(a)
    return img


def polyline_data(points, radius=None):
    """A vtkPolyData of one polyline through `points` (n x 3, their dtype kept), with the point
    array Radius when `radius` is given."""
    import numpy as np
    import vtk
    from vtk.util.numpy_support import numpy_to_vtk
    pd = vtk.vtkPolyData()
    p = vtk.vtkPoints()
    p.SetData(numpy_to_vtk(np.ascontiguousarray(points), deep=True))
    pd.SetPoints(p)
    lines = vtk.vtkCellArray()
    lines.InsertNextCell(len(points), list(range(len(points))))
    pd.SetLines(lines)
    if radius is not None:
        a = numpy_to_vtk(np.ascontiguousarray(radius), deep=True)
        a.SetName("Radius")
        pd.GetPointData().AddArray(a)
    return pd


def write_metaimage(img, path, compression=False):
    """Writes the vtkImageData `img` to `path` as MetaImage (uncompressed unless `compression`);
    returns `path`."""
    import vtk
    w = vtk.vtkMetaImageWriter()
    w.SetInputData(img)
    w.SetFileName(path)
    w.SetCompression(compression)
    w.Write()
    return path


def label_of_uncollapsed_phantom(folder, seed=3):
    """A colon label of a collapsed phantom (`tubemap phantom --collapse N --seed S`): the same
    phantom without its collapses (seed S, no --collapse) at 3 mm (another grid than the mapped
    CT's, as a TotalSegmentator label), its CT's voxels below -500 HU (the lumen; no body
    outline, so no other air) as a vtkImageData of 0 and 1. Made without the code under test
    (only the phantom and the DICOM reader)."""
    import numpy as np
    import vtk
    from vtk.util.numpy_support import numpy_to_vtk, vtk_to_numpy
    import tubemap
    tool = os.path.join(os.environ["TUBEMAP_BIN"], "tubemap")
    res = subprocess.run([tool, "phantom", "--out", folder, "--seed", str(seed), "--spacing", "3",
                          "--rings", "3", "--ring-vertices", "24", "--polyps", "none", "--quiet"],
                         capture_output=True, text=True, timeout=600)
    lines = [l for l in res.stderr.splitlines() if l.strip()]
    check(res.returncode == 0 and not lines,
          "the uncollapsed phantom for the label (exit %d %r)" % (res.returncode, lines[:2]))
    r = tubemap.vtkTubeMapDICOMSeriesReader()
    r.SetDirectoryName(os.path.join(folder, "dicom"))
    r.Update()
    ct = r.GetOutput()
    m = ct.GetDirectionMatrix()
    check(all(m.GetElement(i, j) == (1.0 if i == j else 0.0) for i in range(3) for j in range(3)),
          "the label's CT is axial HFS (identity direction: MetaImage keeps origin and spacing)")
    img = vtk.vtkImageData()
    img.SetDimensions(ct.GetDimensions())
    img.SetSpacing(ct.GetSpacing())
    img.SetOrigin(ct.GetOrigin())
    hu = vtk_to_numpy(ct.GetPointData().GetScalars())
    values = numpy_to_vtk((hu < -500).astype(np.uint8), deep=True)
    values.SetName("label")
    img.GetPointData().SetScalars(values)
    return img


def with_points(pd, points):
    """A deep copy of the vtkPolyData `pd` with its points replaced by `points` (n x 3, stored as
    doubles)."""
    import numpy as np
    import vtk
    from vtk.util.numpy_support import numpy_to_vtk
    out = vtk.vtkPolyData()
    out.DeepCopy(pd)
    p = vtk.vtkPoints()
    p.SetDataTypeToDouble()
    p.SetData(numpy_to_vtk(np.ascontiguousarray(points, dtype=np.float64), deep=True))
    out.SetPoints(p)
    return out


def run_timed(command, timeout):
    """Runs `command` (a list); (exit code, stripped stderr, seconds), the exit code None when it
    did not exit within `timeout` seconds."""
    t0 = time.time()
    try:
        res = subprocess.run(command, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, "no exit after %d s" % timeout, time.time() - t0
    return res.returncode, res.stderr.strip(), time.time() - t0


class ErrorCapture:
    """Collects VTK error text (instead of printing it) so a test can check the message."""

    def __init__(self):
        import vtk
        self.window = vtk.vtkStringOutputWindow()
        vtk.vtkOutputWindow.SetInstance(self.window)

        self.offset = 0

    def text(self):
        """Errors reported since the last clear()."""
        return self.window.GetOutput()[self.offset:]

    def clear(self):
        self.offset = len(self.window.GetOutput())

    def update(self, algorithm):
        """Clears, updates `algorithm`: (its output, the errors its update reported)."""
        self.clear()
        algorithm.Update()
        return algorithm.GetOutput(), self.text()


def vtk_error_messages(text, class_name):
    """The messages of the VTK errors in `text` that objects of class_name reported (the text after
    "class_name (0x...): " in vtkErrorMacro's format)."""
    return [l.split("): ", 1)[-1].strip() for l in text.splitlines() if class_name + " (0x" in l]
