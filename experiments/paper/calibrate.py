#!/usr/bin/env python3
"""What the paper does not give, chosen by measurement.

  start OUT [--aheads 0:12:0.5] [--behinds 0:8:0.5] [--runs 1000]
      The no-obstacle slot with the car heading along the street in its
      middle, its rear bumper AHEAD m past the slot's front end (a driver who
      has passed the slot) or its front bumper BEHIND m short of the slot's
      rear end (one who comes to it), for each distance of the two grids: the
      95th percentile of the unoptimised cost (each run's cost before the
      optimisation; the paper's configuration otherwise) and of the costs
      after Dijkstra's and RRT*-Smart's optimisations of the same trees. The
      street runs from 8 m behind the slot to 15.5 m ahead of it, or further
      to leave 5 m beyond the car. Every start whose 95 % bootstrap interval
      of the unoptimised p95 holds the paper's 40.31 m fits it; of those, the
      one whose Dijkstra p95 is nearest the paper's 33.29 m is chosen.
  circles OUT --start ahead:M|behind:M [--xs A:B:STEP] [--ys A:B:STEP] [--runs 200] [--base-runs 1000]
      That slot with one 0.5 m circle at each (x, y) of the grid on the street
      (positions whose circle touches the car at init or goal left out, and
      those where a probe of 3 runs of 2 s finds no path: the circle closes
      the street), and without it: the 95th percentile of the iterations to
      the first path over all runs (a run without a path counts as infinitely
      many), as a ratio to the slot without the circle. The chosen positions
      are the grid's nearest (in log ratio) to the paper's 0.12 / 0.13
      (scenario 1) and 0.66 / 0.13 (scenario 2).
  scenarios --start S [--circle-1 X,Y] [--circle-2 X,Y]
      Writes scenarios/paper/calibrated_no_obstacle.json and, given their
      circles, calibrated_circle_1.json and calibrated_circle_2.json: the start
      and circles the searches chose.
  check [--dest DIR]
      Recomputes each committed table from its committed runs; exit 1 naming
      the first row that differs (the docs test runs it).

Iterations, not seconds: the same seeds take the same iterations on any
machine, so the calibration is reproducible run for run; the seconds' ratio is
printed beside it (this machine is shared). Each writes OUT/<what>.jsonl (the
bench's results: run again to resume) and, in DEST (default
experiments/paper/results), calibration_<what>.csv, whose first line says the
command, commit and machine and whose last lines the choice, and
calibration_<what>.jsonl.gz, the runs it was computed from.
Options: --jobs N (default 1), --bin PATH (default build/release/apps/parkstack).
"""
import argparse
import csv
import gzip
import io
import json
import math
import os
import platform
import re
import subprocess
import sys
from collections import defaultdict

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import stats  # noqa: E402
from paper_config import PAPER, PAPER_FIG4_P95_S, PAPER_FIG5_P95_M, PAPER_SEC52_P95_S, configuration  # noqa: E402
from stats import pct  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
PAPER_NONE_P95_M = PAPER_FIG5_P95_M["none"]
PAPER_DIJKSTRA_P95_M = PAPER_FIG5_P95_M["dijkstra"]
# Section 5.2's times over Fig. 4's Euclidean one (the slot without a circle).
PAPER_TIME_RATIO = {name: t / PAPER_FIG4_P95_S["euclidean"] for name, t in PAPER_SEC52_P95_S.items()}
CIRCLE_RADIUS_M = 0.25                               # the paper's 0.5 m diameter
# A circle position with no path in these few short runs is left out.
PROBE_RUNS, PROBE_BUDGET_S = 3, 2.0


def grid(text, flag):
    """'a:b:step' -> [a, a + step, ..., b] (b included when on the grid)."""
    try:
        a, b, step = (float(v) for v in text.split(":"))
    except ValueError:
        sys.exit(f"calibrate.py: {flag}: '{text}' is not A:B:STEP (three numbers)")
    if step <= 0 or b < a:
        sys.exit(f"calibrate.py: {flag}: '{text}' needs STEP > 0 and B >= A")
    n = int(math.floor((b - a) / step + 1e-9))
    return [round(a + i * step, 6) for i in range(n + 1)]


def nearest(rows, key, target, log=False):
    """The row whose `key` is nearest the target (in log ratio when `log`); ties to the first."""
    def off(row):
        v = row[key]
        if v is None or (log and v <= 0):
            return math.inf
        return abs(math.log(v / target)) if log else abs(v - target)
    return min(rows, key=off) if rows else None


