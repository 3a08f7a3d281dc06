"""experiments/paper/'s statistics, censoring and calibration search against
values worked by hand, and a calibration search run on a small grid.

Run by ctest (PaperStatistics.*) with PARKSTACK_BINARY and PARKSTACK_SOURCE_DIR set."""
import gzip
import json
import math
import os
import pathlib
import random
import subprocess
import sys
import tempfile

SRC = os.environ.get("PARKSTACK_SOURCE_DIR", os.path.dirname(os.path.dirname(os.path.dirname(__file__))))
sys.path.insert(0, os.path.join(SRC, "experiments", "paper"))
import calibrate  # noqa: E402
import stats  # noqa: E402
import summarize  # noqa: E402
import tables  # noqa: E402


def resampled_ci(values, statistic, resamples, seed, level=0.95):
    """The oracle: the percentile bootstrap by seeded resampling, as a textbook does it."""
    rng = random.Random(seed)
    n = len(values)
    got = sorted(statistic([values[rng.randrange(n)] for _ in range(n)]) for _ in range(resamples))
    tail = (1 - level) / 2
    return got[stats.rank(tail, resamples) - 1], got[stats.rank(1 - tail, resamples) - 1]


def test_nearest_rank_percentiles():
    assert stats.pct([5, 1, 3, 2, 4], 0.5) == 3      # rank ceil(2.5) = 3
    assert stats.pct([5, 1, 3, 2, 4], 0.95) == 5     # rank ceil(4.75) = 5
    assert stats.pct(list(range(1, 21)), 0.95) == 19  # the 19th of 20
    assert stats.pct(list(range(1, 61)), 0.95) == 57  # 0.95 x 60 = 57 exactly, not 58 from its float error
    assert stats.pct([], 0.5) is None


def test_a_percentile_on_a_timeout_is_censored_at_the_budget():
    assert stats.censored_pct([1.0, 2.0, 3.0], 4, 10.0, 0.5) == (2.0, False)
    assert stats.censored_pct([1.0, 2.0, 3.0], 4, 10.0, 0.95) == (10.0, True)
    found = [float(i) for i in range(95)]
    # 100 runs, 5 timeouts: the 95th value is still a run that found a path ...
    assert stats.censored_pct(found, 100, 10.0, 0.95) == (94.0, False)
    # ... 6 timeouts (more than 5 %): it is a timeout.
    assert stats.censored_pct(found[:94], 100, 10.0, 0.95) == (10.0, True)
    assert stats.censored_pct([], 0, 10.0, 0.95) == (None, False)


def test_wilson_interval_by_hand():
    # 0 of 10: centre = (z^2 / 20) / (1 + z^2 / 10) = half-width: [0, 0.2775].
    lo, hi = stats.wilson(0, 10)
    assert lo == 0.0 and abs(hi - 0.27753) < 1e-5
    lo, hi = stats.wilson(5, 10)  # symmetric about 0.5
    assert abs(lo - 0.23659) < 1e-5 and abs(hi - 0.76341) < 1e-5
    lo, hi = stats.wilson(10, 10)
    assert abs(lo - 0.72247) < 1e-5 and hi == 1.0
    assert stats.wilson(0, 0) == (None, None)


def test_the_exact_bootstrap_holds_the_statistic():
    values = [0.8, 0.9, 1.0, 1.1, 1.2, 0.95, 1.05, 1.15, 0.85, 1.0]
    lo, hi = stats.bootstrap_quantile_ci(values, 0.5)
    assert lo <= stats.median(values) <= hi and lo < hi
    assert stats.bootstrap_quantile_ci([2.0] * 10, 0.5) == (2.0, 2.0)


def test_a_censored_time_shows_as_a_lower_bound():
    spread = summarize.spread([0.1, 0.2, 0.3], 4, 10.0)
    assert spread["p95_censored"] and tables.timed(spread, "p95") == "> 10.000"
    assert not spread["p50_censored"] and tables.timed(spread, "p50") == "0.200"


