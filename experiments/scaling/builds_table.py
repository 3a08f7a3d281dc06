#!/usr/bin/env python3
"""Two builds' results of the same runs side by side (docs/planner.md, "The quality
mode's stages on two threads"): whether every answer is the same, and the time.

    builds_table.py BEFORE.jsonl[.gz] AFTER.jsonl[.gz]

A run is the same when its status, cost and iterations are. Then, per scenario group
(a car park's size, lot_WIDTHm_AISLESa from experiments/scaling/run, or the scenario's
own name) and configuration: the whole plan's time (planner_time_s), median / 95th
percentile (nearest rank) before and after, and the sum's ratio."""
import os, re, sys

sys.dont_write_bytecode = True  # no __pycache__ beside the scripts
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot import percentile, results  # nearest rank as plot.py's tables take it; its reader

CAR_PARK = re.compile(r"^lot_(\d+m_\d+a)_\d+$")


def runs(path):
    return {(r["scenario"], r["configuration"], r["seed"]): r for r in results(path)}


def group_of(scenario):
    m = CAR_PARK.match(scenario)
    return m.group(1) if m else scenario


def main():
    before, after = runs(sys.argv[1]), runs(sys.argv[2])
    if before.keys() != after.keys():
        sys.exit("builds_table.py: the two files hold different runs")
    answer = lambda r: (r["status"], r["cost_m"], r["iterations"])
    different = sorted(k for k in before if answer(before[k]) != answer(after[k]))
    print(f"{len(before) - len(different)} of {len(before)} runs give the same answer")
    for k in different:
        b, a = before[k], after[k]
        print(f"  different: {k[0]} {k[1]} seed {k[2]}: {answer(b)} -> {answer(a)},"
              f" first path {b['time_to_first_path_s']} -> {a['time_to_first_path_s']} s")
    groups = {}
    for key in sorted(before):
        groups.setdefault((group_of(key[0]), key[1]), []).append(key)
    print("| scenarios | configuration | before: median / p95 | after: median / p95 | sum after / before |")
    print("| --- | --- | --- | --- | --- |")
    for (group, config), keys in groups.items():
        b = [before[k]["planner_time_s"] for k in keys]
        a = [after[k]["planner_time_s"] for k in keys]
        print(f"| {group} ({len(keys)} runs) | {config} | {percentile(b, 0.5):.3f} / {percentile(b, 0.95):.3f} s"
              f" | {percentile(a, 0.5):.3f} / {percentile(a, 0.95):.3f} s | {sum(a) / sum(b):.2f} |")


if __name__ == "__main__":
    main()
