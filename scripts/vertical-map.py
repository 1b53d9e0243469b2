#!/usr/bin/env python3
"""A top-down map of a scan's vertical triangles, for annotating its room
outline by hand (tests/data/annotations/). Reads an OBJ or HoloToolkit .room
file (Y up), draws every triangle whose normal is within 30 degrees of
horizontal, projected onto the floor plane (x right, z down the image), darker
where more wall area piles up, and the up-facing triangles near the floor in
tan; a 10 cm grid, darker every 0.5 m and every metre, the origin (the
wearer's head) as a red cross. One pixel is one centimetre.

    scripts/vertical-map.py SCAN OUT.png [--floor-y Y] [--above H]
                            [--layout report.json] [--annotation A.json]
                            [--footprint outline_footprint.ply]

--above H draws only vertical triangles more than H m above the floor: the
walls over the furniture. --layout draws the room holorecon found (blue),
--annotation a hand-drawn outline (green), --footprint the outline stage's
footprint as `run` writes it (orange).

Only the standard library: the PNG is written with zlib."""
import math
import re
import struct
import sys
import zlib


def read_obj(path):
    verts, tris = [], []
    with open(path, encoding="utf-8", errors="replace") as f:
        for line in f:
            if line.startswith("v "):
                x, y, z = (float(t) for t in line.split()[1:4])
                verts.append((x, y, z))
            elif line.startswith("f "):
                idx = [int(t.split("/")[0]) for t in line.split()[1:]]
                idx = [i - 1 if i > 0 else len(verts) + i for i in idx]
                for k in range(1, len(idx) - 1):
                    tris.append((idx[0], idx[k], idx[k + 1]))
    return verts, tris


def read_room(path):
    data = open(path, "rb").read()
    verts, tris, at = [], [], 0
    while at + 8 <= len(data):
        nv, ni = struct.unpack_from("<ii", data, at)
        at += 8
        base = len(verts)
        for k in range(nv):
            # Unity is left-handed: mirror z as holorecon's reader does, so the
            # map and the annotations share the frame of report.json.
            x, y, z = struct.unpack_from("<fff", data, at + 12 * k)
            verts.append((x, y, -z))
        at += 12 * nv
        idx = struct.unpack_from("<%di" % ni, data, at)
        at += 4 * ni
        for k in range(0, ni - 2, 3):
            tris.append((base + idx[k], base + idx[k + 1], base + idx[k + 2]))
    return verts, tris


def polygon(path, key):
    import json
    doc = json.load(open(path))
    if key == "layout":
        return [(c["at"][0], c["at"][2]) for c in doc["layout"]["corner_list"]]
    return [tuple(p) for p in doc["outline"]]


def footprint_polygon(path):
    """The vertices of outline_footprint.ply (binary, x y z + rgb), as (x, z)."""
    data = open(path, "rb").read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    n = int(re.search(rb"element vertex (\d+)", data[:end]).group(1))
    out = []
    for k in range(n):
        x, _, z = struct.unpack_from("<fff", data, end + 15 * k)
        out.append((x, z))
    return out


def draw_polygon(rows, w, h, x0, z0, poly, colour):
    for k in range(len(poly)):
        (ax, az), (bx, bz) = poly[k], poly[(k + 1) % len(poly)]
        steps = int(max(abs(bx - ax), abs(bz - az)) * 200) + 1
        for s in range(steps + 1):
            t = s / steps
            i, j = int((ax + t * (bx - ax) - x0) * 100), int((az + t * (bz - az) - z0) * 100)
            for di, dj in ((0, 0), (1, 0), (0, 1), (1, 1)):
                if 0 <= i + di < w and 0 <= j + dj < h:
                    rows[j + dj][1 + 3 * (i + di):4 + 3 * (i + di)] = bytes(colour)


