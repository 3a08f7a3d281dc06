#!/usr/bin/env python3
"""The tables of docs/experiments.md: the paper's numbers beside ours.

Reads the results files that experiments/paper/run writes (OUT/<experiment>.jsonl)
and prints Markdown. Percentiles are nearest-rank, as in `parkstack bench`.
Usage: experiments/paper/tables.py [OUT=out/paper]
"""
import json
import math
import os
import sys
from collections import defaultdict

OUT = sys.argv[1] if len(sys.argv) > 1 else "out/paper"

# The paper's numbers (Section 5, Figs 4-5, Section 6).
PAPER_FIG4_P95_S = {"euclidean": 0.13, "reeds_shepp_same_heading": 1.16, "reeds_shepp": 5.98}
PAPER_FIG5_P95_M = {"dijkstra": 33.29, "smart": 37.56, "none": 40.31}
PAPER_SEC52_P95_S = {"parallel_circle_1": 0.12, "parallel_circle_2": 0.66}


def pct(values, q):
    v = sorted(values)
    return v[max(1, math.ceil(q * len(v))) - 1] if v else None


def load(name):
    path = os.path.join(OUT, name + ".jsonl")
    cells = defaultdict(list)
    if os.path.exists(path):
        for line in open(path):
            r = json.loads(line)
            cells[(r["scenario"], r["configuration"])].append(r)
    return cells


def f(v, fmt="{:.3f}"):
    return "-" if v is None else fmt.format(v)


def found(rs):
    return [r for r in rs if r["status"] == "found"]


def fig4():
    cells = load("fig4_nearest_neighbour")
    print("| scenario | nearest neighbour | runs | found % | time p95 (s), paper | time p95 (s), ours | median (s) |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for (sc, conf), rs in sorted(cells.items()):
        t = [r["time_to_first_path_s"] for r in found(rs)]
        print(f"| {sc} | {conf} | {len(rs)} | {100 * len(found(rs)) / len(rs):.1f} | {PAPER_FIG4_P95_S[conf]} | "
              f"{f(pct(t, .95))} | {f(pct(t, .5), '{:.4f}')} |")


def fig5():
    cells = load("fig5_optimisation")
    # Section 6's "63% of the original cost in 95% of cases", read two ways: the 95th percentile
    # of each run's optimised / unoptimised cost, and the ratio of the two configurations' p95 costs.
    print("| scenario | optimisation | runs | cost p95 (m), paper | cost p95 (m), ours | median (m) | "
          "after / before per run, p95 | p95 / p95 of none (paper: 0.63 for dijkstra) |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    p95_none = {sc: pct([r["cost_m"] for r in found(rs)], .95) for (sc, conf), rs in cells.items() if conf == "none"}
    for (sc, conf), rs in sorted(cells.items()):
        c = [r["cost_m"] for r in found(rs)]
        ratio = [r["cost_m"] / r["cost_before_opt_m"] for r in found(rs) if r["cost_before_opt_m"]]
        of_none = pct(c, .95) / p95_none[sc] if sc in p95_none and c else None
        print(f"| {sc} | {conf} | {len(rs)} | {PAPER_FIG5_P95_M[conf]} | {f(pct(c, .95), '{:.2f}')} | "
              f"{f(pct(c, .5), '{:.2f}')} | {f(pct(ratio, .95))} | {f(of_none)} |")


def sec52():
    cells = load("sec52_circle")
    # Iterations to the first path do not depend on the machine's load; times do.
    print("| scenario | configuration | runs | found % | time p95 (s), paper | time p95 (s), ours | "
          "iterations p95 | cost p95 (m) | cost median (m) |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for (sc, conf), rs in sorted(cells.items()):
        t = [r["time_to_first_path_s"] for r in found(rs)]
        it = [r["iterations"] for r in found(rs)]
        c = [r["cost_m"] for r in found(rs)]
        paper = PAPER_SEC52_P95_S.get(sc, "-") if conf == "improved" else "-"
        print(f"| {sc} | {conf} | {len(rs)} | {100 * len(found(rs)) / len(rs):.1f} | {paper} | {f(pct(t, .95))} | "
              f"{f(pct(it, .95), '{:.0f}')} | {f(pct(c, .95), '{:.2f}')} | {f(pct(c, .5), '{:.2f}')} |")
    # Section 6: with the circle, the optimised cost is 96% of the unoptimised at p95, and the improved
    # algorithm's cost is 10-20% worse than the plain RRT*'s. The same seeds in both configurations.
    print()
    print("| scenario | improved runs with a path | optimised / unoptimised per run, p95 | "
          "p95 / p95 of unoptimised (paper: 0.96) | "
          "improved / plain RRT* cost, median over the same seeds (paper: 1.10-1.20) | seeds compared |")
    print("| --- | --- | --- | --- | --- | --- |")
    for sc in sorted({k[0] for k in cells}):
        # The unoptimised cost of a run is its cost_before_opt_m: the same tree, the same first path
        # (improved_unoptimised runs the same seeds without the optimisation and gives the same costs).
        opt = {r["seed"]: r for r in found(cells.get((sc, "improved"), []))}
        plain = {r["seed"]: r for r in found(cells.get((sc, "plain_rrtstar"), []))}
        ratio = [opt[s]["cost_m"] / opt[s]["cost_before_opt_m"] for s in opt]
        vs = [opt[s]["cost_m"] / plain[s]["cost_m"] for s in opt if s in plain]
        p95_opt = pct([r["cost_m"] for r in opt.values()], .95)
        p95_raw = pct([r["cost_before_opt_m"] for r in opt.values()], .95)
        of_raw = p95_opt / p95_raw if p95_opt and p95_raw else None
        print(f"| {sc} | {len(opt)} | {f(pct(ratio, .95))} | {f(of_raw)} | {f(pct(vs, .5))} | {len(vs)} |")


def ompl():
    cells = load("ompl_baselines")
    best = best_known()
    print("| scenario | planner | runs | found % | time median / p95 (s) | cost median / p95 (m) | cost p95 / best known |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for (sc, conf), rs in sorted(cells.items()):
        t = [r["time_to_first_path_s"] for r in found(rs)]
        c = [r["cost_m"] for r in found(rs)]
        b = best.get(sc)
        rel = f(pct(c, .95) / b, "{:.2f}") if b and c else "-"
        print(f"| {sc} | {conf} | {len(rs)} | {100 * len(found(rs)) / len(rs):.1f} | {f(pct(t, .5))} / {f(pct(t, .95))} | "
              f"{f(pct(c, .5), '{:.2f}')} / {f(pct(c, .95), '{:.2f}')} | {rel} |")


def best_known():
    cells = load("best_known")
    best = {}
    for (sc, conf), rs in cells.items():
        for r in found(rs):
            best[sc] = min(best.get(sc, math.inf), r["cost_m"])
    return best


def best_table():
    cells = load("best_known")
    print("| scenario | planner (60 s anytime) | best cost (m) |")
    print("| --- | --- | --- |")
    for (sc, conf), rs in sorted(cells.items()):
        c = [r["cost_m"] for r in found(rs)]
        print(f"| {sc} | {conf} | {f(min(c) if c else None, '{:.2f}')} |")


for title, table in [("Fig. 4", fig4), ("Fig. 5", fig5), ("Section 5.2 and 6", sec52), ("OMPL", ompl),
                     ("Best known", best_table)]:
    print(f"### {title}\n")
    table()
    print()
