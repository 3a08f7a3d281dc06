#!/usr/bin/env bash
# How long the closed loop's deterministic budgets take (planner/closed_loop_budget.hpp):
# `parkstack run` with its defaults on every shipped scenario and TPCAP case, one
# seed, and for each the verdict, the plan's status, iterations (every stage's),
# wall time and whether the wall-clock cap ended a stage. Run it on an idle machine;
# the budgets are chosen so that the slowest plan stays within 10 s here.
# Usage: bench/closed_loop_budgets.sh [extra run flags, e.g. --planner hybrid-astar]
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/release/apps/parkstack
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
echo "# $(date -u +%FT%TZ) commit $(git rev-parse --short HEAD) on $(hostname), run flags: ${*:-(defaults)}"
printf 'scenario\tpass\tstatus\titerations\tplan_s\tstopped_by_clock\n'
for scenario in scenarios/{paper,examples,tpcap,tpcap_benchmark}/*; do
  out="$work/$(basename "$scenario")"
  "$bin" run "$scenario" --out "$out" "$@" > /dev/null 2>&1 || true
  python3 - "$scenario" "$out" <<'PY'
import json, os, sys
scenario, out = sys.argv[1:3]
verdict = json.load(open(os.path.join(out, "verdict.json")))
plan = json.load(open(os.path.join(out, "plan.json")))
print(os.path.basename(scenario), verdict["pass"], plan["status"], plan["iterations"], f'{plan["elapsed_s"]:.2f}',
      plan["stopped_by_clock"], sep="\t")
PY
done
