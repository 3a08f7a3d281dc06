#!/usr/bin/env python3
"""The backover family against its physics bound (issue 27, part 7).

The car backs 12 m straight out of a driveway; a child (radius 0.2 m) walks across
its way 6.1 m behind the rear bumper, hidden by a hedge that ends 0.15 m beside the
car's side. The child appears at the later of two moments: when they step into the
car's way (their near side within its half width), and when a sensor first has an
echo of them that the map cannot explain (the nearest hit of a beam is the child's,
shorter than the map alone would echo by the perception's tolerance; the verdict
records when, as ground truth the car is never told). Seen standing aside is not in
the way; in the way but unseen, or unseen apart from the hedge behind them, is not
seen. A stop short of them is possible iff the rear bumper is then at least
    v L + v^2 / (2 a)
from their near side, where v is the car's speed then, a = max_decel and L the
sensing latency (an ultrasonic period, its latency and one step). The car's
undisturbed motion (speed, where the bumper is) comes from runs of the same scene
without the child, one a seed (the plan is seeded). The bound is per run: when the child first echoes depends on the
seed (dropout, noise).

It writes one scenario per (start delay after reverse is engaged, walking speed), runs
them through the runner (`parkstack bench --mode run`, 2 levels of ultrasonic noise,
N seeds) and prints, per cell and on each side of the bound, pass % with Wilson 95 %
intervals and the contacts; a run past the bound fails with its reason.
Usage: experiments/agents/backover_sweep.py OUT_DIR [--runs N] [--jobs J] [--binary PARKSTACK] [--csv FILE]
       [--delays D,D,...] [--noises N,N,...]"""
import argparse
import csv
import json
import math
import pathlib
import platform
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
CAR = {"length": 4.5, "width": 1.8, "wheelbase": 2.7, "rear_overhang": 0.9, "min_turning_radius": 5.0, "safety_margin": 0.0}
CHILD_X, CHILD_R, CHILD_Y0, HEDGE_EDGE_Y = -7.0, 0.2, -4.0, -1.05
DELAYS = [1.0 + 0.5 * k for k in range(9)]   # s after reverse is engaged
SPEEDS = [1.0, 1.4]                           # m/s: a child walking, an adult
NOISES = [0.02, 0.10]                         # m: ultrasonic noise, the default and five times it
RATE_HZ, LATENCY_S, DT_S, DECEL = 20.0, 0.05, 0.01, 1.0  # the defaults of the parameter table


def scene(delay, speed):
    s = {
        "name": f"backover_d{delay:g}_u{speed:g}" if delay is not None else "backover_nominal",
        "description": "experiments/agents/backover_sweep.py's backover family",
        "car": CAR, "bounds": {"x_min": -20.0, "x_max": 8.0, "y_min": -8.0, "y_max": 8.0},
        "init": {"x": 0.0, "y": 0.0, "heading": 0.0}, "goal": {"x": -12.0, "y": 0.0, "heading": 0.0},
        "segments": [{"x1": -5.0, "y1": -1.6, "x2": 6.0, "y2": -1.6}, {"x1": -5.0, "y1": 1.6, "x2": 6.0, "y2": 1.6},
                     {"x1": 6.0, "y1": -1.6, "x2": 6.0, "y2": 1.6}],
        "polygons": [{"points": [[-6.6, -3.0], [-5.2, -3.0], [-5.2, HEDGE_EDGE_Y], [-6.6, HEDGE_EDGE_Y]]}],
    }
    if delay is not None:
        s["agents"] = [{"name": "child", "kind": "pedestrian", "radius_m": CHILD_R,
                        "waypoints": [{"x": CHILD_X, "y": CHILD_Y0}, {"x": CHILD_X, "y": 7.0, "speed_mps": speed}],
                        "start": {"ego_gear": "reverse", "delay_s": delay}, "at_end": "leave"}]
    return s


