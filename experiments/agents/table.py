#!/usr/bin/env python3
"""Runs every scenario with agents (scenarios/agents/expected.tsv) once with `parkstack run`
and prints what came of it as a markdown table: the outcome against the expected one,
each agent's least distance, how often and how long the safety layer held the car, the
replans and the drive time (docs/closed_loop.md, "People and cars that move").
Usage: experiments/agents/table.py [PARKSTACK]   (default: build/release/apps/parkstack)"""
import json
import pathlib
import subprocess
import sys
import tempfile

root = pathlib.Path(__file__).resolve().parents[2]
binary = sys.argv[1] if len(sys.argv) > 1 else str(root / "build/release/apps/parkstack")
scenarios = root / "scenarios"
print("| scenario | expected | got | least distance (m) | held (times, s) | replans | drive (s) |")
print("| --- | --- | --- | --- | --- | --- | --- |")
for line in (scenarios / "agents/expected.tsv").read_text().splitlines():
    if not line.strip() or line.startswith("#"):
        continue
    scenario, agents, expect, _ = line.split("\t")
    with tempfile.TemporaryDirectory() as out:
        args = [binary, "run", str(scenarios / scenario), "--out", out]
        if agents != "-":
            args += ["--agents", str(scenarios / agents)]
        subprocess.run(args, capture_output=True, text=True, timeout=900)
        v = json.loads(pathlib.Path(out, "verdict.json").read_text())
    got = "PASS" if v["pass"] else "FAIL: " + v["reasons"][0].split(":")[0] + (
        ' "' + v["reasons"][0].split('"')[1] + '"' if '"' in v["reasons"][0] else "")
    least = ", ".join(f'{a["name"]} {a["min_distance_m"]:.2f}' for a in v["agents"])
    name = pathlib.Path(scenario).stem + (" + " + pathlib.Path(agents).name if agents != "-" else "")
    print(f'| {name} | {expect} | {got} | {least} | {v["safety_stops"]}, {v["held_s"]:.1f} | {v["replans"]} | {v["duration_s"]:.1f} |')
