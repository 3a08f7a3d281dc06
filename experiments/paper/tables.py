#!/usr/bin/env python3
"""The tables of docs/experiments.md, from the committed results alone.

  tables.py                     print every table, each under its name
  tables.py NAME                print one
  tables.py --write DOC         rewrite DOC's generated blocks in place
  tables.py --check DOC         exit 1, naming the block, if DOC's blocks differ from the results

A generated block in a document is
    <!-- tables.py: NAME -->
    ...
    <!-- end tables.py -->
Sources: experiments/paper/results/<experiment>.summary.json (summarize.py) and
experiments/paper/results/calibration_*.csv (calibrate.py). Percentiles are
nearest-rank; a time percentile that falls on a run without a path is shown as
"> budget" (censored); found % carries Wilson's 95 % interval.
"""
import csv
import json
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
RESULTS = os.path.join(HERE, "results")

sys.path.insert(0, HERE)
from paper_config import PAPER, PAPER_FIG4_P95_S, PAPER_FIG5_P95_M, PAPER_OPT_RATIO_P95, PAPER_SEC52_P95_S  # noqa: E402

# The paper's Scenarios 1 and 2 are our calibrated circle scenarios.
PAPER_SEC52_BY_SCENARIO = {f"calibrated_circle_{n}": PAPER_SEC52_P95_S[f"scenario_{n}"] for n in (1, 2)}
NO_RESULTS = "(no results committed yet)"


def summary(name):
    path = os.path.join(RESULTS, name + ".summary.json")
    return json.load(open(path)) if os.path.exists(path) else None


def calibration(name):
    """The rows of results/calibration_<name>.csv and its '# ' lines (provenance, choices)."""
    path = os.path.join(RESULTS, f"calibration_{name}.csv")
    if not os.path.exists(path):
        return None, []
    lines = open(path).read().splitlines()
    notes = [l[2:] for l in lines if l.startswith("# ")]
    rows = list(csv.DictReader(l for l in lines if not l.startswith("#")))
    return rows, notes


def num(v, fmt="{:.3f}"):
    return "-" if v is None or v == "" else fmt.format(float(v))


def timed(spread, key, fmt="{:.3f}"):
    """A time percentile, '> budget' where censored."""
    if spread[key] is None:
        return "-"
    return ("> " if spread[key + "_censored"] else "") + fmt.format(spread[key])


def counted(spread, key):
    return "censored" if spread[key + "_censored"] else num(spread[key], "{:.0f}")


def found(cell):
    lo, hi = cell["found_ci95_pct"]
    return f"{cell['found_pct']:.2f} [{lo:.2f}, {hi:.2f}]"


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "| " + " | ".join("---" for _ in header) + " |"]
    out += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(out)


# The columns every run-count table starts with after its names: how many runs, how
# many found a path, and the time to it.
OUTCOME_HEADER = ["runs", "found % [95 % CI]", "time median (s)", "time p95 (s)"]


def outcome(c):
    return [c["runs"], found(c), timed(c["time_s"], "p50", "{:.4f}"), timed(c["time_s"], "p95")]


def cells_of(name):
    s = summary(name)
    return None if s is None else s["cells"]


def fig4():
    cells = cells_of("fig4_nearest_neighbour")
    if cells is None:
        return NO_RESULTS
    return table(["scenario", "nearest neighbour", *OUTCOME_HEADER, "time p95 (s), paper", "iterations p95"],
                 [[c["scenario"], c["configuration"], *outcome(c), PAPER_FIG4_P95_S.get(c["configuration"], "-"),
                   counted(c["iterations"], "p95")] for c in cells])


def fig5():
    cells = cells_of("fig5_optimisation")
    if cells is None:
        return NO_RESULTS
    return table(["scenario", "optimisation", "runs", "cost median (m)", "cost p95 (m)", "cost p95 (m), paper",
                  "optimised / unoptimised per run, p95"],
                 [[c["scenario"], c["configuration"], c["runs"], num(c["cost_m"]["p50"], "{:.2f}"),
                   num(c["cost_m"]["p95"], "{:.2f}"), PAPER_FIG5_P95_M.get(c["configuration"], "-"),
                   num(c["opt_ratio"]["p95"])] for c in cells])


