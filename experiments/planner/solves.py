#!/usr/bin/env python3
"""RS solves per first path, before and after a change, from two results files of the same seeds.

    parkstack bench experiments/planner/lower_bound.json --results BEFORE.jsonl   # with the old build
    parkstack bench experiments/planner/lower_bound.json --results AFTER.jsonl    # with the new one
    experiments/planner/solves.py BEFORE.jsonl AFTER.jsonl
"""
import collections
import json
import statistics
import sys


def load(path):
    runs = collections.defaultdict(dict)
    for line in open(path):
        if line.strip():
            r = json.loads(line)
            runs[r["scenario"]][r["seed"]] = r
    return runs


def p95(values):
    v = sorted(values)
    return v[min(len(v) - 1, int(0.95 * len(v)))]


def main(before_path, after_path):
    before, after = load(before_path), load(after_path)
    print("| scenario | seeds | same iterations to the first path | RS solves p50 before / after | p95 before / after |")
    print("| --- | --- | --- | --- | --- |")
    for s in sorted(before):
        seeds = sorted(set(before[s]) & set(after[s]))
        same = sum(1 for k in seeds if before[s][k]["iterations"] == after[s][k]["iterations"])
        b = [before[s][k]["rs_solves"] for k in seeds if before[s][k]["status"] == "found"]
        a = [after[s][k]["rs_solves"] for k in seeds if after[s][k]["status"] == "found"]
        print(f"| {s} | {len(seeds)} | {same} | {statistics.median(b):.0f} / {statistics.median(a):.0f} "
              f"({statistics.median(a) / statistics.median(b):.2f}x) | {p95(b)} / {p95(a)} |")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: solves.py BEFORE.jsonl AFTER.jsonl")
    main(sys.argv[1], sys.argv[2])
