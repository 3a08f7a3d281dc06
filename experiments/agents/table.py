#!/usr/bin/env python3
"""Runs every scenario with agents (scenarios/agents/expected.tsv) once with `parkstack run`
and prints what came of it as a markdown table: the outcome against the expected one,
each agent's least distance, how often and how long the safety layer held the car, the
replans and the drive time (docs/closed_loop.md, "People and cars that move").
Usage: experiments/agents/table.py [PARKSTACK] [-- RUN_FLAGS...]   (default: build/release/apps/parkstack;
       flags after -- go to every run, e.g. -- --noise-position 0.02 --noise-heading 0.01 --delay 0.1 --seed 2)"""
import json
import pathlib
import re
import subprocess
import sys
import tempfile

root = pathlib.Path(__file__).resolve().parents[2]
args = sys.argv[1:]
extra = args[args.index("--") + 1:] if "--" in args else []
args = args[:args.index("--")] if "--" in args else args
binary = args[0] if args else str(root / "build/release/apps/parkstack")
scenarios = root / "scenarios"
print("| scenario | expected | got | least distance (m) | held (times, s) | replans | drive (s) |")
print("| --- | --- | --- | --- | --- | --- | --- |")
for line in (scenarios / "agents/expected.tsv").read_text().splitlines():
    if not line.strip() or line.startswith("#"):
        continue
    scenario, agents, expect, _ = line.split("\t")
    with tempfile.TemporaryDirectory() as out:
        command = [binary, "run", str(scenarios / scenario), "--out", out, *extra]
        if agents != "-":
            command += ["--agents", str(scenarios / agents)]
        subprocess.run(command, capture_output=True, text=True, timeout=900)
        v = json.loads(pathlib.Path(out, "verdict.json").read_text())
    got = "PASS" if v["pass"] else "FAIL: " + re.split(r" \(|:", v["reasons"][0])[0]
    least = ", ".join(f'{a["name"]} {a["min_distance_m"]:.2f}' for a in v["agents"])
    name = pathlib.Path(scenario).stem + (" + " + pathlib.Path(agents).name if agents != "-" else "")
    print(f'| {name} | {expect} | {got} | {least} | {v["safety_stops"]}, {v["held_s"]:.1f} | {v["replans"]} | {v["duration_s"]:.1f} |')
