#!/usr/bin/env bash
# Iterations per second of a planner on a few scenes, as `plan` counts them
# (max_iterations' unit: the Accelerated RRT*'s iterations, Hybrid A*'s expansions,
# the OMPL planners' termination checks), with a wall-clock budget alone: what a
# count of the closed loop's budget table (planner/closed_loop_budget.hpp) costs.
# Usage: bench/iteration_rates.sh [SECONDS=4] [PLANNER...]
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/release/apps/parkstack
seconds="${1:-4}"
shift || true
planners=("${@:-ompl-rrtconnect ompl-rrtstar ompl-informed-rrtstar ompl-bitstar}")
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
echo "# $(date -u +%FT%TZ) commit $(git rev-parse --short HEAD) on $(hostname), ${seconds} s each"
printf 'planner\tscenario\tstatus\titerations\tseconds\titerations_per_s\n'
for p in ${planners[@]}; do
  for scenario in scenarios/paper/parallel_circle_1.json scenarios/examples/alley_turnaround.json scenarios/tpcap/Case1.csv; do
    "$bin" plan "$scenario" --planner "$p" --iterations 100000000 --time-budget "$seconds" -o "$work/plan.json" > /dev/null || true
    python3 - "$p" "$scenario" "$work/plan.json" <<'PY'
import json, os, sys
p, scenario, file = sys.argv[1:4]
j = json.load(open(file))
print(p, os.path.basename(scenario), j["status"], j["iterations"], f'{j["elapsed_s"]:.2f}', round(j["iterations"] / j["elapsed_s"]), sep="\t")
PY
  done
done
