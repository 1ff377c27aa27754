#!/usr/bin/env python3
"""Writes the three meshes Relevo ships (materials/meshes/), deterministically, with the standard
library only:

  rounded_box.obj  a box of half-size 1 with edges rounded at radius 0.2; each face its own uv island
                   (uv seams along the rounded edges, one shared position and normal per point), quads
  rock.glb         a deformed icosphere (4 subdivisions; bumps and cut planes from a fixed-seed LCG),
                   box-projected uvs (a seam wherever the dominant axis changes), normals, binary glTF
  vase.obj         a teapot-like solid of revolution (belly, shoulder, neck, lid with a knob), no
                   normals in the file (the loader computes them), a uv seam where u wraps

Run from anywhere: python3 materials/meshes/make_meshes.py (writes next to this script).
"""
import json
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def fmt(x):
    s = "%.5f" % x
    return "0.00000" if s == "-0.00000" else s


def normalize(v):
    n = math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
    return (v[0] / n, v[1] / n, v[2] / n) if n > 0 else (0.0, 0.0, 1.0)


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


# --- rounded box -----------------------------------------------------------------------------------

def rounded_box(path, radius=0.2, edge_cells=4, flat_cells=10):
    inner = 1.0 - radius
    # Grid coordinates along a face: edge_cells over each rounded band, flat_cells over the flat part.
    g = [-1.0 + radius * i / edge_cells for i in range(edge_cells)]
    g += [-inner + 2 * inner * i / flat_cells for i in range(flat_cells)]
    g += [inner + radius * i / edge_cells for i in range(edge_cells + 1)]
    n = len(g) - 1
    positions, normals, pos_index = [], [], {}
    texcoords, faces = [], []
    # Each face: the axis it faces, its sign, and the two axes its u and v run along (right-handed, outward).
    for axis, sign in ((0, 1), (0, -1), (1, 1), (1, -1), (2, 1), (2, -1)):
        ua, va = (axis + 1) % 3, (axis + 2) % 3
        if sign < 0:
            ua, va = va, ua
        corner_ids = []
        for j in range(n + 1):
            row = []
            for i in range(n + 1):
                p = [0.0, 0.0, 0.0]
                p[axis] = float(sign)
                p[ua] = g[i]
                p[va] = g[j]
                c = [max(-inner, min(inner, x)) for x in p]
                d = normalize(sub(p, c))
                q = tuple(c[k] + radius * d[k] for k in range(3))
                key = tuple(fmt(x) for x in q)
                if key not in pos_index:
                    pos_index[key] = len(positions) + 1
                    positions.append(key)
                    normals.append(tuple(fmt(x) for x in d))
                texcoords.append((fmt(i / n), fmt(j / n)))
                row.append((pos_index[key], len(texcoords)))
            corner_ids.append(row)
        for j in range(n):
            for i in range(n):
                quad = (corner_ids[j][i], corner_ids[j][i + 1], corner_ids[j + 1][i + 1], corner_ids[j + 1][i])
                faces.append(quad)
    with open(path, "w", newline="\n") as f:
        f.write("# Relevo: a rounded box, written by materials/meshes/make_meshes.py\n")
        f.write("# %d positions, %d texture coordinates, %d quads; one uv island per face\n" % (len(positions), len(texcoords), len(faces)))
        for p in positions:
            f.write("v %s %s %s\n" % p)
        for t in texcoords:
            f.write("vt %s %s\n" % t)
        for nn in normals:
            f.write("vn %s %s %s\n" % nn)
        for quad in faces:
            f.write("f " + " ".join("%d/%d/%d" % (p, t, p) for p, t in quad) + "\n")


# --- rock ------------------------------------------------------------------------------------------

class Lcg:
    """Numerical Recipes' 32-bit LCG: the same numbers on every machine and Python version."""

    def __init__(self, seed):
        self.state = seed & 0xFFFFFFFF

    def next(self):
        self.state = (1664525 * self.state + 1013904223) & 0xFFFFFFFF
        return self.state / 4294967296.0

    def direction(self):
        z = 2 * self.next() - 1
        a = 2 * math.pi * self.next()
        r = math.sqrt(max(0.0, 1 - z * z))
        return (r * math.cos(a), r * math.sin(a), z)


def icosphere(subdivisions):
    t = (1 + math.sqrt(5)) / 2
    verts = [normalize(v) for v in [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
                                    (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]]
    tris = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6),
            (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10),
            (8, 6, 7), (9, 8, 1)]
    for _ in range(subdivisions):
        mid = {}

        def midpoint(a, b):
            key = (min(a, b), max(a, b))
            if key not in mid:
                mid[key] = len(verts)
                verts.append(normalize(tuple((verts[a][k] + verts[b][k]) / 2 for k in range(3))))
            return mid[key]

        new = []
        for a, b, c in tris:
            ab, bc, ca = midpoint(a, b), midpoint(b, c), midpoint(c, a)
            new += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        tris = new
    return verts, tris


