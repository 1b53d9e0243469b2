#!/usr/bin/env bash
# Regenerates the golden images in screenshots/ from the current renderer
# (synthetic rooms; real scans from ../shared/data when present): stage
# snapshots, the editor's windows, the floor plans. Look at every image before
# committing them (git diff shows which changed).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
HOLORECON_UPDATE_GOLDENS=1 build/tests/test_render
# The editor's windows (offscreen; the real-scan plan view when ../shared/data
# is there) and the floor plans rendered from SVG and PDF.
HOLORECON_UPDATE_GOLDENS=1 build/tests/test_gui --gtest_filter='*Offscreen*:*PlanView*'
HOLORECON_UPDATE_GOLDENS=1 build/tests/test_plan_export --gtest_filter='*Golden*'
# The README's strip of stage snapshots.
build/holorecon synth --layout l-shape --seed 1 --out build/readme-room/room.obj >/dev/null
build/holorecon run build/readme-room/room.obj --out build/readme-room/out --snapshots -q
echo "goldens written to screenshots/; stage snapshots in build/readme-room/out/snapshots/"
