#!/usr/bin/env bash
# A Slurm job array running gyroprint-cli batch over a folder of recordings, one shard per
# array task; a dependent job merges the shards into one summary.csv (docs/cli.md, "batch").
#
#   sbatch --array=0-15 --export=ALL,RECORDINGS=/data/night,OUT=/data/night-out \
#          packaging/slurm/gyroprint-batch.sbatch
#
# The merge runs as its own job once every task has finished:
#   sbatch --dependency=afterany:<array job id> --wrap \
#     "gyroprint-cli batch --merge /data/night-out.shard-{1..16} --output /data/night-out"
# (or let this script submit it: set MERGE=1). Extra batch options (--spec, --rate ...) go in
# BATCH_OPTIONS and must be the same for every task, or the merge refuses the shards.
#SBATCH --job-name=gyroprint-batch
#SBATCH --cpus-per-task=4
#SBATCH --mem=8G
#SBATCH --time=04:00:00
#SBATCH --output=gyroprint-batch-%A_%a.log
set -euo pipefail

: "${RECORDINGS:?set RECORDINGS to the folder of recordings}"
: "${OUT:?set OUT to the output folder; shard K writes OUT.shard-K}"
: "${SLURM_ARRAY_TASK_ID:?submit with sbatch --array=0-(N-1)}"
CLI="${GYROPRINT_CLI:-gyroprint-cli}"
read -r -a EXTRA <<< "${BATCH_OPTIONS:-}"

# Slurm numbers the tasks from --array's first index (0 here); gyroprint's K counts from 1.
N="${SLURM_ARRAY_TASK_COUNT:?submit as a job array}"
K=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-0} + 1))

# oneTBB sizes its threads by the CPU affinity mask, i.e. the cores Slurm gave the task.
status=0
"$CLI" batch "$RECORDINGS" --shard "$K/$N" --output "$OUT.shard-$K" "${EXTRA[@]}" || status=$?
# Exit 3 (a unit out of --spec) is a verdict, not a failed task: the merge still runs.
if [ "$status" -ne 0 ] && [ "$status" -ne 3 ]; then exit "$status"; fi

if [ "${MERGE:-0}" = 1 ] && [ "$K" -eq 1 ]; then
  shards=()
  for k in $(seq 1 "$N"); do shards+=("$OUT.shard-$k"); done
  sbatch --dependency="afterok:${SLURM_ARRAY_JOB_ID}" --job-name=gyroprint-merge \
    --output="gyroprint-merge-%j.log" --wrap "$(printf '%q ' "$CLI" batch --merge "${shards[@]}" --output "$OUT")"
fi
exit 0
