"""The section-5 step filters refuse what is not theirs with one clear error naming the problem
(and which output to connect) and empty outputs, never a crash or a silent wrong map: a closed
mesh where a sliced disk is expected, a surface without phi1, a mesh where the boundary
polygon is expected, outputs of two different pipelines mixed (phantoms of different seeds),
missing inputs, an unknown solver, a centerline that does not belong to the surface, a ribbon
width factor outside [1, pi] (boundary placement, layout, one-step map); the
correspondence, radius, frame and defect steps given what is not theirs; and an abort request
leaves empty outputs. Each refusal is
quick (the error comes before any solve)."""
import os
import sys

import vtk
import tubemap

from tubemap_testing import ErrorCapture, check, phantom_source

sys.path.insert(0, os.path.join(os.environ["TUBEMAP_SOURCE_DIR"], "Examples", "Python"))
import step_by_step  # noqa: E402

errors = ErrorCapture()


def message(err):
    lines = [l for l in err.splitlines() if "vtkTubeMap" in l and "): " in l]
    return lines[0].split("): ", 1)[1] if lines else err.strip()[:200]


def refuses(alg, phrase, what, ports=(0,)):
    errors.clear()
    ok = alg.GetExecutive().Update()
    err = errors.text()
    empty = all(alg.GetOutputDataObject(p).GetNumberOfPoints() == 0 for p in ports)
    check(ok == 0 and empty and phrase in err,
          "%s: refused with '%s' and empty outputs (%r)" % (what, phrase, message(err)))


def phantom(seed):
    p = phantom_source(Seed=seed, GenerateVolume=False)
    return p


a = phantom(1)
chain = step_by_step.build_chain(a.GetOutputPort(a.SurfacePort), a.GetOutputPort(a.CenterlinePort))
check(chain["cameras"].GetExecutive().Update() == 1, "the phantom's chain runs")
b = phantom(2)
other = step_by_step.build_chain(b.GetOutputPort(b.SurfacePort), b.GetOutputPort(b.CenterlinePort))
check(other["cameras"].GetExecutive().Update() == 1, "a second phantom's chain runs")

f = tubemap.vtkTubeMapSurfaceRicciFlow()
f.SetInputConnection(a.GetOutputPort(a.SurfacePort))
refuses(f, "BoundaryLoop", "Ricci flow of the closed mesh", (0, 1))

f = tubemap.vtkTubeMapSurfaceRicciFlow()
f.SetInputConnection(chain["slicing"].GetOutputPort())
f.SetSolver("no-such-solver")
refuses(f, "no-such-solver", "an unknown solver", (0, 1))

t = tubemap.vtkTubeMapTargetTriangulation()
t.SetInputConnection(a.GetOutputPort(a.SurfacePort))
refuses(t, "boundary polygon", "triangulation of a mesh instead of the polygon")

t = tubemap.vtkTubeMapTargetRicciFlow()
t.SetInputConnection(chain["slicing"].GetOutputPort())
refuses(t, "vtkTubeMapTargetTriangulation", "target flow of the sliced disk", (0, 1))

h = tubemap.vtkTubeMapHarmonicRectangleMap()
h.SetInputConnection(0, chain["ricci_target"].GetOutputPort(0))
h.SetInputConnection(1, chain["slicing"].GetOutputPort())
refuses(h, "RectangleCoordinates", "harmonic map with a surface without phi1", (0, 1))

h = tubemap.vtkTubeMapHarmonicRectangleMap()
h.SetInputConnection(0, chain["ricci_target"].GetOutputPort(0))
h.SetInputConnection(1, other["ricci_surface"].GetOutputPort(0))
refuses(h, "one to one", "harmonic map mixing two pipelines", (0, 1))

c = tubemap.vtkTubeMapMapComposition()
c.SetInputConnection(0, other["ricci_surface"].GetOutputPort(0))
c.SetInputConnection(1, chain["harmonic"].GetOutputPort(0))
refuses(c, "one to one", "composition mixing two pipelines")

