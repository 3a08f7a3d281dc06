#!/usr/bin/env python3
"""Sweeps the position noise of the closed loop and plots the pass rate and the
final position error against it: parkstack as a Python library.

    PYTHONPATH=build/release/python python3 examples/python/sweep_noise.py \
        scenarios/paper/parallel_no_obstacle.json --seeds 10 --out noise.png

Each (noise, seed) run plans with a deterministic iteration budget and drives
in closed loop; a thread pool runs them in parallel (the bindings release the
GIL while planning and driving).
"""
import argparse
import concurrent.futures
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import parkstack  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("scenario")
    parser.add_argument("--noise", default="0,0.01,0.02,0.03,0.05", help="position noise levels (m), comma-separated")
    parser.add_argument("--seeds", type=int, default=10, help="runs per level: seeds 1..N")
    parser.add_argument("--iterations", type=int, default=20000, help="planner iteration budget")
    parser.add_argument("--jobs", type=int, default=os.cpu_count())
    parser.add_argument("--out", default="noise_sweep.png")
    args = parser.parse_args()

    scenario = parkstack.load_scenario(args.scenario)
    levels = [float(v) for v in args.noise.split(",")]
    cells = [(noise, seed) for noise in levels for seed in range(1, args.seeds + 1)]

    def drive(cell):
        noise, seed = cell
        return parkstack.run(scenario, seed=seed, max_iterations=args.iterations, position_noise_m=noise)

    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        results = dict(zip(cells, pool.map(drive, cells)))

    pass_rate = [np.mean([results[(n, s)].passed for s in range(1, args.seeds + 1)]) * 100 for n in levels]
    errors = [[results[(n, s)].final_position_error_m for s in range(1, args.seeds + 1)
               if results[(n, s)].final_position_error_m is not None] for n in levels]
    for noise, rate, err in zip(levels, pass_rate, errors):
        print(f"noise {noise * 100:4.1f} cm: pass {rate:5.1f} %, final error median "
              f"{np.median(err) * 100 if err else float('nan'):.1f} cm over {len(err)} driven runs")

    cm = [n * 100 for n in levels]
    fig, (left, right) = plt.subplots(1, 2, figsize=(9, 3.5), constrained_layout=True)
    left.plot(cm, pass_rate, "o-", color="#0072B2")
    left.set(xlabel="position noise (cm, std dev)", ylabel="pass (%)", ylim=(0, 105),
             title=f"{scenario.name}: {args.seeds} seeds a level")
    right.boxplot([[e * 100 for e in err] or [np.nan] for err in errors], positions=cm,
                  widths=0.6 * (cm[1] - cm[0] if len(cm) > 1 else 1))
    right.set(xlabel="position noise (cm, std dev)", ylabel="final position error (cm)")
    fig.savefig(args.out, dpi=120)
    print(f"{args.out}: pass rate and final error against noise")


if __name__ == "__main__":
    main()