def wilson(k, n, z=1.96):
    if n == 0:
        return (float("nan"), float("nan"))
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return (max(0.0, centre - half), min(1.0, centre + half))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out")
    ap.add_argument("--runs", type=int, default=10)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--binary", default=str(ROOT / "build/release/apps/parkstack"))
    ap.add_argument("--csv", help="write the per-cell table here")
    ap.add_argument("--delays", help="start delays to sweep, comma-separated (s; default 1 to 5 by 0.5)")
    ap.add_argument("--noises", help="ultrasonic noise levels, comma-separated (m; default 0.02,0.1)")
    a = ap.parse_args()
    delays = [float(x) for x in a.delays.split(",")] if a.delays else DELAYS
    noises = [float(x) for x in a.noises.split(",")] if a.noises else NOISES
    out = pathlib.Path(a.out).resolve()
    out.mkdir(parents=True, exist_ok=True)

    # The car's undisturbed motion, seed by seed (the plan is seeded): the same scene without the child.
    (out / "nominal.json").write_text(json.dumps(scene(None, None), indent=2))
    nominal = {}
    for seed in range(1, a.runs + 1):
        subprocess.run([a.binary, "run", str(out / "nominal.json"), "--seed", str(seed), "--out", str(out / f"nominal_{seed}")],
                       check=True, capture_output=True)
        nominal[seed] = list(csv.DictReader(open(out / f"nominal_{seed}" / "trace.csv")))
    t_gear = next(float(r["t"]) for r in nominal[1] if int(float(r["gear"])) == -1)
    latency = 1.0 / RATE_HZ + LATENCY_S + DT_S

    def at(seed, t):
        r = min(nominal[seed], key=lambda r: abs(float(r["t"]) - t))
        return float(r["x"]) - CAR["rear_overhang"] * math.cos(float(r["heading"])), abs(float(r["speed"]))

    files, appears = [], {}
    for d in delays:
        for u in SPEEDS:
            s = scene(d, u)
            f = out / f"{s['name']}.json"
            f.write_text(json.dumps(s, indent=2))
            files.append(str(f))
            # Their near side within the car's half width: in its way.
            appears[s["name"]] = t_gear + d + (-(CAR["width"] / 2 + CHILD_R) - CHILD_Y0) / u

    def possible(name, seed, echo_s):
        if echo_s is None:
            return False, float("nan"), float("nan")
        bumper, v = at(seed, max(echo_s, appears[name]))
        room = bumper - (CHILD_X + CHILD_R)
        need = v * latency + v * v / (2 * DECEL)
        return room >= need, room, need
    experiment = {"name": "backover_sweep", "description": "experiments/agents/backover_sweep.py", "mode": "run",
                  "runs": a.runs, "scenarios": files,
                  "configurations": [{"name": f"noise_{n:g}", "sensing": {"ultrasonic_noise_m": n}} for n in noises]}
    (out / "experiment.json").write_text(json.dumps(experiment, indent=2))
    results = out / "results.jsonl"
    # Resumable: runs already in the results file are not run again. Exit 1 is a run that failed, as expected here.
    bench = subprocess.run([a.binary, "bench", str(out / "experiment.json"), "--mode", "run", "--jobs", str(a.jobs),
                            "--results", str(results)], capture_output=True, text=True)
    if bench.returncode not in (0, 1):
        sys.exit(f"parkstack bench failed (exit {bench.returncode}): {bench.stderr.strip()}")

    cells = {}
    for line in open(results):
        r = json.loads(line)
        ok, room, need = possible(r["scenario"], r["seed"], r.get("agent_first_echo_s", {}).get("child"))
        c = cells.setdefault((r["scenario"], r["configuration"], ok),
                             {"n": 0, "pass": 0, "contact": 0, "other": set(), "room": [], "need": []})
        c["n"] += 1
        c["pass"] += bool(r["pass"])
        c["room"].append(room)
        c["need"].append(need)
        touched = any("contact with agent" in why for why in r["reasons"])
        c["contact"] += touched
        if not r["pass"] and not touched:
            c["other"].add(r["reasons"][0][:60])
    commit = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    print(f"# backover sweep: {a.runs} seeds a scenario and noise, commit {commit}, {platform.node()}, L = {latency:.2f} s, "
          f"max_decel {DECEL} m/s^2; reverse engaged at t = {t_gear:.2f} s")
    table = []
    for (name, conf, ok), c in sorted(cells.items(), key=lambda kv: (appears[kv[0][0]], kv[0][1], not kv[0][2])):
        lo, hi = wilson(c["pass"], c["n"])
        finite = [x for x in c["room"] if x == x]
        table.append({"scenario": name, "configuration": conf, "in_the_way_s": round(appears[name], 2),
                      "room_min_m": round(min(finite), 2) if finite else None,
                      "room_max_m": round(max(finite), 2) if finite else None,
                      "needed_m": round(max(x for x in c["need"] if x == x), 2) if finite else None,
                      "stop_possible": ok, "runs": c["n"], "passed": c["pass"],
                      "pass_lo95": round(lo, 3), "pass_hi95": round(hi, 3), "contacts": c["contact"],
                      "other_failures": "; ".join(sorted(c["other"]))})
    print("| scenario | noise | in the way at (s) | room when it appears (m) | needed (m) | stop possible | pass | 95 % | contacts |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for t in table:
        room = "never echoed" if t["room_min_m"] is None else f"{t['room_min_m']:.2f}-{t['room_max_m']:.2f}"
        need = "" if t["needed_m"] is None else f"{t['needed_m']:.2f}"
        print(f"| {t['scenario']} | {t['configuration']} | {t['in_the_way_s']:.2f} | {room} | {need} | "
              f"{'yes' if t['stop_possible'] else 'no'} | {t['passed']}/{t['runs']} | {t['pass_lo95']:.2f}-{t['pass_hi95']:.2f} | {t['contacts']} |")
    for side in (True, False):
        n = sum(t["runs"] for t in table if t["stop_possible"] == side)
        k = sum(t["passed"] for t in table if t["stop_possible"] == side)
        contacts = sum(t["contacts"] for t in table if t["stop_possible"] == side)
        lo, hi = wilson(k, n)
        print(f"stop {'possible' if side else 'impossible'}: {k}/{n} passed ({lo:.2f}-{hi:.2f} at 95 %), {contacts} contacts")
    if a.csv:
        with open(a.csv, "w", newline="") as f:
            f.write(f"# experiments/agents/backover_sweep.py OUT --runs {a.runs}"
                    + (f" --delays {a.delays}" if a.delays else "") + (f" --noises {a.noises}" if a.noises else "")
                    + f"; commit {commit}; {platform.node()}\n")
            w = csv.DictWriter(f, fieldnames=list(table[0].keys()))
            w.writeheader()
            w.writerows(table)
    bad = sum(t["contacts"] for t in table if t["stop_possible"])
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
