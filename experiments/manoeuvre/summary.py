#!/usr/bin/env python3
"""Summarises a results file of experiments/manoeuvre/drive.json (issue 30's before and after):
per scenario family and per scenario, the medians of drive time, TPCAP's score and gear changes,
the mean share of distance in reverse, the longest reverse stretch, and the pass rate.

    experiments/manoeuvre/summary.py RESULTS.jsonl[.gz] [--label TEXT] > SUMMARY.csv
    experiments/manoeuvre/summary.py RESULTS.jsonl[.gz] --markdown     # docs/closed_loop.md's tables
    experiments/manoeuvre/summary.py RESULTS.jsonl[.gz] --configuration NAME ...  # one configuration's runs

The first lines (# ...) say what was summarised; the CSV follows. Rows: one per family
(paper, examples, lots, tpcap: by the scenario's name), then 'all', then each scenario.
--markdown prints the families and the 20 TPCAP cases as markdown tables instead; --planning
the planning time (planner_time_s, both plans of a run where space was short) per family,
median and p95 (nearest rank), as a markdown table."""
import argparse, csv, gzip, json, math, statistics, sys

def family(name):
    if name.startswith("Case"): return "tpcap"
    if name.startswith("lot_"): return "lots"
    if name.startswith("parallel_") and ("circle" in name or "no_obstacle" in name): return "paper"
    return "examples"

def rows_of(records):
    driven = [r for r in records if r.get("manoeuvre")]
    m = lambda key: [r["manoeuvre"][key] for r in driven]
    out = {"runs": len(records), "passed": sum(bool(r.get("pass")) for r in records), "driven": len(driven)}
    if driven:
        out.update({
            "drive_time_median_s": statistics.median(m("drive_time_s")),
            "tpcap_score_median": statistics.median(m("tpcap_score")),
            "gear_changes_median": statistics.median(m("gear_changes")),
            "reverse_share_mean": statistics.fmean(m("reverse_share")),
            "longest_reverse_max_m": max(m("longest_reverse_m")),
            "runs_reversing_over_10m": sum(x > 10.0 for x in m("longest_reverse_m")),
            "mean_speed_median_mps": statistics.median(m("mean_speed_mps")),
        })
    return out

def nearest_rank(values, q):
    """The q-quantile by nearest rank: the ceil(q n)-th smallest."""
    v = sorted(values)
    return v[max(0, math.ceil(q * len(v)) - 1)]

def planning_rows(groups):
    keys = sorted(k for k in groups if k[0] == "family") + [("all", "all")]
    out = []
    for key in keys:
        t = [r["planner_time_s"] for r in groups[key]]
        out.append((key[1], len(t), statistics.median(t), nearest_rank(t, 0.95)))
    return out

def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("results")
    p.add_argument("--label", default="", help="said in the header, e.g. the commit and machine")
    p.add_argument("--markdown", action="store_true", help="the docs' tables instead of the CSV")
    p.add_argument("--planning", action="store_true", help="the planning time per family instead")
    p.add_argument("--configuration", help="only the runs of this configuration (a file with several)")
    a = p.parse_args()
    opener = gzip.open if a.results.endswith(".gz") else open
    with opener(a.results, "rt") as f:
        records = [json.loads(line) for line in f if line.strip()]
    if a.configuration:
        records = [r for r in records if r.get("configuration") == a.configuration]
    if not records:
        sys.exit(f"{a.results}: holds no runs" + (f" of configuration '{a.configuration}'" if a.configuration else ""))
    groups = {}
    for r in records:
        groups.setdefault(("family", family(r["scenario"])), []).append(r)
        groups.setdefault(("all", "all"), []).append(r)
        groups.setdefault(("scenario", r["scenario"]), []).append(r)
    if a.markdown:
        return markdown(groups)
    if a.planning:
        print("| family | runs | planning time median | planning time p95 |")
        print("| --- | --- | --- | --- |")
        for name, n, median, p95 in planning_rows(groups):
            print(f"| {name} | {n} | {median:.2f} s | {p95:.2f} s |")
        return
    print(f"# {a.results}: {len(records)} runs. {a.label}".rstrip())
    columns = ["level", "name", "runs", "passed", "driven", "drive_time_median_s", "tpcap_score_median",
               "gear_changes_median", "reverse_share_mean", "longest_reverse_max_m", "runs_reversing_over_10m",
               "mean_speed_median_mps"]
    w = csv.DictWriter(sys.stdout, fieldnames=columns, lineterminator="\n")
    w.writeheader()
    order = {"family": 0, "all": 1, "scenario": 2}
    for (level, name) in sorted(groups, key=lambda k: (order[k[0]], k[1])):
        row = {"level": level, "name": name, **rows_of(groups[(level, name)])}
        w.writerow({k: (f"{v:.4g}" if isinstance(v, float) else v) for k, v in row.items()})

def markdown(groups):
    def table(title, keys):
        print(f"| {title} | runs | pass | drive time median | TPCAP score median | gear changes median | "
              "reverse share mean | longest reverse max | runs reversing > 10 m | mean speed median |")
        print("| --- |" + " --- |" * 9)
        for key in keys:
            r = rows_of(groups[key])
            if "drive_time_median_s" not in r:
                print(f"| {key[1]} | {r['runs']} | {r['passed']} |" + " - |" * 7)
                continue
            print(f"| {key[1]} | {r['runs']} | {r['passed']} | {r['drive_time_median_s']:.1f} s | {r['tpcap_score_median']:.0f} | "
                  f"{r['gear_changes_median']:.0f} | {r['reverse_share_mean']:.2f} | {r['longest_reverse_max_m']:.1f} m | "
                  f"{r['runs_reversing_over_10m']} | {r['mean_speed_median_mps']:.2f} m/s |")
        print()
    table("family", sorted(k for k in groups if k[0] == "family") + [("all", "all")])
    cases = sorted((k for k in groups if k[0] == "scenario" and k[1].startswith("Case")), key=lambda k: int(k[1][4:]))
    if cases:
        table("TPCAP case", cases)


if __name__ == "__main__":
    main()
