"""The phantom: surface closed, manifold, one component, genus 0; centerline inside it;
1.2-1.6 m long with radius 12-35 mm; each polyp bump present in the volume at its recorded
centre (tissue there, air without the polyps); deterministic for a seed; bad arguments refused."""
import subprocess
import tempfile
import os

import vtk
import tubemap
from tubemap_testing import ErrorCapture, check


def make(seed=2, polyps=(4.0, 6.0, 10.0), volume=True, spacing=1.0):
    s = tubemap.vtkTubeMapColonPhantomSource()
    s.SetSeed(seed)
    s.RemoveAllPolypDiameters()
    for d in polyps:
        s.AddPolypDiameter(d)
    s.SetGenerateVolume(volume)
    s.SetVolumeSpacing(spacing)
    s.SetNoiseSigma(0.0)
    s.Update()
    return s


src = make()
surface = src.GetSurface()
edges = vtk.vtkFeatureEdges()
edges.SetInputData(surface)
edges.BoundaryEdgesOn(); edges.NonManifoldEdgesOff(); edges.FeatureEdgesOff(); edges.ManifoldEdgesOff()
edges.Update()
check(edges.GetOutput().GetNumberOfCells() == 0, "surface has no boundary edge (closed)")
edges.BoundaryEdgesOff(); edges.NonManifoldEdgesOn(); edges.Update()
check(edges.GetOutput().GetNumberOfCells() == 0, "surface has no non-manifold edge")
ext = vtk.vtkExtractEdges()
ext.SetInputData(surface); ext.Update()
V, E, F = surface.GetNumberOfPoints(), ext.GetOutput().GetNumberOfCells(), surface.GetNumberOfCells()
check(V - E + F == 2, "Euler characteristic V-E+F = %d - %d + %d = 2 (genus 0)" % (V, E, F))
conn = vtk.vtkPolyDataConnectivityFilter()
conn.SetInputData(surface); conn.SetExtractionModeToAllRegions(); conn.Update()
check(conn.GetNumberOfExtractedRegions() == 1, "one connected component")
mass = vtk.vtkMassProperties(); mass.SetInputData(surface); mass.Update()
check(mass.GetVolume() > 0, "positive enclosed volume (%.0f mm^3)" % mass.GetVolume())

cl = src.GetCenterline()
length = sum(((vtk.vtkMath.Distance2BetweenPoints(cl.GetPoint(i), cl.GetPoint(i + 1))) ** 0.5)
             for i in range(cl.GetNumberOfPoints() - 1))
check(1200 <= length <= 1600, "centerline length %.1f mm in [1200, 1600]" % length)
rmin, rmax = cl.GetPointData().GetArray("Radius").GetRange()
check(12 <= rmin and rmax <= 35, "radius %.1f..%.1f mm within [12, 35]" % (rmin, rmax))
enc = vtk.vtkSelectEnclosedPoints()
enc.SetInputData(cl); enc.SetSurfaceData(surface); enc.SetTolerance(1e-6); enc.Update()
inside = sum(enc.IsInside(i) for i in range(cl.GetNumberOfPoints()))
check(inside == cl.GetNumberOfPoints(), "all %d centerline points inside the surface (%d)"
      % (cl.GetNumberOfPoints(), inside))

vol = src.GetVolume()
plain = make(polyps=()).GetVolume()
probe_pts = src.GetPolyps()
check(probe_pts.GetNumberOfPoints() == 3, "three polyps recorded")


def hu_at(image, p):
    probe = vtk.vtkProbeFilter()
    pts = vtk.vtkPolyData(); points = vtk.vtkPoints(); points.InsertNextPoint(p); pts.SetPoints(points)
    probe.SetInputData(pts); probe.SetSourceData(image); probe.Update()
    return probe.GetOutput().GetPointData().GetScalars().GetValue(0)


for i in range(3):
    p = probe_pts.GetPoint(i)
    d = probe_pts.GetPointData().GetArray("PolypDiameter").GetValue(i)
    a, b = hu_at(vol, p), hu_at(plain, p)
    check(a > -200 and b < -800, "polyp %g mm: %.0f HU with it, %.0f HU without" % (d, a, b))

again = make(volume=False)
same = all(again.GetSurface().GetPoint(i) == surface.GetPoint(i) for i in range(0, V, 97))
check(same and again.GetSurface().GetNumberOfCells() == F, "same seed, same surface")
other = make(seed=3, volume=False)
check(other.GetSurface().GetPoint(V // 2) != surface.GetPoint(V // 2), "another seed, another phantom")

errors = ErrorCapture()
bad = tubemap.vtkTubeMapColonPhantomSource()
bad.RemoveAllPolypDiameters(); bad.AddPolypDiameter(-3.0); bad.GenerateVolumeOff(); bad.Update()
check(bad.GetSurface().GetNumberOfPoints() == 0 and "olyp" in errors.text(),
      "a negative polyp diameter is refused with a message naming it")

tool = os.path.join(os.environ["TUBEMAP_BIN"], "tubemap")
with tempfile.TemporaryDirectory() as tmp:
    for argv, what in ((["--spacing", "-1"], "negative spacing"), (["--position", "XYZ"], "unknown position"),
                       (["--polyps", "4,abc"], "malformed polyp list"), (["--frobnicate"], "unknown option")):
        res = subprocess.run([tool, "phantom", "--out", tmp] + argv, capture_output=True, text=True)
        lines = [l for l in res.stderr.splitlines() if l.strip()]
        check(res.returncode == 2 and len(lines) == 1 and lines[0].startswith("tubemap: error:"),
              "tubemap phantom %s: exit 2 and one line (%r)" % (what, res.stderr.strip()))
    res = subprocess.run([tool, "phantom", "--out", tmp, "--spacing", "3", "--quiet", "--seed", "4"],
                         capture_output=True, text=True)
    check(res.returncode == 0, "tubemap phantom runs (%s)" % res.stderr.strip())
    names = sorted(os.listdir(tmp))
    check(names == ["centerline.vtp", "dicom", "polyps.csv", "surface.vtp"], "outputs written: %s" % names)
    rows = open(os.path.join(tmp, "polyps.csv")).read().split()
    check(rows[0] == "id,diameter_mm,x,y,z" and len(rows) == 4, "polyps.csv has a header and three rows")
