#!/usr/bin/python3
"""A top-down map of a scan with metre axes, to read a room's corners off by
eye (tests/data/annotations/README.md). Reads the scan itself (OBJ, or a
HoloToolkit .room with --mirror-z, as holorecon reads it) and nothing of
holorecon: the vertical triangles from LO to HI metres above the floor,
darker where more wall area piles up (log scale), the floor's up-facing
triangles in tan, the origin (where the wearer started) as a red cross;
x right, z up. --outline A.json draws an annotation's outline (green).

    scripts/annotation-map.py SCAN OUT.png [--mirror-z] [--floor Y]
                              [--lo 0.2] [--hi 2.2] [--lim X0,X1,Z0,Z1]
                              [--outline A.json]

Needs Debian's python3-numpy and python3-matplotlib (a person's tool, not
the tests': apt-get install python3-numpy python3-matplotlib)."""
import json
import struct
import sys

import numpy as np


def load(path, mirror_z):
    """Vertices and triangles of an OBJ or a HoloToolkit .room file."""
    if path.endswith(".room"):
        b = open(path, "rb").read()
        o, verts, faces, base = 0, [], [], 0
        while o + 8 <= len(b):
            nv, ni = struct.unpack_from("<ii", b, o)
            o += 8
            verts.append(np.frombuffer(b, "<f4", nv * 3, o).reshape(-1, 3))
            o += 12 * nv
            faces.append(np.frombuffer(b, "<i4", ni, o).reshape(-1, 3) + base)
            o += 4 * ni
            base += nv
        v, f = np.vstack(verts).astype(float), np.vstack(faces)
    else:
        v, f = [], []
        for line in open(path, errors="replace"):
            if line.startswith("v "):
                v.append([float(x) for x in line.split()[1:4]])
            elif line.startswith("f "):
                idx = [int(t.split("/")[0]) for t in line.split()[1:]]
                for k in range(1, len(idx) - 1):
                    f.append([idx[0], idx[k], idx[k + 1]])
        v, f = np.array(v), np.array(f)
        f = np.where(f < 0, f + len(v), f - 1)
    if mirror_z:
        v[:, 2] = -v[:, 2]
        f = f[:, ::-1]
    return v, f


def option(name, default):
    return sys.argv[sys.argv.index(name) + 1] if name in sys.argv else default


def main():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    scan, out = sys.argv[1], sys.argv[2]
    v, f = load(scan, "--mirror-z" in sys.argv)
    p = v[f]
    n = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    area = np.linalg.norm(n, axis=1) / 2
    ok = area > 1e-9
    p, n, area = p[ok], n[ok], area[ok]
    n = n / (2 * area[:, None])
    c = p.mean(1)
    up = n[:, 1] > 0.9
    if "--floor" in sys.argv:
        floor = float(option("--floor", 0))
    else:  # the level with the most up-facing area
        hist, edges = np.histogram(c[up, 1], bins=np.arange(c[up, 1].min(), c[up, 1].max() + 0.02, 0.02),
                                   weights=area[up])
        floor = edges[np.argmax(hist)] + 0.01
    lo, hi = float(option("--lo", 0.2)), float(option("--hi", 2.2))
    wall = (np.abs(n[:, 1]) < 0.3) & (c[:, 1] > floor + lo) & (c[:, 1] < floor + hi)
    flo = up & (np.abs(c[:, 1] - floor) < 0.1)
    w, fl = c[wall][:, [0, 2]], c[flo][:, [0, 2]]
    fig, ax = plt.subplots(figsize=(13, 11), dpi=100)
    ax.scatter(fl[:, 0], fl[:, 1], s=1, c="#e8d8a8")
    ax.hist2d(w[:, 0], w[:, 1], weights=area[wall], cmap="Greys", norm=matplotlib.colors.LogNorm(),
              bins=[np.arange(w[:, 0].min(), w[:, 0].max(), 0.03), np.arange(w[:, 1].min(), w[:, 1].max(), 0.03)],
              cmin=1e-6)
    ax.plot([0], [0], "r+", ms=12)
    both_x, both_z = np.concatenate([w[:, 0], fl[:, 0]]), np.concatenate([w[:, 1], fl[:, 1]])
    ax.set_xlim(np.percentile(both_x, 0.2) - 0.3, np.percentile(both_x, 99.8) + 0.3)
    ax.set_ylim(np.percentile(both_z, 0.2) - 0.3, np.percentile(both_z, 99.8) + 0.3)
    if "--lim" in sys.argv:
        x0, x1, z0, z1 = (float(t) for t in option("--lim", "").split(","))
        ax.set_xlim(x0, x1)
        ax.set_ylim(z0, z1)
    if "--outline" in sys.argv:
        o = json.load(open(option("--outline", "")))
        ring = o.get("outline") or o.get("xz")
        if ring:
            r = np.array(ring + [ring[0]])
            ax.plot(r[:, 0], r[:, 1], "g-", lw=1.2)
    ax.set_aspect("equal")
    ax.minorticks_on()
    ax.grid(True, which="major", lw=0.6)
    ax.grid(True, which="minor", lw=0.2)
    ax.set_title(f"{scan.split('/')[-1]}: floor {floor:.2f}, walls {lo}-{hi} m above it (x right, z up)")
    fig.savefig(out, bbox_inches="tight")
    print(f"{out}: floor {floor:.3f}")


if __name__ == "__main__":
    main()