def configuration_named(c):
    """A configuration, and where its runs are another's read without the optimisation, whose."""
    return c["configuration"] + (f" (from {c['derived_from']})" if c.get("derived_from") else "")


def sec52():
    cells = cells_of("sec52_circle")
    if cells is None:
        return NO_RESULTS
    return table(["scenario", "configuration", *OUTCOME_HEADER, "time p95 (s), paper", "iterations p95",
                  "cost median (m)", "cost p95 (m)"],
                 [[c["scenario"], configuration_named(c), *outcome(c),
                   PAPER_SEC52_BY_SCENARIO.get(c["scenario"], "-") if c["configuration"] == "improved" else "-",
                   counted(c["iterations"], "p95"), num(c["cost_m"]["p50"], "{:.2f}"),
                   num(c["cost_m"]["p95"], "{:.2f}")] for c in cells])


def readings():
    """Section 6's 63 % and 96 %, one reading for both: per run, optimised / unoptimised, its 95th percentile."""
    rows = []
    for name, family, conf in (("fig5_optimisation", "no obstacle", "dijkstra"), ("sec52_circle", "circle", "improved")):
        for c in cells_of(name) or []:
            if c["configuration"] != conf:
                continue
            of_p95 = (c["cost_m"]["p95"] / c["cost_before_opt_m"]["p95"]
                      if c["cost_m"]["p95"] and c["cost_before_opt_m"]["p95"] else None)
            rows.append([c["scenario"], c["found"], num(c["opt_ratio"]["p95"]), PAPER_OPT_RATIO_P95[family],
                         num(c["opt_ratio"]["p50"]), num(c["opt_ratio"]["p05"]), num(of_p95)])
    if not rows:
        return NO_RESULTS
    return table(["scenario", "runs with a path", "optimised / unoptimised per run, p95 (the reading)",
                  "paper", "per run, median", "per run, p05", "p95 optimised / p95 unoptimised (not the reading)"],
                 rows)


def two_by_two():
    s = summary("sec52_circle")
    if s is None:
        return NO_RESULTS
    wanted = [("improved", "plain_rrtstar", "both improvements"),
              ("improved", "reeds_shepp_dijkstra", "Euclidean nearest neighbour, with Dijkstra"),
              ("improved_unoptimised", "plain_rrtstar", "Euclidean nearest neighbour, no optimisation"),
              ("improved", "improved_unoptimised", "Dijkstra, Euclidean nearest neighbour"),
              ("reeds_shepp_dijkstra", "plain_rrtstar", "Dijkstra, Reeds-Shepp nearest neighbour")]
    rows = []
    for p in s["paired"]:
        for a, b, what in wanted:
            if {p["a"], p["b"]} == {a, b}:
                flip = p["a"] != a  # the stored pair is b / a: show a / b
                med, (lo, hi) = p["ratio_median"], p["ratio_median_ci95"]
                if flip and med:
                    med, lo, hi = 1 / med, 1 / hi, 1 / lo
                rows.append([p["scenario"], f"{a} / {b}", what, p["seeds"], num(med), f"[{num(lo)}, {num(hi)}]"])
    return table(["scenario", "cost ratio", "the change", "seeds both found", "median per seed",
                  "95 % bootstrap CI"], rows)


def ompl():
    cells = cells_of("ompl_baselines")
    if cells is None:
        return NO_RESULTS
    best = best_costs()
    rows = []
    for c in cells:
        b = best.get(c["scenario"])
        rel = num(c["cost_m"]["p95"] / b, "{:.2f}") if b and c["cost_m"]["p95"] else "-"
        rows.append([c["scenario"], c["configuration"], c["runs"], found(c),
                     f"{timed(c['time_s'], 'p50')} / {timed(c['time_s'], 'p95')}",
                     f"{num(c['cost_m']['p50'], '{:.2f}')} / {num(c['cost_m']['p95'], '{:.2f}')}", rel])
    return table(["scenario", "planner", "runs", "found % [95 % CI]", "time median / p95 (s)",
                  "cost median / p95 (m)", "cost p95 / best known"], rows)