c = tubemap.vtkTubeMapMapComposition()
c.SetInputConnection(0, chain["ricci_surface"].GetOutputPort(0))
c.SetInputConnection(1, chain["ricci_target"].GetOutputPort(0))
refuses(c, "DeformedRectangleCoordinates", "composition with the undeformed target")

m = tubemap.vtkTubeMapMapCameras()
m.SetInputConnection(0, chain["composition"].GetOutputPort())
m.SetInputConnection(1, other["boundary"].GetOutputPort(2))
m.SetInputConnection(2, other["boundary"].GetOutputPort(1))
refuses(m, "same pipeline", "cameras mixing two pipelines", (0, 1))

m = tubemap.vtkTubeMapMapCameras()
m.SetInputConnection(0, chain["composition"].GetOutputPort())
m.SetInputConnection(1, chain["layout"].GetOutputPort(1))
m.SetInputConnection(2, chain["boundary"].GetOutputPort(1))
refuses(m, "EstimatedRadius", "cameras given the layout's centerline instead of the boundary's skeleton", (0, 1))

r = tubemap.vtkTubeMapCenterlineRadius()
r.SetInputConnection(0, a.GetOutputPort(a.SurfacePort))
refuses(r, "0 connections", "centerline radius without a centerline (VTK's executive names the port)")

# The centerline step refuses a centerline that does not belong to the surface, as the one-step
# filter does: in metres beside a mesh in mm, moved out of the surface.
for what, transform, phrase in (("in metres", (0.001, (0, 0, 0)), "units"),
                                ("moved 300 mm out of the surface", (1.0, (300, 0, 0)), "outside")):
    t = vtk.vtkTransform()
    t.Translate(*transform[1])
    t.Scale(transform[0], transform[0], transform[0])
    moved = vtk.vtkTransformPolyDataFilter()
    moved.SetTransform(t)
    moved.SetInputConnection(a.GetOutputPort(a.CenterlinePort))
    fit = tubemap.vtkTubeMapCenterlineFit()
    fit.SetInputConnection(0, chain["repair"].GetOutputPort())
    fit.SetInputConnection(1, moved.GetOutputPort())
    refuses(fit, phrase, "centerline fit of a centerline %s" % what)

# The steps added for the chain to be the one-step map: correspondence, radius, frame, defects.
k = tubemap.vtkTubeMapSkeletalCorrespondence()
k.SetInputConnection(0, a.GetOutputPort(a.SurfacePort))
k.SetInputConnection(1, chain["layout"].GetOutputPort(1))
refuses(k, "not a sliced disk", "correspondence of the closed mesh instead of the sliced disk")

k = tubemap.vtkTubeMapSkeletonRadius()
k.SetInputConnection(0, chain["slicing"].GetOutputPort())
k.SetInputConnection(1, chain["layout"].GetOutputPort(1))
refuses(k, "no skeletal correspondence", "skeleton radius of a disk without its correspondence")

k = tubemap.vtkTubeMapSkeletonRadius()
k.SetInputConnection(0, chain["correspondence"].GetOutputPort())
k.SetInputConnection(1, other["layout"].GetOutputPort(1))
other["layout"].Update()
check(other["layout"].GetOutput(1).GetNumberOfPoints() != chain["layout"].GetOutput(1).GetNumberOfPoints(),
      "the two phantoms' resampled centerlines differ in size (the mix below is detectable)")
refuses(k, "connect the same 3D centerline", "skeleton radius on another pipeline's centerline")

k = tubemap.vtkTubeMapBoundaryPlacement()
k.SetInputConnection(0, chain["correspondence"].GetOutputPort())
k.SetInputConnection(1, other["layout"].GetOutputPort(1))
k.SetInputConnection(2, other["layout"].GetOutputPort(0))
refuses(k, "connect the same 3D centerline", "boundary placement given another pipeline's correspondence", (0, 1, 2))

