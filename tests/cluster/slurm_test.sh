#!/usr/bin/env bash
# The `cluster` test: a one-node Slurm cluster on this machine runs an
# experiment as a job array of 3 shards and a dependent merge
# (cluster/slurm/submit); the merged results must equal a one-shot run's,
# timings aside; GNU parallel's recipe must too. Stops the daemons it started.
# Usage: slurm_test.sh PARKSTACK SOURCE_DIR
set -euo pipefail
parkstack="$1" src="$2"
work="$(mktemp -d /tmp/parkstack_cluster_XXXXXX)"
cluster="$work/slurm"
trap '"$src/tests/cluster/one_node_slurm.sh" stop "$cluster"; rm -rf "$work"' EXIT

cat > "$work/small.json" <<JSON
{"name": "small", "mode": "run", "runs": 6,
 "scenarios": ["$src/scenarios/examples/garage.json", "$src/scenarios/examples/perpendicular_reverse.json"],
 "configurations": [{"name": "dijkstra", "planner": {"quality": false, "max_iterations": 20000, "time_budget_s": 300}},
                    {"name": "none", "planner": {"quality": false, "opt": "none", "max_iterations": 20000, "time_budget_s": 300}}]}
JSON
"$parkstack" bench "$work/small.json" --jobs 2 --quiet --results "$work/one-shot.jsonl" > /dev/null

export SLURM_CONF
SLURM_CONF="$("$src/tests/cluster/one_node_slurm.sh" start "$cluster")"
read -r array merge < <(PARKSTACK="$parkstack" "$src/cluster/slurm/submit" "$work/small.json" "$work/out" 3)
echo "slurm_test: submitted array $array and merge $merge"
for _ in $(seq 600); do
  [ -z "$(squeue -h -j "$array,$merge" 2>/dev/null)" ] && break
  sleep 0.5
done
[ -z "$(squeue -h -j "$array,$merge")" ] || { echo "slurm_test: the jobs did not end in 300 s" >&2; squeue >&2; exit 1; }
[ -f "$work/out/merged.jsonl" ] || { echo "slurm_test: no merged results" >&2; cat "$work"/out/*.out >&2; exit 1; }

PARKSTACK="$parkstack" "$src/cluster/parallel/run-shards" "$work/small.json" "$work/parallel" 4 -j 2 > /dev/null

same() {  # the lines of two results files, sorted, timings aside
  /usr/bin/python3 - "$1" "$2" <<'PY'
import json, sys
def content(f):
    out = []
    for line in open(f):
        d = json.loads(line)
        for k in ("time_to_first_path_s", "wall_time_s", "planner_time_s"):
            d.pop(k)
        out.append(json.dumps(d, sort_keys=True))
    return sorted(out)
a, b = content(sys.argv[1]), content(sys.argv[2])
print(f"slurm_test: {sys.argv[2]}: {len(b)} runs, {'the same as' if a == b else 'DIFFERENT from'} the one-shot run's {len(a)}")
sys.exit(0 if a == b and len(a) == 24 else 1)
PY
}
same "$work/one-shot.jsonl" "$work/out/merged.jsonl"
same "$work/one-shot.jsonl" "$work/parallel/merged.jsonl"
grep -q "garage" "$work/out/summary.txt"
/usr/bin/python3 -c "import xml.etree.ElementTree as E; E.parse('$work/out/junit.xml')"
echo "slurm_test: ok"