def best_costs():
    best = {}
    for c in cells_of("best_known") or []:
        if c["cost_m"]["min"] is not None:
            best[c["scenario"]] = min(best.get(c["scenario"], float("inf")), c["cost_m"]["min"])
    return best


def best_known():
    cells = cells_of("best_known")
    if cells is None:
        return NO_RESULTS
    return table(["scenario", "planner (60 s anytime)", "runs", "best cost (m)"],
                 [[c["scenario"], c["configuration"], c["runs"], num(c["cost_m"]["min"], "{:.2f}")] for c in cells])


def planner_sweep():
    cells = cells_of("planner_sweep")
    if cells is None:
        return NO_RESULTS
    return table(["scenario", "setting", *OUTCOME_HEADER, "cost median (m)", "cost p95 (m)"],
                 [[c["scenario"], c["configuration"], *outcome(c), num(c["cost_m"]["p50"], "{:.2f}"),
                   num(c["cost_m"]["p95"], "{:.2f}")] for c in cells])


def near_radius():
    """The near radius read against the paper's own ratio of the Dijkstra p95 cost to the unoptimised
    one (33.29 / 40.31), which the start moves little: a wider radius rewires more in the tree and
    leaves less for the optimisation to take."""
    cells = [c for c in cells_of("planner_sweep") or []
             if c["configuration"] == "paper" or c["configuration"].startswith("near_radius_")]
    if not cells:
        return NO_RESULTS
    paper = PAPER_FIG5_P95_M["dijkstra"] / PAPER_FIG5_P95_M["none"]
    radius = lambda c: (PAPER["near_radius_max_m"] if c["configuration"] == "paper"
                        else float(c["configuration"].rsplit("_", 1)[1]))
    return table(["scenario", "near radius cap (m)", "unoptimised cost p95 (m)", "Dijkstra cost p95 (m)",
                  f"ratio (paper {PAPER_FIG5_P95_M['dijkstra']} / {PAPER_FIG5_P95_M['none']} = {paper:.3f})"],
                 [[c["scenario"], f"{radius(c):g}", num(c["cost_before_opt_m"]["p95"], "{:.2f}"),
                   num(c["cost_m"]["p95"], "{:.2f}"), num(c["cost_m"]["p95"] / c["cost_before_opt_m"]["p95"])]
                  for c in sorted(cells, key=lambda c: (c["scenario"], radius(c)))])


def rs_profile():
    cells = cells_of("rs_profile")
    if cells is None:
        return NO_RESULTS
    return table(["configuration", "runs", "found % [95 % CI]", "iterations median / p95", "time median / p95 (s)",
                  "time per iteration, median (us)"],
                 [[c["configuration"], c["runs"], found(c),
                   f"{counted(c['iterations'], 'p50')} / {counted(c['iterations'], 'p95')}",
                   f"{timed(c['time_s'], 'p50')} / {timed(c['time_s'], 'p95')}",
                   num(c["time_per_iteration_us"]["p50"], "{:.1f}")] for c in cells])