# Issue 21: a ribbon width factor outside [1, pi] is an error in the three filters that take it
# (not clamped: another map than the one asked for would be silently wrong).
for width in (0.5, 3.2):
    k = tubemap.vtkTubeMapBoundaryPlacement()
    k.SetInputConnection(0, chain["correspondence"].GetOutputPort())
    k.SetInputConnection(1, chain["layout"].GetOutputPort(1))
    k.SetInputConnection(2, chain["layout"].GetOutputPort(0))
    k.SetRibbonWidthFactor(width)
    refuses(k, "ribbon width factor must be in [1, pi]", "boundary placement, ribbon width %g" % width, (0, 1, 2))
    k = tubemap.vtkTubeMapSkeletonLayout()
    k.SetInputConnection(a.GetOutputPort(a.CenterlinePort))
    k.SetRibbonWidthFactor(width)
    refuses(k, "ribbon width factor must be in [1, pi]", "skeleton layout, ribbon width %g" % width, (0, 1, 2))
    k = tubemap.vtkTubeMapContextPreservingMap()
    k.SetInputConnection(0, a.GetOutputPort(a.SurfacePort))
    k.SetInputConnection(1, a.GetOutputPort(a.CenterlinePort))
    k.SetRibbonWidthFactor(width)
    refuses(k, "ribbon width factor must be in [1, pi]", "one-step map, ribbon width %g" % width, tuple(range(7)))

# The bound of the boundary's slide (tubemapBoundarySlide.h) is >= 0 local radii, not clamped.
for bound in (-1.0, float("nan")):
    k = tubemap.vtkTubeMapContextPreservingMap()
    k.SetInputConnection(0, a.GetOutputPort(a.SurfacePort))
    k.SetInputConnection(1, a.GetOutputPort(a.CenterlinePort))
    k.SetBoundarySlide(bound)
    refuses(k, "boundary slide must be finite and >= 0", "one-step map, boundary slide %g" % bound, tuple(range(7)))

k = tubemap.vtkTubeMapInputFrame()
k.SetInputConnection(0, a.GetOutputPort(a.SurfacePort))
t = vtk.vtkTransform()
t.Scale(0.001, 0.001, 0.001)
metres = vtk.vtkTransformPolyDataFilter()
metres.SetTransform(t)
metres.SetInputConnection(a.GetOutputPort(a.CenterlinePort))
k.SetInputConnection(1, metres.GetOutputPort())
refuses(k, "units", "input frame of a centerline in metres beside a mesh in mm", (0, 1))

k = tubemap.vtkTubeMapOutputFrame()
k.SetInputConnection(0, chain["cameras"].GetOutputPort(0))
k.SetInputConnection(1, a.GetOutputPort(a.CenterlinePort))  # no Frame.* field data
refuses(k, "vtkTubeMapInputFrame", "output frame without a frame")

k = tubemap.vtkTubeMapMapDefects()
k.SetInputConnection(0, chain["cameras"].GetOutputPort(0))
k.SetInputConnection(1, chain["layout"].GetOutputPort(0))
k.SetInputConnection(2, chain["layout"].GetOutputPort(0))
k.SetInputConnection(3, chain["harmonic"].GetOutputPort(0))
refuses(k, "boundary polygon", "map defects given the skeleton where the boundary polygon belongs")

# Abort: the flow is asked to stop at its first progress report; the outputs are empty and the
# pipeline is not left half-computed.
f = tubemap.vtkTubeMapSurfaceRicciFlow()
f.SetInputConnection(chain["slicing"].GetOutputPort())
f.AddObserver(vtk.vtkCommand.ProgressEvent, lambda obj, ev: obj.SetAbortExecute(1))
errors.clear()
f.Update()
check(f.GetOutput(0).GetNumberOfPoints() == 0 and f.GetOutput(1).GetNumberOfPoints() == 0,
      "an aborted Ricci flow leaves empty outputs")
