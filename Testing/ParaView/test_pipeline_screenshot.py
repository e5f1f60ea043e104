# tubemap-test: render
"""pvbatch runs the whole pipeline with the plugin's one-step filter: on the coarse phantom
(with its CT: ray cast) and on the real colon (surface + midline: mesh shading; skipped with a
note when /work/shared/data/gca-colon is absent), shows the rendered map with the polyps placed
by the navigation filter in a render view, saves a screenshot and checks it for content. It also
checks that the plugin's filters report progress and honour abort."""
import os
import shutil
import sys
import tempfile

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.util.numpy_support import vtk_to_numpy

LoadPlugin(os.environ["TUBEMAP_PLUGIN"], remote=False, ns=globals())


def check(cond, msg):
    print(("ok: " if cond else "FAIL: ") + msg)
    sys.stdout.flush()
    if not cond:
        sys.exit(1)


BACKGROUND = [0.1, 0.1, 0.12]
# TUBEMAP_SCREENSHOT_DIR keeps the screenshots (scripts/make_doc_images.sh makes the docs' two so).
keep = os.environ.get("TUBEMAP_SCREENSHOT_DIR")
tmp = keep or tempfile.mkdtemp(prefix="tubemap-pv-")
if keep:
    os.makedirs(keep, exist_ok=True)


def count_blobs(mask):
    """Number of 4-connected groups of True pixels (the markers are a few hundred pixels)."""
    seen = set()
    blobs = 0
    h, w = mask.shape
    for start in zip(*mask.nonzero()):
        if start in seen:
            continue
        blobs += 1
        seen.add(start)
        stack = [start]
        while stack:
            y, x = stack.pop()
            for q in ((y + 1, x), (y - 1, x), (y, x + 1), (y, x - 1)):
                if 0 <= q[0] < h and 0 <= q[1] < w and mask[q] and q not in seen:
                    seen.add(q)
                    stack.append(q)
    return blobs


def screenshot(name, image, polyps=None):
    """Shows the rendered map (RGBA, direct colours) in a 2D render view and saves it."""
    view = CreateRenderView()
    view.ViewSize = [900, 700]
    view.OrientationAxesVisibility = 0
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.Background = BACKGROUND
    view.InteractionMode = "2D"
    disp = Show(image, view)
    ColorBy(disp, ("POINTS", "RGBA"))
    disp.MapScalars = 0  # the ray caster's colours as they are
    if polyps is not None:
        # Sphere glyphs (10 mm), not points rendered as spheres: with those one of the three
        # polyps' markers was missing from the screenshot (and from docs/images).
        glyph = Glyph(Input=polyps, GlyphType="Sphere")
        glyph.OrientationArray = ["POINTS", "No orientation array"]
        glyph.ScaleArray = ["POINTS", "No scale array"]
        glyph.ScaleFactor = 10.0
        glyph.GlyphMode = "All Points"
        pd = Show(glyph, view)
        pd.ColorArrayName = ["POINTS", ""]  # solid colour
        pd.AmbientColor = pd.DiffuseColor = [1.0, 0.9, 0.1]
    ResetCamera(view)
    png = os.path.join(tmp, name + ".png")
    SaveScreenshot(png, view, ImageResolution=[900, 700])
    r = vtkPNGReader()
    r.SetFileName(png)
    r.Update()
    img = r.GetOutput()
    w, h = img.GetDimensions()[:2]
    px = vtk_to_numpy(img.GetPointData().GetScalars())[:, :3].astype(float)
    bg = [255 * c for c in BACKGROUND]
    content = (abs(px - bg).max(axis=1) > 12)
    frac = content.mean()
    wall = px[content]
    reddish = (wall[:, 0] > wall[:, 2] + 20).mean() if len(wall) else 0
    check((w, h) == (900, 700), "%s: screenshot is 900x700 (%dx%d)" % (name, w, h))
    check(frac > 0.04, "%s: %.1f %% of the screenshot shows the map" % (name, 100 * frac))
    check(reddish > 0.5, "%s: the map is wall-coloured (%.0f %% reddish)" % (name, 100 * reddish))
    if polyps is not None:
        yellow = (px[:, 0] > 200) & (px[:, 1] > 180) & (px[:, 2] < 90)
        markers = count_blobs(yellow.reshape(h, w))
        expected = servermanager.Fetch(polyps).GetNumberOfPoints()
        check(markers == expected, "%s: each polyp's marker is drawn on the map (%d yellow blobs, %d "
              "polyps, %d yellow pixels)" % (name, markers, expected, yellow.sum()))
    Delete(view)
    return png


def figures(proxy):
    m = servermanager.Fetch(proxy, idx=0)
    fd = m.GetFieldData()
    # Numbers, and Map.Solver, a string array (GetArray would give None for it); the defect
    # arrays (Map.Defects, ...) are empty for a valid map and left out.
    return m, {fd.GetArrayName(i): fd.GetAbstractArray(i).GetVariantValue(0).ToDouble()
               if fd.GetAbstractArray(i).IsNumeric() else fd.GetAbstractArray(i).GetVariantValue(0).ToString()
               for i in range(fd.GetNumberOfArrays()) if fd.GetAbstractArray(i).GetNumberOfValues() > 0}


