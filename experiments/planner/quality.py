#!/usr/bin/env python3
"""Quality mode against the paper's mode, from the results of quality.json and best_known.json.

    parkstack bench experiments/planner/quality.json --results Q.jsonl
    parkstack bench experiments/planner/best_known.json --results B.jsonl
    experiments/planner/quality.py B.jsonl[,B2.jsonl ...] Q.jsonl [MORE.jsonl ...] [--runs-of SCENARIO]
        [--best-out best_known_costs.csv]

Runs of the first argument (comma-separated files) count only towards the best known; a .csv
among them is a table of best-known costs (scenario,best_known_m: experiments/planner/
best_known_costs.csv, what --best-out wrote from earlier runs). A run in a later file replaces
the run of the same configuration, scenario and seed in an earlier one (a configuration rerun
after a change, with `bench --only`). --best-out writes the best known per scenario, of every
file, as such a table.

The manoeuvre cost of a path is its length plus PENALTY_M per cusp. Per scenario the best
known is the least manoeuvre cost of any run in any file. Prints, per configuration, the
found %, the time to the first path and the whole planning time (p50/p95), and the manoeuvre
cost as a ratio to the best known (p50/p95 over every found run, and the number of scenarios
whose p95 ratio is at most 1.2); then the per-scenario p95 ratios; then the time to the first path
against the paper's mode's, on the scenarios that mode solves on every seed; then, per scenario, the
first paths over 0.3 s. With --runs-of, only
each run's manoeuvre on that scenario (of every file, the best-known files included): cost (length, cusps).
"""
import collections
import json
import sys

from compare import quantile  # the same percentile as the planner comparison's (beside this script)

PENALTY_M = 2.0  # the cusp penalty of quality.json's arrt_quality


def read(path):
    with open(path) as f:
        return [json.loads(line) for line in f if line.strip()]


def read_best(path):
    """A best-known table as runs of one configuration, "best_known"."""
    with open(path) as f:
        lines = [line.strip().split(",") for line in f if line.strip()]
    return [{"configuration": "best_known", "scenario": row[0], "seed": 0, "status": "found",
             "cost_m": float(row[1]), "cusps": 0} for row in lines[1:]]


def read_any(path):
    return read_best(path) if path.endswith(".csv") else read(path)


def manoeuvre(r):
    return r["cost_m"] + PENALTY_M * r["cusps"]


def fmt(v, spec="%.2f"):
    return "-" if v is None else spec % v


def main(best_files, quality_files, best_out=None):
    best_runs = [r for f in best_files.split(",") for r in read_any(f)]
    latest = {}
    for f in quality_files:
        for r in read(f):
            latest[(r["configuration"], r["scenario"], r["seed"])] = r
    quality = list(latest.values())
    best = {}
    for r in quality + best_runs:
        if r["status"] == "found":
            best[r["scenario"]] = min(best.get(r["scenario"], float("inf")), manoeuvre(r))
    if best_out:
        with open(best_out, "w") as f:
            f.write("scenario,best_known_m\n")
            for scenario in sorted(best):
                f.write(f"{scenario},{best[scenario]:.2f}\n")
    by = collections.defaultdict(list)
    for r in quality:
        by[(r["configuration"], r["scenario"])].append(r)
    order = ["arrt_paper", "arrt_refine", "arrt_quality", "arrt_quality_hybrid", "arrt_quality_polish",
             "arrt_quality_polish_goal_tree", "hybrid_astar"]
    configurations = sorted({c for c, _ in by}, key=lambda c: order.index(c) if c in order else len(order))
    scenarios = sorted({s for _, s in by})
    print(f"Manoeuvre cost = length + {PENALTY_M:g} m per cusp; best known per scenario from every file.\n")
    print("| configuration | found % | first path p50 / p95 (s) | planning p50 / p95 (s) | cost / best p50 / p95 | scenarios with p95 <= 1.2 |")
    print("|---|---|---|---|---|---|")
    per_scenario = collections.defaultdict(dict)
    for c in configurations:
        runs = [r for s in scenarios for r in by[(c, s)]]
        found = [r for r in runs if r["status"] == "found"]
        ratios = [manoeuvre(r) / best[r["scenario"]] for r in found]
        good = 0
        for s in scenarios:
            rs = [manoeuvre(r) / best[s] for r in by[(c, s)] if r["status"] == "found"]
            all_found = len(rs) == len(by[(c, s)])
            p95 = quantile(rs, 0.95) if rs else None
            per_scenario[s][c] = (p95, len(rs), len(by[(c, s)]))
            good += p95 is not None and p95 <= 1.2 and all_found
        first = [r["time_to_first_path_s"] for r in found]
        total = [r["planner_time_s"] for r in found]
        print(f"| {c} | {100.0 * len(found) / len(runs):.1f} | {fmt(quantile(first, 0.5), '%.3f')} / {fmt(quantile(first, 0.95), '%.3f')} "
              f"| {fmt(quantile(total, 0.5), '%.3f')} / {fmt(quantile(total, 0.95), '%.3f')} "
              f"| {fmt(quantile(ratios, 0.5))} / {fmt(quantile(ratios, 0.95))} | {good} of {len(scenarios)} |")
    print("\nPer scenario: p95 of cost / best known (found of runs).\n")
    print("| scenario | best known (m) | " + " | ".join(configurations) + " |")
    print("|---|---|" + "---|" * len(configurations))
    for s in scenarios:
        cells = []
        for c in configurations:
            p95, n, total = per_scenario[s][c]
            cells.append(f"{fmt(p95)} ({n}/{total})")
        print(f"| {s} | {fmt(best.get(s), '%.1f')} | " + " | ".join(cells) + " |")
    first_path_against_paper(by, configurations, scenarios)
    slow_first_paths(by, configurations, scenarios)


