#!/usr/bin/python3
"""From the corners a person read off a map (scripts/annotation-map.py) to an
annotated outline (tests/data/annotations/README.md): each side is refitted to
the wall triangles near it by ../shared/tools/refit-outline.py, which uses
nothing of holorecon; a side with under 0.3 m2 of wall triangles (never seen),
or one named in --keep, stays where it was drawn; the corners are where the
sides meet.

    scripts/annotate-outline.py SCAN APPROX.json [--mirror-z] [--floor Y] [--keep 1,5]

APPROX.json: {"xz": [[x, z], ...]}. Prints {"floor_y", "xz", "edge_support_m2",
"area_m2"}. Needs Debian's python3-numpy and python3-matplotlib."""
import json
import os
import subprocess
import sys

REFIT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "shared", "tools",
                     "refit-outline.py")
MIN_SUPPORT = 0.3  # m2 of wall triangles along a side for it to count as seen


def meet(p, u, q, v):
    det = u[0] * (-v[1]) - u[1] * (-v[0])
    t = ((q[0] - p[0]) * (-v[1]) - (q[1] - p[1]) * (-v[0])) / det
    return [round(p[0] + t * u[0], 3), round(p[1] + t * u[1], 3)]


def area(c):
    return abs(sum(c[i][0] * c[(i + 1) % len(c)][1] - c[(i + 1) % len(c)][0] * c[i][1]
                   for i in range(len(c)))) / 2


def main():
    scan, approx_path = sys.argv[1], sys.argv[2]
    extra = sys.argv[3:]
    keep = set()
    if "--keep" in extra:
        k = extra.index("--keep")
        keep = {int(v) for v in extra[k + 1].split(",")}
        del extra[k:k + 2]
    approx = json.load(open(approx_path))["xz"]
    plot = os.path.join(os.environ.get("TMPDIR", "/tmp"), "refit-outline.png")
    r = json.loads(subprocess.check_output(["/usr/bin/python3", REFIT, scan, approx_path, plot] + extra))
    ref, support = r["xz"], r["edge_support_m2"]
    n = len(approx)
    lines = []
    for j in range(n):
        a, b = (ref[j], ref[(j + 1) % n]) if support[j] >= MIN_SUPPORT and j not in keep else \
            (approx[j], approx[(j + 1) % n])
        lines.append((a, [b[0] - a[0], b[1] - a[1]]))
    final = [meet(*lines[i - 1], *lines[i]) for i in range(n)]
    print(json.dumps({"floor_y": r["floor_y"], "xz": final, "edge_support_m2": support,
                      "area_m2": round(area(final), 2)}))


if __name__ == "__main__":
    main()
