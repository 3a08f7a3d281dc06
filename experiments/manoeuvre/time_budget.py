#!/usr/bin/env python3
"""Where a run's drive time goes, from its trace.csv (docs/closed_loop.md, "How the car drives"):
the time stopped (|speed| < 0.01 m/s), below 0.3 m/s, and of that slow time how much is within
half a metre of the next stop and how much with the wheels more than 0.05 rad from their command;
the time at walking pace (0.9-1.1 m/s, the default walking_speed_mps of 1 m/s) and the share of
the drive with the footprint within a metre of anything (the default proximity_distance_m).

    experiments/manoeuvre/time_budget.py DIR/trace.csv     (after `parkstack run FILE --out DIR`)"""
import csv, math, sys

STOPPED, SLOW, NEAR_STOP_M, WHEEL_GAP_RAD = 0.01, 0.3, 0.5, 0.05
WALKING_MPS, NEAR_ANYTHING_M = (0.9, 1.1), 1.0


def main():
    rows = list(csv.DictReader(open(sys.argv[1])))
    if len(rows) < 2:
        sys.exit(f"{sys.argv[1]}: fewer than two rows")
    dt = float(rows[1]["t"]) - float(rows[0]["t"])
    speed = [abs(float(r["speed"])) for r in rows]
    # The distance still to drive before the car next stops, row by row.
    to_stop = [0.0] * len(rows)
    for i in range(len(rows) - 2, -1, -1):
        step = math.hypot(float(rows[i + 1]["x"]) - float(rows[i]["x"]), float(rows[i + 1]["y"]) - float(rows[i]["y"]))
        to_stop[i] = 0.0 if speed[i] < STOPPED else to_stop[i + 1] + step
    stopped = sum(dt for v in speed if v < STOPPED)
    slow = [i for i, v in enumerate(speed) if STOPPED <= v < SLOW]
    near = sum(dt for i in slow if to_stop[i] < NEAR_STOP_M)
    waiting = sum(dt for i in slow if to_stop[i] >= NEAR_STOP_M
                  and abs(float(rows[i]["steer"]) - float(rows[i]["steer_cmd"])) > WHEEL_GAP_RAD)
    walking = sum(dt for v in speed if WALKING_MPS[0] <= v < WALKING_MPS[1])
    close = sum(1 for r in rows if float(r["clearance"]) < NEAR_ANYTHING_M) / len(rows)
    print(f"drive time {float(rows[-1]['t']):.1f} s: stopped {stopped:.1f} s; below {SLOW} m/s {len(slow) * dt:.1f} s, "
          f"{near:.1f} s of it within {NEAR_STOP_M} m of a stop and {waiting:.1f} s elsewhere with the wheels "
          f"more than {WHEEL_GAP_RAD} rad from their command; at walking pace ({WALKING_MPS[0]}-{WALKING_MPS[1]} m/s) "
          f"{walking:.1f} s; within {NEAR_ANYTHING_M} m of anything {100 * close:.0f} % of the drive")


if __name__ == "__main__":
    main()
