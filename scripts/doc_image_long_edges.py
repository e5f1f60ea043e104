"""The before/after picture of the long-edge bisection (issue 17.2), for scripts/make_doc_images.sh:
the smooth S tube of test_render_smooth_wall.py (a CT made here, flying edges, vtkDecimatePro
60 %) mapped by `tubemap map` with --refine-edges 0 (left) and the default 4 (right), each map
ray cast on the CPU at --pixels (default 2048, the CLI's resolution: the measure depends on it,
at 900 px both maps have 13-24 steps) along its longer side with the default lighting, then
shrunk by --shrink for the page; the pixels of brightness steps (adjacent pixels showing wall
points within 0.5 mm that differ by more than 8/255, the test's measure) are drawn red. Prints
the steps per million of each.

    python3 scripts/doc_image_long_edges.py OUT.png [--pixels 2048] [--shrink 2]

(with build/tubemap-env.sh sourced: the tubemap package, TUBEMAP_BIN, Testing/Python helpers).
"""
import argparse
import os
import subprocess
import sys
import tempfile

import numpy as np
import vtk
from vtk.util import numpy_support as ns

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Testing", "Python"))
from tubemap_render_testing import brightness_steps, s_tube_scene  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("out")
ap.add_argument("--pixels", type=int, default=2048)
ap.add_argument("--shrink", type=int, default=2)
args = ap.parse_args()
tool = os.path.join(os.environ.get("TUBEMAP_BIN", ""), "tubemap")

panels = []
with tempfile.TemporaryDirectory() as tmp:
    surface, centerline, ct = s_tube_scene(tmp)
    volume = vtk.vtkMetaImageReader()
    volume.SetFileName(ct)
    volume.Update()
    for refine in ("0", "4"):
        out = os.path.join(tmp, "map-" + refine)
        res = subprocess.run([tool, "map", "--mesh", surface, "--centerline", centerline, "--volume", ct,
                              "--out", out, "--no-render", "--quiet", "--refine-edges", refine],
                             capture_output=True, text=True)
        # A map with defects (exit 4) is drawn too: the picture shows what the reader would see.
        if res.returncode not in (0, 4):
            sys.exit("doc_image_long_edges: tubemap map --refine-edges %s failed: %s" % (refine, res.stderr.strip()))
        reader = vtk.vtkXMLPolyDataReader()
        reader.SetFileName(os.path.join(out, "map.vtp"))
        reader.Update()
        pairs, steps, pm, rgba, mask = brightness_steps(reader.GetOutput(), volume.GetOutputPort(), args.pixels)
        print("--refine-edges %s: %d steps in %d pairs (%.1f per million), exit %d"
              % (refine, steps, pairs, pm, res.returncode))
        img = rgba[..., :3].copy()
        img[rgba[..., 3] == 0] = 255
        # Shrunk: colours averaged over k x k blocks, a block with a step pixel is a step pixel.
        k = args.shrink
        ny, nx = (img.shape[0] // k) * k, (img.shape[1] // k) * k
        img = img[:ny, :nx].reshape(ny // k, k, nx // k, k, 3).mean(axis=(1, 3)).round().astype(int)
        mask = mask[:ny, :nx].reshape(ny // k, k, nx // k, k).any(axis=(1, 3))
        # Step pixels in red, grown by one pixel so that single steps show at page size.
        grown = mask.copy()
        grown[1:, :] |= mask[:-1, :]
        grown[:-1, :] |= mask[1:, :]
        grown[:, 1:] |= mask[:, :-1]
        grown[:, :-1] |= mask[:, 1:]
        img[grown] = (220, 0, 0)
        panels.append(img)

h = max(p.shape[0] for p in panels)
gap = np.full((h, 16, 3), 255, dtype=int)
padded = [np.vstack([p, np.full((h - p.shape[0], p.shape[1], 3), 255, dtype=int)]) for p in panels]
both = np.hstack([padded[0], gap, padded[1]]).astype(np.uint8)
image = vtk.vtkImageData()
image.SetDimensions(both.shape[1], both.shape[0], 1)
arr = ns.numpy_to_vtk(both.reshape(-1, 3), deep=1, array_type=vtk.VTK_UNSIGNED_CHAR)
image.GetPointData().SetScalars(arr)
w = vtk.vtkPNGWriter()
w.SetFileName(args.out)
w.SetInputData(image)
w.Write()
