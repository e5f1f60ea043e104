"""CT to mesh and centerline on the phantom: the segmentation matches the ground truth (Dice >= 0.95
against the voxels below -500 HU of the noise-free volume), the centerline follows the true one
(mean <= 1.5 mm, max <= 5 mm, a radius left out at each end) with a plausible Radius, and the
surface is one closed, manifold, genus-0 mesh near the true surface with outward normals, from the
mask and from the CT."""
import time

import numpy as np
import vtk
import tubemap
from vtk.util.numpy_support import vtk_to_numpy
from tubemap_testing import check, distances_to_polyline, imaging_chain, phantom_source

SPACING = 1.5


def phantom(noise):
    src = phantom_source(VolumeSpacing=SPACING, NoiseSigma=noise)
    return src


def scalars(image):
    return vtk_to_numpy(image.GetPointData().GetScalars())


def closed_genus(poly):
    """(closed and manifold, genus, components) of a triangle mesh, computed here from scratch."""
    cells = vtk_to_numpy(poly.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    edges = np.sort(np.concatenate([cells[:, [0, 1]], cells[:, [1, 2]], cells[:, [2, 0]]]), axis=1)
    _, counts = np.unique(edges, axis=0, return_counts=True)
    manifold = bool(np.all(counts == 2))
    conn = vtk.vtkPolyDataConnectivityFilter()
    conn.SetInputData(poly)
    conn.SetExtractionModeToAllRegions()
    conn.Update()
    components = conn.GetNumberOfExtractedRegions()
    chi = poly.GetNumberOfPoints() - len(counts) + len(cells)
    return manifold, (2 * components - chi) // 2, components


t0 = time.time()
noisy = phantom(20.0)
truth_src = phantom(0.0)
ct = noisy.GetVolume()
truth = scalars(truth_src.GetVolume()) < -500.0
print("phantom %s at %.1f mm: %.1f s" % (ct.GetDimensions(), SPACING, time.time() - t0))

# --- Segmentation ---------------------------------------------------------------------------
t = time.time()
seg = tubemap.vtkTubeMapLumenSegmentation()
seg.SetInputData(ct)
seg.Update()
mask_image = seg.GetOutput()
mask = scalars(mask_image) != 0
dice = 2.0 * np.count_nonzero(mask & truth) / (np.count_nonzero(mask) + np.count_nonzero(truth))
print("segmentation %.2f s: %s" % (time.time() - t,
      mask_image.GetFieldData().GetAbstractArray("LumenSegmentation.Summary").GetValue(0)))
check(dice >= 0.95, "segmentation Dice %.4f >= 0.95 against the noise-free volume below -500 HU" % dice)
check(mask_image.GetPointData().GetScalars().GetName() == "LumenMask"
      and mask_image.GetScalarType() == vtk.VTK_UNSIGNED_CHAR, "mask is unsigned char 'LumenMask'")
check(set(np.unique(scalars(mask_image)).tolist()) == {0, 1}, "mask values are 0 and 1")
same_grid = (mask_image.GetDimensions() == ct.GetDimensions() and mask_image.GetOrigin() == ct.GetOrigin()
             and mask_image.GetSpacing() == ct.GetSpacing()
             and all(mask_image.GetDirectionMatrix().GetElement(i, j) == ct.GetDirectionMatrix().GetElement(i, j)
                     for i in range(3) for j in range(3)))
check(same_grid, "mask on the CT's grid (dimensions, origin, spacing, direction)")
check(mask_image.GetFieldData().GetArray("ViewRight") is not None, "the view plane passes through")

# --- Centerline -----------------------------------------------------------------------------
t = time.time()
cl = tubemap.vtkTubeMapCenterlineExtraction()
cl.SetInputData(mask_image)
cl.Update()
line = cl.GetOutput()
print("centerline %.2f s: %s" % (time.time() - t,
      line.GetFieldData().GetAbstractArray("CenterlineExtraction.Summary").GetValue(0)))
pts = vtk_to_numpy(line.GetPoints().GetData()).astype(float)
arc = vtk_to_numpy(line.GetPointData().GetArray("ArcLength"))
radius = vtk_to_numpy(line.GetPointData().GetArray("Radius"))
true_line = truth_src.GetCenterline()
tpts = vtk_to_numpy(true_line.GetPoints().GetData()).astype(float)
trad = vtk_to_numpy(true_line.GetPointData().GetArray("Radius"))
check(np.linalg.norm(pts[0] - tpts[0]) < trad[0] + 10.0 and np.linalg.norm(pts[-1] - tpts[-1]) < trad[-1] + 10.0,
      "the centerline runs from the rectum (the lower end) to the cecum, as the true one (ends %.1f and %.1f mm "
      "from the true ends)" % (np.linalg.norm(pts[0] - tpts[0]), np.linalg.norm(pts[-1] - tpts[-1])))
# Leave out about a radius at each end (the path starts on the cap's wall): the true radius at the
# nearer end plus 5 mm.
r_first = trad[0] if np.linalg.norm(pts[0] - tpts[0]) < np.linalg.norm(pts[0] - tpts[-1]) else trad[-1]
r_last = trad[-1] if r_first == trad[0] else trad[0]
inner = (arc > r_first + 5.0) & (arc < arc[-1] - r_last - 5.0)
d = distances_to_polyline(pts[inner], tpts)
check(d.mean() <= 1.5, "centerline mean distance to the true one %.2f mm <= 1.5 mm" % d.mean())
check(d.max() <= 5.0, "centerline max distance to the true one %.2f mm <= 5 mm" % d.max())
back = distances_to_polyline(tpts[(np.arange(len(tpts)) > 30) & (np.arange(len(tpts)) < len(tpts) - 30)], pts)
check(back.max() <= 5.0, "every true centerline point (but the ends) is within 5 mm of the extracted one (%.2f)"
      % back.max())
steps = np.linalg.norm(np.diff(pts, axis=0), axis=1)
check(abs(steps.mean() - 1.0) < 0.01 and steps.max() - steps.min() < 0.01,
      "centerline resampled at 1 mm (mean %.4f, spread %.2g)" % (steps.mean(), steps.max() - steps.min()))
check(np.all(radius > 0) and np.median(radius) > 0.6 * np.median(trad) and np.median(radius) < 1.1 * np.median(trad),
      "Radius median %.1f mm vs the true lumen radius %.1f (folds narrow it)" % (np.median(radius), np.median(trad)))
check(abs(arc[-1] - line.GetFieldData().GetArray("CenterlineExtraction.Length").GetValue(0)) < 1e-9,
      "ArcLength ends at the reported length")
check(line.GetFieldData().GetArray("ViewNormal") is not None, "the view plane reaches the centerline")

# --- Surface --------------------------------------------------------------------------------
true_surface = truth_src.GetSurface()
locator = vtk.vtkCellLocator()
locator.SetDataSet(true_surface)
locator.BuildLocator()


def surface_distances(poly):
    out = np.empty(poly.GetNumberOfPoints())
    closest = [0.0, 0.0, 0.0]
    cell, sub, d2 = vtk.reference(0), vtk.reference(0), vtk.reference(0.0)
    for i in range(poly.GetNumberOfPoints()):
        locator.FindClosestPoint(poly.GetPoint(i), closest, cell, sub, d2)
        out[i] = d2.get() ** 0.5
    return out


for source in ("mask", "CT"):
    t = time.time()
    surf = tubemap.vtkTubeMapLumenSurface()
    surf.SetInputData(mask_image)
    if source == "CT":
        surf.SetIsosurfaceSource(surf.CT)
        surf.SetInputData(1, ct)
    surf.Update()
    mesh = surf.GetOutput()
    fd = mesh.GetFieldData()
    print("surface from the %s %.2f s: %d -> %d faces; %s" % (source, time.time() - t,
          fd.GetArray("LumenSurface.ContourFaces").GetValue(0), mesh.GetNumberOfPolys(),
          fd.GetAbstractArray("LumenSurface.Timing").GetValue(0)))
    manifold, genus, components = closed_genus(mesh)
    check(manifold and genus == 0 and components == 1,
          "%s surface: closed manifold (%s), genus %d, %d component(s)" % (source, manifold, genus, components))
    check(fd.GetArray("LumenSurface.GenusAfter").GetValue(0) == 0, "%s surface: reported genus 0" % source)
    contour = fd.GetArray("LumenSurface.ContourFaces").GetValue(0)
    check(abs(mesh.GetNumberOfPolys() - 0.05 * contour) <= 4, "%s surface: decimated to 5 %% of %d faces (%d)"
          % (source, contour, mesh.GetNumberOfPolys()))
    dist = surface_distances(mesh)
    check(dist.mean() < 0.5 * SPACING and np.percentile(dist, 99) < 2.0 * SPACING,
          "%s surface: mean distance to the true surface %.2f mm, 99th percentile %.2f mm"
          % (source, dist.mean(), np.percentile(dist, 99)))
    # Outward: the normal points away from the nearest true centerline point.
    normals = vtk_to_numpy(mesh.GetPointData().GetNormals())
    mp = vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)
    kd = vtk.vtkKdTreePointLocator()
    kd.SetDataSet(true_line)
    kd.BuildLocator()
    nearest = np.array([tpts[kd.FindClosestPoint(p)] for p in mp])
    outward = np.mean(((mp - nearest) * normals).sum(1) > 0)
    check(outward > 0.99, "%s surface: %.2f %% of the normals point away from the axis" % (source, 100 * outward))

