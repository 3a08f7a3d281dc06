#!/usr/bin/env bash
# Shows that a change meant only for speed leaves the searches as they were: two
# builds plan the same scenes, and every answer is compared.
# - Hybrid A* on every shipped scene, TPCAP case and lot (a bound on expansions,
#   none that the clock reaches first): its expansions, tree size, status, cost
#   and the path (its JSON's hash).
# - The Accelerated RRT* in the paper's mode on SEEDS seeds of the paper's slot and
#   of TPCAP Case4: each seed's iterations, tree size, status and costs.
# Counters of checks and solves are printed, not compared (a faster check may ask less).
# Usage: bench/same_search.sh OLD_BUILD_DIR NEW_BUILD_DIR [SEEDS=200]
#   (build directories as `scripts/build release` makes them: build/release)
# Exits 1 when any answer differs.
set -euo pipefail
cd "$(dirname "$0")/.."
old="$1/apps/parkstack"
new="$2/apps/parkstack"
seeds="${3:-200}"
for bin in "$old" "$new"; do
  [[ -x "$bin" ]] || { echo "same_search.sh: $bin: no parkstack binary there" >&2; exit 2; }
done
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

for scene in scenarios/examples/*.json scenarios/lots/*.json scenarios/tpcap/*.csv; do
  for side in old new; do
    bin="$old"; [[ "$side" == new ]] && bin="$new"
    "$bin" plan "$scene" --planner hybrid-astar --iterations 1000000 --time-budget 600 -o "$work/$side.json" \
      > /dev/null 2>&1 || true
  done
  python3 - "$scene" "$work/old.json" "$work/new.json" >> "$work/hybrid.tsv" <<'PY'
import hashlib, json, sys
scene, old, new = sys.argv[1:4]
def answer(file):
    j = json.load(open(file))
    return (j["status"], j["iterations"], j["tree_size"], j.get("cost_m"),
            hashlib.sha256(json.dumps(j.get("path")).encode()).hexdigest()[:16]), j
a, ja = answer(old)
b, jb = answer(new)
print(scene, "same" if a == b else "DIFFERENT", *a, ja["collision_checks"], jb["collision_checks"], sep="\t")
PY
done

for side in old new; do
  bin="$old"; [[ "$side" == new ]] && bin="$new"
  "$bin" bench scenarios/paper/parallel_no_obstacle.json scenarios/tpcap/Case4.csv --runs "$seeds" --jobs 1 --quiet \
    --results "$work/$side.jsonl" > /dev/null
done
python3 - "$work/old.jsonl" "$work/new.jsonl" > "$work/arrt.tsv" <<'PY'
import json, sys
def answers(file):
    out = {}
    for line in open(file):
        r = json.loads(line)
        out[(r["scenario"], r["seed"])] = (r["status"], r["iterations"], r["tree_size"], r["cost_m"], r["cost_before_opt_m"])
    return out
a, b = answers(sys.argv[1]), answers(sys.argv[2])
for scenario in sorted({s for s, _ in a}):
    seeds = sorted(k for k in a if k[0] == scenario)
    differ = [k[1] for k in seeds if a[k] != b.get(k)]
    print(f"arrt {scenario}", "same" if not differ else "DIFFERENT", f"{len(seeds)} seeds", f"differ: {differ[:10]}", sep="\t")
PY

echo "# $(date -u +%FT%TZ) on $(hostname): old $1, new $2"
printf 'scene\tverdict\tstatus\texpansions\ttree\tcost_m\tpath\tchecks_old\tchecks_new\n'
cat "$work/hybrid.tsv" "$work/arrt.tsv"
! grep -q DIFFERENT "$work/hybrid.tsv" "$work/arrt.tsv"
