#!/usr/bin/env bash
# A folder of scans through GNU parallel, one `holorecon batch --task K` per
# scan, then the summary: the same OUT/summary.json and summary.html as
# `holorecon batch SCANS --out OUT --jobs N`. Anything after OUT goes to
# parallel: `-j 4`, or `--sshlogin host1,host2` to spread the tasks over
# machines that see SCANS and OUT at the same paths (a shared folder) and
# have holorecon installed ($HOLORECON names it; the build's by default).
# Usage: scripts/batch-parallel.sh SCANS OUT [parallel options...]
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: $0 SCANS OUT [parallel options...]" >&2
  exit 1
fi
scans=$1
out=$2
shift 2
holo=${HOLORECON:-$(cd "$(dirname "$0")/.." && pwd)/build/holorecon}
"$holo" batch "$scans" --list | cut -f1 |
  parallel --will-cite --halt never "$@" "$holo" batch "$scans" --out "$out" --task {}
"$holo" batch --summarize "$out"
