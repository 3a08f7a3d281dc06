#!/usr/bin/env python3
"""Time-series plots of a closed-loop run, from its trace.csv (called by `parkstack run --report`).

What a controller is judged by, each against time, with every cusp (gear change) dotted and
every replan dashed: speed and gear, the steering angle and the command, the cross-track and
heading error against the path tracked, and the clearance to the nearest obstacle (contacts
marked). One PNG each in OUT_DIR (speed.png, steering.png, tracking_error.png, clearance.png),
drawn with matplotlib as the experiments report is, in the Okabe-Ito palette.

Usage: trace_plots.py TRACE_CSV OUT_DIR
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")  # no display
import matplotlib.pyplot as plt  # noqa: E402

# The columns trace.csv has (stack/files.hpp's kTraceHeader).
COLUMNS = ["t", "x", "y", "heading", "speed", "steer", "gear", "clearance", "contact", "steer_cmd", "cross_track",
           "heading_error", "replans"]
BLUE, ORANGE, GREEN, VERMILLION, PURPLE, SKY = "#0072B2", "#E69F00", "#009E73", "#D55E00", "#CC79A7", "#56B4E9"
PLOTS = ("speed.png", "steering.png", "tracking_error.png", "clearance.png")


def read_trace(path):
    """The trace as a dict of columns; a clear error naming the file for anything else."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows or rows[0] != COLUMNS:
        raise ValueError(f"{path}: line 1: expected the header {','.join(COLUMNS)}")
    if len(rows) < 2:
        raise ValueError(f"{path}: no rows: nothing was driven")
    columns = {name: [] for name in COLUMNS}
    for n, row in enumerate(rows[1:], start=2):
        if len(row) != len(COLUMNS):
            raise ValueError(f"{path}: line {n}: expected {len(COLUMNS)} values, got {len(row)}")
        for name, value in zip(COLUMNS, row):
            columns[name].append(float(value))
    return columns


def events(trace):
    """The times of the cusps (gear changes), the replans and the first step of each contact."""
    t, gear, replans, contact = trace["t"], trace["gear"], trace["replans"], trace["contact"]
    cusps = [t[i] for i in range(1, len(t)) if gear[i] != gear[i - 1]]
    replanned = [t[i] for i in range(1, len(t)) if replans[i] > replans[i - 1]]
    contacts = [t[i] for i in range(len(t)) if contact[i] and (i == 0 or not contact[i - 1])]
    return cusps, replanned, contacts


def mark_events(ax, cusps, replanned):
    for k, x in enumerate(cusps):
        ax.axvline(x, color="0.45", linestyle=":", linewidth=1.0, label="cusp (gear change)" if k == 0 else None)
    for k, x in enumerate(replanned):
        ax.axvline(x, color=VERMILLION, linestyle="--", linewidth=1.2, label="replan" if k == 0 else None)


def figure(title):
    fig, ax = plt.subplots(figsize=(8, 2.8), dpi=100, layout="constrained")
    ax.set_title(title, fontsize=11, loc="left")
    ax.grid(True, alpha=0.3)
    return fig, ax


def save(fig, ax, out_dir, name):
    ax.set_xlabel("time (s)")
    ax.legend(fontsize=8, loc="best")
    path = os.path.join(out_dir, name)
    fig.savefig(path)
    plt.close(fig)
    return path


def plot_trace(trace_csv, out_dir):
    """Writes the four PNGs; returns their paths."""
    trace = read_trace(trace_csv)
    os.makedirs(out_dir, exist_ok=True)
    t = trace["t"]
    cusps, replanned, contacts = events(trace)
    written = []

    fig, ax = figure("Speed and gear")
    reverse = [g < 0 for g in trace["gear"]]
    ax.fill_between(t, 0, 1, where=reverse, transform=ax.get_xaxis_transform(), color=PURPLE, alpha=0.15, step="post",
                    label="gear R (reverse)")
    ax.plot(t, trace["speed"], color=BLUE, linewidth=1.5, label="speed")
    ax.axhline(0, color="0.3", linewidth=0.8)
    ax.set_ylabel("speed (m/s)")
    mark_events(ax, cusps, replanned)
    written.append(save(fig, ax, out_dir, PLOTS[0]))

    fig, ax = figure("Steering")
    ax.plot(t, trace["steer_cmd"], color=ORANGE, linewidth=1.2, label="commanded")
    ax.plot(t, trace["steer"], color=BLUE, linewidth=1.5, label="front-wheel angle")
    ax.set_ylabel("steering angle (rad)")
    mark_events(ax, cusps, replanned)
    written.append(save(fig, ax, out_dir, PLOTS[1]))

    fig, ax = figure("Tracking error against the path")
    ax.plot(t, trace["cross_track"], color=BLUE, linewidth=1.5, label="cross-track error (m)")
    ax.set_ylabel("cross-track (m)")
    right = ax.twinx()
    right.plot(t, trace["heading_error"], color=GREEN, linewidth=1.2, label="heading error (rad)")
    right.set_ylabel("heading error (rad)")
    mark_events(ax, cusps, replanned)
    lines, labels = ax.get_legend_handles_labels()
    more, more_labels = right.get_legend_handles_labels()
    ax.set_xlabel("time (s)")
    ax.legend(lines + more, labels + more_labels, fontsize=8, loc="best")
    fig.savefig(os.path.join(out_dir, PLOTS[2]))
    plt.close(fig)
    written.append(os.path.join(out_dir, PLOTS[2]))

    fig, ax = figure("Clearance to the nearest obstacle")
    ax.plot(t, trace["clearance"], color=BLUE, linewidth=1.5, label="clearance")
    ax.axhline(0, color="0.3", linewidth=0.8)
    for k, x in enumerate(contacts):
        ax.axvline(x, color=VERMILLION, linewidth=2.0, label="contact" if k == 0 else None)
    ax.set_ylabel("clearance (m)")
    ax.set_ylim(bottom=min(0.0, min(trace["clearance"])))
    mark_events(ax, cusps, replanned)
    written.append(save(fig, ax, out_dir, PLOTS[3]))
    return written


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    try:
        for path in plot_trace(argv[1], argv[2]):
            print(path)
    except (OSError, ValueError) as e:
        print(f"trace_plots: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
