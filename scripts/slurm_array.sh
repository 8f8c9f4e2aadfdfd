#!/usr/bin/env bash
# A snakesweep sweep as a Slurm job array: each array task runs one shard of the config
# (`run --shard I/N`), all cores of its node with OpenMP; a last step merges the shards.
#
#   sbatch --array=0-7 --cpus-per-task=16 scripts/slurm_array.sh CONFIG.toml OUTDIR
#   sbatch --dependency=afterok:JOBID scripts/slurm_array.sh --merge OUTDIR      # -> OUTDIR/sweep.h5
#
# A task that was killed (time limit, node failure) is simply submitted again: an existing
# shard file is resumed (its finished runs are kept). Environment: SLURM_ARRAY_TASK_ID and
# SLURM_ARRAY_TASK_COUNT (set by Slurm), SLURM_CPUS_PER_TASK (threads), SNAKESWEEP_BIN
# (default build/sweeps/snakesweep). docs/cluster.md.
#SBATCH --job-name=snakesweep
#SBATCH --output=snakesweep_%A_%a.log
set -euo pipefail
BIN=${SNAKESWEEP_BIN:-build/sweeps/snakesweep}
say() { echo "slurm_array.sh: $*" >&2; }
if [ "${1:-}" = "--merge" ]; then
    OUT=${2:?usage: slurm_array.sh --merge OUTDIR}
    shopt -s nullglob
    shards=("$OUT"/shard_*.h5)
    [ ${#shards[@]} -gt 0 ] || { say "no shard files in $OUT"; exit 2; }
    "$BIN" merge "${shards[@]}" -o "$OUT/sweep.h5" --force
    exec "$BIN" classify "$OUT/sweep.h5"
fi
CONFIG=${1:?usage: slurm_array.sh CONFIG.toml OUTDIR}
OUT=${2:?usage: slurm_array.sh CONFIG.toml OUTDIR}
I=${SLURM_ARRAY_TASK_ID:?not an array task (submit with sbatch --array=0-N)}
N=${SLURM_ARRAY_TASK_COUNT:?SLURM_ARRAY_TASK_COUNT is not set}
THREADS=()
[ -n "${SLURM_CPUS_PER_TASK:-}" ] && THREADS=(--threads "$SLURM_CPUS_PER_TASK")
mkdir -p "$OUT"
SHARD="$OUT/shard_$I.h5"
RESUME=()
[ -e "$SHARD" ] && RESUME=(--resume)
say "shard $I of $N -> $SHARD ${RESUME[*]}"
exec "$BIN" run "$CONFIG" --shard "$I/$N" "${THREADS[@]}" "${RESUME[@]}" --no-classify -q -o "$SHARD"
