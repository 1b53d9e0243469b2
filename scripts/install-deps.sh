#!/usr/bin/env bash
# Installs every Debian package holorecon needs, only what is missing.
# Safe to run twice: packages already installed are skipped, and apt-get is
# not called at all when nothing is missing.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config clang-format python3
  libpcl-dev libvtk9-dev libcgal-dev libeigen3-dev libgmp-dev libmpfr-dev libglpk-dev libboost-dev
  libflann-dev libqhull-dev liblz4-dev  # PCL templates compiled in core (core/CMakeLists.txt)
  libgtest-dev libbenchmark-dev
  nlohmann-json3-dev libcli11-dev libfast-float-dev libtinygltf-dev libstb-dev
  libimgui-dev libglfw3-dev libosmesa6-dev libgl-dev
  libcairo2-dev libdxflib-dev fonts-dejavu-core  # floor plans: SVG/PDF, DXF, the font drawn
  libifcplusplus-dev  # the building model: IFC4 entities, STEP writer and reader (tests: its geometry)
  librsvg2-bin poppler-utils  # the plan tests render SVG and PDF to PNG (rsvg-convert, pdftoppm)
  xvfb xauth xdotool  # GUI tests in a real window, driven as a person would
  parallel  # scripts/batch-parallel.sh and its test: batch tasks under GNU parallel
  x11-apps netpbm  # ... and their screenshots (xwd, xwdtopnm, pnmtopng)
  clang libclang-rt-14-dev  # scripts/fuzz.sh: libFuzzer and the sanitizer runtimes
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
