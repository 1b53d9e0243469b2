#!/usr/bin/env bash
# Builds the whole project with AddressSanitizer + UBSan (HOLORECON_SANITIZE)
# into build-asan/ and runs every test there. Any sanitizer report fails the
# test that caused it (-fno-sanitize-recover); LeakSanitizer reports leaks.
# Usage: scripts/sanitize.sh [ctest arguments...]  (BUILD_DIR=build-asan)
set -euo pipefail
cd "$(dirname "$0")/.."
dir="${BUILD_DIR:-build-asan}"
# -O1 -g1: line tables are all a report's stack needs; CGAL's templates build
# faster with less optimisation and debug information (28 min for everything
# on 2 busy cores, tests 8 min).
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHOLORECON_SANITIZE=ON \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DHOLORECON_BUILD_BENCH=OFF >/dev/null
cmake --build "$dir" -j"$(nproc)"
cd "$dir"
# Debian's PCL and VTK are not instrumented; suppressions name what is theirs.
# alloc_dealloc_mismatch=0: PCL's vtk2mesh (Debian's build, reached by a test's
# STL baseline) frees with delete what VTK malloc'ed; our own code has GCC's
# -Wmismatched-new-delete (in -Wall) for that.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:alloc_dealloc_mismatch=0"
export LSAN_OPTIONS="suppressions=$PWD/../tests/sanitizer/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$PWD/../tests/sanitizer/ubsan.supp"
ctest --output-on-failure -j"$(nproc)" "$@"