def footprint_touches_circle(pose, car, cx, cy, r):
    """Does the car's box at pose (rear axle x, y, heading) come within r of (cx, cy)?"""
    c, s = math.cos(pose["heading"]), math.sin(pose["heading"])
    dx, dy = cx - pose["x"], cy - pose["y"]
    lx, ly = c * dx + s * dy, -s * dx + c * dy
    x0, x1 = -car["rear_overhang"], car["length"] - car["rear_overhang"]
    y0, y1 = -car["width"] / 2, car["width"] / 2
    ex, ey = max(x0 - lx, 0.0, lx - x1), max(y0 - ly, 0.0, ly - y1)
    return math.hypot(ex, ey) <= r


SLOT_LENGTH_M = 6.5
STREET_BEHIND_M, STREET_AHEAD_M, BEYOND_CAR_M = 8.0, 15.5, 5.0


def parse_start(text):
    side, _, metres = (text or "").partition(":")
    try:
        value = float(metres)
    except ValueError:
        value = None
    if side not in ("ahead", "behind") or value is None or value < 0:
        sys.exit(f"calibrate.py: --start: '{text}' is not ahead:M or behind:M (M >= 0 metres)")
    return side, value


def where_of(start):
    side, metres = start
    if side == "ahead":
        return f"rear bumper {metres:g} m past the slot's front end"
    return f"front bumper {metres:g} m short of the slot's rear end"


def start_name(side, metres):
    return f"start_{side}_{metres:g}"


def generate(binary, start, name, out_dir, circle=None):
    """The paper's slot (`parkstack generate paper-no-obstacle`) with the car at `start`
    (side, metres) and, if given, a 0.5 m circle at `circle` (x, y)."""
    side, metres = start
    path = os.path.join(out_dir, "scenarios", name + ".json")
    os.makedirs(os.path.dirname(path), exist_ok=True)
    text = subprocess.run([binary, "generate", "paper-no-obstacle"], check=True, capture_output=True, text=True).stdout
    s = json.loads(text)
    car = s["car"]
    if side == "ahead":
        s["init"]["x"] = SLOT_LENGTH_M + metres + car["rear_overhang"]
    else:
        s["init"]["x"] = -metres - (car["length"] - car["rear_overhang"])
    rear = s["init"]["x"] - car["rear_overhang"]
    front = rear + car["length"]
    x_min = min(-STREET_BEHIND_M, rear - BEYOND_CAR_M)
    x_max = max(SLOT_LENGTH_M + STREET_AHEAD_M, front + BEYOND_CAR_M)
    old = (s["bounds"]["x_min"], s["bounds"]["x_max"])
    s["bounds"]["x_min"], s["bounds"]["x_max"] = x_min, x_max
    for seg in s["segments"]:  # the curbs and the street's far side run to the bounds
        for k in ("x1", "x2"):
            seg[k] = x_min if seg[k] == old[0] else x_max if seg[k] == old[1] else seg[k]
    s["name"] = name
    s["description"] = f"Calibration (experiments/paper/calibrate.py): the no-obstacle slot, the car's {where_of(start)}."
    if circle:
        s["circles"] = [{"x": circle[0], "y": circle[1], "radius": CIRCLE_RADIUS_M}]
        s["description"] += f" A 0.5 m circle at ({circle[0]:g}, {circle[1]:g})."
    with open(path, "w") as f:
        json.dump(s, f, indent=2, sort_keys=True)
    return path, s


def bench(binary, files, results, runs, jobs, opt="dijkstra", name="paper", budget_s=PAPER["time_budget_s"]):
    """The files in the paper's configuration (paper_config.PAPER) with `opt` and `budget_s`."""
    experiment = {"name": "calibration", "mode": "plan", "runs": runs,
                  "scenarios": [os.path.abspath(f) for f in files],
                  "configurations": [configuration(name, opt=opt, time_budget_s=budget_s)]}
    path = os.path.splitext(results)[0] + f".{name}.experiment.json"
    with open(path, "w") as f:
        json.dump(experiment, f, indent=1)
    cmd = [binary, "bench", path, "--jobs", str(jobs), "--quiet", "--results", results]
    status = subprocess.run(cmd).returncode
    if status > 1:  # 1: some runs found no path, a result
        sys.exit(f"calibrate.py: the bench failed with exit status {status}: {' '.join(cmd)}")


def provenance(argv):
    commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True,
                            text=True).stdout.strip() or "unknown"
    cpu = "unknown"
    if os.path.exists("/proc/cpuinfo"):
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    return (f"# command: experiments/paper/calibrate.py {' '.join(argv)}; commit {commit}; "
            f"host {platform.node()} ({os.cpu_count()} cores, {cpu})")


