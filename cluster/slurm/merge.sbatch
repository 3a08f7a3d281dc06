#!/usr/bin/env bash
#SBATCH --job-name=parkstack-merge
#SBATCH --cpus-per-task=1
#SBATCH --output=%x-%j.out
# After the shards: one results file sorted by key, the summary (CSV, JSON, text)
# and JUnit. Same variables as bench-shard.sbatch.
set -euo pipefail
"$PARKSTACK" bench merge "$OUT/merged.jsonl" "$OUT"/shard-*.jsonl
status=0
# Every run is in the merged file already: bench only summarises it.
# shellcheck disable=SC2086
"$PARKSTACK" bench "$EXPERIMENT" --results "$OUT/merged.jsonl" --quiet --summary-csv "$OUT/summary.csv" \
  --summary-json "$OUT/summary.json" --junit "$OUT/junit.xml" ${BENCH_ARGS:-} > "$OUT/summary.txt" || status=$?
[ "$status" -le 1 ]
