#!/usr/bin/env python3
"""Checks that includes point one way: from a higher layer down to a lower
one (or within a layer), never up. Exits 1 listing each include that goes up.

The layers, lowest first (DEVELOPERS.md draws them):
  base        core/ root files (geometry, polygons, params, formats, ids,
              colours, errors...), core/io, core/import, core/modules, core/memory
  algorithms  core/mesh, core/layout, core/synth
  pipeline    core/stages and the pipeline around them (pipeline*, report*,
              decisions*, id_check*)
  exporters   core/export, core/registration: what works on finished runs
              (exports; two runs brought into one frame)
  panels      panels/ (the action layer and the ImGui panels; no GL)
  viewer      viewer/ (window, renderer, camera, programs)
Besides, io never includes import (io sits under every reader and writer).

An include "x.h" is looked up beside the including file, then under core/,
panels/ and viewer/ (the include roots of the targets). System and library
headers (<...>) are not checked."""
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LAYERS = ["base", "algorithms", "pipeline", "exporters", "panels", "viewer"]
PIPELINE_ROOT_FILES = re.compile(r"^core/(pipeline|report|decisions|id_check)[\w.]*$")
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)
SEARCH = ["core", "panels", "viewer"]


def layer_of(path):
    """The layer of a file given relative to the project root, None outside them."""
    parts = path.split("/")
    if parts[0] == "panels":
        return "panels"
    if parts[0] == "viewer":
        return "viewer"
    if parts[0] != "core":
        return None
    if len(parts) == 2:
        return "pipeline" if PIPELINE_ROOT_FILES.match(path) else "base"
    sub = parts[1]
    if sub in ("io", "import", "modules", "memory"):
        return "base"
    if sub in ("mesh", "layout", "synth"):
        return "algorithms"
    if sub == "stages":
        return "pipeline"
    if sub in ("export", "registration"):
        return "exporters"
    return None


def resolve(including, name):
    here = os.path.dirname(including)
    for base in [here] + SEARCH:
        candidate = os.path.normpath(os.path.join(base, name))
        if os.path.isfile(os.path.join(ROOT, candidate)):
            return candidate
    return None


def sources():
    for top in ("core", "panels", "viewer"):
        for dirpath, _, files in os.walk(os.path.join(ROOT, top)):
            for f in sorted(files):
                if f.endswith((".h", ".cpp")):
                    yield os.path.relpath(os.path.join(dirpath, f), ROOT)


def violations():
    out = []
    for src in sources():
        src_layer = layer_of(src)
        with open(os.path.join(ROOT, src), encoding="utf-8") as fh:
            text = fh.read()
        for name in INCLUDE.findall(text):
            target = resolve(src, name)
            if target is None:
                continue  # a generated header (build/) or a library's
            dst_layer = layer_of(target)
            if src_layer is None or dst_layer is None:
                continue
            if LAYERS.index(dst_layer) > LAYERS.index(src_layer):
                out.append(f"{src} ({src_layer}) includes {target} ({dst_layer})")
            elif src.startswith("core/io/") and target.startswith("core/import/"):
                out.append(f"{src} (io) includes {target} (a reader)")
    return out


def main():
    bad = violations()
    for v in bad:
        print(v)
    if bad:
        print(f"{len(bad)} include(s) point up a layer (scripts/check-layers.py)")
        return 1
    print("check-layers: every include points down or within its layer")
    return 0


if __name__ == "__main__":
    sys.exit(main())
