#!/usr/bin/env bash
# The planner linked against shared libraries (the default build) against the
# same code in static libraries: the same 150 seeds on the paper's slot, in
# alternating rounds so that the machine's load falls on both alike.
#   bench/shared_vs_static.sh [ROUNDS=3]
# Builds build/static (static libraries, the binary only) when it is missing.
set -euo pipefail
cd "$(dirname "$0")/.."
rounds="${1:-3}"
[ -x build/static/apps/parkstack ] || {
  cmake -S . -B build/static -G Ninja -DCMAKE_BUILD_TYPE=Release -DBUILD_SHARED_LIBS=OFF -DPARKSTACK_BUILD_TESTS=OFF \
    -DPARKSTACK_PYTHON=OFF -DPARKSTACK_BUILD_BENCH=OFF > /dev/null
  cmake --build build/static --target parkstack > /dev/null
}
work=$(mktemp -d "${TMPDIR:-/tmp}/parkstack_shared_static_XXXXXX")
trap 'rm -rf "$work"' EXIT
for round in $(seq "$rounds"); do
  for kind in static release; do
    "build/$kind/apps/parkstack" bench scenarios/paper/parallel_no_obstacle.json --runs 150 --jobs 1 --quiet \
      --time-budget 10 --results "$work/$kind-$round.jsonl" > /dev/null
  done
done
/usr/bin/python3 - "$work" <<'PY'
import glob, json, statistics, sys
for kind, label in (("static", "static libraries"), ("release", "shared libraries")):
    rounds = [[json.loads(line)["planner_time_s"] for line in open(f)] for f in sorted(glob.glob(f"{sys.argv[1]}/{kind}-*.jsonl"))]
    print(f"{label}: planner time per round, median (ms) {[round(statistics.median(r) * 1e3, 2) for r in rounds]}, "
          f"total (s) {[round(sum(r), 2) for r in rounds]}, all rounds {sum(map(sum, rounds)):.2f} s")
PY
