#!/usr/bin/env python3
"""Closed-loop runs per configuration, from `parkstack bench --mode run` results.

    parkstack bench 'scenarios/paper/*.json' 'scenarios/examples/*.json' 'scenarios/tpcap/*.csv' \\
        'scenarios/tpcap_benchmark/*.csv' --mode run --runs 3 --name paper_run --results P.jsonl
    (the same with --quality --name quality_run --results Q.jsonl)
    experiments/planner/closed_loop.py P.jsonl Q.jsonl

Prints, per configuration, the runs that pass, the scenarios of those that fail, and over the
passing runs the drive's duration (p50) and its least clearance (p50 and p5).
"""
import collections
import json
import sys

from compare import quantile  # the same percentile as the planner comparison's (beside this script)


def main(files):
    by = collections.defaultdict(list)
    for f in files:
        with open(f) as lines:
            for line in lines:
                if line.strip():
                    r = json.loads(line)
                    by[r["configuration"]].append(r)
    print("| configuration | pass | failed runs | duration p50 (s) | least clearance p50 / p5 (m) |")
    print("|---|---|---|---|---|")
    for c, runs in by.items():
        passed = [r for r in runs if r["pass"]]
        failed = collections.Counter(r["scenario"] for r in runs if not r["pass"])
        duration = quantile([r["duration_s"] for r in passed], 0.5)
        clearance = [r["min_clearance_m"] for r in passed]
        print(f"| {c} | {len(passed)} of {len(runs)} | " + ", ".join(f"{s} {n}" for s, n in sorted(failed.items()))
              + f" | {duration:.1f} | {quantile(clearance, 0.5):.3f} / {quantile(clearance, 0.05):.3f} |")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    main(sys.argv[1:])