def csv_text(header_line, rows, choice_lines):
    f = io.StringIO()
    f.write(header_line + "\n")
    w = csv.DictWriter(f, fieldnames=list(rows[0].keys()), lineterminator="\n")
    w.writeheader()
    for row in rows:
        w.writerow({k: ("" if v is None else f"{v:.6g}" if isinstance(v, float) else v) for k, v in row.items()})
    for line in choice_lines:
        f.write(f"# {line}\n")
    return f.getvalue()


KEPT = ["scenario", "configuration", "seed", "status", "time_to_first_path_s", "cost_m", "cost_before_opt_m",
        "iterations", "tree_size", "scenario_sha256", "config_hash"]


def record(dest, what, header_line, results, table):
    """DEST/calibration_<what>.jsonl.gz (the runs, the fields the tables read) and .csv (the table)."""
    os.makedirs(dest, exist_ok=True)
    lines = sorted((json.dumps({k: r.get(k) for k in KEPT}, sort_keys=True) for r in
                    (json.loads(l) for l in open(results))))
    with open(os.path.join(dest, f"calibration_{what}.jsonl.gz"), "wb") as raw:
        with gzip.GzipFile(fileobj=raw, mode="wb", mtime=0, filename="") as gz:
            gz.write(("\n".join(lines) + "\n").encode())
    rows, choices = table(results_of(lines))
    with open(os.path.join(dest, f"calibration_{what}.csv"), "w") as f:
        f.write(csv_text(header_line, rows, choices))
    return choices


def results_of(lines):
    return [json.loads(l) for l in lines if l.strip()]


def cells_by_scenario(runs, configuration=None):
    cells = defaultdict(list)
    for r in runs:
        if configuration is None or r["configuration"] == configuration:
            cells[r["scenario"]].append(r)
    return cells


START = re.compile(r"start_(ahead|behind)_([0-9.]+)$")
CIRCLE = re.compile(r"circle_x(-?[0-9.]+)_y(-?[0-9.]+)$")


def start_table(runs):
    """The start table and its choice, from the runs (Dijkstra's and RRT*-Smart's on the same seeds)."""
    dijkstra, smart = cells_by_scenario(runs, "dijkstra"), cells_by_scenario(runs, "smart")
    starts = sorted(((m.group(1), float(m.group(2))) for m in map(START.match, dijkstra) if m),
                    key=lambda st: (st[0] != "behind", -st[1] if st[0] == "behind" else st[1]))
    rows = []
    for side, metres in starts:
        found = [r for r in dijkstra[start_name(side, metres)] if r["status"] == "found"]
        smart_found = [r for r in smart.get(start_name(side, metres), []) if r["status"] == "found"]
        unoptimised = [r["cost_before_opt_m"] for r in found]
        lo, hi = stats.bootstrap_quantile_ci(unoptimised, .95)
        rows.append({"side": side, "distance_m": metres, "runs": len(dijkstra[start_name(side, metres)]),
                     "found": len(found),
                     "unoptimised_cost_p95_m": pct(unoptimised, .95),
                     "unoptimised_p95_ci95_low_m": lo, "unoptimised_p95_ci95_high_m": hi,
                     "dijkstra_cost_p95_m": pct([r["cost_m"] for r in found], .95),
                     "smart_cost_p95_m": pct([r["cost_m"] for r in smart_found], .95),
                     "unoptimised_cost_median_m": pct([r["cost_before_opt_m"] for r in found], .5)})
    # The starts whose interval holds the paper's unoptimised p95 fit it equally well; of
    # those, the one nearest the paper's Dijkstra p95 (then RRT*-Smart's is the test).
    fits = [r for r in rows if r["unoptimised_p95_ci95_low_m"] <= PAPER_NONE_P95_M <= r["unoptimised_p95_ci95_high_m"]]
    nearest_one = nearest(rows, "unoptimised_cost_p95_m", PAPER_NONE_P95_M)
    best = nearest(fits, "dijkstra_cost_p95_m", PAPER_DIJKSTRA_P95_M) or nearest_one
    within = ", ".join(f"{r['side']}:{r['distance_m']:g}" for r in fits) or "none"
    return rows, [f"nearest the paper's unoptimised {PAPER_NONE_P95_M} m: {nearest_one['side']}:"
                  f"{nearest_one['distance_m']:g} ({nearest_one['unoptimised_cost_p95_m']:.2f} m)",
                  f"its 95 % bootstrap interval holds {PAPER_NONE_P95_M} m at: {within}",
                  f"chosen: {best['side']}:{best['distance_m']:g} (unoptimised cost p95 "
                  f"{best['unoptimised_cost_p95_m']:.2f} m, Dijkstra {best['dijkstra_cost_p95_m']:.2f} m; the "
                  f"paper's {PAPER_NONE_P95_M} and {PAPER_DIJKSTRA_P95_M})"]


