#!/usr/bin/env bash
# Final-error distribution of closed-loop runs over many seeds (issue 4):
# plans and executes each paper scenario with seeds 1..N and summarises verdict.json.
# Usage: bench/closed_loop_errors.sh [N=100] [OUT=out/closed_loop]
set -euo pipefail
cd "$(dirname "$0")/.."
n="${1:-100}"
out="${2:-out/closed_loop}"
bin=build/release/apps/parkstack
echo "# $(date -u +%FT%TZ) commit $(git rev-parse --short HEAD), seeds 1..$n"
for scenario in scenarios/paper/*.json; do
  name=$(basename "$scenario" .json)
  for seed in $(seq 1 "$n"); do
    "$bin" run "$scenario" --seed "$seed" --out "$out/$name/$seed" > /dev/null || true
  done
  python3 - "$out/$name" "$name" <<'PY'
import json, math, os, sys
root, name = sys.argv[1], sys.argv[2]
vs = []
for d in sorted(os.listdir(root)):
    p = os.path.join(root, d, "verdict.json")
    if os.path.exists(p):
        vs.append(json.load(open(p)))
def pct(v, q):
    v = sorted(v); return v[max(1, math.ceil(q * len(v))) - 1] if v else float("nan")
passed = sum(v["pass"] for v in vs)
vs = [v for v in vs if v["driven"]]  # a run with no path has no drive metrics (null)
pos = [v["final_position_error_m"] for v in vs]
head = [v["final_heading_error_rad"] for v in vs]
clr = [v["min_clearance_m"] for v in vs]
cte = [v["max_cross_track_m"] for v in vs]
print(f"{name}: {passed}/{len(vs)} passed | final position error m: median {pct(pos,.5):.4f} p95 {pct(pos,.95):.4f} max {pct(pos,1):.4f}"
      f" | heading rad: median {pct(head,.5):.4f} p95 {pct(head,.95):.4f} | max cross-track m: median {pct(cte,.5):.3f} p95 {pct(cte,.95):.3f}"
      f" | min clearance m: median {pct(clr,.5):.3f} p5 {pct(clr,.05):.3f}")
PY
done
