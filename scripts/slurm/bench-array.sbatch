#!/bin/bash
# One shard of a terraplan benchmark per Slurm array task, each task on a node of its own (so
# that no other job disturbs its timings and memory figures).
#
#   jid=$(sbatch --parsable --array=1-N scripts/slurm/bench-array.sbatch CFG OUTBASE [bench options])
#   sbatch --dependency=afterok:${jid%%;*} scripts/slurm/bench-merge.sbatch CFG OUTBASE
#
# Array task ID writes the results folder OUTBASE/task-ID of shard I/N (`terraplan bench
# --shard auto`: N tasks, I the task's place in the array, so --array=0-7 or 5-12:1 work too;
# a list such as --array=1,3,8 is refused). Bench options (--runs, --time, --max-cells) are
# passed on; every task must get the same ones (the merge checks). The merge job
# (bench-merge.sbatch) makes OUTBASE/merged from all of them once every task succeeded.
# Relative paths are relative to the folder sbatch was called from. The program is $TERRAPLAN,
# else `terraplan` on the PATH, else build/apps/terraplan in the submitting folder.
# To run one failed task again, run its shard by hand (not --array=ID, which is an array of one):
#   terraplan bench CFG --shard I/N --output OUTBASE/task-ID
#SBATCH --job-name=terraplan-bench
#SBATCH --nodes=1
#SBATCH --ntasks=1
#SBATCH --exclusive
set -euo pipefail
if [ $# -lt 2 ]; then
    echo "usage: sbatch --array=1-N $0 CFG OUTBASE [bench options]" >&2
    exit 2
fi
cfg=$1 base=$2
shift 2
if [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
    echo "bench-array.sbatch: not a Slurm array task; submit with sbatch --array=1-N" >&2
    exit 2
fi
terraplan=${TERRAPLAN:-$(command -v terraplan || echo "${SLURM_SUBMIT_DIR:-.}/build/apps/terraplan")}
mkdir -p "$base"
echo "terraplan bench on $(hostname): array job ${SLURM_ARRAY_JOB_ID:-?} task $SLURM_ARRAY_TASK_ID -> $base/task-$SLURM_ARRAY_TASK_ID"
# No plots per task: the merge job makes them once, from all the logs.
exec "$terraplan" bench "$cfg" --shard auto --no-plots --output "$base/task-$SLURM_ARRAY_TASK_ID" "$@"
