#!/usr/bin/env bash
# Installs what is missing, builds, generates the bundled default scan (a
# synthetic L-shaped room, fixed seed) and opens it in the editor. With no
# display it runs the whole pipeline headless instead, and says so.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
mkdir -p out
build/holorecon synth --layout l-shape --seed 1 --out out/default-room.obj
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  exec build/holorecon out/default-room.obj
fi
echo "demo: no display, so running the pipeline headless (the editor needs a display or xvfb-run)"
build/holorecon run out/default-room.obj --out out/default-room --export out/default-room.glb --snapshots
echo "Ground truth of the room: out/default-room.gt.json; stage snapshots: out/default-room/snapshots/"
