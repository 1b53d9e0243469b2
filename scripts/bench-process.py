#!/usr/bin/env python3
"""Whole-process timings, as users see them: start-up, `holorecon run` up to
the walls and through the whole pipeline, beside the plain PCL way
(build/holorecon_pcl_way: the OBJ's vertices read in a getline loop, voxel
grid, RANSAC the planes), on synthetic rooms of about 30 k, 300 k and 3 M
triangles (a size ladder: add 30000000 to --sizes for a 2 GB OBJ), with each
stage's time from the last run's report.json, so the growth with size shows.

Runs are interleaved (one of each command in turn, `--repeats` times) so that a
busy machine slows them alike; medians are reported, with each command's ratio
to the PCL way and its peak memory (maximum resident set, from wait4).

    scripts/bench-process.py [--build build] [--sizes 30000,300000] [--repeats 5]
                             [--compare /path/to/an/older/holorecon]

`--compare` times another holorecon binary in the same interleaving (a
before/after figure from one run of this script).
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time


def run_once(cmd):
    """Wall time in ms and peak RSS in MB of one process (its output discarded)."""
    t0 = time.perf_counter()
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(p.pid, 0)
    ms = (time.perf_counter() - t0) * 1000
    err = p.stderr.read().decode(errors="replace")
    p.stderr.close()
    p.returncode = os.waitstatus_to_exitcode(status)
    if p.returncode != 0:
        sys.exit(f"bench-process: {' '.join(cmd)} failed ({p.returncode}):\n{err}")
    return ms, usage.ru_maxrss / 1024.0


def room(work, holorecon, n):
    """A synthetic room of about n triangles (cached)."""
    obj = os.path.join(work, f"room{n}.obj")
    if not os.path.exists(obj):
        subprocess.run([holorecon, "synth", "--seed", "5", "--triangles", str(n), "--out", obj],
                       check=True, stdout=subprocess.DEVNULL)
    return obj


def stage_times(report):
    """Each stage's milliseconds in a run's report.json (its timings)."""
    import json
    with open(report) as f:
        j = json.load(f)
    t = j.get("timings_ms", j.get("timings", {}))
    return {k: float(v) for k, v in t.items() if isinstance(v, (int, float))}


def triangles(obj):
    with open(obj, "rb") as f:
        return sum(1 for line in f if line.startswith(b"f "))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--build", default="build")
    ap.add_argument("--sizes", default="30000,300000,3000000")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--compare", help="another holorecon binary, timed beside this one")
    ap.add_argument("--work", default=os.path.join(tempfile.gettempdir(), "holorecon-bench"))
    a = ap.parse_args()
    holo = os.path.abspath(os.path.join(a.build, "holorecon"))
    pcl_way = os.path.abspath(os.path.join(a.build, "holorecon_pcl_way"))
    os.makedirs(a.work, exist_ok=True)
    binaries = [("holorecon", holo)] + ([("compare", os.path.abspath(a.compare))] if a.compare else [])

    # Start-up: --help loads what every command loads and reads nothing.
    startup = {name: [] for name, _ in binaries}
    base_rss = {}
    for _ in range(max(9, a.repeats)):
        for name, b in binaries:
            ms, rss = run_once([b, "--help"])
            startup[name].append(ms)
            base_rss[name] = rss
    print("| command | median ms | peak MB |")
    print("|---|---|---|")
    for name, _ in binaries:
        print(f"| {name} --help | {statistics.median(startup[name]):.1f} | {base_rss[name]:.0f} |")
    print()

    stage_ms = {}
    print("| triangles | command | median ms | x PCL way | peak MB | bytes/triangle beyond --help |")
    print("|---|---|---|---|---|---|")
    for n in [int(s) for s in a.sizes.split(",")]:
        obj = room(a.work, holo, n)
        tri = triangles(obj)
        cmds = [("PCL way", [pcl_way, obj], None)]
        for name, b in binaries:
            out = os.path.join(a.work, f"out-{name}")
            cmds.append((f"{name} run --until walls", [b, "run", obj, "--out", out, "--until", "walls"], name))
            cmds.append((f"{name} run", [b, "run", obj, "--out", out], name))
        times = {c[0]: [] for c in cmds}
        peaks = {c[0]: 0.0 for c in cmds}
        for _ in range(a.repeats):
            for label, cmd, _ in cmds:
                ms, rss = run_once(cmd)
                times[label].append(ms)
                peaks[label] = max(peaks[label], rss)
        pcl_ms = statistics.median(times["PCL way"])
        for label, _, name in cmds:
            med = statistics.median(times[label])
            beyond = "" if name is None else f"{(peaks[label] - base_rss[name]) * 1048576 / tri:.0f}"
            print(f"| {tri} | {label} | {med:.0f} | {med / pcl_ms:.2f} | {peaks[label]:.0f} | {beyond} |")
        stage_ms[tri] = stage_times(os.path.join(a.work, "out-holorecon", "report.json"))
    print()
    stages = list(next(iter(stage_ms.values())).keys()) if stage_ms else []
    print("| triangles | " + " | ".join(stages) + " |")
    print("|---|" + "---|" * len(stages))
    for tri, ms in stage_ms.items():
        print(f"| {tri} | " + " | ".join(f"{ms.get(s, 0):.0f}" for s in stages) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