def main():
    if len(sys.argv) < 3:
        print(__doc__)
        return 1
    path, out = sys.argv[1], sys.argv[2]
    opts = dict(zip(sys.argv[3::2], sys.argv[4::2]))
    floor_y = float(opts["--floor-y"]) if "--floor-y" in opts else None
    above = float(opts.get("--above", "-100"))
    verts, tris = read_room(path) if path.lower().endswith(".room") else read_obj(path)
    xs = [v[0] for v in verts]
    zs = [v[2] for v in verts]
    x0, z0 = math.floor(min(xs)) - 0.5, math.floor(min(zs)) - 0.5
    w, h = int((max(xs) - x0 + 0.5) * 100) + 1, int((max(zs) - z0 + 0.5) * 100) + 1
    wall = [0.0] * (w * h)
    floor = [False] * (w * h)
    for a, b, c in tris:
        p, q, r = verts[a], verts[b], verts[c]
        u = (q[0] - p[0], q[1] - p[1], q[2] - p[2])
        v = (r[0] - p[0], r[1] - p[1], r[2] - p[2])
        n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
        area = 0.5 * math.sqrt(n[0] ** 2 + n[1] ** 2 + n[2] ** 2)
        if area <= 0:
            continue
        ny = n[1] / (2 * area)
        cx, cy, cz = [(p[k] + q[k] + r[k]) / 3 for k in range(3)]
        i, j = int((cx - x0) * 100), int((cz - z0) * 100)
        if not (0 <= i < w and 0 <= j < h):
            continue
        if abs(ny) < 0.5 and (floor_y is None or cy - floor_y > above):
            # Spread the triangle's area over its own extent along the floor.
            steps = max(1, int(max(abs(q[0] - p[0]), abs(r[0] - p[0]), abs(q[2] - p[2]),
                                   abs(r[2] - p[2])) * 100))
            for s in range(steps + 1):
                t = s / steps
                for e0, e1 in ((p, q), (p, r), (q, r)):
                    ii = int(((e0[0] + t * (e1[0] - e0[0])) - x0) * 100)
                    jj = int(((e0[2] + t * (e1[2] - e0[2])) - z0) * 100)
                    if 0 <= ii < w and 0 <= jj < h:
                        wall[jj * w + ii] += area / (3 * (steps + 1))
        elif ny > 0.9 and (floor_y is None or abs(cy - floor_y) < 0.1):
            for dj in range(-3, 4):
                for di in range(-3, 4):
                    if 0 <= i + di < w and 0 <= j + dj < h:
                        floor[(j + dj) * w + i + di] = True
    top = sorted(wall)[int(0.995 * len(wall))] or 1.0
    rows = []
    for j in range(h):
        row = bytearray([0])
        for i in range(w):
            x, z = x0 + i / 100, z0 + j / 100
            g = 255
            if floor[j * w + i]:
                pix = [235, 220, 180]
            else:
                pix = [255, 255, 255]
            for step, shade in ((1.0, 150), (0.5, 190), (0.1, 232)):
                if abs(x / step - round(x / step)) < 0.006 / step or abs(z / step - round(z / step)) < 0.006 / step:
                    g = min(g, shade)
                    break
            pix = [min(c, g) for c in pix]
            d = min(1.0, wall[j * w + i] / top)
            if d > 0:
                pix = [int(c * (1 - d)) for c in pix]
            if (abs(x) < 0.1 and abs(z) < 0.01) or (abs(z) < 0.1 and abs(x) < 0.01):
                pix = [220, 30, 30]
            row.extend(pix)
        rows.append(row)
    if "--footprint" in opts:
        draw_polygon(rows, w, h, x0, z0, footprint_polygon(opts["--footprint"]), (240, 140, 20))
    for key, colour in (("layout", (40, 90, 230)), ("annotation", (20, 170, 60))):
        if "--" + key in opts:
            draw_polygon(rows, w, h, x0, z0, polygon(opts["--" + key], key), colour)
    png = b"\x89PNG\r\n\x1a\n"
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xffffffff)
    png += chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(b"".join(bytes(r) for r in rows), 9))
    png += chunk(b"IEND", b"")
    open(out, "wb").write(png)
    print(f"{out}: {w} x {h} px, x from {x0:.2f} m (left), z from {z0:.2f} m (top), 1 px = 1 cm")
    return 0


if __name__ == "__main__":
    sys.exit(main())
