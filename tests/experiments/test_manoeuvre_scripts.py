"""experiments/manoeuvre/'s floor of the drive time, best-known table and planning times against values worked by hand.

Run by ctest (ManoeuvreScripts.*) with PARKSTACK_SOURCE_DIR set."""
import csv
import io
import json
import math
import os
import sys
import tempfile
from contextlib import redirect_stdout

SRC = os.environ.get("PARKSTACK_SOURCE_DIR", os.path.dirname(os.path.dirname(os.path.dirname(__file__))))
sys.path.insert(0, os.path.join(SRC, "experiments", "manoeuvre"))
import best_known  # noqa: E402
import summary  # noqa: E402
import time_floor  # noqa: E402


def test_a_straight_is_accelerated_cruised_and_braked():
    # 10 m at 2 m/s, 1 m/s^2 both ways: 2 s and 2 m up, 6 m (3 s) at 2 m/s, 2 s and 2 m down.
    s = [0.01 * i for i in range(1001)]
    assert math.isclose(time_floor.profile_time(s, [2.0] * len(s), 1.0, 1.0), 7.0, rel_tol=1e-3)
    # 1 m never reaches 2 m/s: up to 1 m/s over 0.5 m and down again, 2 s.
    s = [0.01 * i for i in range(101)]
    assert math.isclose(time_floor.profile_time(s, [2.0] * len(s), 1.0, 1.0), 2.0, rel_tol=1e-3)


def test_an_arc_is_held_to_its_lateral_acceleration():
    # A 4 m radius at 1 m/s^2 sideways: 2 m/s at most, here under a 3 m/s gear limit, on a 20 m arc:
    # 2 s up, 16 m at 2 m/s (8 s), 2 s down.
    s = [0.01 * i for i in range(2001)]
    limit = [min(3.0, math.sqrt(1.0 / 0.25))] * len(s)
    assert math.isclose(time_floor.profile_time(s, limit, 1.0, 1.0), 12.0, rel_tol=1e-3)


def test_the_proximity_rule_is_the_controllers():
    assert time_floor.proximity_limit(0.5, 1.0, 1.0, 2.0) == 1.0
    assert time_floor.proximity_limit(1.5, 1.0, 1.0, 2.0) == 1.5
    assert time_floor.proximity_limit(3.0, 1.0, 1.0, 2.0) == 2.0


def test_the_wheels_turn_where_the_car_stands():
    rows = [{"speed": v, "gear": g, "steer": d} for v, g, d in
            [(0, 1, 0.0), (0, 1, 0.3), (0.5, 1, 0.5), (0.5, 1, 0.2), (0.1, -1, 0.2), (0, -1, 0.0), (0, -1, -0.4),
             (-0.5, -1, -0.4)]]
    # 0 -> 0.5 at the start, 0.2 -> -0.4 at the cusp (the gear changed while the car still rolled);
    # the turn while rolling (0.5 -> 0.2) is not counted.
    assert math.isclose(time_floor.standing_steer_rad(rows), 1.1)


def record(scenario, configuration, cusps, cost, reverse, status="found"):
    return {"scenario": scenario, "configuration": configuration, "status": status, "cusps": cusps,
            "cost_m": cost, "reverse_m": reverse}


def test_the_best_known_takes_the_fewest_and_the_least_of_any_planner():
    table = best_known.best_known([record("a", "x", 3, 10.0, 5.0), record("a", "w", 1, 18.0, 18.0),
                                   record("a", "y", 1, 20.0, 16.0), record("a", "z", 0, None, None, status="timeout")])
    # Of the two with one gear change, the one that reverses less.
    assert table["a"]["fewest"] == 1 and table["a"]["fewest_by"] == "y" and table["a"]["fewest_reverse_m"] == 16.0
    assert table["a"]["least_share"] == 0.5 and table["a"]["least_share_by"] == "x"
    assert table["a"]["planned"] == 4 and table["a"]["found"] == 3


def test_driven_runs_are_held_to_twice_the_fewest():
    with tempfile.TemporaryDirectory() as tmp:
        best = os.path.join(tmp, "best.jsonl")
        driven = os.path.join(tmp, "driven.jsonl")
        with open(best, "w") as f:
            for r in [record("a", "x", 2, 10.0, 5.0), record("b", "x", 0, 10.0, 0.0)]:
                f.write(json.dumps(r) + "\n")
        with open(driven, "w") as f:
            for scenario, gears, share in [("a", 3, 0.6), ("a", 5, 0.4), ("a", 4, 0.5), ("b", 1, 0.2)]:
                f.write(json.dumps({"scenario": scenario, "manoeuvre": {"gear_changes": gears, "reverse_share": share}})
                        + "\n")
        out = io.StringIO()
        sys.argv = ["best_known.py", best, "--driven", driven]
        with redirect_stdout(out):
            best_known.main()
    text = out.getvalue()
    # a: median 4 <= 4 but the run with 5 > 4; b: 1 > 2 x 0.
    assert "2 scenarios judged: gear changes at most twice the fewest in every run: 0, in the median: 1" in text
    # Driven (0.6 + 0.4 + 0.5 + 0.2) / 4 = 0.425; least (0.5 x 3 + 0) / 4 = 0.375.
    assert "mean reverse share of the driven runs 0.425; of the least found, weighted alike 0.375" in text
    rows = list(csv.DictReader(line for line in text.splitlines() if not line.startswith("#")))
    assert [(r["scenario"], r["gear_changes_max"], r["within_twice_median"]) for r in rows] == \
        [("a", "5", "True"), ("b", "1", "False")]


def test_the_planning_times_are_the_median_and_the_nearest_rank_p95_of_each_family():
    groups = {}
    for i, t in enumerate([0.1 * k for k in range(1, 21)]):  # Case1: 0.1 .. 2.0 s
        r = {"scenario": "Case1", "planner_time_s": t}
        groups.setdefault(("family", "tpcap"), []).append(r)
        groups.setdefault(("all", "all"), []).append(r)
    r = {"scenario": "garage", "planner_time_s": 5.0}
    groups.setdefault(("family", "examples"), []).append(r)
    groups.setdefault(("all", "all"), []).append(r)
    rows = {name: (n, median, p95) for name, n, median, p95 in summary.planning_rows(groups)}
    # 20 runs: the median between the 10th and 11th (1.0, 1.1), p95 the 19th (ceil(0.95 x 20)).
    assert rows["tpcap"][0] == 20 and math.isclose(rows["tpcap"][1], 1.05) and math.isclose(rows["tpcap"][2], 1.9)
    assert rows["examples"] == (1, 5.0, 5.0)
    # 21 runs: the 11th (1.1 s) and the 20th (ceil(19.95)): 2.0 s.
    assert math.isclose(rows["all"][1], 1.1) and math.isclose(rows["all"][2], 2.0)
