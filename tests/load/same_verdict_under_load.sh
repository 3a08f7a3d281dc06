#!/usr/bin/env bash
# The `load` test: every shipped scenario and TPCAP case run with `parkstack run`'s
# defaults twice, once with nothing else running (ctest runs this test alone) and
# once with both cores kept busy by other processes; each run's verdict (pass and
# reasons) and the SHA-256 of its trace.csv must be the same in both, and every run
# must pass (TPCAP Case7, whose plan took 9.3 s of a 10 s wall-clock budget before
# the budgets became counts, among them). Stops the processes it started.
# Usage: same_verdict_under_load.sh PARKSTACK SOURCE_DIR
set -euo pipefail
parkstack="$1" src="$2"
work="$(mktemp -d /tmp/parkstack_load_XXXXXX)"
busy=()
stop_busy() {
  for pid in "${busy[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${busy[@]}"; do wait "$pid" 2>/dev/null || true; done
  busy=()
}
trap 'stop_busy; rm -rf "$work"' EXIT

scenarios=("$src"/scenarios/{paper,examples,tpcap,tpcap_benchmark}/*)

# One line per scenario: its name, the verdict's pass and reasons, the trace's hash.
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
trace = os.path.join(out, "trace.csv")
digest = hashlib.sha256(open(trace, "rb").read()).hexdigest() if os.path.exists(trace) else "no-trace"
print(name, verdict["pass"], json.dumps(verdict["reasons"]), digest, sep="\t")
PY
  done
}

mkdir -p "$work/idle" "$work/busy"
run_all "$work/idle" > "$work/idle.tsv"
for _ in 1 2; do
  (while :; do :; done) &
  busy+=("$!")
done
run_all "$work/busy" > "$work/busy.tsv"
stop_busy

status=0
if ! diff "$work/idle.tsv" "$work/busy.tsv" > "$work/diff"; then
  echo "load: verdicts or traces differ between the idle and the busy machine:" >&2
  cat "$work/diff" >&2
  status=1
fi
failed="$(awk -F'\t' '$2 != "True"' "$work/idle.tsv")"
if [ -n "$failed" ]; then
  echo "load: runs that did not pass:" >&2
  echo "$failed" >&2
  status=1
fi
[ "$(wc -l < "$work/idle.tsv")" -eq "${#scenarios[@]}" ] || { echo "load: not every scenario ran" >&2; status=1; }
grep -q '^Case7.csv	True	' "$work/idle.tsv" || { echo "load: TPCAP Case7 did not pass" >&2; status=1; }
echo "load: ${#scenarios[@]} scenarios, the same verdict and trace idle and with both cores busy: $([ $status -eq 0 ] && echo yes || echo no)"
exit $status
