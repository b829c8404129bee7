#!/bin/bash
# The merge after bench-array.sbatch: the results folders OUTBASE/task-* of every array task
# become one results folder OUTBASE/merged (logs and pictures of all shards; database, table and
# plots from all the logs), with `terraplan merge`, which checks that they are the shards of
# CFG (same bytes, same N) and that none is missing.
#
#   sbatch --dependency=afterok:JOBID scripts/slurm/bench-merge.sbatch CFG OUTBASE [merge options]
#
# JOBID is the array job's id: afterok waits for all its tasks and runs only if all succeeded
# (if one fails, this job is cancelled: --kill-on-invalid-dep). Merge options: e.g. --overwrite.
#SBATCH --job-name=terraplan-merge
#SBATCH --nodes=1
#SBATCH --ntasks=1
#SBATCH --kill-on-invalid-dep=yes
set -euo pipefail
if [ $# -lt 2 ]; then
    echo "usage: sbatch --dependency=afterok:JOBID $0 CFG OUTBASE [merge options]" >&2
    exit 2
fi
cfg=$1 base=$2
shift 2
terraplan=${TERRAPLAN:-$(command -v terraplan || echo "${SLURM_SUBMIT_DIR:-.}/build/apps/terraplan")}
# The tasks' folders only (not task-ID.lock, nor a killed run's task-ID.running-PID).
shards=()
for d in "$base"/task-*; do
    [[ -d $d && ${d##*/} =~ ^task-[0-9]+$ ]] && shards+=("$d")
done
if [ ${#shards[@]} -eq 0 ]; then
    echo "bench-merge.sbatch: no task folders $base/task-ID (did the array job run?)" >&2
    exit 2
fi
exec "$terraplan" merge --config "$cfg" --output "$base/merged" "$@" "${shards[@]}"
