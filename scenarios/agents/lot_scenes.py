#!/usr/bin/env python3
"""Writes the car-park scenes of scenarios/agents/ (one aisle 8 m wide, a row of
2.6 m x 5.0 m bays each side, parked cars in most): each with its agents and
its expected outcome in the description. Run from anywhere; rewrites the files.
Usage: scenarios/agents/lot_scenes.py"""
import json
import math
import pathlib

HERE = pathlib.Path(__file__).resolve().parent
CAR = {"length": 4.5, "width": 1.8, "wheelbase": 2.7, "rear_overhang": 0.9, "min_turning_radius": 5.0, "safety_margin": 0.0}
AISLE = (5.0, 13.0)   # y of its two edges (m)
BAY_W, BAY_D = 2.6, 5.0
X0, BAYS = -26.0, 20  # west end of the rows, bays a row


def bay_x(k):
    return X0 + BAY_W * (k + 0.5)


def parked(x, south):
    """A parked car (4.5 m x 1.8 m) centred in the bay at x, nose in."""
    y0, y1 = (0.25, 4.75) if south else (AISLE[1] + 0.25, AISLE[1] + 4.75)
    return {"points": [[x - 0.9, y0], [x + 0.9, y0], [x + 0.9, y1], [x - 0.9, y1]]}


def lot(name, description, free_south, free_north=(), goal=None, init=None, agents=(), extra=None):
    polygons = [parked(bay_x(k), True) for k in range(BAYS) if k not in free_south]
    polygons += [parked(bay_x(k), False) for k in range(BAYS) if k not in free_north]
    x1 = X0 + BAY_W * BAYS
    scene = {
        "name": name,
        "description": description,
        "car": CAR,
        "bounds": {"x_min": X0 - 0.5, "x_max": x1 + 0.5, "y_min": -0.5, "y_max": AISLE[1] + BAY_D + 0.5},
        "init": init or {"x": X0 + 3.0, "y": 7.0, "heading": 0.0},
        "goal": goal,
        "segments": [{"x1": X0, "y1": 0.0, "x2": x1, "y2": 0.0},
                     {"x1": X0, "y1": AISLE[1] + BAY_D, "x2": x1, "y2": AISLE[1] + BAY_D}],
        "polygons": polygons,
        "agents": list(agents),
    }
    scene.update(extra or {})
    (HERE / f"{name}.json").write_text(json.dumps(scene, indent=2) + "\n")


def reverse_into_south(k):
    return {"x": bay_x(k), "y": 1.2, "heading": math.pi / 2}


# A car backs out of a bay ahead of the ego, turns east and drives off.
k_out = 10
lot("car_backing_out",
    "A car park aisle (8 m). The ego drives east along it to reverse into a free bay 30 m on; as it comes within 12 m of the "
    "bay's mouth, the car parked nose-in in a bay ahead on its right backs out (1 m/s) into the aisle, its rear swinging west "
    "towards the ego, and then drives off east (3 m/s) and leaves. Expected: PASS: the ego stops short of the car backing "
    "out, waits, follows it and parks.",
    free_south={16, k_out}, goal=reverse_into_south(16),
    agents=[{"name": "backing_car", "kind": "car", "length_m": 4.5, "width_m": 1.8, "heading_rad": -math.pi / 2,
             "waypoints": [{"x": bay_x(k_out), "y": 2.5},
                           {"x": bay_x(k_out), "y": 5.5, "speed_mps": 1.0, "reverse": True},
                           {"x": bay_x(k_out) - 0.8, "y": 7.3, "speed_mps": 1.0, "reverse": True},
                           {"x": bay_x(k_out) - 2.2, "y": 8.5, "speed_mps": 1.0, "reverse": True},
                           {"x": bay_x(k_out) - 3.8, "y": 9.0, "speed_mps": 1.0, "reverse": True, "wait_s": 1.0},
                           {"x": X0 + BAY_W * BAYS - 1.0, "y": 9.0, "speed_mps": 3.0}],
             "start": {"ego_near": [bay_x(k_out), 7.0], "distance_m": 12.0}, "at_end": "leave"}])

