#!/usr/bin/env python3
"""The committed record of the paper's experiments, from experiments/paper/run's results.

  summarize.py OUT [--dest experiments/paper/results]
      For each experiment file of experiments/paper/ with results in OUT
      (OUT/<file>.jsonl): DEST/<file>/<scenario>__<configuration>.jsonl.gz, its
      runs a file a cell (gzip without a time stamp: the same runs give the same
      bytes), and DEST/<file>.summary.json,
      its statistics per scenario and configuration with the provenance of
      the bench steps that made them (OUT/provenance.jsonl: command, commit,
      machine, start and end).
  summarize.py --restore OUT [--dest experiments/paper/results]
      Puts the committed runs back (OUT/<file>.jsonl, where OUT has none), so
      that experiments/paper/run goes on from them instead of from nothing.
  summarize.py --check [--dest experiments/paper/results]
      Recomputes every summary from its committed runs and exits 1, naming the
      first figure that differs, when any does (the docs test runs it).

The statistics (experiments/paper/stats.py): found % with Wilson's 95 %
interval; times and iterations over all runs, censored at the budget where a
run found no path; costs over the runs that found one; for each pair of
configurations of the 2 x 2 (sec52_circle), the per-seed cost ratio over the
seeds where both found a path, with the exact bootstrap interval of its median.
"""
import argparse
import gzip
import hashlib
import json
import math
import os
import sys
from collections import defaultdict
from itertools import combinations

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import make_experiments  # noqa: E402
import stats  # noqa: E402

EXPERIMENTS = list(make_experiments.EXPERIMENTS)  # the experiment files' names, from their one table
PAIRED = {"sec52_circle"}  # the experiments whose configurations are compared seed by seed (the 2 x 2)
# The plain RRT* (Reeds-Shepp nearest neighbour, no optimisation) grows the same tree
# as reeds_shepp_dijkstra with the same seed: the optimisation runs after the first
# path. Where it has no runs of its own, its cell is that configuration's runs with
# the path before optimisation (on calibrated_circle_1, run both ways over 1,000
# seeds, 994 give the same iterations and cost; the other 6 met the 10 s wall clock,
# 5 in both: docs/experiments.md, "The plain RRT*, derived").
DERIVED = {"plain_rrtstar": "reeds_shepp_dijkstra"}
DIGITS = 6               # significant digits kept: far below any table's, above float noise


def rounded(v):
    if v is None or isinstance(v, bool) or not isinstance(v, float):
        return v
    if not math.isfinite(v) or v == 0.0:
        return v
    return float(f"{v:.{DIGITS}g}")


def spread(found_values, runs, budget):
    """p50, p95 and max over all runs, a run without a path censored at budget."""
    out = {}
    for name, q in (("p50", 0.5), ("p95", 0.95), ("max", 1.0)):
        value, censored = stats.censored_pct(found_values, runs, budget, q)
        out[name] = rounded(value)
        out[name + "_censored"] = censored
    return out


def of_found(values):
    return {"p05": rounded(stats.pct(values, 0.05)), "p50": rounded(stats.pct(values, 0.5)),
            "p95": rounded(stats.pct(values, 0.95)),
            "min": rounded(min(values)) if values else None, "max": rounded(max(values)) if values else None}


def budgets_of(experiment):
    """Each configuration's budget, which make_experiments.py writes into every one."""
    return {c["name"]: float(c["planner"]["time_budget_s"]) for c in experiment["configurations"]}


def generated_names(experiment):
    """The scenarios an experiment draws from a generator (a new scenario every seed)."""
    return {s["generator"] for s in experiment["scenarios"] if isinstance(s, dict) and "generator" in s}


def scenario_files(scenario, configuration, rows, generated):
    """The scenario hashes of a cell, checked: one file, or for a generator one file a seed."""
    files, by_seed = set(), defaultdict(set)
    for r in rows:
        files.add(r["scenario_sha256"])
        by_seed[r["seed"]].add(r["scenario_sha256"])
    mixed = len({r["config_hash"] for r in rows}) > 1 or any(len(f) > 1 for f in by_seed.values())
    if mixed or (len(files) > 1 and not generated):  # one name, two scenarios or settings: the figures would mix them
        sys.exit(f"summarize.py: {scenario} x {configuration}: runs of {len(files)} different scenario files or "
                 "settings under one name (results of an older experiment file in the same OUT?)")
    if not generated:
        return sorted(files)
    # A thousand hashes say no more than their count and one hash of them all.
    return {"generated_files": len(files), "sha256_of_sorted": hashlib.sha256("".join(sorted(files)).encode()).hexdigest()}


