"""Surfaces through vtkTubeMapSurfaceReader in every format it takes: the phantom surface written
with VTK's STL, OBJ, PLY, legacy VTK and XML writers reads back with the same point and triangle
counts and the same area (1e-6 relative; STL and PLY store float32, OBJ decimal text), and a
malformed file of each kind (garbage, truncated binary and ASCII, a face naming a missing vertex,
a NaN coordinate (OBJ; NaN and infinities in VTK XML, where VTK's reader itself errs on the
infinity), vertices without faces, an empty file, a PLY header without y and z: the last
three crash or abort VTK's own PLY reader) is refused with an error naming the file and an empty
output, never a crash."""
import math
import os
import shutil
import struct
import tempfile

import vtk
import tubemap
from tubemap_testing import ErrorCapture, check

errors = ErrorCapture()
vtk.vtkLogger.SetStderrVerbosity(vtk.vtkLogger.VERBOSITY_OFF)

src = tubemap.vtkTubeMapColonPhantomSource()
src.SetGenerateVolume(False)
src.SetRingSpacing(6.0)
src.SetVerticesPerRing(24)
src.Update()
surface = src.GetOutput(0)
check(surface.GetNumberOfPolys() > 1000, "phantom surface built (%d triangles)" % surface.GetNumberOfPolys())


def area(poly):
    mass = vtk.vtkMassProperties()
    mass.SetInputData(poly)
    mass.Update()
    return mass.GetSurfaceArea()


def reader_message(err):
    """The reader's own error line (the file's problem), without VTK's prefix."""
    lines = [l for l in err.splitlines() if "vtkTubeMapSurfaceReader (0x" in l and " file '" in l]
    return lines[0].split("): ", 1)[-1].strip() if lines else ""


def read(path):
    r = tubemap.vtkTubeMapSurfaceReader()
    r.SetFileName(path)
    return errors.update(r)


# Only the geometry: the writers differ in which arrays they keep.
geometry = vtk.vtkPolyData()
geometry.SetPoints(surface.GetPoints())
geometry.SetPolys(surface.GetPolys())
a0 = area(geometry)

