#!/usr/bin/env python3
"""The table of docs/planner.md's "Weighted A*", from a results file of heuristic_weight.json.

    weight_table.py RESULTS.jsonl[.gz]

Two groups: the scaling car parks 60 m across and more (lot_WIDTHm_AISLESa_DRAW, from
experiments/scaling/run) and every shipped scenario and TPCAP case. Per weight: how
many found a path; the time to it, median / 95th percentile (nearest rank) / slowest,
with a run that found nothing counted at its 10 s budget; the cost as a ratio to the
same scenario's at weight 1 (median and largest, over the scenarios both found); the
cusps and expansions summed over the found paths' scenarios."""
import os, re, statistics, sys

sys.dont_write_bytecode = True  # no __pycache__ beside the scripts
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot import percentile, results  # nearest rank as plot.py's tables take it; its reader

BUDGET_S = 10.0
CAR_PARK = re.compile(r"^lot_(\d+)m_\d+a_\d+$")


def group_of(scenario):
    m = CAR_PARK.match(scenario)
    if not m:
        return "shipped scenarios and TPCAP cases"
    return "car parks of 60-150 m" if int(m.group(1)) >= 60 else None


def main():
    runs = {(r["scenario"], r["configuration"]): r for r in results(sys.argv[1])}
    weights = sorted({c for _, c in runs}, key=lambda c: float(c[1:].replace("_", ".")))
    baseline = weights[0]
    print("| scenes | weight | found | time median / p95 / max | cost / weight 1's, median / max | cusps | expansions |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for group in ("car parks of 60-150 m", "shipped scenarios and TPCAP cases"):
        scenarios = sorted({s for s, _ in runs if group_of(s) == group})
        for w in weights:
            rs = [runs[(s, w)] for s in scenarios]
            times = [r["time_to_first_path_s"] if r["status"] == "found" else BUDGET_S for r in rs]
            ratios = [runs[(s, w)]["cost_m"] / runs[(s, baseline)]["cost_m"] for s in scenarios
                      if runs[(s, w)]["cost_m"] and runs[(s, baseline)]["cost_m"]]
            found = [r for r in rs if r["status"] == "found"]
            print(f"| {group} ({len(scenarios)}) | {w[1:].replace('_', '.')} | {len(found)} "
                  f"| {statistics.median(times):.3f} / {percentile(times, 0.95):.3f} / {max(times):.3f} s "
                  f"| {statistics.median(ratios):.3f} / {max(ratios):.3f} "
                  f"| {sum(r['cusps'] for r in found)} | {sum(r['iterations'] for r in rs):,} |")


if __name__ == "__main__":
    main()
