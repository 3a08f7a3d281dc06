#!/usr/bin/env python3
"""Issue 30's forward-only check: was a reverse stretch longer than 10 m needed?

For each run of a results file of experiments/manoeuvre/drive.json whose longest
reverse stretch is over 10 m, the run is driven again (same scenario, seed and
imperfections: runs are deterministic), its longest reverse stretch A -> B is found
in the trace, and P, the pose 10 m before B along it: where a driver who wants to
reverse no more than 10 m would stop to start reversing. The stretch counts as
needed when a forward-only Hybrid A* (`forward_only`: no reverse primitive, no
Reeds-Shepp shot that reverses) finds no way from A to P within its budget
(1,000,000 expansions); a way found means the run could have driven forward to P and
reversed only the last 10 m. Hybrid A* is resolution-complete, not complete: "needed"
means "not found on its lattice within the budget".

    PYTHONPATH=build/release/python experiments/manoeuvre/forward_check.py \\
        experiments/manoeuvre/drive.json RESULTS.jsonl[.gz] [--limit N] [--csv OUT.csv]

Prints one line per checked run, then per scenario how many long stretches were
needed; --csv writes the per-run lines."""
import argparse, csv, gzip, json, math, os, sys

import parkstack

LONG_M = 10.0  # issue 30: no reverse stretch longer than this unless needed
SEARCH = dict(planner="hybrid-astar", forward_only=True, max_iterations=1000000,
              time_budget_s=120.0)  # the count decides; the clock only caps


def records(path):
    opener = gzip.open if path.endswith(".gz") else open
    with opener(path, "rt") as f:
        return [json.loads(line) for line in f if line.strip()]


def stretches(xs, ys, gears):
    """(first, last, metres) of each maximal run of reverse samples."""
    out, start, length = [], None, 0.0
    for i, g in enumerate(gears):
        if g < 0:
            if start is None:
                start, length = i, 0.0
            elif i > 0:
                length += math.hypot(xs[i] - xs[i - 1], ys[i] - ys[i - 1])
        elif start is not None:
            out.append((start, i - 1, length))
            start = None
    if start is not None:
        out.append((start, len(gears) - 1, length))
    return out


def check(scenario_file, seed, imperfections):
    s = parkstack.load_scenario(scenario_file)
    r = parkstack.run(s, seed=seed, **imperfections)
    cols = {c: i for i, c in enumerate(parkstack.TRACE_COLUMNS)}
    t = r.trace
    xs, ys, hs, gears = t[:, cols["x"]], t[:, cols["y"]], t[:, cols["heading"]], t[:, cols["gear"]]
    moving = [abs(v) > 1e-3 for v in t[:, cols["speed"]]]
    g = [gear if m else 0 for gear, m in zip(gears, moving)]  # a standing car is in no stretch
    first, last, metres = max(stretches(xs, ys, g), key=lambda st: st[2])
    # P: walk back from B along the stretch until 10 m are left to it.
    i, left = last, 0.0
    while i > first and left < LONG_M:
        left += math.hypot(xs[i] - xs[i - 1], ys[i] - ys[i - 1])
        i -= 1
    a = (xs[first], ys[first], hs[first])
    p = (xs[i], ys[i], hs[i])
    plan = parkstack.plan(s.with_poses(a, p), seed=seed, **SEARCH)
    if not plan.found:
        return metres, "needed", f"no forward way from A to P: {plan.failure}"
    return metres, "avoidable", f"a forward way of {plan.cost_m:.1f} m from A to P"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("experiment")
    ap.add_argument("results")
    ap.add_argument("--limit", type=int, default=0, help="check at most this many runs per scenario (0: all)")
    ap.add_argument("--csv", help="write the per-run lines here")
    a = ap.parse_args()
    experiment = json.load(open(a.experiment))
    base = os.path.dirname(os.path.abspath(a.experiment))
    files = {os.path.splitext(os.path.basename(f))[0]: os.path.normpath(os.path.join(base, f))
             for f in experiment["scenarios"]}
    if len(experiment["configurations"]) != 1:
        sys.exit(f"{a.experiment}: /configurations: one configuration expected, got {len(experiment['configurations'])}")
    imperfections = experiment["configurations"][0].get("imperfections", {})
    rows, per = [], {}
    for rec in records(a.results):
        m = rec.get("manoeuvre") or {}
        if m.get("longest_reverse_m", 0.0) <= LONG_M:
            continue
        name = rec["scenario"]
        if a.limit and per.get(name, [0])[0] >= a.limit:
            continue
        metres, verdict, why = check(files[name], rec["seed"], imperfections)
        per.setdefault(name, [0, 0])
        per[name][0] += 1
        per[name][1] += verdict == "needed"
        rows.append({"scenario": name, "seed": rec["seed"], "longest_reverse_m": round(metres, 2),
                     "verdict": verdict, "why": why})
        print(f"{name} seed {rec['seed']}: {metres:.1f} m in reverse: {verdict}: {why}", flush=True)
    print("\nscenario, runs with a reverse stretch over 10 m checked, of which needed")
    for name, (checked, needed) in sorted(per.items()):
        print(f"{name}, {checked}, {needed}")
    if a.csv:
        with open(a.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=["scenario", "seed", "longest_reverse_m", "verdict", "why"])
            w.writeheader()
            w.writerows(rows)


if __name__ == "__main__":
    main()