def rock(path):
    rng = Lcg(14)
    verts, tris = icosphere(4)
    bumps = [(rng.direction(), 0.05 + 0.1 * rng.next(), 0.5 + 0.4 * rng.next()) for _ in range(24)]
    cuts = [(rng.direction(), 0.75 + 0.15 * rng.next()) for _ in range(7)]
    shaped = []
    for v in verts:
        r = 1.0
        for d, amp, width in bumps:
            r += amp * max(0.0, dot(v, d) - width) / (1 - width)
        for d, dist in cuts:  # a flat facet: the ray from the centre stops at the plane
            c = dot(v, d)
            if c > 1e-9:
                r = min(r, dist / c)
        shaped.append(tuple(v[k] * r * (1.0, 0.8, 0.9)[k] for k in range(3)))
    # Angle-weighted vertex normals over the shared vertices.
    acc = [[0.0, 0.0, 0.0] for _ in shaped]
    for tri in tris:
        p = [shaped[i] for i in tri]
        fn = normalize(cross(sub(p[1], p[0]), sub(p[2], p[0])))
        for c in range(3):
            e1, e2 = normalize(sub(p[(c + 1) % 3], p[c])), normalize(sub(p[(c + 2) % 3], p[c]))
            ang = math.acos(max(-1.0, min(1.0, dot(e1, e2))))
            for k in range(3):
                acc[tri[c]][k] += fn[k] * ang
    vnormals = [normalize(a) for a in acc]
    # Box projection: each triangle takes the axis its face normal is closest to; a vertex is split
    # where triangles of different axes meet (a uv seam with one position).
    out_pos, out_nrm, out_uv, out_idx, split = [], [], [], [], {}
    for tri in tris:
        p = [shaped[i] for i in tri]
        fn = cross(sub(p[1], p[0]), sub(p[2], p[0]))
        axis = max(range(3), key=lambda k: abs(fn[k]))
        for i in tri:
            key = (i, axis)
            if key not in split:
                split[key] = len(out_pos)
                a, b = [(1, 2), (2, 0), (0, 1)][axis]
                out_pos.append(shaped[i])
                out_nrm.append(vnormals[i])
                # glTF's v runs down the image: store 1 - v of the upward projection.
                out_uv.append((0.5 + 0.5 * shaped[i][a], 1.0 - (0.5 + 0.5 * shaped[i][b])))
            out_idx.append(split[key])
    write_glb(path, out_pos, out_nrm, out_uv, out_idx, "rock")


