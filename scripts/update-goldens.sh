#!/usr/bin/env bash
# Regenerates the golden snapshots in screenshots/ from the current renderer
# (synthetic room: l-shape seed 1; real scan: ../shared/data collabxr when
# present). Look at every image before committing them.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
HOLORECON_UPDATE_GOLDENS=1 build/tests/test_render
# The README's strip of stage snapshots.
build/holorecon synth --layout l-shape --seed 1 --out build/readme-room/room.obj >/dev/null
build/holorecon run build/readme-room/room.obj --out build/readme-room/out --snapshots -q
echo "goldens written to screenshots/; stage snapshots in build/readme-room/out/snapshots/"
