#!/usr/bin/env python3
"""docs/robustness.md's tables and curves from a robustness results file.

Usage: experiments/robustness/curves.py RESULTS.jsonl [OUT_DIR=docs/img]
Reads the JSON lines `parkstack bench experiments/robustness/sweep.json` (or
modest.json) writes; prints Markdown tables (pass % per scenario family and
configuration, and why runs failed) and draws pass rate against noise and
against delay, one line per family, as OUT_DIR/robustness_noise.png and
OUT_DIR/robustness_delay.png.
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
    cells = collections.defaultdict(lambda: [0, 0])
    why = collections.defaultdict(collections.Counter)
    for r in runs:
        for fam in (family(r["command"]), "all"):
            c = cells[(r["configuration"], fam)]
            c[0] += bool(r["pass"])
            c[1] += 1
        if not r["pass"]:
            why[r["configuration"]][reason_kind(r["reasons"][0])] += 1
    configs = list(dict.fromkeys(r["configuration"] for r in runs))
    lines = ["| configuration | " + " | ".join(FAMILIES) + " | all | failures |",
             "| --- | " + " | ".join("---" for _ in FAMILIES) + " | --- | --- |"]
    for c in configs:
        row = []
        for fam in FAMILIES + ("all",):
            p, n = cells[(c, fam)]
            row.append(f"{100.0 * p / n:.1f}% ({p}/{n})" if n else "")
        fails = ", ".join(f"{k} {v}" for k, v in why[c].most_common()) or "none"
        lines.append(f"| {c} | " + " | ".join(row) + f" | {fails} |")
    return "\n".join(lines), cells


def curve(cells, pattern, scale):
    """[(level, {family: pass %})] for the configurations named by pattern."""
    points = []
    for (config, fam), (p, n) in cells.items():
        m = re.fullmatch(pattern, config)
        if m and n:
            points.append((float(m.group(1)) * scale, fam, 100.0 * p / n))
    levels = sorted({x for x, _, _ in points})
    return [(x, {fam: y for lx, fam, y in points if lx == x}) for x in levels]


def plot(series, xlabel, file):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 3.6), dpi=120)
    markers = {"paper": "o", "examples": "s", "tpcap": "^", "all": "D"}
    for fam in FAMILIES + ("all",):
        xs = [x for x, ys in series if fam in ys]
        ax.plot(xs, [ys[fam] for x, ys in series if fam in ys], marker=markers[fam], label=fam,
                linewidth=2.5 if fam == "all" else 1.2)
    ax.axhline(99.0, color="grey", linestyle="--", linewidth=0.8)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("closed-loop pass %")
    ax.set_ylim(0, 101)
    ax.grid(alpha=0.3)
    ax.legend(loc="lower left")
    fig.tight_layout()
    fig.savefig(file)
    plt.close(fig)


def main():
    if len(sys.argv) < 2:
        sys.exit("usage: curves.py RESULTS.jsonl [OUT_DIR]")
    out_dir = sys.argv[2] if len(sys.argv) > 2 else "docs/img"
    runs = load(sys.argv[1])
    text, cells = table(runs)
    print(text)
    noise = curve(cells, r"noise_(\d+)cm", 1.0)
    delay = curve(cells, r"delay_(\d+)ms", 1.0)
    if noise and delay:
        # No delay is the noise curve's 0 cm point.
        zero = dict(noise[0][1]) if noise[0][0] == 0 else None
        if zero is not None:
            delay = [(0.0, zero)] + delay
        os.makedirs(out_dir, exist_ok=True)
        plot(noise, "position noise std dev, cm (heading: 0.005 rad per cm)", os.path.join(out_dir, "robustness_noise.png"))
        plot(delay, "actuation delay, ms", os.path.join(out_dir, "robustness_delay.png"))
        print(f"\nwrote {out_dir}/robustness_noise.png and {out_dir}/robustness_delay.png")


if __name__ == "__main__":
    main()
