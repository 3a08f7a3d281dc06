#!/usr/bin/env python3
"""How fast could a run's planned path be driven at all? Floors under any pace, from the run's own
files and the controller's own limits (docs/closed_loop.md, "How fast these paths can be driven").

For each piece of the path (one direction between cusps) it takes the time-optimal speed along the
samples, from rest to rest, under the speed limit of the gear (cruise_speed_mps forward,
reverse_speed_mps in reverse), the lateral acceleration on arcs (v^2 |k| <= max_lateral_accel_mps2)
and max_accel_mps2 / max_decel_mps2 (the forward and backward passes of a time-optimal profile on a
fixed path): the floor of the driving. To it, the floor adds the time the wheels need where the car
stands, at the start and at each cusp: their turn there as the run's trace.csv shows it, at
max_steer_rate_radps. The third floor adds the proximity rule too (walking_speed_mps within
proximity_distance_m of anything, rising linearly to the gear's speed at twice that), with each
sample's clearance taken from the trace row nearest to it.

What no floor holds: the wheels turning at a change of curvature while rolling, the tracker's
corrections, its creeping onto a stop. So no controller that follows the path, stops at its cusps
and steers there no more than this run did is faster than the second floor, nor, with the proximity
rule, than the third.

A run that replanned is judged on its first plan. Prints one CSV line per run and, on stderr, the
medians per scenario family (summary.py's) and over all runs."""
USAGE = """usage:
    experiments/manoeuvre/time_floor.py DIR...     (each DIR from `parkstack run FILE --out DIR`)
    experiments/manoeuvre/time_floor.py --results RESULTS.jsonl[.gz] [--jobs N] > FLOORS.csv
        (each run of a drive.json results file driven again with its own command, in a temporary
        folder that is removed; PARKSTACK_BINARY or --binary names the parkstack, default
        build/release/apps/parkstack)"""
import argparse, bisect, concurrent.futures, csv, gzip, json, math, os, shlex, statistics, subprocess, sys, tempfile

from summary import family


def pieces(path, curvature):
    """The path's samples split where the direction changes: (direction, [(x, y, k), ...])."""
    out = []
    for (x, y, _heading, direction), k in zip(path, curvature):
        if not out or out[-1][0] != direction:
            out.append((direction, []))
        out[-1][1].append((x, y, k))
    return out


def profile_time(s, limit, accel, decel):
    """Least time along arc lengths `s` under per-sample speed limits, from rest to rest."""
    v = list(limit)
    v[0] = v[-1] = 0.0
    for i in range(1, len(v)):  # accelerating from the last sample's speed
        v[i] = min(v[i], math.sqrt(v[i - 1] ** 2 + 2 * accel * (s[i] - s[i - 1])))
    for i in range(len(v) - 2, -1, -1):  # braking for the next
        v[i] = min(v[i], math.sqrt(v[i + 1] ** 2 + 2 * decel * (s[i + 1] - s[i])))
    # Between two samples the speed changes at constant acceleration: ds over the mean speed.
    return sum(2 * (s[i + 1] - s[i]) / (v[i] + v[i + 1]) for i in range(len(v) - 1) if v[i] + v[i + 1] > 0)


def proximity_limit(clearance, near, walking, cruise):
    """controller/speed_profile.hpp's proximity_speed_limit, written again."""
    if clearance <= near:
        return walking
    if clearance >= 2 * near:
        return cruise
    return walking + (cruise - walking) * (clearance - near) / near


def standing_steer_rad(trace):
    """The wheels' turn where the car stands to change direction, and at the start: between the
    last row moving one way (or the first row) and the first row moving the other. (By the speed's
    sign, not the gear column: under an actuation delay the gear is changed while the car still rolls.)"""
    turn, last_steer, last_way = 0.0, float(trace[0]["steer"]), 0
    for row in trace:
        speed = float(row["speed"])
        if abs(speed) < 1e-3:
            continue
        way, steer = (1 if speed > 0 else -1), float(row["steer"])
        if way != last_way:
            turn += abs(steer - last_steer)
        last_steer, last_way = steer, way
    return turn


def nearest_clearance(trace):
    """A function of (x, y): the clearance of the trace row nearest to it (rows bucketed by x)."""
    rows = sorted((float(r["x"]), float(r["y"]), float(r["clearance"])) for r in trace)
    xs = [r[0] for r in rows]

    def at(x, y, reach=0.5):
        while True:
            lo, hi = bisect.bisect_left(xs, x - reach), bisect.bisect_right(xs, x + reach)
            near = min(rows[lo:hi], key=lambda r: (r[0] - x) ** 2 + (r[1] - y) ** 2, default=None)
            if near is not None and math.hypot(near[0] - x, near[1] - y) <= reach:
                return near[2]
            reach *= 2
    return at