def p95_over_all_runs(rs, key, censored_at):
    """The 95th percentile of key over all runs, a run without a path at censored_at."""
    return stats.censored_pct([r[key] for r in rs if r["status"] == "found"], len(rs), censored_at, .95)[0]


def circle_table(runs):
    """The circle table (a row per position) and its choices, from the runs."""
    cells = cells_by_scenario(runs)
    base = cells.get("circle_none", [])
    base_it = p95_over_all_runs(base, "iterations", math.inf)
    base_t = p95_over_all_runs(base, "time_to_first_path_s", PAPER["time_budget_s"])
    positions = sorted((float(m.group(1)), float(m.group(2))) for m in map(CIRCLE.match, cells) if m)
    rows = []
    for (x, y) in positions:
        rs = cells[circle_name(x, y)]
        it = p95_over_all_runs(rs, "iterations", math.inf)
        t = p95_over_all_runs(rs, "time_to_first_path_s", PAPER["time_budget_s"])
        rows.append({"x_m": x, "y_m": y, "runs": len(rs), "found": sum(r["status"] == "found" for r in rs),
                     "iterations_p95": it, "time_p95_s": t,
                     "iterations_ratio": it / base_it if it and base_it else None,
                     "time_ratio": t / base_t if t and base_t else None})
    choices = [f"without the circle: {len(base)} runs, iterations p95 {base_it}, time p95 {base_t:.4f} s"]
    for name, target in PAPER_TIME_RATIO.items():
        best = nearest(rows, "iterations_ratio", target, log=True)
        choices.append(f"chosen for {name}: x_m {best['x_m']:g} y_m {best['y_m']:g} (iterations ratio "
                       f"{best['iterations_ratio']:.3f}, time ratio {best['time_ratio']:.3f}; the paper's time "
                       f"ratio {target:.3f})")
    return rows, choices


def circle_name(x, y):
    return f"circle_x{x:g}_y{y:g}"


TABLES = {"start": start_table, "circles": circle_table}


def parse_point(text, flag):
    try:
        x, y = (float(v) for v in text.split(","))
    except (AttributeError, ValueError):
        sys.exit(f"calibrate.py: {flag}: '{text}' is not X,Y (two numbers, metres)")
    return x, y


def write_scenarios(binary, start, circles):
    """The calibrated scenarios, into scenarios/paper/ (their descriptions say how they were chosen)."""
    made = "experiments/paper/calibrate.py (docs/experiments.md, \"Calibration\")"
    texts = {"calibrated_no_obstacle": (None, f"The paper's no-obstacle slot with the start calibrated: the car's "
                                              f"{where_of(start)}, heading along the street in its middle. Of the "
                                              f"starts whose unoptimised cost's 95th percentile fits the paper's "
                                              f"{PAPER_NONE_P95_M} m (Fig. 5; its bootstrap interval holds it), the one whose "
                                              f"Dijkstra p95 is nearest the paper's {PAPER_DIJKSTRA_P95_M} m. Chosen by {made}.")}
    for n, (key, target) in enumerate(PAPER_TIME_RATIO.items(), start=1):
        if circles[n - 1] is None:
            continue
        x, y = circles[n - 1]
        texts[f"calibrated_circle_{n}"] = (
            (x, y), f"The paper's Scenario {n} (Section 5.2) as calibrated: the calibrated start and a 0.5 m circle at "
                    f"({x:g}, {y:g}), where the 95th percentile of the iterations to the first path is nearest "
                    f"{target:.2f} times the slot's without the circle (the paper's time ratio). Chosen by {made}.")
    for name, (circle, description) in texts.items():
        path, s = generate(binary, start, name, os.path.join(ROOT, "out", "calibrated"), circle)
        s["description"] = description
        with open(os.path.join(ROOT, "scenarios", "paper", name + ".json"), "w") as f:
            json.dump(s, f, indent=2, sort_keys=True)
            f.write("\n")
        os.remove(path)
        print(f"calibrate.py: scenarios/paper/{name}.json")


def check(dest):
    for what, table in TABLES.items():
        path = os.path.join(dest, f"calibration_{what}.csv")
        if not os.path.exists(path):
            continue
        committed = open(path).read().splitlines()
        with gzip.open(os.path.join(dest, f"calibration_{what}.jsonl.gz"), "rt") as f:
            rows, choices = table(results_of(f.read().splitlines()))
        again = csv_text(committed[0], rows, choices).splitlines()
        for i, (a, b) in enumerate(zip(committed, again)):
            if a != b:
                sys.exit(f"calibrate.py: {path}:{i + 1}: '{a}' but its runs give '{b}'")
        if len(committed) != len(again):
            sys.exit(f"calibrate.py: {path}: {len(committed)} lines but its runs give {len(again)}")
    print("calibrate.py: the calibration tables match their runs")


