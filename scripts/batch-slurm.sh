#!/usr/bin/env bash
# One scan of a batch as a Slurm array task: `holorecon batch --task K` with
# K the array index, on whichever node Slurm gives (SCANS and OUT on a shared
# file system, holorecon installed or named by $HOLORECON). Then the summary
# once all have ended:
#   n=$(holorecon batch SCANS --list | wc -l)
#   job=$(sbatch --parsable --array=1-$n scripts/batch-slurm.sh SCANS OUT)
#   sbatch --dependency=afterany:$job --wrap "holorecon batch --summarize OUT"
#SBATCH --job-name=holorecon-batch
#SBATCH --cpus-per-task=2
#SBATCH --mem=4G
set -euo pipefail
holo=${HOLORECON:-holorecon}
exec "$holo" batch "$1" --out "$2" --task "${SLURM_ARRAY_TASK_ID:?run this as an sbatch --array job}"
