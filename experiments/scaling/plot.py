#!/usr/bin/env python3
"""Issue 32's scaling figures and table from a results file of car_parks.json.

    plot.py RESULTS.jsonl LOTS_DIR OUT_DIR

For each planner and car-park size (the lots' obstacle count and width): the median
and 95th percentile (nearest rank) over the draws and seeds of the time to the first
path and of the planner's whole time (the quality plan's, for the quality mode), with
a run that found nothing counted at its 10 s budget (a censored value: the row says
how many), the found rate and the median cost. Writes OUT_DIR/scaling.csv and
OUT_DIR/scaling.png (log axes) and prints the markdown tables docs/planner.md quotes:
the times and costs, then how each part grows (growth_table)."""
import csv, glob, gzip, json, math, os, sys

BUDGET_S = 10.0


def results(path):
    """The runs of a results file: JSON lines, gzipped where the name ends in .gz."""
    opener = gzip.open if path.endswith(".gz") else open
    with opener(path, "rt") as f:
        return [json.loads(line) for line in f]


def percentile(values, q):
    v = sorted(values)
    return v[max(0, math.ceil(q * len(v)) - 1)] if v else None


def main():
    results_file, lots_dir, out = sys.argv[1:4]
    size = {}
    for f in glob.glob(os.path.join(lots_dir, "*.json")):
        s = json.load(open(f))
        n = sum(len(s.get(k, [])) for k in ("circles", "segments", "polygons"))
        b = s["bounds"]
        size[os.path.splitext(os.path.basename(f))[0]] = (n, round(b["x_max"] - b["x_min"] - 0.6), round(b["y_max"] - b["y_min"] - 0.6))
    cells = {}
    for r in results(results_file):
        lot = r["scenario"].rsplit("_", 1)[0]  # lot_WIDTHm_AISLESa, over its draws
        cells.setdefault((r["configuration"], lot), []).append(r)
    rows = []
    for (config, lot), rs in cells.items():
        draws = [size[r["scenario"]] for r in rs]
        first = [r["time_to_first_path_s"] if r["time_to_first_path_s"] is not None else BUDGET_S for r in rs]
        whole = [r["planner_time_s"] if r["status"] == "found" else BUDGET_S for r in rs]
        costs = [r["cost_m"] for r in rs if r["cost_m"] is not None]
        rows.append({
            "configuration": config, "lot": lot, "obstacles_median": sorted(d[0] for d in draws)[len(draws) // 2],
            "width_m": draws[0][1], "depth_m": draws[0][2], "runs": len(rs), "found": sum(r["status"] == "found" for r in rs),
            "first_median_s": percentile(first, 0.5), "first_p95_s": percentile(first, 0.95),
            "whole_median_s": percentile(whole, 0.5), "whole_p95_s": percentile(whole, 0.95),
            "cost_median_m": percentile(costs, 0.5)})
    rows.sort(key=lambda r: (r["configuration"], r["obstacles_median"]))
    with open(os.path.join(out, "scaling.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 3, figsize=(16, 4.8))
    for config in sorted({r["configuration"] for r in rows}):
        rs = [r for r in rows if r["configuration"] == config]
        x = [r["obstacles_median"] for r in rs]
        for ax, key, title in ((axes[0], "first", "time to the first path (s)"), (axes[1], "whole", "planner's whole time (s)")):
            line, = ax.plot(x, [r[f"{key}_median_s"] for r in rs], marker="o", label=f"{config} median")
            ax.plot(x, [r[f"{key}_p95_s"] for r in rs], ls="--", color=line.get_color(), label=f"{config} p95")
            ax.set_title(title)
        axes[2].plot(x, [r["cost_median_m"] for r in rs], marker="o", label=config)
        axes[2].set_title("cost median (m)")
    for ax in axes:
        ax.set_xscale("log")
        ax.set_xlabel("obstacles in the car park")
        ax.grid(True, which="both", alpha=0.3)
    for ax in axes[:2]:
        ax.set_yscale("log")
        ax.axhline(BUDGET_S, color="k", lw=0.8, ls=":")
    axes[0].legend(fontsize=7)
    axes[2].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "scaling.png"), dpi=110)

    print("| planner | car park (obstacles) | found | first path median / p95 | whole plan median / p95 | cost median |")
    print("| --- | --- | --- | --- | --- | --- |")
    for r in rows:
        cens = lambda v: f"> {BUDGET_S:g} s" if v is not None and v >= BUDGET_S else f"{v:.3f} s"
        cost = "-" if r["cost_median_m"] is None else f"{r['cost_median_m']:.1f} m"
        print(f"| {r['configuration']} | {r['width_m']} x {r['depth_m']} m ({r['obstacles_median']}) | {r['found']}/{r['runs']} | "
              f"{cens(r['first_median_s'])} / {cens(r['first_p95_s'])} | {cens(r['whole_median_s'])} / {cens(r['whole_p95_s'])} | {cost} |")
    print()
    growth_table(cells, rows)


def growth_table(cells, rows):
    """How each part grows: per planner and car park, medians over the runs of the tree (or
    the search's nodes), the iterations (expansions for Hybrid A*), the planner's time per
    iteration and the exact footprint checks and Reeds-Shepp solves per iteration, from the
    counters every run records."""
    print("| planner | car park (obstacles) | tree or nodes | iterations | time / iteration | exact checks / iteration | RS solves / iteration |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for r in rows:
        rs = [x for x in cells[(r["configuration"], r["lot"])] if x["iterations"]]
        per = lambda key: percentile([x[key] / x["iterations"] for x in rs], 0.5)
        print(f"| {r['configuration']} | {r['width_m']} x {r['depth_m']} m ({r['obstacles_median']}) "
              f"| {percentile([x['tree_size'] for x in rs], 0.5):,} | {percentile([x['iterations'] for x in rs], 0.5):,} "
              f"| {1e6 * per('planner_time_s'):.1f} us | {per('collision_checks'):.1f} | {per('rs_solves'):.2f} |")


if __name__ == "__main__":
    main()
