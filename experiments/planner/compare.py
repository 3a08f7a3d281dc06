#!/usr/bin/env python3
"""The planner comparison of docs/planner.md from a results file of hybrid_astar.json.

    parkstack bench experiments/planner/hybrid_astar.json --results R.jsonl
    experiments/planner/compare.py R.jsonl

Prints two Markdown tables: per scenario group (found %, closed-loop pass %,
time to the first path p50/p95, cost as a ratio to the cheapest median of any
planner on the same scenario p50/p95, cusps p50), and per scenario (found and
passed runs, median time, median cost).
"""
import collections
import json
import sys


def quantile(values, p):
    """Linear interpolation between order statistics (numpy's default)."""
    v = sorted(values)
    if not v:
        return None
    k = (len(v) - 1) * p
    i = int(k)
    return v[i] if i + 1 >= len(v) else v[i] + (v[i + 1] - v[i]) * (k - i)


def group_of(scenario):
    if scenario.startswith("Case"):
        return "TPCAP (20)"
    if scenario.startswith("parallel_") and ("circle" in scenario or "no_obstacle" in scenario):
        return "paper (4)"
    return "examples (7)"


def fmt(x, digits=3):
    return "-" if x is None else f"{x:.{digits}f}"


def main(path):
    rows = [json.loads(line) for line in open(path) if line.strip()]
    configs = list(dict.fromkeys(r["configuration"] for r in rows))
    cells = collections.defaultdict(list)
    for r in rows:
        cells[(r["scenario"], r["configuration"])].append(r)
    scenarios = sorted({r["scenario"] for r in rows})
    best = {}
    for s in scenarios:
        medians = [quantile([r["cost_m"] for r in cells[(s, c)] if r["status"] == "found"], 0.5) for c in configs]
        medians = [m for m in medians if m is not None]
        best[s] = min(medians) if medians else None

    print("| group | planner | runs | found % | pass % | time p50 / p95 (s) | cost / best p50 / p95 | cusps p50 |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for group in ["paper (4)", "examples (7)", "TPCAP (20)"]:
        for c in configs:
            runs = [r for s in scenarios if group_of(s) == group for r in cells[(s, c)]]
            found = [r for r in runs if r["status"] == "found"]
            passed = [r for r in runs if r.get("pass")]
            times = [r["time_to_first_path_s"] for r in found]
            ratios = [r["cost_m"] / best[r["scenario"]] for r in found]
            print(f"| {group} | {c} | {len(runs)} | {100 * len(found) / len(runs):.0f} | "
                  f"{100 * len(passed) / len(runs):.0f} | {fmt(quantile(times, 0.5))} / {fmt(quantile(times, 0.95))} | "
                  f"{fmt(quantile(ratios, 0.5), 2)} / {fmt(quantile(ratios, 0.95), 2)} | "
                  f"{fmt(quantile([r['cusps'] for r in found], 0.5), 0)} |")
    print()
    print("| scenario | " + " | ".join(configs) + " |")
    print("| --- |" + " --- |" * len(configs))
    for s in scenarios:
        out = []
        for c in configs:
            runs = cells[(s, c)]
            found = [r for r in runs if r["status"] == "found"]
            passed = sum(1 for r in runs if r.get("pass"))
            if not found:
                out.append(f"0/{len(runs)}")
                continue
            t = quantile([r["time_to_first_path_s"] for r in found], 0.5)
            cost = quantile([r["cost_m"] for r in found], 0.5)
            out.append(f"{len(found)}/{passed}/{len(runs)}, {t:.3f} s, {cost:.1f} m")
        print(f"| {s} | " + " | ".join(out) + " |")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: compare.py RESULTS.jsonl")
    main(sys.argv[1])