def test_found_share_carries_its_interval():
    runs = [{"status": "found", "time_to_first_path_s": 0.1, "iterations": 10, "cost_m": 12.0,
             "cost_before_opt_m": 15.0, "seed": s, "scenario_sha256": "a", "config_hash": "b",
             "planner_time_s": 0.1} for s in range(1, 10)]
    runs.append({"status": "timeout", "time_to_first_path_s": None, "iterations": 99, "cost_m": None,
                 "cost_before_opt_m": None, "seed": 10, "scenario_sha256": "a", "config_hash": "b",
                 "planner_time_s": 10.0})
    cell = summarize.cell_summary("s", "c", runs, 10.0)
    assert cell["found"] == 9 and cell["found_pct"] == 90.0
    lo, hi = stats.wilson(9, 10)
    assert cell["found_ci95_pct"] == [summarize.rounded(100 * lo), summarize.rounded(100 * hi)]
    # Wilson's interval of 9 of 10, by hand: [0.5958, 0.9821].
    shown, interval = tables.found(cell).split(" [")
    low, high = (float(v) for v in interval.rstrip("]").split(", "))
    assert shown == "90.00" and abs(low - 59.58) <= 0.011 and abs(high - 98.21) <= 0.011
    assert cell["opt_ratio"]["p95"] == 0.8 and cell["time_s"]["p95_censored"]


def test_a_generated_family_has_a_file_a_seed_and_nothing_else_may():
    def run(seed, scenario):
        return {"status": "found", "time_to_first_path_s": 0.1, "iterations": 10, "cost_m": 12.0,
                "cost_before_opt_m": 15.0, "seed": seed, "scenario_sha256": scenario, "config_hash": "b",
                "planner_time_s": 0.1}
    family = [run(s, f"circle{s}") for s in range(1, 4)]
    cell = summarize.cell_summary("paper-random-circle", "c", family, 10.0, generated=True)
    assert cell["runs"] == 3 and cell["scenario_sha256"]["generated_files"] == 3
    for rows, generated in ((family, False),                                    # a file is one scenario
                            (family + [run(1, "another")], True),               # a seed is one scenario
                            ([dict(family[0], config_hash="other")] + family[1:], True)):  # one setting
        try:
            summarize.cell_summary("s", "c", rows, 10.0, generated=generated)
            assert False, "mixed runs were summarised"
        except SystemExit as e:
            assert "different scenario files or settings under one name" in str(e)


def test_calibration_picks_the_nearest_row():
    rows = [{"v": 38.0}, {"v": 41.0}, {"v": 39.5}, {"v": None}]
    assert calibrate.nearest(rows, "v", 40.31) == {"v": 41.0}  # 0.69 off, against 0.81
    ratios = [{"v": 2.0}, {"v": 8.0}, {"v": 0.0}]
    # In log ratio 5.08 is nearer 8 (log 1.58 = 0.45) than 2 (log 2.54 = 0.93).
    assert calibrate.nearest(ratios, "v", 5.08, log=True) == {"v": 8.0}


def test_a_circle_touches_the_car_where_it_stands():
    car = {"length": 3.76, "width": 1.625, "rear_overhang": 0.655}
    at_origin = {"x": 0.0, "y": 0.0, "heading": 0.0}
    assert not calibrate.footprint_touches_circle(at_origin, car, 4.0, 0.0, 0.25)  # 0.895 m beyond the nose
    assert calibrate.footprint_touches_circle(at_origin, car, 3.3, 0.0, 0.25)      # 0.195 m
    turned = {"x": 0.0, "y": 0.0, "heading": math.pi / 2}
    assert calibrate.footprint_touches_circle(turned, car, 0.0, 3.3, 0.25)
    assert not calibrate.footprint_touches_circle(turned, car, 3.3, 0.0, 0.25)


