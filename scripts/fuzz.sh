#!/usr/bin/env bash
# Builds the libFuzzer harnesses (clang, ASan + UBSan) into build-fuzz/ and
# runs each for SECONDS (default 60), seeded from tests/fuzz/seeds/<format>
# and tests/data/bad_inputs. Exits non-zero on the first crash, leak or
# timeout; the input that caused it is written to build-fuzz/findings/.
# Usage: scripts/fuzz.sh [SECONDS] [HARNESS...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
shift || true
harnesses=("$@")
[ ${#harnesses[@]} -eq 0 ] && harnesses=(obj room ply pcd json decisions session script layout_edits apply_edits)
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHOLORECON_FUZZ=ON >/dev/null
cmake --build build-fuzz -j"$(nproc)"
mkdir -p build-fuzz/findings
for h in "${harnesses[@]}"; do
  corpus="build-fuzz/corpus/$h"
  mkdir -p "$corpus"
  rm -f build-fuzz/findings/"$h"-*  # an earlier run's finding (kept in tests/data/bad_inputs)
  seeds=(tests/fuzz/seeds/"$h")
  case "$h" in obj | room | ply | pcd) seeds+=(tests/data/bad_inputs) ;; esac
  if [ ! -x "build-fuzz/tests/fuzz/fuzz_$h" ]; then
    echo "fuzz: no harness '$h' (harnesses are named as tests/fuzz/seeds/ names them)" >&2
    exit 2
  fi
  echo "fuzz: $h for ${seconds}s"
  # -rss_limit_mb: a reader must not need more than 1 GB for any input of this size.
  "build-fuzz/tests/fuzz/fuzz_$h" "$corpus" "${seeds[@]}" -max_total_time="$seconds" \
    -timeout=10 -rss_limit_mb=1024 -max_len=65536 -print_final_stats=1 \
    -artifact_prefix="build-fuzz/findings/$h-" 2>&1 | grep -E "^(#[0-9]+ *DONE|stat::number_of_executed_units|stat::peak_rss_mb|==|SUMMARY|Test unit written)" || true
  if ls build-fuzz/findings/"$h"-* >/dev/null 2>&1; then
    echo "fuzz: $h found a problem: build-fuzz/findings/$h-*" >&2
    exit 1
  fi
done
echo "fuzz: no crashes, leaks or timeouts"
