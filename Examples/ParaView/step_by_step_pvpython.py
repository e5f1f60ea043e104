"""The context preserving map step by step in ParaView's Python (pvpython or pvbatch): the
pipeline of one TubeMap filter per step of the paper, as a ParaView user builds it in the GUI,
and a picture of six intermediates side by side.

    pvpython Examples/ParaView/step_by_step_pvpython.py --plugin PATH/TubeMap.so --out steps.png
    pvpython ... --mesh large_intestine_100k.vtk --midline large_intestine_path.json --out colon-steps.png
    pvpython ... --out steps.png --each DIR      # and each intermediate as its own picture

Without --mesh/--midline it uses the synthetic phantom (4 mm rings, 32 vertices per ring).
The picture, left to right and top to bottom: the sliced surface S1 (coloured by side of the cut),
its rectangle D1 = phi1(S1) (the paper's Figure 9; y stretched to read as a rectangle), the
boundary polygon with the 2D skeleton, the target triangulation S2, its rectangle D2 = phi2(S2)
(y stretched too), and the map f(S1) coloured by the conformal distortion (blue 1, red twice
the mean excess). The same chain's map equals the one-step TubeMap Context Preserving Map's
bit for bit (Testing/ParaView/test_step_filters_chain.py). --plugin defaults to $TUBEMAP_PLUGIN.
With --each, also one picture per intermediate and one of the cameras (section 5.3): the
surface with each vertex's camera position, coloured by its skeleton parameter.
"""
import argparse
import os
import sys

from paraview.simple import *  # noqa: F401,F403

ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
ap.add_argument("--plugin", default=os.environ.get("TUBEMAP_PLUGIN"), help="path of TubeMap.so")
ap.add_argument("--mesh", help="closed surface (.vtp .vtk .stl .obj .ply)")
ap.add_argument("--midline", help="its centerline: a GCA midline JSON or a polyline file")
ap.add_argument("--out", default="steps.png", help="picture to write")
ap.add_argument("--each", metavar="DIR", help="also write each intermediate as its own 600 x 400 picture into DIR "
                "(steps-sliced-disk, -surface-rectangle, -boundary-polygon, -target-triangulation, "
                "-target-rectangle, -map, -cameras .png)")
args = ap.parse_args()
if not args.plugin:
    sys.exit("step_by_step_pvpython: give --plugin or set TUBEMAP_PLUGIN")
if bool(args.mesh) != bool(args.midline):
    sys.exit("step_by_step_pvpython: --mesh and --midline go together")
LoadPlugin(args.plugin, remote=False, ns=globals())

if args.mesh:
    surface = TubeMapSurfaceReader(FileName=args.mesh)
    centerline = (TubeMapMidlineJSONReader(FileName=args.midline) if args.midline.endswith(".json")
                  else TubeMapSurfaceReader(FileName=args.midline))
else:
    phantom = TubeMapColonPhantom(Seed=1, RingSpacing=4.0, VerticesPerRing=32, GenerateVolume=0)
    surface, centerline = OutputPort(phantom, 0), OutputPort(phantom, 1)

# Sections 3-4.
validation = TubeMapMeshValidation(Input=surface, RepairNonManifold=1)
repair = TubeMapLongEdgeRefinement(Input=TubeMapTopologyRepair(Input=validation))
fit = TubeMapCenterlineFit(Input=repair, Centerline=centerline)
radius = TubeMapCenterlineRadius(Input=repair, Centerline=fit)
layout2d = TubeMapSkeletonLayout(Input=radius)
slicing = TubeMapSurfaceSlicing(Input=repair, Centerline=OutputPort(layout2d, 1))
correspondence = TubeMapSkeletalCorrespondence(Input=slicing, Centerline3D=OutputPort(layout2d, 1))
skeleton_radius = TubeMapSkeletonRadius(Input=correspondence, Centerline3D=OutputPort(layout2d, 1))
boundary = TubeMapBoundaryPlacement(Input=correspondence, Centerline3D=skeleton_radius,
                                    Skeleton2D=OutputPort(layout2d, 0))
# Section 5: phi1 from the slicing (a boundary change then leaves it alone), S2 and phi2 from the
# boundary polygon, h, the composition and the cameras.
phi1 = TubeMapSurfaceRicciFlow(Input=slicing)
target = TubeMapTargetTriangulation(Input=OutputPort(boundary, 1))
phi2 = TubeMapTargetRicciFlow(Input=target)
h = TubeMapHarmonicRectangleMap(Input=OutputPort(phi2, 0), Surface=OutputPort(phi1, 0))
f = TubeMapMapComposition(Input=OutputPort(phi1, 0), Target=OutputPort(h, 0))
cameras = TubeMapMapCameras(Input=f, Skeleton=OutputPort(boundary, 2), Boundary=OutputPort(boundary, 1))
cameras.UpdatePipeline()
print("map: %d triangles" % cameras.GetDataInformation().GetNumberOfCells())