def first_path_against_paper(by, configurations, scenarios, paper="arrt_paper"):
    """The time to the first path on the scenarios the paper's mode solves on every seed: pooled p95,
    and per scenario where a configuration's p95 is above the paper's mode's, by how much at most."""
    solved = [s for s in scenarios if by[(paper, s)] and all(r["status"] == "found" for r in by[(paper, s)])]
    if not solved:
        return
    def first(c, s):
        return [r["time_to_first_path_s"] for r in by[(c, s)] if r["status"] == "found"]
    print(f"\nFirst path on the {len(solved)} scenarios {paper} solves on every seed.\n")
    print(f"| configuration | pooled p95 (s) | scenarios with p95 above {paper}'s | most above (s) |")
    print("|---|---|---|---|")
    for c in configurations:
        if not all(first(c, s) for s in solved):
            continue
        pooled = quantile([t for s in solved for t in first(c, s)], 0.95)
        above = [quantile(first(c, s), 0.95) - quantile(first(paper, s), 0.95) for s in solved]
        slower = [a for a in above if a > 0.0]
        print(f"| {c} | {pooled:.3f} | {len(slower)} of {len(solved)} | {fmt(max(slower) if slower else None, '%.4f')} |")


def slow_first_paths(by, configurations, scenarios, over_s=0.3):
    """Per configuration, the scenarios of its first paths slower than over_s, and how many."""
    print(f"\nFirst paths over {over_s:g} s, per scenario.\n")
    for c in configurations:
        counts = {s: sum(1 for r in by[(c, s)] if r["status"] == "found" and r["time_to_first_path_s"] > over_s)
                  for s in scenarios}
        slow = sorted(((n, s) for s, n in counts.items() if n), reverse=True)
        print(f"- {c}: {sum(n for n, _ in slow)}" + (": " + ", ".join(f"{s} {n}" for n, s in slow) if slow else ""))


def runs_of(scenario, files):
    by = collections.defaultdict(list)
    for f in files:
        for r in read_any(f):
            if r["scenario"] == scenario and r["status"] == "found":
                by[r["configuration"]].append((manoeuvre(r), r["cost_m"], r["cusps"]))
    for c, runs in by.items():
        print(f"{c}: " + ", ".join(f"{m:.1f} ({length:.1f} m, {k})" for m, length, k in sorted(runs)))


if __name__ == "__main__":
    args = sys.argv[1:]
    best_out = None
    if "--best-out" in args:
        i = args.index("--best-out")
        best_out = args[i + 1]
        del args[i:i + 2]
    if "--runs-of" in args:
        i = args.index("--runs-of")
        runs_of(args[i + 1], args[0].split(",") + args[1:i] + args[i + 2:])
        sys.exit(0)
    if len(args) < 2:
        print(__doc__.strip().splitlines()[4].strip(), file=sys.stderr)
        sys.exit(2)
    main(args[0], args[1:], best_out)
