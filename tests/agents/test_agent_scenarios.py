"""Every scenario with agents (scenarios/agents/expected.tsv) runs with its written
outcome, and its trace agrees with an independent checker that moves the agents
itself (agent_oracle.py): the same contacts, the same least distances."""
import json
import math
import os
import pathlib
import re
import subprocess
import sys
import tempfile

import pytest

sys.path.insert(0, str(pathlib.Path(__file__).parent))
import agent_oracle  # noqa: E402

SOURCE = pathlib.Path(os.environ["PARKSTACK_SOURCE_DIR"])
BINARY = os.environ["PARKSTACK_BINARY"]
SCENARIOS = SOURCE / "scenarios"


def cases():
    out = []
    for line in (SCENARIOS / "agents/expected.tsv").read_text().splitlines():
        if line.strip() and not line.startswith("#"):
            scenario, agents, expect, say = line.split("\t")
            out.append(pytest.param(scenario, None if agents == "-" else agents, expect, None if say == "-" else say,
                                    id=pathlib.Path(scenario).stem + ("+agents" if agents != "-" else "")))
    return out


def car_of(scenario):
    """The car's dimensions: the JSON's, or for a TPCAP case what `parkstack info` reports of it."""
    if scenario.endswith(".json"):
        return json.loads((SCENARIOS / scenario).read_text())["car"]
    info = subprocess.run([BINARY, "info", str(SCENARIOS / scenario)], capture_output=True, text=True, check=True).stdout
    m = re.search(r"length ([\d.]+) m, width ([\d.]+) m, wheelbase ([\d.]+) m, rear overhang ([\d.]+) m", info)
    return {"length": float(m[1]), "width": float(m[2]), "wheelbase": float(m[3]), "rear_overhang": float(m[4])}


@pytest.mark.parametrize("scenario,agents_file,expect,say", cases())
def test_outcome_and_independent_contacts(scenario, agents_file, expect, say):
    with tempfile.TemporaryDirectory() as out:
        args = [BINARY, "run", str(SCENARIOS / scenario), "--out", out]
        if agents_file:
            args += ["--agents", str(SCENARIOS / agents_file)]
        run = subprocess.run(args, capture_output=True, text=True, timeout=600)
        assert run.returncode == (0 if expect == "PASS" else 1), run.stdout + run.stderr
        verdict = json.loads(pathlib.Path(out, "verdict.json").read_text())
        if say:
            assert any(say in r for r in verdict["reasons"]), verdict["reasons"]
        source = SCENARIOS / (agents_file or scenario)
        agents = json.loads(source.read_text())["agents"]
        found = agent_oracle.check(car_of(scenario), agents, pathlib.Path(out, "trace.csv"))
        for mine, theirs in zip(found, verdict["agents"]):
            assert mine["name"] == theirs["name"]
            assert (mine["start_s"] is None) == (theirs["start_s"] is None)
            if mine["start_s"] is not None and mine["start_s"] <= verdict["duration_s"]:
                assert mine["start_s"] == pytest.approx(theirs["start_s"], abs=1e-9)
            # Box2D measures in floats: a millimetre.
            if math.isfinite(mine["min_distance_m"]):
                assert mine["min_distance_m"] == pytest.approx(theirs["min_distance_m"], abs=2e-3), mine["name"]
            touched = mine["contact_t"] is not None
            assert touched == theirs["contact"], (mine, theirs)
            if touched:
                assert mine["contact_t"] == pytest.approx(verdict["contact_time_s"], abs=0.011)