def calibration_start():
    rows, notes = calibration("start")
    if rows is None:
        return NO_RESULTS
    chosen = next((n.split()[1] for n in notes if n.startswith("chosen:")), None)
    body = []
    for r in rows:
        start = f"{r['side']}:{float(r['distance_m']):g}"
        mark = "**" if start == chosen else ""
        body.append([f"{mark}{r['side']} {float(r['distance_m']):g} m{mark}", r["runs"],
                     num(r["unoptimised_cost_p95_m"], "{:.2f}"),
                     f"[{num(r['unoptimised_p95_ci95_low_m'], '{:.2f}')}, {num(r['unoptimised_p95_ci95_high_m'], '{:.2f}')}]",
                     num(r["dijkstra_cost_p95_m"], "{:.2f}"), num(r["smart_cost_p95_m"], "{:.2f}")])
    return table(["start (bumper to the slot)", "runs", f"unoptimised cost p95 (m; paper {PAPER_FIG5_P95_M['none']})",
                  "its 95 % bootstrap CI", f"Dijkstra p95 (m; paper {PAPER_FIG5_P95_M['dijkstra']})",
                  f"RRT*-Smart p95 (m; paper {PAPER_FIG5_P95_M['smart']})"], body) + \
        "\n\n" + "\n".join(f"`{n}`" for n in notes if not n.startswith("command"))


def calibration_circles():
    rows, notes = calibration("circles")
    if rows is None:
        return NO_RESULTS
    xs = sorted({float(r["x_m"]) for r in rows})
    ys = sorted({float(r["y_m"]) for r in rows}, reverse=True)
    at = {(float(r["x_m"]), float(r["y_m"])): r for r in rows}
    chosen = set()
    for n in notes:
        m = re.match(r"chosen for \S+: x_m (\S+) y_m (\S+)", n)
        if m:
            chosen.add((float(m.group(1)), float(m.group(2))))
    body = []
    for y in ys:
        line = [f"y {y:g}"]
        for x in xs:
            r = at.get((x, y))
            v = "" if r is None else num(r["iterations_ratio"], "{:.2f}")
            line.append(f"**{v}**" if (x, y) in chosen else v)
        body.append(line)
    return table(["circle centre (m)"] + [f"x {x:g}" for x in xs], body) + \
        "\n\n" + "\n".join(f"`{n}`" for n in notes if not n.startswith("command"))


def cell(name, scenario, configuration):
    return next((c for c in cells_of(name) or [] if c["scenario"] == scenario and c["configuration"] == configuration),
                None)


def findings():
    """The comparisons the text draws, each from the tables above, as sentences."""
    out = []
    eu = cell("fig4_nearest_neighbour", "calibrated_no_obstacle", "euclidean")
    if eu:
        line = (f"- Fig. 4, calibrated start: the Euclidean nearest neighbour's 95th percentile is "
                f"{timed(eu['time_s'], 'p95')} s (paper 0.13 s, {eu['runs']} runs)")
        for conf in ("reeds_shepp_same_heading", "reeds_shepp"):
            c = cell("fig4_nearest_neighbour", "calibrated_no_obstacle", conf)
            if c:
                line += (f"; {conf}'s {timed(c['time_s'], 'p95')} s (paper {PAPER_FIG4_P95_S[conf]} s, "
                         f"{c['runs']} runs, found {found(c)} %)")
        out.append(line + ".")
    costs = {conf: cell("fig5_optimisation", "calibrated_no_obstacle", conf) for conf in PAPER_FIG5_P95_M}
    if all(costs.values()):
        out.append("- Fig. 5, calibrated start, cost p95: " + ", ".join(
            f"{conf} {num(c['cost_m']['p95'], '{:.2f}')} m (paper {PAPER_FIG5_P95_M[conf]})"
            for conf, c in costs.items()) + ".")
    if eu and eu["time_s"]["p95"] and eu["iterations"]["p95"]:
        for n in (1, 2):
            paper = PAPER_SEC52_P95_S[f"scenario_{n}"]
            c = cell("sec52_circle", f"calibrated_circle_{n}", "improved")
            if c and c["time_s"]["p95"] and c["iterations"]["p95"]:
                out.append(f"- Section 5.2, calibrated Scenario {n}: time p95 {timed(c['time_s'], 'p95')} s, "
                           f"{c['time_s']['p95'] / eu['time_s']['p95']:.2f} times the no-obstacle start's "
                           f"(iterations {c['iterations']['p95'] / eu['iterations']['p95']:.2f} times; the paper: "
                           f"{paper} / {PAPER_FIG4_P95_S['euclidean']} = "
                           f"{paper / PAPER_FIG4_P95_S['euclidean']:.2f}).")
    ratios = []
    for name, sc, conf in (("fig5_optimisation", "calibrated_no_obstacle", "dijkstra"),
                           ("sec52_circle", "calibrated_circle_1", "improved"),
                           ("sec52_circle", "calibrated_circle_2", "improved")):
        c = cell(name, sc, conf)
        if c:
            ratios.append(f"{num(c['opt_ratio']['p95'])} on {sc}")
    if ratios:
        out.append("- Section 6, per run optimised / unoptimised cost, 95th percentile: " + ", ".join(ratios) +
                   " (the paper: 0.63 without obstacles, 0.96 with the circle).")
    per_iteration = {c["configuration"]: c for c in cells_of("rs_profile") or []}
    for nn in ("reeds_shepp_same_heading", "reeds_shepp"):
        parts = [f"{how.replace('_', ' ')} {num(per_iteration[f'{nn}_{how}']['time_per_iteration_us']['p50'], '{:.0f}')} us"
                 for how in ("brute_ompl", "brute_ours", "pruned_ompl", "pruned_ours") if f"{nn}_{how}" in per_iteration]
        if parts:
            out.append(f"- {nn}, time per iteration to the first path (median): " + ", ".join(parts) + ".")
    s52 = summary("sec52_circle")
    for p in (s52 or {}).get("paired", []):
        if {p["a"], p["b"]} == {"improved", "plain_rrtstar"} and p["seeds"]:
            med, (lo, hi) = p["ratio_median"], p["ratio_median_ci95"]
            if p["a"] != "improved":
                med, lo, hi = 1 / med, 1 / hi, 1 / lo
            out.append(f"- Section 6, {p['scenario']}: the improved cost is {num(med)} [{num(lo)}, {num(hi)}] of "
                       f"the plain RRT*'s (median over the {p['seeds']} seeds where both found a path; the paper: "
                       f"1.10-1.20).")
    return "\n".join(out) if out else NO_RESULTS


