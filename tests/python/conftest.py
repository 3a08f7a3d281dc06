"""Shared fixtures: the source tree, the CLI binary, a temporary folder, and the CLI run as a user would."""
import json
import os
import pathlib
import subprocess
import tempfile

import pytest

SOURCE = pathlib.Path(os.environ.get("PARKSTACK_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
BINARY = os.environ.get("PARKSTACK_BINARY", str(SOURCE / "build/release/apps/parkstack"))
PAPER = str(SOURCE / "scenarios/paper/parallel_no_obstacle.json")
# Fields that measure time or the machine: they differ between any two runs.
TIMING = {"time_to_first_path_s", "elapsed_s", "provenance"}


def cli(*args, check=True):
    """Runs the parkstack binary; returns the completed process."""
    done = subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True)
    if check and done.returncode not in (0, 1):
        raise AssertionError(f"parkstack {' '.join(map(str, args))}: exit {done.returncode}: {done.stderr}")
    return done


def without_timing(document):
    return {k: v for k, v in document.items() if k not in TIMING}


def read_json(path):
    with open(path) as f:
        return json.load(f)


@pytest.fixture
def tmp_path():
    """A temporary folder removed after the test (pytest's own keeps its last three runs)."""
    with tempfile.TemporaryDirectory(prefix="parkstack_pytest_") as folder:
        yield pathlib.Path(folder)


@pytest.fixture
def paper():
    import parkstack
    return parkstack.load_scenario(PAPER)
