#!/usr/bin/env python3
"""Issue 30's forward-only check: was a reverse stretch longer than 10 m needed?

For each run of a results file of experiments/manoeuvre/drive.json whose longest
reverse stretch is over 10 m, the run is driven again (same scenario, seed and
imperfections: runs are deterministic), its longest reverse stretch A -> B is found
in the trace, and P, the pose 10 m before B along it: where a driver who wants to
reverse no more than 10 m would stop to start reversing. The stretch counts as
needed when Hybrid A* with a metre in reverse costing 100 (reverse_penalty and
reverse_factor 100, the most the settings allow) finds no way from A to P within its
budget whose reverse stretches are all 10 m or shorter. A way found means the run
could have driven forward to P and reversed only the last 10 m.

    PYTHONPATH=build/release/python experiments/manoeuvre/forward_check.py \\
        experiments/manoeuvre/drive.json RESULTS.jsonl[.gz] [--limit N] [--csv OUT.csv]

Prints one line per checked run, then per scenario how many long stretches were
needed; --csv writes the per-run lines."""
import argparse, csv, gzip, json, math, os, sys

import parkstack

LONG_M = 10.0  # issue 30: no reverse stretch longer than this unless needed
SEARCH = dict(planner="hybrid-astar", reverse_penalty=100.0, reverse_factor=100.0,
              max_iterations=300000, time_budget_s=120.0)  # counts decide; the clock only caps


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


def longest_reverse(xs, ys, gears):
    return max((m for _, _, m in stretches(xs, ys, gears)), default=0.0)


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
        return metres, "needed", f"no way from A to P ({plan.failure})", None
    path = plan.path
    reverse = longest_reverse(path[:, 0], path[:, 1], path[:, 3])
    verdict = "needed" if reverse > LONG_M else "avoidable"
    return metres, verdict, f"a way of {plan.cost_m:.1f} m whose longest reverse is {reverse:.1f} m", reverse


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
        metres, verdict, why, _ = check(files[name], rec["seed"], imperfections)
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
