#!/usr/bin/env python3
"""The HTML report of a results file (called by `parkstack bench report`).

Reads RESULTS (one JSON line per run) and the files `bench report` wrote into
DIR (summary.json, worst.json), draws with matplotlib, and writes DIR/index.html:
the summary table, per scenario the histograms of time to the first path and of
cost on a log axis with the 95th percentile dashed (as the paper's Figs 4-5
draw them), the success rate per configuration, and links to the worst runs.

Usage: report.py RESULTS DIR
"""
import html
import json
import math
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")  # no display
import matplotlib.pyplot as plt  # noqa: E402

# Okabe-Ito: told apart by colour-blind readers too.
PALETTE = ["#0072B2", "#E69F00", "#009E73", "#D55E00", "#CC79A7", "#56B4E9", "#F0E442", "#000000"]


def percentile(values, q):
    """Nearest rank, as the C++ summary computes it."""
    v = sorted(values)
    if not v:
        return None
    return v[max(1, math.ceil(q * len(v))) - 1]


def log_histogram(ax, series, xlabel):
    """One histogram per configuration on a shared log axis; the 95th percentile dashed."""
    positive = [x for values in series.values() for x in values if x > 0]
    if not positive:
        ax.text(0.5, 0.5, "no data", ha="center", va="center", transform=ax.transAxes)
        return
    lo, hi = min(positive), max(positive)
    if hi <= lo:
        hi = lo * 1.01
    bins = [lo * (hi / lo) ** (i / 40) for i in range(41)]
    for k, (name, values) in enumerate(sorted(series.items())):
        colour = PALETTE[k % len(PALETTE)]
        values = [x for x in values if x > 0]
        if not values:
            continue
        p95 = percentile(values, 0.95)
        # As a share of each configuration's runs: configurations run at different counts compare.
        ax.hist(values, bins=bins, histtype="step", linewidth=1.6, color=colour, weights=[100.0 / len(values)] * len(values),
                label=f"{name}, {len(values)} runs (p95 {p95:.4g})")
        ax.axvline(p95, color=colour, linestyle="--", linewidth=1.2)
    ax.set_xscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("% of the runs that found a path")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    results, out = sys.argv[1], sys.argv[2]
    runs = [json.loads(line) for line in open(results) if line.strip()]
    summary = json.load(open(os.path.join(out, "summary.json")))
    worst_file = os.path.join(out, "worst.json")
    worst = json.load(open(worst_file)) if os.path.exists(worst_file) else []

    by_scenario = defaultdict(lambda: defaultdict(list))
    for r in runs:
        by_scenario[r["scenario"]][r["configuration"]].append(r)

    figures = []
    for scenario, configs in sorted(by_scenario.items()):
        fig, axes = plt.subplots(1, 3, figsize=(15, 4))
        times = {c: [r["time_to_first_path_s"] for r in rs if r["time_to_first_path_s"] is not None] for c, rs in configs.items()}
        costs = {c: [r["cost_m"] for r in rs if r["cost_m"] is not None] for c, rs in configs.items()}
        log_histogram(axes[0], times, "time to the first path (s)")
        log_histogram(axes[1], costs, "cost (m)")
        names = sorted(configs)
        found = [100.0 * sum(r["status"] == "found" for r in configs[c]) / len(configs[c]) for c in names]
        passed = [100.0 * sum(bool(r["pass"]) for r in configs[c]) / len(configs[c]) if configs[c][0]["mode"] == "run" else None for c in names]
        x = range(len(names))
        axes[2].bar([i - 0.2 for i in x], found, width=0.4, color=PALETTE[0], label="found")
        if any(p is not None for p in passed):
            axes[2].bar([i + 0.2 for i in x], [p or 0 for p in passed], width=0.4, color=PALETTE[2], label="closed-loop pass")
        axes[2].set_xticks(list(x))
        axes[2].set_xticklabels(names, rotation=20, ha="right", fontsize=8)
        axes[2].set_ylim(0, 105)
        axes[2].set_ylabel("% of runs")
        axes[2].legend(fontsize=8)
        fig.suptitle(scenario)
        fig.tight_layout()
        name = f"{scenario}.png"
        fig.savefig(os.path.join(out, name), dpi=110)
        plt.close(fig)
        figures.append((scenario, name))

    def cell(v, f="{:.4g}"):
        return "&ndash;" if v is None else f.format(v)

    rows = []
    for c in summary:
        n = max(1, c["runs"])
        passed = "&ndash;"
        if c["passed"] is not None:
            passed = f'{100 * c["passed"] / n:.1f} [{100 * c["pass_low"]:.1f}, {100 * c["pass_high"]:.1f}]'
        rows.append(
            "<tr>" + "".join(f"<td>{v}</td>" for v in [
                html.escape(c["scenario"]), html.escape(c["configuration"]), c["runs"], f'{100 * c["found"] / n:.1f}', passed,
                cell(c["time_median_s"]), cell(c["time_p95_s"]), cell(c["time_max_s"]), cell(c["cost_median_m"], "{:.2f}"),
                cell(c["cost_p95_m"], "{:.2f}"), cell(c["opt_ratio_p95"], "{:.3f}")]) + "</tr>")
    head = ["scenario", "configuration", "runs", "found %", "pass % [95% Wilson]", "time median (s)", "time p95 (s)",
            "time max (s)", "cost median (m)", "cost p95 (m)", "cost after/before p95"]
    # How the driven runs drove (sim/manoeuvre.hpp's metrics, medians over each cell's driven runs).
    shown = [("drive_time_s", "drive time (s)", "{:.1f}"), ("tpcap_score", "TPCAP score", "{:.0f}"),
             ("gear_changes", "gear changes", "{:.0f}"), ("reverse_distance_m", "reverse (m)", "{:.1f}"),
             ("longest_reverse_m", "longest reverse (m)", "{:.1f}"), ("reverse_share", "reverse share", "{:.2f}"),
             ("mean_speed_mps", "mean speed (m/s)", "{:.2f}")]
    driven = [c for c in summary if any(v is not None for v in (c.get("manoeuvre_median") or {}).values())]
    manoeuvre = []
    if driven:
        manoeuvre.append("<h2 id='manoeuvre'>How the car drove (medians over the driven runs)</h2><table><tr>" +
                         "".join(f"<th>{h}</th>" for h in ["scenario", "configuration"] + [t for _, t, _ in shown]) + "</tr>")
        for c in driven:
            m = c["manoeuvre_median"]
            manoeuvre.append("<tr>" + "".join(f"<td>{v}</td>" for v in [html.escape(c["scenario"]), html.escape(c["configuration"])] +
                                              [cell(m.get(k), f) for k, _, f in shown]) + "</tr>")
        manoeuvre.append("</table>")
    page = [
        "<!doctype html><html><head><meta charset='utf-8'><title>parkstack bench report</title>",
        "<style>body{font-family:sans-serif;max-width:1500px;margin:auto}table{border-collapse:collapse}"
        "td,th{padding:3px 10px;border-bottom:1px solid #ddd;text-align:right}td:nth-child(-n+2){text-align:left}"
        "img{max-width:100%}</style></head><body>",
        f"<h1>parkstack bench: {len(runs)} runs</h1>",
        f"<p>From <code>{html.escape(results)}</code>. Percentiles are nearest-rank; the dashed lines mark the 95th.</p>",
        "<table><tr>" + "".join(f"<th>{h}</th>" for h in head) + "</tr>", *rows, "</table>", *manoeuvre,
    ]
    for scenario, name in figures:
        page.append(f"<h2>{html.escape(scenario)}</h2><img src='{name}' alt='{html.escape(scenario)}'>")
    if worst:
        page.append("<h2>The worst closed-loop runs, run again with their reports</h2><ul>")
        for w in worst:
            status = "PASS" if w["pass"] else "FAIL"
            # A run the report could not redo (no experiment given, or another one) keeps its command.
            name = (f"<a href='{w['href']}'>{html.escape(w['name'])}</a>" if "href" in w
                    else f"{html.escape(w['name'])} (not run again: give the experiment to bench report)")
            page.append(f"<li>{name}: {status} {html.escape(w['reason'])}"
                        f"<br><code>{html.escape(w['command'])}</code></li>")
        page.append("</ul>")
    page.append("</body></html>")
    with open(os.path.join(out, "index.html"), "w") as f:
        f.write("\n".join(page) + "\n")


if __name__ == "__main__":
    main()
