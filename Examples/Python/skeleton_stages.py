#!/usr/bin/env python3
"""Draws the skeleton layout's stages like the paper's Figures 3 and 5: projected, lengthened,
untangled, smoothed, spaced and final skeletons, each in its own panel; where a stage has
self-intersections the stretches between them alternate black and red (as in Figure 3).

    /usr/bin/python3 Examples/Python/skeleton_stages.py --out stages.png                  # phantom
    /usr/bin/python3 Examples/Python/skeleton_stages.py --midline path.json --out real.png

Prints one JSON line per stage with its self-intersection count and length.
"""
import argparse
import json
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import vtk  # noqa: F401,E402
import tubemap  # noqa: E402
from vtk.util.numpy_support import vtk_to_numpy  # noqa: E402

NAMES = ["projected", "lengthened", "untangled", "smoothed", "spaced", "final"]


def crossings(p):
    """Parameters (segment index + fraction) where the polyline p (n x 2) crosses itself."""
    a, b = p[:-1], p[1:]
    d = b - a
    hits = []
    for i in range(len(a)):
        j = np.arange(i + 2, len(a))
        if len(j) == 0:
            continue
        e = d[j]
        den = d[i, 0] * e[:, 1] - d[i, 1] * e[:, 0]
        w = a[j] - a[i]
        ok = np.abs(den) > 1e-15
        t = np.where(ok, (w[:, 0] * e[:, 1] - w[:, 1] * e[:, 0]) / np.where(ok, den, 1), -1)
        u = np.where(ok, (w[:, 0] * d[i, 1] - w[:, 1] * d[i, 0]) / np.where(ok, den, 1), -1)
        m = ok & (t >= 0) & (t <= 1) & (u >= 0) & (u <= 1)
        for k in np.nonzero(m)[0]:
            hits += [i + t[k], j[k] + u[k]]
    return sorted(hits)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--midline", help="GCA midline JSON (default: the synthetic phantom's centerline)")
    ap.add_argument("--seed", type=int, default=1, help="phantom seed")
    ap.add_argument("--out", required=True, help="PNG to write")
    args = ap.parse_args()

    if args.midline:
        src = tubemap.vtkTubeMapMidlineJSONReader()
        src.SetFileName(args.midline)
        port = src.GetOutputPort()
    else:
        src = tubemap.vtkTubeMapColonPhantomSource()
        src.SetSeed(args.seed)
        src.GenerateVolumeOff()
        port = src.GetOutputPort(1)
    layout = tubemap.vtkTubeMapSkeletonLayout()
    layout.SetInputConnection(port)
    layout.Update()
    if layout.GetOutput(0).GetNumberOfPoints() == 0:
        print("skeleton_stages.py: the skeleton layout failed", file=sys.stderr)
        return 1
    stages = layout.GetOutput(2)
    ids = vtk_to_numpy(stages.GetCellData().GetArray("Stage"))
    fig, axes = plt.subplots(2, 3, figsize=(15, 10))
    for cell, stage in enumerate(ids):
        pts = stages.GetCell(cell).GetPoints()
        p = vtk_to_numpy(pts.GetData())[:, :2]
        cuts = crossings(p)
        ax = axes.flat[int(stage)]
        # Alternate colours between consecutive intersections along the path.
        bounds = [0.0] + cuts + [len(p) - 1.0]
        for k in range(len(bounds) - 1):
            i0, i1 = int(np.floor(bounds[k])), int(np.ceil(bounds[k + 1]))
            ax.plot(p[i0:i1 + 1, 0], p[i0:i1 + 1, 1], color="black" if k % 2 == 0 else "red", lw=1)
        ax.set_aspect("equal")
        ax.set_title("%s: %d intersections" % (NAMES[int(stage)], len(cuts) // 2))
        ax.axis("off")
        length = float(np.sum(np.linalg.norm(np.diff(p, axis=0), axis=1)))
        print(json.dumps({"stage": NAMES[int(stage)], "intersections": len(cuts) // 2,
                          "length_mm": round(length, 3)}))
    fig.tight_layout()
    fig.savefig(args.out, dpi=80)
    return 0


if __name__ == "__main__":
    sys.exit(main())