def run_floors(directory):
    plan = json.load(open(os.path.join(directory, "plan.json")))
    verdict = json.load(open(os.path.join(directory, "verdict.json")))
    trace = list(csv.DictReader(open(os.path.join(directory, "trace.csv"))))
    c = plan["config"]["controller"]
    clearance = nearest_clearance(trace)
    driving = near = length = 0.0
    parts = pieces(plan["path"], plan["curvature"])
    for direction, points in parts:
        if len(points) < 2:
            continue
        s = [0.0]
        for (x0, y0, _), (x1, y1, _) in zip(points, points[1:]):
            s.append(s[-1] + math.hypot(x1 - x0, y1 - y0))
        gear_speed = c["cruise_speed_mps"] if direction > 0 else c["reverse_speed_mps"]
        limit = [min(gear_speed, math.sqrt(c["max_lateral_accel_mps2"] / abs(k)) if k else math.inf)
                 for _, _, k in points]
        driving += profile_time(s, limit, c["max_accel_mps2"], c["max_decel_mps2"])
        slowed = [min(v, proximity_limit(clearance(x, y), c["proximity_distance_m"], c["walking_speed_mps"],
                                         gear_speed)) for v, (x, y, _) in zip(limit, points)]
        near += profile_time(s, slowed, c["max_accel_mps2"], c["max_decel_mps2"])
        length += s[-1]
    wheels = standing_steer_rad(trace) / c["max_steer_rate_radps"]
    return {"scenario": plan["scenario"], "seed": plan["config"]["seed"],
            "drive_time_s": verdict["manoeuvre"]["drive_time_s"], "driving_floor_s": driving,
            "floor_s": driving + wheels, "floor_with_proximity_s": near + wheels,
            "path_length_m": length, "gear_changes": len(parts) - 1}


def drive_again(command, binary):
    """Drives a results line's run again (runs are deterministic) into a temporary folder and
    returns its floors; the folder is removed."""
    argv = shlex.split(command)
    if argv[:2] != ["parkstack", "run"]:
        raise ValueError(f"not a closed-loop run: {command}")
    with tempfile.TemporaryDirectory(prefix="time_floor_") as out:
        done = subprocess.run([binary, *argv[1:], "--out", out], capture_output=True, text=True)
        if not os.path.exists(os.path.join(out, "trace.csv")):
            raise RuntimeError(f"`{command}` drove nothing (exit {done.returncode}): {done.stderr.strip()[-300:]}")
        return run_floors(out)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0], epilog=USAGE,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("dirs", nargs="*", help="run folders (parkstack run FILE --out DIR)")
    p.add_argument("--results", help="a results file of experiments/manoeuvre/drive.json: drive each run again")
    p.add_argument("--jobs", type=int, default=os.cpu_count(), help="runs driven at once (default: the cores)")
    p.add_argument("--binary", default=os.environ.get("PARKSTACK_BINARY", "build/release/apps/parkstack"))
    a = p.parse_args()
    if bool(a.dirs) == bool(a.results):
        p.error("give run folders or --results, not both")
    rows = []
    if a.results:
        opener = gzip.open if a.results.endswith(".gz") else open
        with opener(a.results, "rt") as f:
            commands = [json.loads(line)["command"] for line in f if line.strip()]
        try:
            with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, a.jobs)) as pool:
                rows = list(pool.map(lambda c: drive_again(c, a.binary), commands))
        except (OSError, RuntimeError, ValueError, KeyError) as e:
            sys.exit(f"{a.results}: {e}")
    for d in a.dirs:
        try:
            rows.append(run_floors(d))
        except (OSError, KeyError, ValueError, IndexError) as e:
            sys.exit(f"{d}: cannot read a driven run's plan.json, verdict.json and trace.csv: {e}")
    if not rows:
        sys.exit(f"{a.results}: holds no runs")
    out = csv.DictWriter(sys.stdout, fieldnames=list(rows[0]))
    out.writeheader()
    for r in rows:
        out.writerow({k: f"{v:.2f}" if isinstance(v, float) else v for k, v in r.items()})
    groups = {}
    for r in rows:
        groups.setdefault(family(r["scenario"]), []).append(r)
    groups["all"] = rows
    for name, group in groups.items():
        medians = ", ".join(f"{k} {statistics.median(r[k] for r in group):.2f}" for k in group[0] if k.endswith("_s"))
        print(f"{name}: {len(group)} runs, medians: {medians}", file=sys.stderr)


if __name__ == "__main__":
    main()
