#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole pipeline on the bundled
# default scan: a synthetic L-shaped room generated with a fixed seed.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
mkdir -p out
build/holorecon synth --layout l-shape --seed 1 --out out/default-room.obj
build/holorecon run out/default-room.obj --out out/default-room --export out/default-room.glb
echo "Ground truth of the room: out/default-room.gt.json"