def main(argv):
    p = argparse.ArgumentParser(prog="experiments/paper/calibrate.py", description=__doc__.split("\n\n")[0])
    p.add_argument("what", choices=["start", "circles", "scenarios", "check"])
    p.add_argument("--circle-1")
    p.add_argument("--circle-2")
    p.add_argument("out", nargs="?")
    p.add_argument("--aheads", default="0:12:0.5")
    p.add_argument("--behinds", default="0:8:0.5")
    p.add_argument("--start", help="circles: the start that `start` chose, ahead:M or behind:M")
    p.add_argument("--xs", default="-2:8.5:0.5")
    p.add_argument("--ys", default="2.45:4.7:0.25")
    p.add_argument("--runs", type=int)
    p.add_argument("--base-runs", type=int, default=1000, help="circles: runs of the slot without the circle")
    p.add_argument("--jobs", type=int, default=1)
    p.add_argument("--dest", default=os.path.join(HERE, "results"))
    p.add_argument("--bin", default=os.path.join(ROOT, "build/release/apps/parkstack"))
    a = p.parse_args(argv)
    if a.what == "check":
        check(a.dest)
        return
    if a.what == "scenarios":
        write_scenarios(a.bin, parse_start(a.start), [a.circle_1 and parse_point(a.circle_1, "--circle-1"),
                                                       a.circle_2 and parse_point(a.circle_2, "--circle-2")])
        return
    if a.out is None:
        p.error(f"{a.what} needs OUT")
    if not os.access(a.bin, os.X_OK):
        sys.exit(f"calibrate.py: {a.bin} is missing: build it with scripts/build release")
    os.makedirs(a.out, exist_ok=True)
    results = os.path.join(a.out, a.what + ".jsonl")
    header = provenance(argv)
    if a.what == "start":
        starts = [("behind", m) for m in grid(a.behinds, "--behinds")] + [("ahead", m) for m in grid(a.aheads, "--aheads")]
        files = [generate(a.bin, st, start_name(*st), a.out)[0] for st in starts]
        # The same seeds grow the same trees: Dijkstra's run gives the unoptimised cost too.
        bench(a.bin, files, results, a.runs or 1000, a.jobs, "dijkstra", "dijkstra")
        bench(a.bin, files, results, a.runs or 1000, a.jobs, "smart", "smart")
    else:
        if a.start is None:
            sys.exit("calibrate.py: circles needs --start (the start that `start` chose, ahead:M or behind:M)")
        base_file, scenario = generate(a.bin, parse_start(a.start), "circle_none", a.out)
        positions = [(x, y) for x in grid(a.xs, "--xs") for y in grid(a.ys, "--ys")
                     if not any(footprint_touches_circle(scenario[end], scenario["car"], x, y, CIRCLE_RADIUS_M)
                                for end in ("init", "goal"))]
        files = {p: generate(a.bin, parse_start(a.start), circle_name(*p), a.out, p)[0] for p in positions}
        # A circle can close the street (the start is behind the slot: the car must pass it),
        # and then every run times out at 10 s. A probe of a few short runs leaves those out.
        probe = os.path.join(a.out, "circles_probe.jsonl")
        bench(a.bin, list(files.values()), probe, PROBE_RUNS, a.jobs, budget_s=PROBE_BUDGET_S)
        probed = cells_by_scenario(results_of(open(probe).read().splitlines()))
        open_positions = [p for p in positions if any(r["status"] == "found" for r in probed[circle_name(*p)])]
        closed = sorted(set(positions) - set(open_positions))
        left_out = (f"{len(closed)} of {len(positions)} positions found no path in {PROBE_RUNS} runs of "
                    f"{PROBE_BUDGET_S:g} s, left out: {' '.join(f'({x:g}, {y:g})' for x, y in closed) or 'none'}")
        print(f"calibrate.py: {left_out}")
        header = f"{header}; {left_out}"
        # Every ratio divides by the slot without the circle: its percentile gets more runs.
        bench(a.bin, [base_file], results, a.base_runs, a.jobs)
        bench(a.bin, [files[p] for p in open_positions], results, a.runs or 200, a.jobs)
    print("\n".join(record(a.dest, a.what, header, results, TABLES[a.what])))


if __name__ == "__main__":
    main(sys.argv[1:])