def write_glb(path, positions, normals, uvs, indices, name):
    def pack(fmt_char, rows):
        return b"".join(struct.pack("<" + fmt_char * len(r), *r) for r in rows)

    pos_bytes = pack("f", positions)
    nrm_bytes = pack("f", normals)
    uv_bytes = pack("f", uvs)
    idx_bytes = struct.pack("<%dH" % len(indices), *indices)
    idx_bytes += b"\0" * (-len(idx_bytes) % 4)
    blobs = [pos_bytes, nrm_bytes, uv_bytes, idx_bytes]
    views, offset = [], 0
    for b in blobs:
        views.append({"buffer": 0, "byteOffset": offset, "byteLength": len(b)})
        offset += len(b)
    views[3]["byteLength"] = 2 * len(indices)
    views[0]["target"] = views[1]["target"] = views[2]["target"] = 34962
    views[3]["target"] = 34963
    lo = [min(p[k] for p in positions) for k in range(3)]
    hi = [max(p[k] for p in positions) for k in range(3)]
    doc = {
        "asset": {"version": "2.0", "generator": "Relevo materials/meshes/make_meshes.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0, "name": name}],
        "meshes": [{"name": name, "primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2}, "indices": 3, "mode": 4}]}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": len(positions), "type": "VEC3", "min": lo, "max": hi},
            {"bufferView": 1, "componentType": 5126, "count": len(normals), "type": "VEC3"},
            {"bufferView": 2, "componentType": 5126, "count": len(uvs), "type": "VEC2"},
            {"bufferView": 3, "componentType": 5123, "count": len(indices), "type": "SCALAR"},
        ],
        "bufferViews": views,
        "buffers": [{"byteLength": offset}],
    }
    js = json.dumps(doc, separators=(",", ":"), sort_keys=True).encode()
    js += b" " * (-len(js) % 4)
    binary = b"".join(blobs)
    total = 12 + 8 + len(js) + 8 + len(binary)
    with open(path, "wb") as f:
        f.write(struct.pack("<4sII", b"glTF", 2, total))
        f.write(struct.pack("<I4s", len(js), b"JSON") + js)
        f.write(struct.pack("<I4s", len(binary), b"BIN\0") + binary)


# --- vase ------------------------------------------------------------------------------------------

def vase(path, segments=48):
    # The profile (radius, height) from the bottom centre to the top of the knob, a teapot's body and
    # lid, resampled by arc length so the quads are even.
    keys = [(0.0, 0.0), (0.45, 0.0), (0.62, 0.08), (0.78, 0.3), (0.8, 0.45), (0.72, 0.68), (0.5, 0.86), (0.4, 0.9),
            (0.42, 0.95), (0.3, 1.02), (0.12, 1.1), (0.07, 1.13), (0.1, 1.2), (0.06, 1.27), (0.0, 1.28)]
    # Catmull-Rom through the keys (the ends clamped), then resampled.
    dense = []
    for i in range(len(keys) - 1):
        p0, p1, p2 = keys[max(i - 1, 0)], keys[i], keys[i + 1]
        p3 = keys[min(i + 2, len(keys) - 1)]
        for s in range(16):
            t = s / 16
            dense.append(tuple(0.5 * (2 * p1[k] + (-p0[k] + p2[k]) * t + (2 * p0[k] - 5 * p1[k] + 4 * p2[k] - p3[k]) * t * t +
                                      (-p0[k] + 3 * p1[k] - 3 * p2[k] + p3[k]) * t * t * t) for k in range(2)))
    dense.append(keys[-1])
    lengths = [0.0]
    for a, b in zip(dense, dense[1:]):
        lengths.append(lengths[-1] + math.hypot(b[0] - a[0], b[1] - a[1]))
    rows = 40
    profile = []
    j = 0
    for r in range(rows + 1):
        target = lengths[-1] * r / rows
        while j < len(dense) - 2 and lengths[j + 1] < target:
            j += 1
        seg = lengths[j + 1] - lengths[j]
        t = 0.0 if seg == 0 else (target - lengths[j]) / seg
        t = max(0.0, min(1.0, t))
        profile.append((max(0.0, dense[j][0] + (dense[j + 1][0] - dense[j][0]) * t), dense[j][1] + (dense[j + 1][1] - dense[j][1]) * t))
    profile[0] = (0.0, 0.0)
    profile[-1] = (0.0, keys[-1][1])
    lines_v, lines_vt, faces = [], [], []
    # Positions: one per ring point (the poles one each); uvs: segments + 1 per ring (u wraps with a seam).
    pole_bottom = 1
    lines_v.append((0.0, 0.0, 0.0))
    ring_start = {}
    for r in range(1, rows):
        ring_start[r] = len(lines_v) + 1
        rad, y = profile[r]
        for s in range(segments):
            a = 2 * math.pi * s / segments
            lines_v.append((rad * math.cos(a), y, -rad * math.sin(a)))
    lines_v.append((0.0, profile[-1][1], 0.0))
    pole_top = len(lines_v)
    vt_index = {}
    for r in range(rows + 1):
        for s in range(segments + 1):
            vt_index[(r, s)] = len(lines_vt) + 1
            lines_vt.append((s / segments, r / rows))

    def v_of(r, s):
        if r == 0:
            return pole_bottom
        if r == rows:
            return pole_top
        return ring_start[r] + (s % segments)

    for r in range(rows):
        for s in range(segments):
            # Counter-clockwise seen from outside: u runs around +y counter-clockwise, v up.
            c = [(r, s), (r, s + 1), (r + 1, s + 1), (r + 1, s)]
            if r == 0:
                c = [(r, s), (r + 1, s + 1), (r + 1, s)]
            elif r == rows - 1:
                c = [(r, s), (r, s + 1), (r + 1, s)]
            faces.append([(v_of(rr, ss), vt_index[(rr, ss)]) for rr, ss in c])
    with open(path, "w", newline="\n") as f:
        f.write("# Relevo: a teapot-like vase (a solid of revolution), written by materials/meshes/make_meshes.py\n")
        f.write("# no normals: Relevo computes them; %d positions, %d faces\n" % (len(lines_v), len(faces)))
        for p in lines_v:
            f.write("v %s %s %s\n" % tuple(fmt(x) for x in p))
        for t in lines_vt:
            f.write("vt %s %s\n" % tuple(fmt(x) for x in t))
        for face in faces:
            f.write("f " + " ".join("%d/%d" % c for c in face) + "\n")


if __name__ == "__main__":
    rounded_box(os.path.join(HERE, "rounded_box.obj"))
    rock(os.path.join(HERE, "rock.glb"))
    vase(os.path.join(HERE, "vase.obj"))
