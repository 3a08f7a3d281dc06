#!/usr/bin/env python3
"""docs/robustness.md's tables and curves from a robustness results file.

Usage: experiments/robustness/curves.py RESULTS.jsonl [RESULTS.jsonl ...] [--out OUT_DIR=docs/img]
Reads the JSON lines `parkstack bench experiments/robustness/{modest,sweep}.json`
write; prints a Markdown table (pass % per scenario family and configuration,
and why runs failed) and draws the drive's pass rate against noise and against
delay, one line per family, as OUT_DIR/robustness_noise.png and
OUT_DIR/robustness_delay.png. Runs in which the planner found no path within
its budget say nothing of the closed loop: the curves leave them out (the
table counts them). The "perfect" configuration is both curves' zero.
"""
import collections
import json
import os
import re
import sys

FAMILIES = ("paper", "examples", "tpcap")


def family(command):
    m = re.search(r"scenarios/([a-z_]+)/", command)
    return m.group(1) if m else "other"


def load(path):
    runs = {}
    for line in open(path):
        r = json.loads(line)
        runs[r["key"]] = r  # a resumed file may repeat a run: the last line counts
    return list(runs.values())


def reason_kind(reason):
    for kind in ("no path", "contact", "final position error", "final heading error", "stuck", "not stopped"):
        if reason.startswith(kind):
            return kind
    return reason.split(":")[0]


def table(runs):
    """The Markdown table, and {(configuration, family): [passed, driven]}."""
    cells = collections.defaultdict(lambda: [0, 0])
    counts = collections.defaultdict(lambda: [0, 0])  # over all runs, no path included
    why = collections.defaultdict(collections.Counter)
    for r in runs:
        for fam in (family(r["command"]), "all"):
            counts[(r["configuration"], fam)][0] += bool(r["pass"])
            counts[(r["configuration"], fam)][1] += 1
            if r["driven"]:
                cells[(r["configuration"], fam)][0] += bool(r["pass"])
                cells[(r["configuration"], fam)][1] += 1
        if not r["pass"]:
            why[r["configuration"]][reason_kind(r["reasons"][0])] += 1
    configs = list(dict.fromkeys(r["configuration"] for r in runs))
    lines = ["| configuration | " + " | ".join(FAMILIES) + " | all runs | drives passed | failures |",
             "| --- | " + " | ".join("---" for _ in FAMILIES) + " | --- | --- | --- |"]
    for c in configs:
        row = []
        for fam in FAMILIES + ("all",):
            p, n = counts[(c, fam)]
            row.append(f"{100.0 * p / n:.1f}% ({p}/{n})" if n else "")
        p, n = cells[(c, "all")]
        row.append(f"{100.0 * p / n:.1f}% ({p}/{n})" if n else "")
        fails = ", ".join(f"{k} {v}" for k, v in why[c].most_common()) or "none"
        lines.append(f"| {c} | " + " | ".join(row) + f" | {fails} |")
    return "\n".join(lines), cells


def curve(cells, pattern):
    """[(level, {family: drive pass %})] for the configurations named by pattern."""
    points = []
    for (config, fam), (p, n) in cells.items():
        m = re.fullmatch(pattern, config)
        level = 0.0 if config == "perfect" else float(m.group(1)) if m else None
        if level is not None and n:
            points.append((level, fam, 100.0 * p / n))
    levels = sorted({x for x, _, _ in points})
    return [(x, {fam: y for lx, fam, y in points if lx == x}) for x in levels]


def plot(series, xlabel, file, without=None, without_label=""):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 3.6), dpi=120)
    markers = {"paper": "o", "examples": "s", "tpcap": "^", "all": "D"}
    for fam in FAMILIES + ("all",):
        xs = [x for x, ys in series if fam in ys]
        ax.plot(xs, [ys[fam] for x, ys in series if fam in ys], marker=markers[fam], label=fam,
                linewidth=2.5 if fam == "all" else 1.2)
    if without:
        ax.plot([x for x, _ in without], [ys["all"] for _, ys in without], "k--", marker="x", label=without_label)
    ax.axhline(99.0, color="grey", linestyle=":", linewidth=0.8)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("drives passed, %")
    ax.set_ylim(0, 101)
    ax.grid(alpha=0.3)
    ax.legend(loc="lower left")
    fig.tight_layout()
    fig.savefig(file)
    plt.close(fig)


def main():
    args = sys.argv[1:]
    out_dir = "docs/img"
    if "--out" in args:
        i = args.index("--out")
        out_dir = args[i + 1]
        del args[i:i + 2]
    if not args:
        sys.exit("usage: curves.py RESULTS.jsonl [RESULTS.jsonl ...] [--out OUT_DIR]")
    runs = [r for path in args for r in load(path)]
    text, cells = table(runs)
    print(text)
    noise = curve(cells, r"noise_(\d+)cm")
    delay = curve(cells, r"delay_(\d+)ms")
    if len(noise) > 1 and len(delay) > 1:
        os.makedirs(out_dir, exist_ok=True)
        plot(noise, "position noise std dev, cm (heading: 0.005 rad per cm)", os.path.join(out_dir, "robustness_noise.png"),
             curve(cells, r"noise_(\d+)cm_unfiltered"), "all, pose filter off")
        plot(delay, "actuation delay, ms", os.path.join(out_dir, "robustness_delay.png"),
             curve(cells, r"delay_(\d+)ms_uncompensated"), "all, delay compensation off")
        print(f"\nwrote {out_dir}/robustness_noise.png and {out_dir}/robustness_delay.png")


if __name__ == "__main__":
    main()