# Six views in a 3 x 2 grid (cells of the layout's binary split tree).
grid = CreateLayout("TubeMap steps")
grid.SplitHorizontal(0, 1.0 / 3.0)
grid.SplitHorizontal(2, 0.5)
cells = []
for c in (1, 5, 6):
    grid.SplitVertical(c, 0.5)
    cells += [2 * c + 1, 2 * c + 2]
views = []
for cell in (cells[0], cells[2], cells[4], cells[1], cells[3], cells[5]):  # row by row
    v = CreateRenderView()
    v.OrientationAxesVisibility = 0
    if hasattr(v, "UseColorPaletteForBackground"):
        v.UseColorPaletteForBackground = 0
    v.Background = [1.0, 1.0, 1.0]
    AssignViewToLayout(view=v, layout=grid, hint=cell)
    views.append(v)


def show(source, view, colour=None, wire=False, solid=(0.55, 0.6, 0.7)):
    d = Show(source, view)
    if colour:
        ColorBy(d, colour)
        d.RescaleTransferFunctionToDataRange(True, False)
    else:
        d.ColorArrayName = ["POINTS", ""]
        d.DiffuseColor = d.AmbientColor = list(solid)
    if wire:
        d.SetRepresentationType("Surface With Edges")
        d.EdgeColor = [0.15, 0.15, 0.2]
    return d


from paraview import servermanager  # noqa: E402


def stretch(display, proxy):
    """Stretches a thin rectangle's y so that it reads as a rectangle (about 1 : 4)."""
    b = proxy.GetDataInformation().GetBounds()
    k = max(1.0, 0.25 * (b[1] - b[0]) / max(1e-9, b[3] - b[2]))
    display.Scale = [1.0, k, 1.0]
    return k


show(slicing, views[0], ("POINTS", "SideLabel"))
k1 = stretch(show(OutputPort(phi1, 1), views[1], solid=(0.45, 0.55, 0.8)), OutputPort(phi1, 1))
poly = show(OutputPort(boundary, 1), views[2], solid=(0.1, 0.1, 0.1))
poly.SetRepresentationType("Wireframe")
sk = show(OutputPort(boundary, 2), views[2], solid=(0.8, 0.1, 0.1))
sk.LineWidth = 2
show(target, views[3], wire=True, solid=(0.85, 0.88, 0.95))
k2 = stretch(show(OutputPort(phi2, 1), views[4], wire=True, solid=(0.85, 0.88, 0.95)), OutputPort(phi2, 1))
m = show(OutputPort(cameras, 0), views[5], ("CELLS", "ConformalDistortion"))
lut = GetColorTransferFunction("ConformalDistortion")
mean = cameras.FieldData["Composition.DistortionMean"].GetRange()[0]
lut.RescaleTransferFunction(1.0, 2.0 * mean - 1.0)  # symmetric around the area-weighted mean
print("D1 and D2 drawn with y stretched %.0f x and %.0f x" % (k1, k2))
views[0].CameraPosition, views[0].CameraFocalPoint, views[0].CameraViewUp = [0, -1, 0], [0, 0, 0], [0, 0, 1]
for v in views[1:]:
    v.InteractionMode = "2D"
for v in views:
    ResetCamera(v)
SaveScreenshot(args.out, grid, ImageResolution=[1500, 800])
print("wrote %s" % args.out)

if args.each:
    # Each intermediate alone, in the order of the chain, and the cameras (section 5.3): the
    # sliced surface in grey with every vertex's camera (Map Cameras' CameraPosition, moved there
    # by a Calculator) coloured by its skeleton parameter.
    os.makedirs(args.each, exist_ok=True)
    names = ["steps-sliced-disk.png", "steps-surface-rectangle.png", "steps-boundary-polygon.png",
             "steps-target-triangulation.png", "steps-target-rectangle.png", "steps-map.png"]
    for v, name in zip(views, names):
        path = os.path.join(args.each, name)
        SaveScreenshot(path, v, ImageResolution=[600, 400])
        print("wrote %s" % path)
    cams = CreateRenderView()
    cams.OrientationAxesVisibility = 0
    if hasattr(cams, "UseColorPaletteForBackground"):
        cams.UseColorPaletteForBackground = 0
    cams.Background = [1.0, 1.0, 1.0]
    wall = show(slicing, cams, solid=(0.75, 0.75, 0.78))
    wall.Opacity = 0.25
    at = Calculator(Input=OutputPort(cameras, 0), ResultArrayName="Camera", Function="CameraPosition")
    at.CoordinateResults = 1
    dots = show(at, cams, ("POINTS", "SkeletonParameter"))
    dots.SetRepresentationType("Points")
    dots.PointSize = 3
    cams.CameraPosition, cams.CameraFocalPoint, cams.CameraViewUp = [0, -1, 0], [0, 0, 0], [0, 0, 1]
    ResetCamera(cams)
    path = os.path.join(args.each, "steps-cameras.png")
    SaveScreenshot(path, cams, ImageResolution=[600, 400])
    print("wrote %s" % path)