# --- A cropped CT whose extent does not start at 0 and that cuts the colon -----------------------
dims = ct.GetDimensions()
voi = vtk.vtkExtractVOI()
voi.SetInputData(ct)
voi.SetVOI(10, dims[0] - 1, 5, dims[1] - 1, int(0.3 * dims[2]), dims[2] - 1)
voi.Update()
cropped = voi.GetOutput()
seg2, surf2, cl2 = imaging_chain(data=cropped)
surf2.Update()
cl2.Update()
check(seg2.GetOutput().GetExtent() == cropped.GetExtent(), "cropped CT (extent %s): the mask keeps the extent"
      % (cropped.GetExtent(),))
manifold, genus, components = closed_genus(surf2.GetOutput())
check(manifold and genus == 0 and components == 1, "cropped CT: the surface is closed where the colon is cut")
dist = surface_distances(surf2.GetOutput())
check(np.median(dist) < 0.5 * SPACING, "cropped CT: surface on the true surface (median %.2f mm; the cut "
      "faces are off it)" % np.median(dist))
p2 = vtk_to_numpy(cl2.GetOutput().GetPoints().GetData()).astype(float)
d2 = distances_to_polyline(p2[30:-30], tpts)
check(d2.mean() <= 1.5, "cropped CT: centerline %d points, mean distance to the true one %.2f mm"
      % (len(p2), d2.mean()))
