"""The paper's planner configuration, every setting spelled out, and the
experiment configurations built from it.

Every experiment file of experiments/paper/ (written by make_experiments.py)
and the calibration (calibrate.py) take their settings from PAPER, so that no
result inherits a default that may change. Which settings apply to which
planner comes from runner/experiment.schema.json, which the planner settings
table generates (scripts/update-experiment-schema).
"""
import json
import math
import os
import re

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# Section 5: Euclidean nearest neighbour over the y-bucketed index, Dijkstra
# over the cusp nodes, 10 s (TMAX), GFDIST 0.05 m and GFANGLE pi/32, stop at
# the first path, the path's length as its cost.
PAPER = {
    "planner": "arrt",
    "nn": "euclidean",
    "nn_brute_force": False,
    "opt": "dijkstra",
    "rs": "ours",
    "time_budget_s": 10.0,
    "max_iterations": None,
    "anytime": False,
    "refine_iterations": 0,
    "goal_dist_m": 0.05,
    "goal_angle_rad": math.pi / 32,
    "sweep_step_m": 0.02,
    "path_step_m": 0.05,
    "node_spacing_m": 1.0,
    "near_radius_max_m": 1.0,
    "iy_step_m": 0.5,
    "goal_bias": 0.0,
    "goal_tree": False,
    "cusp_penalty_m": 0.0,
    "reverse_factor": 1.0,
    "hybrid_refine_expansions": 0,
    "polish_tries": 0,
    "quality": False,
}


# The paper's own numbers, the one place they are spelled (calibrate.py, tables.py).
PAPER_FIG4_P95_S = {"euclidean": 0.13, "reeds_shepp_same_heading": 1.16, "reeds_shepp": 5.98}  # Fig. 4
PAPER_FIG5_P95_M = {"dijkstra": 33.29, "smart": 37.56, "none": 40.31}                           # Fig. 5
PAPER_SEC52_P95_S = {"scenario_1": 0.12, "scenario_2": 0.66}                                    # Section 5.2
PAPER_OPT_RATIO_P95 = {"no obstacle": 0.63, "circle": 0.96}                                     # Section 6


def planner_keys():
    """{key: planners it applies to, or None for every planner} from the experiment schema."""
    schema = json.load(open(os.path.join(ROOT, "runner", "experiment.schema.json")))
    props = schema["properties"]["configurations"]["items"]["properties"]["planner"]["properties"]
    keys = {}
    for key, spec in props.items():
        if key == "planner":
            keys[key] = None
            continue
        # "... (m; arrt, portfolio; default 1)": the last parenthesis, its parts split by "; ".
        parts = re.findall(r"\(([^()]*)\)\s*$", spec["description"])[0].split("; ")
        applies = next(p for p in parts if not p.startswith("default") and p not in ("m", "s", "rad"))
        keys[key] = None if applies == "every planner" else set(applies.split(", "))
    return keys


def configuration(name, **overrides):
    """An experiment configuration: PAPER with the overrides, keeping the keys that apply to its planner."""
    settings = {**PAPER, **overrides}
    unknown = set(overrides) - set(PAPER)
    if unknown:
        raise KeyError(f"not a setting of PAPER: {sorted(unknown)}")
    applies = planner_keys()
    planner = settings["planner"]
    kept = {k: v for k, v in settings.items() if applies[k] is None or planner in applies[k]}
    return {"name": name, "planner": kept}
