#!/usr/bin/env bash
# The planner comparison of issue 3 / docs/planner.md: our Accelerated RRT*
# (euclidean + dijkstra, the paper's configuration) next to OMPL's RRTConnect
# and RRT* on the same scenario, checker and machine, in one run.
# Usage: bench/planner_comparison.sh [ARRT_RUNS=1000] [OMPL_RUNS=200] [OUT=out/bench]
set -euo pipefail
cd "$(dirname "$0")/.."
arrt_runs="${1:-1000}"
ompl_runs="${2:-200}"
out="${3:-out/bench}"
bin=build/release/apps/parkstack
scenario=scenarios/paper/parallel_no_obstacle.json
mkdir -p "$out"
echo "# $(date -u +%FT%TZ) commit $(git rev-parse --short HEAD) on $(nproc) cores: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2)"
"$bin" bench "$scenario" --runs "$arrt_runs" --quiet --results "$out/arrt.jsonl" --summary-csv "$out/arrt.csv"
for p in ompl-rrtconnect ompl-rrtstar; do
  "$bin" bench "$scenario" --runs "$ompl_runs" --planner "$p" --quiet --results "$out/$p.jsonl" --summary-csv "$out/$p.csv"
done
