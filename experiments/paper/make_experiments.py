#!/usr/bin/env python3
"""Writes the experiment files of experiments/paper/ from one table (EXPERIMENTS
below) and paper_config.PAPER, every planner setting spelled out.

  make_experiments.py           write them
  make_experiments.py --check   exit 1, naming the file, when one differs from what this writes
  make_experiments.py --names   their names, one a line (experiments/paper/run reads them)

The calibrated scenarios (scenarios/paper/calibrated_*.json, experiments/paper/
calibrate.py) are the paper's as far as its numbers pin them; today's
hand-placed ones stay beside them, named as what they are in their descriptions.
"""
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from paper_config import configuration  # noqa: E402

NO_OBSTACLE = ["calibrated_no_obstacle", "parallel_no_obstacle", "parallel_no_obstacle_far"]
CIRCLES = ["calibrated_circle_1", "calibrated_circle_2", "parallel_circle_1", "parallel_circle_2"]


def files(names):
    return [f"../../scenarios/paper/{n}.json" for n in names]


EXPERIMENTS = {
    "fig4_nearest_neighbour": {
        "name": "fig4",
        "description": "Fig. 4: time to the first path for the three nearest-neighbour searches on the no-obstacle "
                       "slot (the calibrated start and our two), 10 s budget, stop at the first path, Dijkstra "
                       "optimisation; the Reeds-Shepp searches solve every node, as the paper did. The paper's p95: "
                       "0.13 s (euclidean), 1.16 s (reeds_shepp_same_heading), 5.98 s (reeds_shepp).",
        "mode": "plan", "runs": 10000, "scenarios": files(NO_OBSTACLE),
        "configurations": [
            configuration("euclidean"),
            configuration("reeds_shepp_same_heading", nn="reeds_shepp_same_heading", nn_brute_force=True),
            configuration("reeds_shepp", nn="reeds_shepp", nn_brute_force=True),
        ],
    },
    "fig5_optimisation": {
        "name": "fig5",
        "description": "Fig. 5: cost of the final path for the three optimisations on the same trees (the same "
                       "seeds grow the same tree: the optimisation runs after the search). The paper's p95: 33.29 m "
                       "(dijkstra), 37.56 m (smart), 40.31 m (none); Section 6: Dijkstra's optimisation brings the "
                       "cost to 63 % of the original in 95 % of cases.",
        "mode": "plan", "runs": 10000, "scenarios": files(NO_OBSTACLE),
        "configurations": [configuration("dijkstra"), configuration("smart", opt="smart"),
                           configuration("none", opt="none")],
    },
    "sec52_circle": {
        "name": "sec52",
        "description": "Section 5.2 and Section 6: the circle scenarios (calibrated and ours) and the random-circle "
                       "family (a fresh 0.5 m circle on the street near the slot every run, from the run's seed), "
                       "nearest neighbour x optimisation: improved (euclidean + dijkstra, the paper's), "
                       "improved_unoptimised (euclidean + none), reeds_shepp_dijkstra, and plain_rrtstar "
                       "(reeds_shepp + none, the paper's RRT* without improvements). The paper's p95 time with the "
                       "improvements: 0.12 s (scenario 1), 0.66 s (scenario 2); the optimised cost 96 % of the "
                       "original in 95 % of cases; the improved cost 10-20 % worse than the plain RRT*'s.",
        "mode": "plan", "runs": 10000, "scenarios": files(CIRCLES) + [{"generator": "paper-random-circle"}],
        "configurations": [
            configuration("improved"),
            configuration("improved_unoptimised", opt="none"),
            configuration("reeds_shepp_dijkstra", nn="reeds_shepp"),
            configuration("plain_rrtstar", nn="reeds_shepp", opt="none"),
        ],
    },
    "ompl_baselines": {
        "name": "ompl",
        "description": "OMPL's RRTConnect, RRT*, Informed RRT* and BIT* beside the paper's configuration on the "
                       "calibrated scenarios: the same collision checker (core's swept check), the same 10 s budget, "
                       "stop at the first path, Dijkstra optimisation of every path.",
        "mode": "plan", "runs": 100,
        "scenarios": files(["calibrated_no_obstacle", "calibrated_circle_1", "calibrated_circle_2"]),
        "configurations": [configuration(p, planner=p) for p in
                           ("arrt", "ompl-rrtconnect", "ompl-rrtstar", "ompl-informed-rrtstar", "ompl-bitstar")],
    },
    "best_known": {
        "name": "best_known",
        "description": "A best-known cost per scenario: the best of long anytime runs (60 s, Dijkstra "
                       "optimisation) of every optimising planner; every other cost can be read as a ratio to it.",
        "mode": "plan", "runs": 3, "scenarios": files(NO_OBSTACLE + CIRCLES),
        "configurations": [configuration(p, planner=p, anytime=True, time_budget_s=60.0) for p in
                           ("arrt", "ompl-rrtstar", "ompl-informed-rrtstar", "ompl-bitstar")],
    },
    "rs_profile": {
        "name": "rs_profile",
        "description": "Why the Reeds-Shepp nearest neighbour costs what it does: both variants, solving every "
                       "node (brute force, the paper's) or the pruned search (the same nearest node, fewer solves), "
                       "with our Reeds-Shepp solver or OMPL's, on the calibrated no-obstacle start. Iterations to "
                       "the first path depend on the search alone; time per iteration on the solver and the pruning.",
        "mode": "plan", "runs": 100, "scenarios": files(["calibrated_no_obstacle"]),
        "configurations": [configuration(f"{nn}_{'brute' if brute else 'pruned'}_{rs}", nn=nn, nn_brute_force=brute,
                                         rs=rs)
                           for nn in ("reeds_shepp_same_heading", "reeds_shepp") for brute in (True, False)
                           for rs in ("ours", "ompl")],
    },
    "planner_sweep": {
        "name": "planner_sweep",
        "description": "The planner's own unknowns, one at a time around the paper configuration's values, on the "
                       "calibrated no-obstacle start and circle scenario 2: the node spacing of a Steer, the cap of "
                       "the near radius (eta) and the y-index's bucket height (IYSTEP).",
        "mode": "plan", "runs": 1000, "scenarios": files(["calibrated_no_obstacle", "calibrated_circle_2"]),
        "configurations": (
            [configuration("paper")]
            + [configuration(f"node_spacing_{v:g}", node_spacing_m=v) for v in (0.25, 0.5, 2.0)]
            + [configuration(f"near_radius_{v:g}", near_radius_max_m=v) for v in (0.5, 2.0, 4.0)]
            + [configuration(f"iy_step_{v:g}", iy_step_m=v) for v in (0.1, 0.25, 1.0, 2.0)]
        ),
    },
}


def text_of(experiment):
    return json.dumps(experiment, indent=2) + "\n"


def main(argv):
    if argv == ["--names"]:
        print("\n".join(EXPERIMENTS))
        return
    check = argv == ["--check"]
    if argv and not check:
        sys.exit("make_experiments.py: the options are --check and --names")
    for name, experiment in EXPERIMENTS.items():
        path = os.path.join(HERE, name + ".json")
        text = text_of(experiment)
        if check:
            if not os.path.exists(path) or open(path).read() != text:
                sys.exit(f"make_experiments.py: {path} differs from what make_experiments.py writes: run it")
        else:
            with open(path, "w") as f:
                f.write(text)
    print(f"make_experiments.py: {len(EXPERIMENTS)} experiment files {'match' if check else 'written'}")


if __name__ == "__main__":
    main(sys.argv[1:])