def test_the_start_search_on_a_small_grid():
    binary = os.environ["PARKSTACK_BINARY"]
    with tempfile.TemporaryDirectory() as tmp:
        out, dest = os.path.join(tmp, "out"), os.path.join(tmp, "dest")
        subprocess.run([sys.executable, os.path.join(SRC, "experiments/paper/calibrate.py"), "start", out,
                        "--aheads", "1:2:1", "--behinds", "3:3:1", "--runs", "4", "--bin", binary, "--dest", dest],
                       check=True, capture_output=True)
        with gzip.open(os.path.join(dest, "calibration_start.jsonl.gz"), "rt") as f:
            runs = [json.loads(line) for line in f]
        assert len(runs) == 3 * 4 * 2  # three starts, four seeds, Dijkstra and RRT*-Smart
        # The oracle: each start's unoptimised p95 worked out here, the nearest to 40.31 m chosen.
        p95 = {}
        for name in ("start_behind_3", "start_ahead_1", "start_ahead_2"):
            costs = sorted(r["cost_before_opt_m"] for r in runs if r["scenario"] == name
                           and r["configuration"] == "dijkstra" and r["status"] == "found")
            p95[name] = costs[math.ceil(0.95 * len(costs)) - 1]
        best = min(p95, key=lambda n: abs(p95[n] - 40.31))
        side, metres = best.split("_")[1:]
        text = open(os.path.join(dest, "calibration_start.csv")).read()
        assert f"# chosen: {side}:{float(metres):g} " in text
        assert len([l for l in text.splitlines() if not l.startswith("#")]) == 4  # header and three starts
        check = subprocess.run([sys.executable, os.path.join(SRC, "experiments/paper/calibrate.py"), "check",
                                "--dest", dest], capture_output=True, text=True)
        assert check.returncode == 0, check.stderr
        # A table that no longer matches its runs is named.
        with open(os.path.join(dest, "calibration_start.csv"), "a") as f:
            f.write("ahead,9,1,1,1,1,1,1\n")
        check = subprocess.run([sys.executable, os.path.join(SRC, "experiments/paper/calibrate.py"), "check",
                                "--dest", dest], capture_output=True, text=True)
        assert check.returncode == 1 and "calibration_start.csv" in check.stderr


def test_the_docs_check_fails_on_a_single_digit(monkeypatch):
    # A temporary folder of its own, removed after (pytest's tmp_path keeps its last three).
    with tempfile.TemporaryDirectory() as tmp:
        docs_check_fails_on_a_single_digit(pathlib.Path(tmp), monkeypatch)


def docs_check_fails_on_a_single_digit(tmp_path, monkeypatch):
    cell = summarize.cell_summary("s", "dijkstra", [
        {"status": "found", "time_to_first_path_s": 0.1 * s, "iterations": 10 * s, "cost_m": 12.0 + s,
         "cost_before_opt_m": 15.0 + s, "seed": s, "scenario_sha256": "a", "config_hash": "b",
         "planner_time_s": 0.1 * s} for s in range(1, 6)], 10.0)
    (tmp_path / "fig5_optimisation.summary.json").write_text(json.dumps({"cells": [cell], "paired": []}))
    monkeypatch.setattr(tables, "RESULTS", str(tmp_path))
    doc = tmp_path / "doc.md"
    doc.write_text("before\n<!-- tables.py: fig5 -->\nstale\n<!-- end tables.py -->\nafter\n")
    tables.main(["--write", str(doc)])
    text = doc.read_text()
    # Costs 13..17 m: median 15 (rank 3 of 5), p95 17; per run 13/16 .. 17/20 = 0.850 at p95.
    assert "| s | dijkstra | 5 | 15.00 | 17.00 | 33.29 | 0.850 |" in text and text.endswith("after\n")
    tables.main(["--check", str(doc)])  # passes as written
    doc.write_text(text.replace("17.00", "17.01"))
    try:
        tables.main(["--check", str(doc)])
        raise AssertionError("a changed digit passed the check")
    except SystemExit as e:
        assert "block 'fig5' differs" in str(e)


def test_the_exact_bootstrap_of_a_quantile_is_resamplings_limit():
    # The oracle: resampling, seeded, many times; the exact interval must equal it.
    rng = random.Random(5)
    values = [rng.random() for _ in range(41)]
    assert stats.bootstrap_quantile_ci(values, 0.5) == resampled_ci(values, stats.median, resamples=20000, seed=2)
    skewed = [rng.expovariate(1.0) for _ in range(200)]
    assert stats.bootstrap_quantile_ci(skewed, 0.95) == resampled_ci(
        skewed, lambda v: stats.pct(v, 0.95), resamples=20000, seed=3)
    # By hand: 3 values, median rank 2; P(resampled median <= x_(1)) = P(Bin(3, 1/3) >= 2) = 7/27 = 0.26 >= 0.025.
    assert abs(stats.binomial_at_least(2, 3, 1 / 3) - 7 / 27) < 1e-12
    assert stats.bootstrap_quantile_ci([1.0, 2.0, 3.0], 0.5) == (1.0, 3.0)