BLOCKS = {"calibration_start": calibration_start, "calibration_circles": calibration_circles,
          "planner_sweep": planner_sweep, "near_radius": near_radius, "rs_profile": rs_profile, "fig4": fig4, "fig5": fig5, "sec52": sec52, "readings": readings,
          "two_by_two": two_by_two, "ompl": ompl, "best_known": best_known, "findings": findings}
BLOCK = re.compile(r"(<!-- tables\.py: (\w+) -->\n)(.*?)(<!-- end tables\.py -->)", re.S)


def rewrite(text):
    def one(m):
        if m.group(2) not in BLOCKS:
            sys.exit(f"tables.py: no table named '{m.group(2)}' (known: {', '.join(BLOCKS)})")
        return m.group(1) + BLOCKS[m.group(2)]() + "\n" + m.group(4)
    return BLOCK.sub(one, text)


def main(argv):
    if argv and argv[0] in ("--write", "--check"):
        if len(argv) != 2:
            sys.exit(f"tables.py: {argv[0]} takes one document")
        doc = argv[1]
        text = open(doc).read()
        names = [m.group(2) for m in BLOCK.finditer(text)]
        again = rewrite(text)
        if argv[0] == "--write":
            open(doc, "w").write(again)
            print(f"tables.py: {doc}: {len(names)} blocks written")
            return
        for m, n in zip(BLOCK.finditer(text), BLOCK.finditer(again)):
            if m.group(3) != n.group(3):
                sys.exit(f"tables.py: {doc}: block '{m.group(2)}' differs from the committed results "
                         f"(experiments/paper/tables.py --write {doc} rewrites it)")
        print(f"tables.py: {doc}: {len(names)} blocks match the committed results")
        return
    for name in argv or BLOCKS:
        if name not in BLOCKS:
            sys.exit(f"tables.py: no table named '{name}' (known: {', '.join(BLOCKS)})")
        print(f"### {name}\n\n{BLOCKS[name]()}\n")


if __name__ == "__main__":
    main(sys.argv[1:])
