#!/bin/bash
# Wall time of an N-task Slurm array (bench-array.sbatch + the dependent bench-merge.sbatch) vs
# one unsharded `terraplan bench` over the same config, on a single-node Slurm started here
# (tests/slurm/local-slurm.sh; needs root). Prints each repetition and the medians; asserts
# nothing. On one node the tasks share its cores (--exclusive=user), so the speed-up is
# bounded by the cores: a cluster gives each task a node.
#   bench/slurm_wall_time.sh [CFG] [REPS] [TASKS] [bench options]   (default maps/demo.cfg 3 2 --runs 4)
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
cfg=$(realpath "${1:-$src/maps/demo.cfg}") reps=${2:-3} tasks=${3:-2}
shift $(($# < 3 ? $# : 3))
opts=("$@")
[ ${#opts[@]} -gt 0 ] || opts=(--runs 4)
export TERRAPLAN=${TERRAPLAN:-$src/build/apps/terraplan}
work=$(mktemp -d /tmp/terraplan-slurm-bench.XXXXXX)
trap '"$src/tests/slurm/local-slurm.sh" stop "$work/slurm"; rm -rf "$work"' EXIT
"$src/tests/slurm/local-slurm.sh" start "$work/slurm" >/dev/null
export SLURM_CONF=$work/slurm/slurm.conf
now() { date +%s.%N; }
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
echo "config $cfg, ${opts[*]}, $tasks tasks, $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
for r in $(seq "$reps"); do
    t0=$(now)
    "$TERRAPLAN" bench "$cfg" --output "$work/whole-$r" "${opts[@]}" >/dev/null 2>&1
    t1=$(now)
    base=$work/array-$r
    jid=$(sbatch --parsable --exclusive=user --chdir "$work" --output "$work/%A_%a.out" --array=1-"$tasks" \
        "$src/scripts/slurm/bench-array.sbatch" "$cfg" "$base" "${opts[@]}")
    jid=${jid%%;*}
    mid=$(sbatch --parsable --chdir "$work" --output "$work/merge-%j.out" --dependency=afterok:"$jid" \
        "$src/scripts/slurm/bench-merge.sbatch" "$cfg" "$base")
    mid=${mid%%;*}
    while [ -n "$(squeue -h -j "$jid" 2>/dev/null)" ]; do sleep 0.2; done
    t2=$(now)
    while [ -n "$(squeue -h -j "$mid" 2>/dev/null)" ]; do sleep 0.2; done
    t3=$(now)
    [ -f "$base/merged/benchmark.db" ] || { echo "repetition $r: no merged database" >&2; cat "$work"/*.out >&2; exit 1; }
    w=$(awk "BEGIN { print $t1 - $t0 }") a=$(awk "BEGIN { print $t2 - $t1 }") m=$(awk "BEGIN { print $t3 - $t1 }")
    echo "$w $a $m" >>"$work/times"
    printf 'rep %d: unsharded %.1f s; array (%d tasks) %.1f s, with the merge job %.1f s\n' "$r" "$w" "$tasks" "$a" "$m"
done
printf 'median: unsharded %.1f s; array %.1f s, with the merge job %.1f s\n' "$(cut -d' ' -f1 "$work/times" | median)" \
    "$(cut -d' ' -f2 "$work/times" | median)" "$(cut -d' ' -f3 "$work/times" | median)"
