#!/usr/bin/env bash
# Trace one run as a Slurm array job: task K of N traces shard K/N into its own directory on
# the shared file system; a second job, started when every task succeeded, merges them.
#
#   sbatch --array=0-15 --cpus-per-task=16 examples/distributed/slurm-shards.sh
#   sbatch --dependency=afterok:JOBID --wrap "raymap merge $OUT/shard-* -o $OUT/map"
#
# A failed or killed task is retried alone (`sbatch --array=K ...`): shards are independent,
# and the same K/N always traces the same parts, bit for bit.
#SBATCH --job-name=raymap-shards
#SBATCH --output=raymap-shard-%a.log
set -euo pipefail
RAYMAP="${RAYMAP:-raymap}"
SCENE="${SCENE:-examples/lens.toml}"
OUT="${OUT:-/shared/raymap/lens-run}"
N="${SLURM_ARRAY_TASK_COUNT:?run as an array job (or set SLURM_ARRAY_TASK_COUNT)}"
K="${SLURM_ARRAY_TASK_ID:?run as an array job (or set SLURM_ARRAY_TASK_ID)}"
RAYS_ARG=()
[ -n "${RAYS:-}" ] && RAYS_ARG=(--rays "$RAYS")
mkdir -p "$OUT"
# A retried task starts from a clean directory: a killed one left an interrupted shard.
rm -rf "$OUT/shard-$K"
"$RAYMAP" trace "$SCENE" -o "$OUT/shard-$K" --shard "$K/$N" \
  --threads "${SLURM_CPUS_PER_TASK:-1}" "${RAYS_ARG[@]}"