tmp = tempfile.mkdtemp(prefix="tubemap-io-surface-")
try:
    writers = {
        "stl": vtk.vtkSTLWriter,
        "obj": vtk.vtkOBJWriter,
        "ply": vtk.vtkPLYWriter,
        "vtk": vtk.vtkPolyDataWriter,
        "vtp": vtk.vtkXMLPolyDataWriter,
    }
    for ext, cls in writers.items():
        path = os.path.join(tmp, "surface." + ext)
        w = cls()
        w.SetInputData(geometry)
        w.SetFileName(path)
        if ext in ("stl", "ply"):
            w.SetFileTypeToBinary()
        check(w.Write() == 1, "%s written by %s" % (ext, cls.__name__))
        back, err = read(path)
        check(back.GetNumberOfPoints() == geometry.GetNumberOfPoints(),
              "%s: %d points read back (%d written)" % (ext, back.GetNumberOfPoints(), geometry.GetNumberOfPoints()))
        check(back.GetNumberOfPolys() == geometry.GetNumberOfPolys(),
              "%s: %d triangles read back" % (ext, back.GetNumberOfPolys()))
        rel = abs(area(back) - a0) / a0
        check(rel < 1e-6, "%s: area %.6f mm^2 vs %.6f (relative difference %.2g < 1e-6)" % (ext, area(back), a0, rel))
        check(err == "", "%s: read without an error message" % ext)

    # Malformed files of each kind.
    w = vtk.vtkPLYWriter()
    w.SetInputData(geometry)
    w.SetFileName(os.path.join(tmp, "ascii.ply"))
    w.SetFileTypeToASCII()
    check(w.Write() == 1, "ASCII PLY written")
    back, err = read(os.path.join(tmp, "ascii.ply"))
    check(back.GetNumberOfPolys() == geometry.GetNumberOfPolys() and abs(area(back) - a0) < 1e-6 * a0,
          "ASCII PLY reads back (%d triangles)" % back.GetNumberOfPolys())
    ply_ascii = open(os.path.join(tmp, "ascii.ply"), "rb").read()
    stl_binary = open(os.path.join(tmp, "surface.stl"), "rb").read()
    ply_binary = open(os.path.join(tmp, "surface.ply"), "rb").read()
    obj_text = open(os.path.join(tmp, "surface.obj")).read()
    nv = geometry.GetNumberOfPoints()
    bad = {
        "empty.stl": b"",
        "garbage.stl": b"solid broken\n  facet normal 0 0 1\n    outer loop\n      vertex 1 2\n",
        "truncated.stl": stl_binary[: len(stl_binary) // 2 + 7],
        "empty.obj": b"",
        "missing_vertex.obj": b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 3 99\n",
        "nan.obj": b"v 0 0 0\nv nan 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 3 4\n",
        "no_faces.obj": b"v 0 0 0\nv 1 0 0\nv 0 1 0\n",
        "garbage.ply": b"ply\nformat ascii 1.0\nelement vertex 3\nproperty floot x\nend_header\n1 2 3\n",
        "truncated.ply": ply_binary[: len(ply_binary) // 2],
        "truncated_ascii.ply": ply_ascii[: len(ply_ascii) // 2],  # vtkPLYReader aborts on it
        "no_y_z.ply": b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nelement face 1\n"
                      b"property list uchar int vertex_indices\nend_header\n1\n2\n3\n3 0 1 2\n",
        "missing_vertex.ply": b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                              b"property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                              b"end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n",
        "not_xml.vtp": b"<VTKFile type=\"PolyData\"><PolyData><Piece NumberOfPoints=\"3\"",
        "not_polydata.vtk": b"# vtk DataFile Version 3.0\nx\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 2\n"
                            b"ORIGIN 0 0 0\nSPACING 1 1 1\nPOINT_DATA 8\nSCALARS s float\nLOOKUP_TABLE default\n"
                            b"0 0 0 0 0 0 0 0\n",
    }
    check("f " in obj_text and obj_text.count("\nv ") + obj_text.startswith("v ") >= nv - 1,
          "the OBJ writer wrote vertices and faces (the malformed variants are built the same way)")
    for name, data in bad.items():
        path = os.path.join(tmp, name)
        open(path, "wb").write(data)
        back, err = read(path)
        lines = [l for l in err.splitlines() if "vtkTubeMapSurfaceReader (0x" in l and name in l]
        check(back.GetNumberOfPoints() == 0 and lines,
              "%s refused with an error naming the file: %s"
              % (name, lines[0].split("): ", 1)[-1].strip() if lines else "(none in %r)" % err[-300:]))
    # Non-finite coordinates in VTK XML. With an infinity in binary data VTK's own reader
    # reports an error (it cannot parse the "Infinity" of the array's range information) but
    # reads the points: the refusal must still name the point, as for NaN, not call the file
    # unparsable. (An infinity in ASCII data is not read by VTK at all: checked below.)
    for value, mode in ((float("inf"), "binary"), (-float("inf"), "binary"), (float("nan"), "ascii"),
                        (float("nan"), "binary")):
        pts = vtk.vtkPoints()
        pts.DeepCopy(geometry.GetPoints())
        p = list(pts.GetPoint(7))
        p[1] = value
        pts.SetPoint(7, p)
        poly = vtk.vtkPolyData()
        poly.SetPoints(pts)
        poly.SetPolys(geometry.GetPolys())
        path = os.path.join(tmp, "nonfinite_%s_%s.vtp" % (str(value).replace("-", "minus"), mode))
        w = vtk.vtkXMLPolyDataWriter()
        w.SetInputData(poly)
        w.SetFileName(path)
        w.SetDataModeToBinary() if mode == "binary" else w.SetDataModeToAscii()
        check(w.Write() == 1, "%s written" % os.path.basename(path))
        back, err = read(path)
        message = reader_message(err)
        check(back.GetNumberOfPoints() == 0 and "point 7 has a non-finite coordinate" in message
              and "could not be parsed" not in err,
              "%s (%s) refused naming point 7: %s" % (os.path.basename(path), value, message))
    # VTK cannot read "-inf" in ASCII XML data (it stops at the points): refused as unparsable,
    # with VTK's reason.
    path = os.path.join(tmp, "nonfinite_ascii_inf.vtp")
    pts = vtk.vtkPoints()
    pts.DeepCopy(geometry.GetPoints())
    pts.SetPoint(7, 0.0, -float("inf"), 0.0)
    poly = vtk.vtkPolyData()
    poly.SetPoints(pts)
    poly.SetPolys(geometry.GetPolys())
    w = vtk.vtkXMLPolyDataWriter()
    w.SetInputData(poly)
    w.SetFileName(path)
    w.SetDataModeToAscii()
    check(w.Write() == 1, "%s written" % os.path.basename(path))
    back, err = read(path)
    message = reader_message(err)
    check(back.GetNumberOfPoints() == 0 and "could not be parsed" in message and "(VTK: " in message,
          "ASCII -inf refused as unparsable with VTK's reason: %s" % message)
    back, err = read(os.path.join(tmp, "surface.xyz"))
    check(back.GetNumberOfPoints() == 0 and "does not exist" in err, "a missing file is refused")
    open(os.path.join(tmp, "surface.xyz"), "w").write("1 2 3\n")
    back, err = read(os.path.join(tmp, "surface.xyz"))
    check(back.GetNumberOfPoints() == 0 and "unknown extension" in err, "an unknown extension is refused")
finally:
    shutil.rmtree(tmp, ignore_errors=True)
