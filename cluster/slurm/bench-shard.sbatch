#!/usr/bin/env bash
#SBATCH --job-name=parkstack-bench
#SBATCH --cpus-per-task=1
#SBATCH --output=%x-%A_%a.out
# One shard of an experiment: shard $SLURM_ARRAY_TASK_ID of $SLURM_ARRAY_TASK_COUNT
# (cluster/slurm/submit sets the array and these variables):
#   PARKSTACK   the parkstack binary, EXPERIMENT the experiment file,
#   OUT         a folder every node sees, BENCH_ARGS more bench flags (optional).
# A resubmitted shard resumes from its results file.
set -euo pipefail
status=0
# shellcheck disable=SC2086 # BENCH_ARGS is a list of flags
"$PARKSTACK" bench "$EXPERIMENT" --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --results "$OUT/shard-$SLURM_ARRAY_TASK_ID.jsonl" --quiet ${BENCH_ARGS:-} || status=$?
# Exit 1 is an honest result (a run failed); the merge still goes ahead. Anything else is an error.
[ "$status" -le 1 ]