# --- The phantom with its CT ------------------------------------------------------------------
src = TubeMapColonPhantom(Seed=1, RingSpacing=4.0, VerticesPerRing=32, GenerateVolume=1, VolumeSpacing=1.5)
cpm = TubeMapContextPreservingMap(Input=OutputPort(src, 0), Centerline=OutputPort(src, 1),
                                  ViewSource=OutputPort(src, 3), ViewMode=4)
progress = []
algo = cpm.GetClientSideObject()
algo.AddObserver("ProgressEvent", lambda o, e: progress.append(o.GetProgress()))
cpm.UpdatePipeline()
back = [(a, b) for a, b in zip(progress, progress[1:]) if b < a]
check(len(progress) >= 20 and progress[0] == 0.0 and progress[-1] == 1.0,
      "the one-step filter reports progress (%d events from 0 to 1)" % len(progress))
# Known gap (conformal part): MapSurfaceToTarget's progress steps back twice by about 0.06 on
# this input; bounded here so that it shows when it changes.
check(len(back) <= 2 and all(a - b < 0.1 for a, b in back),
      "progress steps back at most twice, by < 0.1 (%s)" % ["%.3f->%.3f" % ab for ab in back])
m, fig = figures(cpm)
check(m.GetNumberOfCells() > 10000, "phantom map: %d triangles" % m.GetNumberOfCells())
check(fig.get("Map.Valid") == 1.0, "phantom map: Map.Valid %r (1 expected)" % fig.get("Map.Valid"))
check(fig["Map.FlippedTriangles"] == 0,
      "phantom map: %d flipped triangles (0 expected)" % fig["Map.FlippedTriangles"])
check(fig.get("Map.Solver") in ("cholmod", "ldlt"),
      "phantom map: the solver used is in the field data (%r)" % fig.get("Map.Solver"))
check(abs(fig["Map.SkeletonLength2D"] - fig["Map.SkeletonLength3D"]) < 1e-6 * fig["Map.SkeletonLength3D"],
      "phantom map: the 2D skeleton keeps the 3D length")
ray = TubeMapMapRayCasterCPU(Input=OutputPort(cpm, 0), Volume=OutputPort(src, 3), LongerSidePixels=512)
nav = TubeMapMapNavigation(Input=OutputPort(cpm, 0), Points=OutputPort(src, 2), Mode=0)
nav.UpdatePipeline()
n = servermanager.Fetch(nav)
valid = n.GetPointData().GetArray("NavigationValid")
check(n.GetNumberOfPoints() == 3 and all(valid.GetValue(i) == 1 for i in range(3)),
      "the navigation filter places the 3 polyps on the map")
# Lift the markers above the image plane so the view shows them on top.
lifted = Transform(Input=nav)
lifted.Transform.Translate = [0, 0, 1]
screenshot("phantom", ray, lifted)

# Abort: the ray caster stops on the first progress event and leaves an empty image.
ray2 = TubeMapMapRayCasterCPU(Input=OutputPort(cpm, 0), Volume=OutputPort(src, 3), LongerSidePixels=256)
rc = ray2.GetClientSideObject()
rc.AddObserver("ProgressEvent", lambda o, e: o.SetAbortExecute(1))
ray2.UpdatePipeline()
check(rc.GetOutput().GetNumberOfPoints() == 0, "an aborted ray cast leaves an empty image")

# --- The real colon -------------------------------------------------------------------------
colon = os.path.join(os.environ.get("TUBEMAP_DATA_DIR", ""), "gca-colon")
surface_file = os.path.join(colon, "large_intestine_100k.vtk")
if not os.path.exists(surface_file):
    print("SKIP: real colon not found at %s (the phantom part passed)" % colon)
    if not keep:
        shutil.rmtree(tmp, ignore_errors=True)
    sys.exit(77)
surface = LegacyVTKReader(FileNames=[surface_file])
midline = TubeMapMidlineJSONReader(FileName=os.path.join(colon, "large_intestine_path.json"))
cpm2 = TubeMapContextPreservingMap(Input=surface, Centerline=midline)
cpm2.UpdatePipeline()
m2, fig2 = figures(cpm2)
check(m2.GetNumberOfCells() > 90000, "real colon map: %d triangles" % m2.GetNumberOfCells())
check(fig2["Map.InputGenus"] == 1 and fig2["Map.RepairHandles"] >= 1, "real colon: the genus-1 input was repaired")
check(fig2.get("Map.Valid") == 1.0, "real colon map: Map.Valid %r (1 expected)" % fig2.get("Map.Valid"))
check(fig2["Map.FlippedTriangles"] == 0,
      "real colon map: %d flipped triangles (0 expected)" % fig2["Map.FlippedTriangles"])
ray3 = TubeMapMapRayCasterCPU(Input=OutputPort(cpm2, 0), Mode=2, LongerSidePixels=768)
screenshot("real_colon", ray3)
print("screenshots in %s" % tmp)
if not keep:
    shutil.rmtree(tmp, ignore_errors=True)
