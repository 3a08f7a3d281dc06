#!/usr/bin/env python3
"""Issue 30's best-known table, and the closed loop held to it (docs/closed_loop.md, "The best known").

From the runs of experiments/manoeuvre/best_known_moves.json (mode plan: every planner there at the
car's real limits, 60 s): per scenario, the fewest gear changes any of them found and the least share
of the path in reverse (reverse_m / cost_m), each with the configuration that found it. Given a
closed-loop results file of experiments/manoeuvre/drive.json too, it puts the driven runs beside
them: their gear changes (median and most) against twice the fewest, and their mean reverse share
against the least found.

    experiments/manoeuvre/best_known.py BEST.jsonl[.gz] [--driven RESULTS.jsonl[.gz]] > TABLE.csv

The first lines (# ...) say what was read and, with --driven, how many scenarios meet
"gear changes at most twice the fewest" (every run, and the median) and the mean reverse share of
the driven runs against the mean of the least shares."""
import argparse, csv, gzip, json, statistics, sys


def records(path):
    opener = gzip.open if path.endswith(".gz") else open
    try:
        with opener(path, "rt") as f:
            return [json.loads(line) for line in f if line.strip()]
    except (OSError, ValueError) as e:
        sys.exit(f"{path}: cannot read it as JSON lines: {e}")


def best_known(runs):
    """scenario -> {fewest, fewest_by, fewest_reverse_m, least_share, least_share_by, planned, found}."""
    table = {}
    for r in runs:
        row = table.setdefault(r["scenario"], {"fewest": None, "fewest_by": "", "fewest_reverse_m": None,
                                               "least_share": None, "least_share_by": "", "planned": 0, "found": 0})
        row["planned"] += 1
        if r["status"] != "found":
            continue
        row["found"] += 1
        if "reverse_m" not in r:
            sys.exit(f"run {r['scenario']} / {r['configuration']}: no reverse_m (written by a parkstack before it)")
        # Of the fewest, the one that reverses least (a forward way in before a whole reverse).
        if row["fewest"] is None or (r["cusps"], r["reverse_m"]) < (row["fewest"], row["fewest_reverse_m"]):
            row["fewest"], row["fewest_by"], row["fewest_reverse_m"] = r["cusps"], r["configuration"], r["reverse_m"]
        share = r["reverse_m"] / r["cost_m"] if r["cost_m"] else 0.0
        if row["least_share"] is None or share < row["least_share"]:
            row["least_share"], row["least_share_by"] = share, r["configuration"]
    return table


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("best")
    p.add_argument("--driven", help="closed-loop results of experiments/manoeuvre/drive.json")
    a = p.parse_args()
    table = best_known(records(a.best))
    driven = {}
    if a.driven:
        for r in records(a.driven):
            if r.get("manoeuvre"):
                driven.setdefault(r["scenario"], []).append(r["manoeuvre"])
    print(f"# best known: {a.best}" + (f"; driven: {a.driven}" if a.driven else ""))
    meets_all = meets_median = judged = 0
    shares, least = [], []
    columns = ["scenario", "fewest_gear_changes", "fewest_by", "its_reverse_m", "least_reverse_share",
               "least_reverse_by"]
    if a.driven:
        columns += ["driven_runs", "gear_changes_median", "gear_changes_max", "within_twice_every_run",
                    "within_twice_median", "reverse_share_mean"]
    rows = []
    for scenario, b in sorted(table.items()):
        row = {"scenario": scenario, "fewest_gear_changes": b["fewest"], "fewest_by": b["fewest_by"],
               "its_reverse_m": None if b["fewest_reverse_m"] is None else round(b["fewest_reverse_m"], 2),
               "least_reverse_share": None if b["least_share"] is None else round(b["least_share"], 3),
               "least_reverse_by": b["least_share_by"]}
        runs = driven.get(scenario, [])
        if a.driven and runs and b["fewest"] is not None:
            gears = [m["gear_changes"] for m in runs]
            every, median = max(gears) <= 2 * b["fewest"], statistics.median(gears) <= 2 * b["fewest"]
            judged += 1
            meets_all += every
            meets_median += median
            share = statistics.fmean(m["reverse_share"] for m in runs)
            shares += [m["reverse_share"] for m in runs]
            least += [b["least_share"]] * len(runs)
            row.update({"driven_runs": len(runs), "gear_changes_median": statistics.median(gears),
                        "gear_changes_max": max(gears), "within_twice_every_run": every,
                        "within_twice_median": median, "reverse_share_mean": round(share, 3)})
        rows.append(row)
    if a.driven:
        print(f"# {judged} scenarios judged: gear changes at most twice the fewest in every run: {meets_all}, "
              f"in the median: {meets_median}")
        if shares:
            print(f"# mean reverse share of the driven runs {statistics.fmean(shares):.3f}; "
                  f"of the least found, weighted alike {statistics.fmean(least):.3f}")
    out = csv.DictWriter(sys.stdout, fieldnames=columns, extrasaction="ignore")
    out.writeheader()
    out.writerows(rows)


if __name__ == "__main__":
    main()
