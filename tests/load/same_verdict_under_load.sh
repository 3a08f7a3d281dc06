#!/usr/bin/env bash
# The `load` test: every shipped scenario and TPCAP case run with `parkstack run`'s
# defaults twice, once with nothing else running (ctest runs this test alone) and
# once with both cores kept busy by other processes; each run's verdict (pass and
# reasons) and the SHA-256 of its trace.csv must be the same in both, and every run
# must pass (TPCAP Case7, whose plan took 9.3 s of a 10 s wall-clock budget before
# the budgets became counts, among them). Both must also equal the pinned
# tests/load/pinned.tsv (as Box2D's determinism test pins its hash): a change that
# is only a refactor or a speed-up changes no plan, trace or verdict; one that means
# to rewrites the file with PARKSTACK_UPDATE_PINNED=1 and says why in its commit.
# Stops the processes it started.
# Usage: same_verdict_under_load.sh PARKSTACK SOURCE_DIR
set -euo pipefail
parkstack="$1" src="$2"
pinned="$src/tests/load/pinned.tsv"
work="$(mktemp -d /tmp/parkstack_load_XXXXXX)"
busy=()
stop_busy() {
  for pid in "${busy[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${busy[@]}"; do wait "$pid" 2>/dev/null || true; done
  busy=()
}
trap 'stop_busy; rm -rf "$work"' EXIT

scenarios=("$src"/scenarios/{paper,examples,lots,tpcap,tpcap_benchmark}/* "$src"/scenarios/agents/{backover_adult,backover_child_occluded,car_backing_out}.json)

# One line per scenario: its name, the verdict's pass and reasons, the plan's path's and the trace's hashes.
run_all() {
  local pass_dir="$1"
  for f in "${scenarios[@]}"; do
    local name out
    name="$(basename "$f")"
    out="$pass_dir/$name"
    "$parkstack" run "$f" --out "$out" > "$out.stdout" 2>&1 || true
    python3 - "$name" "$out" <<'PY'
import hashlib, json, os, sys
name, out = sys.argv[1:3]
verdict = json.load(open(os.path.join(out, "verdict.json")))
plan = json.load(open(os.path.join(out, "plan.json")))
path = hashlib.sha256(json.dumps(plan["path"]).encode()).hexdigest()
trace = os.path.join(out, "trace.csv")
digest = hashlib.sha256(open(trace, "rb").read()).hexdigest() if os.path.exists(trace) else "no-trace"
print(name, verdict["pass"], json.dumps(verdict["reasons"]), path, digest, sep="\t")
PY
  done
}

# The planner alone, as `plan` and the experiments use it: the paper's mode and Hybrid
# A*, by counts: one line per scenario and planner with the hash of the path.
plan_all() {
  for f in "${scenarios[@]}"; do
    for planner in arrt hybrid-astar; do
      "$parkstack" plan "$f" --planner "$planner" --seed 1 --iterations 30000 --time-budget 600 -o "$work/plan.json" > /dev/null 2>&1 || true
      python3 - "$(basename "$f")" "$planner" "$work/plan.json" <<'PY'
import hashlib, json, sys
name, planner, file = sys.argv[1:4]
plan = json.load(open(file))
print(f"plan {planner}: {name}", plan["status"], plan["iterations"], hashlib.sha256(json.dumps(plan["path"]).encode()).hexdigest(), sep="\t")
PY
    done
  done
}

mkdir -p "$work/idle" "$work/busy"
{ run_all "$work/idle"; plan_all; } > "$work/idle.tsv"
if [ "${PARKSTACK_UPDATE_PINNED:-0}" = 1 ]; then
  cp "$work/idle.tsv" "$pinned"
  echo "load: wrote $pinned"
fi
for _ in 1 2; do
  (while :; do :; done) &
  busy+=("$!")
done
run_all "$work/busy" > "$work/busy.tsv"
stop_busy

status=0
if ! diff <(grep -v '^plan ' "$work/idle.tsv") "$work/busy.tsv" > "$work/diff"; then
  echo "load: verdicts or traces differ between the idle and the busy machine:" >&2
  cat "$work/diff" >&2
  status=1
fi
if ! diff "$pinned" "$work/idle.tsv" > "$work/pinned.diff"; then
  echo "load: plans, traces or verdicts differ from the pinned $pinned (< pinned, > now):" >&2
  cat "$work/pinned.diff" >&2
  status=1
fi
failed="$(grep -v '^plan ' "$work/idle.tsv" | awk -F'\t' '$2 != "True"')"
if [ -n "$failed" ]; then
  echo "load: runs that did not pass:" >&2
  echo "$failed" >&2
  status=1
fi
[ "$(wc -l < "$work/busy.tsv")" -eq "${#scenarios[@]}" ] || { echo "load: not every scenario ran" >&2; status=1; }
grep -q '^Case7.csv	True	' "$work/idle.tsv" || { echo "load: TPCAP Case7 did not pass" >&2; status=1; }
echo "load: ${#scenarios[@]} scenarios, the same verdict and trace idle and with both cores busy: $([ $status -eq 0 ] && echo yes || echo no)"
exit $status