def cell_summary(scenario, configuration, rows, budget, generated=False):
    files = scenario_files(scenario, configuration, rows, generated)
    found = [r for r in rows if r["status"] == "found"]
    lo, hi = stats.wilson(len(found), len(rows))
    ratios = [r["cost_m"] / r["cost_before_opt_m"] for r in found if r.get("cost_before_opt_m")]
    return {
        "scenario": scenario, "configuration": configuration,
        "scenario_sha256": files,
        "config_hash": sorted({r["config_hash"] for r in rows}),
        "seeds": [min(r["seed"] for r in rows), max(r["seed"] for r in rows)],
        "runs": len(rows), "found": len(found), "budget_s": budget,
        "found_pct": rounded(100.0 * len(found) / len(rows)),
        "found_ci95_pct": [rounded(100.0 * lo), rounded(100.0 * hi)],
        "errors": sum(r["status"] not in ("found", "timeout", "no_path") for r in rows),
        "time_s": spread([r["time_to_first_path_s"] for r in found], len(rows), budget),
        "iterations": spread([float(r["iterations"]) for r in found], len(rows), None),
        "cost_m": of_found([r["cost_m"] for r in found]),
        "cost_before_opt_m": of_found([r["cost_before_opt_m"] for r in found if r.get("cost_before_opt_m")]),
        "opt_ratio": of_found(ratios),
        "time_per_iteration_us": of_found([1e6 * r["time_to_first_path_s"] / r["iterations"] for r in found
                                           if r["iterations"]]),
        "planner_time_s_sum": rounded(sum(r["planner_time_s"] for r in rows)),
    }


def paired(cells):
    """Per scenario, for each pair of configurations: cost a / cost b over the seeds both found."""
    out = []
    by_scenario = defaultdict(dict)
    for (scenario, configuration), rows in cells.items():
        by_scenario[scenario][configuration] = {r["seed"]: r for r in rows if r["status"] == "found"}
    for scenario in sorted(by_scenario):
        confs = by_scenario[scenario]
        for a, b in combinations(sorted(confs), 2):
            seeds = sorted(set(confs[a]) & set(confs[b]))
            ratios = [confs[a][s]["cost_m"] / confs[b][s]["cost_m"] for s in seeds]
            lo, hi = stats.bootstrap_quantile_ci(ratios, 0.5)
            out.append({"scenario": scenario, "a": a, "b": b, "seeds": len(seeds),
                        "ratio_median": rounded(stats.median(ratios)), "ratio_median_ci95": [rounded(lo), rounded(hi)],
                        "ratio_p05": rounded(stats.pct(ratios, 0.05)), "ratio_p95": rounded(stats.pct(ratios, 0.95))})
    return out


def read_runs(lines):
    cells = defaultdict(list)
    for line in lines:
        if line.strip():
            r = json.loads(line)
            cells[(r["scenario"], r["configuration"])].append(r)
    return cells


def with_derived(cells):
    """The cells, and for each DERIVED configuration without runs in a scenario, its runs
    read from its source's: the same search, the path before optimisation."""
    out = dict(cells)
    for (scenario, configuration), rows in cells.items():
        for derived, source in DERIVED.items():
            if configuration == source and (scenario, derived) not in cells:
                out[(scenario, derived)] = [dict(r, configuration=derived, cost_m=r["cost_before_opt_m"],
                                                 derived_from=source) for r in rows]
    return out


def summary(name, lines, provenance):
    experiment = json.load(open(os.path.join(HERE, name + ".json")))
    budgets = budgets_of(experiment)
    generated = generated_names(experiment)
    cells = read_runs(lines)
    if name in PAIRED:
        cells = with_derived(cells)
    summaries = []
    for (sc, conf), rows in sorted(cells.items()):
        cell = cell_summary(sc, conf, rows, budgets[conf], generated=sc in generated)
        if rows[0].get("derived_from"):
            cell["derived_from"] = rows[0]["derived_from"]
        summaries.append(cell)
    return {
        "experiment": f"experiments/paper/{name}.json",
        "provenance": provenance,
        "cells": summaries,
        "paired": paired(cells) if name in PAIRED else [],
    }


def provenance_of(out, name):
    path = os.path.join(out, "provenance.jsonl")
    if not os.path.exists(path):
        return []
    steps = [json.loads(line) for line in open(path) if line.strip()]
    return [s for s in steps if s.get("experiment") == name]