# A cyclist crosses the aisle from a footpath between two rows, in front of the ego.
k_path = 8
lot("cyclist_crossing_aisle",
    "A car park aisle (8 m) with a footpath crossing it through two free bays. The ego drives east to reverse into a free bay; "
    "a cyclist (1.8 m x 0.6 m) rides across the aisle along the footpath at 4 m/s, from the north row to the south, as the "
    "ego comes within 9 m of the crossing. Expected: PASS: the ego slows or stops for the cyclist, then goes on and parks.",
    free_south={k_path, 15}, free_north={k_path}, goal=reverse_into_south(15),
    agents=[{"name": "cyclist", "kind": "cyclist", "length_m": 1.8, "width_m": 0.6,
             "waypoints": [{"x": bay_x(k_path), "y": AISLE[1] + 4.0}, {"x": bay_x(k_path), "y": 0.8, "speed_mps": 4.0}],
             "start": {"ego_near": [bay_x(k_path), 7.0], "distance_m": 9.0}, "at_end": "leave"}])

# A pedestrian walks towards the ego in its lane, then steps into a free bay to let it pass.
k_gap = 9
lot("pedestrian_head_on",
    "A car park aisle (8 m). The ego drives east to reverse into a free bay; a pedestrian walks west towards it along the "
    "ego's own lane (1.2 m/s) and steps into a free bay on the south side to let it pass, where they wait 5 s and then walk "
    "on west along the bay's edge. Expected: PASS: the ego slows for the pedestrian ahead, passes once they have stepped aside, and parks.",
    free_south={k_gap, 16}, goal=reverse_into_south(16),
    agents=[{"name": "walker", "kind": "pedestrian", "radius_m": 0.3,
             "waypoints": [{"x": bay_x(k_gap) + 6.0, "y": 7.0},
                           {"x": bay_x(k_gap), "y": 7.0, "speed_mps": 1.2},
                           {"x": bay_x(k_gap), "y": 3.0, "speed_mps": 1.2, "wait_s": 5.0}],
             "start": {"time_s": 0.0}, "at_end": "stay"}])

# A car drives into the aisle ahead and stops in the ego's lane, for good; the north lane is free.
lot("car_stops_in_aisle",
    "A car park aisle (8 m, two lanes). A car coming the other way swerves into the ego's lane 20 m ahead and stops there "
    "for good (a driver waiting for a bay). The ego has a lidar (sensing.lidar). Expected: PASS: the ego stops short of it, "
    "waits 10 s (safety.replan_after_s), replans around what its sensors saw through the free north lane, and parks.",
    free_south={17}, goal=reverse_into_south(17),
    agents=[{"name": "waiting_car", "kind": "car", "length_m": 4.5, "width_m": 1.8,
             "waypoints": [{"x": 20.0, "y": 11.0},
                           {"x": 4.0, "y": 11.0, "speed_mps": 3.0},
                           {"x": 0.0, "y": 7.0, "speed_mps": 2.0}],
             "start": {"time_s": 0.0}, "at_end": "stay"}],
    extra={"sensing": {"lidar": True}})

# The same car blocks a one-lane aisle: the ego can only wait, and says so.
lot("car_blocks_aisle",
    "As car_stops_in_aisle, but the car turns across the aisle and stops there, leaving 1.8 m or less each side of it, "
    "too little for the ego (1.8 m wide) to pass: "
    "Expected: FAIL, honestly: the ego stops short of it, replans around it and finds no way, waits, and the run ends at its "
    "time limit with the reason \"held at the end: the way was blocked\".",
    free_south={17}, goal=reverse_into_south(17),
    agents=[{"name": "blocking_car", "kind": "car", "length_m": 4.5, "width_m": 1.8,
             "waypoints": [{"x": 20.0, "y": 11.0},
                           {"x": 1.0, "y": 11.0, "speed_mps": 3.0},
                           {"x": 0.5, "y": 9.0, "speed_mps": 1.0}],
             "heading_rad": math.pi,
             "start": {"time_s": 0.0}, "at_end": "stay"}],
    extra={"sensing": {"lidar": True}, "simulation": {"time_limit_s": 90.0}})
