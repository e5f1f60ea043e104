#!/usr/bin/env python3
"""Writes the small seed corpora under corpus/<target>/ (committed; rerun after changing the
byte formats documented at the top of each Fuzz*.cxx)."""
import json
import math
import os
import struct

here = os.path.dirname(os.path.abspath(__file__))


def write(target, name, data):
    d = os.path.join(here, "corpus", target)
    os.makedirs(d, exist_ok=True)
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(d, name), "wb") as f:
        f.write(data)


# midline_json: valid documents of each shape, and near misses.
pts = [[0, 0, 0], [1.5, 0, 0], [3, 1e-3, -2]]
write("midline_json", "points", json.dumps({"points": pts}))
write("midline_json", "full", json.dumps({"n": 3, "points": pts, "tangents": pts, "normals": pts,
                                          "extra": {"a": [1, "x\\u00e9", None, True]}}))
write("midline_json", "null_normals", '{"points": [[1,2,3],[4,5,6]], "normals": null, "n": 2}')
write("midline_json", "n_mismatch", '{"n": 4, "points": [[1,2,3]]}')
write("midline_json", "truncated", '{"points": [[1,2,3],[4,5')
write("midline_json", "numbers", '{"points": [[-0.0, 1e-308, 1.7976931348623157e308]]}')

# mesh_validation: byte 0 flags, byte 1 point count, points, then triangles (see the .cxx).
def mesh_bytes(points, tris, flags=0):
    out = bytearray([flags, len(points)])
    for p in points:
        if flags & 1:
            out += struct.pack("<3d", *p)
        else:
            out += bytes((int(round(c * 4)) & 0xFF) for c in p)
    for t in tris:
        for i in t:
            out += struct.pack("<h", i) if flags & 2 else bytes([i & 0xFF])
    return bytes(out)


tet_p = [(0, 0, 0), (4, 0, 0), (0, 4, 0), (0, 0, 4)]
tet_t = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
write("mesh_validation", "tetrahedron", mesh_bytes(tet_p, tet_t))
write("mesh_validation", "tetrahedron_inverted", mesh_bytes(tet_p, [(a, c, b) for a, b, c in tet_t]))
write("mesh_validation", "tetrahedron_raw_nan", mesh_bytes(tet_p[:3] + [(float("nan"), 0, 1)], tet_t, 1))
write("mesh_validation", "tetrahedron_bad_ids", mesh_bytes(tet_p, tet_t + [(0, 1, 9), (-1, 2, 3)], 2))
oct_p = [(3, 0, 0), (-3, 0, 0), (0, 3, 0), (0, -3, 0), (0, 0, 3), (0, 0, -3)]
oct_t = [(0, 2, 4), (2, 1, 4), (1, 3, 4), (3, 0, 4), (2, 0, 5), (1, 2, 5), (3, 1, 5), (0, 3, 5)]
write("mesh_validation", "octahedron_dup", mesh_bytes(oct_p + [(3, 0, 0)], oct_t + [(6, 2, 4)]))


def torus(nu, nv, R, r):
    p, t = [], []
    for i in range(nu):
        for j in range(nv):
            u, v = 2 * math.pi * i / nu, 2 * math.pi * j / nv
            p.append(((R + r * math.cos(v)) * math.cos(u), (R + r * math.cos(v)) * math.sin(u), r * math.sin(v)))
    for i in range(nu):
        for j in range(nv):
            a, b = i * nv + j, ((i + 1) % nu) * nv + j
            c, d = ((i + 1) % nu) * nv + (j + 1) % nv, i * nv + (j + 1) % nv
            t += [(a, b, c), (a, c, d)]
    return p, t


tp, tt = torus(6, 4, 20, 8)
write("mesh_validation", "torus_genus1", mesh_bytes(tp, tt))

# untangle: byte 0 flags, byte 1 point count, points (and radii with bit 1).
def poly_bytes(points, flags=0, radii=None):
    out = bytearray([flags, len(points)])
    for k, p in enumerate(points):
        if flags & 1:
            out += struct.pack("<2d", *p[:2])
            if flags & 4:
                out += struct.pack("<d", p[2])
        else:
            out += bytes((int(round(c * 2)) & 0xFF) for c in p[:2])
            if flags & 4:
                out += bytes([int(round(p[2] * 2)) & 0xFF])
        if flags & 2:
            out += struct.pack("<d", radii[k]) if flags & 1 else bytes([int(radii[k] * 16) & 0xFF])
    return bytes(out)


loop = [(0, 0, 0), (10, 0, 0), (20, 0, 0), (20, 10, 0), (10, 10, 0), (10, -10, 0), (30, -10, 0)]
write("untangle", "loop", poly_bytes(loop))
write("untangle", "loop_radius", poly_bytes(loop, 2, [1.0] * len(loop)))
spiral = [(r * math.cos(a), r * math.sin(a), a) for a, r in ((0.5 * k, 3 + 5 * math.sin(0.9 * k)) for k in range(40))]
write("untangle", "spiral", poly_bytes(spiral))
write("untangle", "spiral_layout_3d", poly_bytes(spiral, 4 | 2, [2.0] * len(spiral)))
write("untangle", "spiral_layout_auto", poly_bytes(spiral, 4 | 64))
write("untangle", "abutment_raw", poly_bytes([(0, 0, 0), (10, 0, 0), (10, 5, 0), (5, 5, 0), (5, 0, 0), (5, -5, 0)], 1))
write("untangle", "repeated", poly_bytes([(0, 0, 0), (0, 0, 0), (1, 0, 0), (1, 0, 0), (2, 1, 0)]))