def write(out, dest):
    os.makedirs(dest, exist_ok=True)
    done = 0
    for name in EXPERIMENTS:
        results = os.path.join(out, name + ".jsonl")
        if not os.path.exists(results):
            continue
        keyed = []
        for line in open(results).read().splitlines():
            r = json.loads(line)
            keyed.append(((r["scenario"], r["configuration"], r["seed"]), line))
        keyed.sort()
        lines = [line for _, line in keyed]
        write_runs(dest, name, keyed)
        with open(os.path.join(dest, name + ".summary.json"), "w") as f:
            json.dump(summary(name, lines, provenance_of(out, name)), f, indent=1, sort_keys=True)
            f.write("\n")
        done += 1
        print(f"summarize.py: {name}: {len(lines)} runs -> {dest}/{name}.summary.json")
    if not done:
        sys.exit(f"summarize.py: no results in {out} (experiments/paper/run writes them)")


def runs_dir(dest, name):
    return os.path.join(dest, name)


def write_runs(dest, name, keyed):
    """DEST/NAME/<scenario>__<configuration>.jsonl.gz, a file a cell, from the runs
    sorted by (scenario, configuration, seed): a finished cell's bytes never change
    again, so committing more runs of the others adds only theirs."""
    folder = runs_dir(dest, name)
    os.makedirs(folder, exist_ok=True)
    cells = defaultdict(list)
    for (scenario, configuration, _), line in keyed:
        cells[f"{scenario}__{configuration}.jsonl.gz"].append(line)
    for stale in set(os.listdir(folder)) - set(cells):
        os.remove(os.path.join(folder, stale))
    for file, lines in cells.items():
        with open(os.path.join(folder, file), "wb") as raw:
            with gzip.GzipFile(fileobj=raw, mode="wb", mtime=0, filename="") as gz:
                gz.write(("\n".join(lines) + "\n").encode())


def read_runs_of(dest, name):
    lines = []
    folder = runs_dir(dest, name)
    for file in sorted(os.listdir(folder)) if os.path.isdir(folder) else []:
        with gzip.open(os.path.join(folder, file), "rt") as f:
            lines += f.read().splitlines()
    return lines


def first_difference(a, b, where=""):
    if type(a) is not type(b):
        return f"{where}: {a!r} against {b!r}"
    if isinstance(a, dict):
        for k in sorted(set(a) | set(b)):
            if k not in a or k not in b:
                return f"{where}/{k}: present in one only"
            d = first_difference(a[k], b[k], f"{where}/{k}")
            if d:
                return d
        return None
    if isinstance(a, list):
        if len(a) != len(b):
            return f"{where}: {len(a)} items against {len(b)}"
        for i, (x, y) in enumerate(zip(a, b)):
            d = first_difference(x, y, f"{where}/{i}")
            if d:
                return d
        return None
    return None if a == b else f"{where}: {a!r} against {b!r}"


def check(dest):
    checked = 0
    for name in EXPERIMENTS:
        path = os.path.join(dest, name + ".summary.json")
        if not os.path.exists(path):
            continue
        committed = json.load(open(path))
        again = summary(name, read_runs_of(dest, name), committed["provenance"])
        d = first_difference(committed, again)
        if d:
            sys.exit(f"summarize.py: {path}{d} (recomputed from {runs_dir(dest, name)}/)")
        checked += 1
    print(f"summarize.py: {checked} summaries match their runs")


def restore(out, dest):
    """The committed runs and their bench steps' provenance back into OUT."""
    os.makedirs(out, exist_ok=True)
    for name in EXPERIMENTS:
        committed, results = runs_dir(dest, name), os.path.join(out, name + ".jsonl")
        if os.path.isdir(committed) and not os.path.exists(results):
            with open(results, "w") as o:
                o.write("".join(line + "\n" for line in read_runs_of(dest, name)))
            with open(os.path.join(out, "provenance.jsonl"), "a") as o:
                for step in json.load(open(os.path.join(dest, name + ".summary.json")))["provenance"]:
                    o.write(json.dumps(step, sort_keys=True) + "\n")
            print(f"summarize.py: {results} restored from {committed}")


def main(argv):
    p = argparse.ArgumentParser(prog="experiments/paper/summarize.py")
    p.add_argument("out", nargs="?")
    p.add_argument("--dest", default=os.path.join(HERE, "results"))
    p.add_argument("--check", action="store_true")
    p.add_argument("--restore", action="store_true")
    a = p.parse_args(argv)
    if a.check:
        check(a.dest)
    elif a.restore and a.out:
        restore(a.out, a.dest)
    elif a.out:
        write(a.out, a.dest)
    else:
        p.error("give OUT, or --check")


if __name__ == "__main__":
    main(sys.argv[1:])
