"""The Python bindings against the CLI: the same scenario, options and seed give
the identical path, verdict and trace; errors are the CLI's one-line messages."""
import concurrent.futures
import json
import os
import subprocess
import sys
import threading

import numpy as np
import pytest

import parkstack
from conftest import PAPER, SOURCE, cli, read_json, without_timing

TPCAP = str(SOURCE / "scenarios/tpcap/Case1.csv")


def trace_csv(path):
    return np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)


def test_load_scenario_gives_the_files_poses_and_seed(paper):
    document = read_json(PAPER)
    assert paper.name == "parallel_no_obstacle"
    assert paper.source == PAPER
    for pose, key in ((paper.init, "init"), (paper.goal, "goal")):
        assert pose == (document[key]["x"], document[key]["y"], document[key]["heading"])
    assert paper.seed == document.get("seed", 1)
    assert len(paper.sha256) == 64
    # The configuration the file implies, as plan.json's `config` writes it.
    config = json.loads(paper.config_json())
    assert config["seed"] == paper.seed and config["controller"]["lookahead_min_m"] == 0.4


def test_a_tpcap_case_keeps_its_own_coordinates():
    case = parkstack.load_scenario(TPCAP)
    info = cli("info", TPCAP).stdout
    assert case.name in info
    # The loader recentres on the initial pose; what Python sees is the file's own frame.
    with open(TPCAP) as f:
        x0, y0 = (float(v) for v in f.readline().split(",")[:2])
    assert case.init[0] == pytest.approx(x0) and case.init[1] == pytest.approx(y0)


def test_with_poses_replaces_init_and_goal_in_the_files_frame(tmp_path):
    case = parkstack.load_scenario(TPCAP)  # recentred inside: the poses given and read are the file's
    a, b = case.goal, case.init
    swapped = case.with_poses(a, b)
    assert swapped.init == pytest.approx(a) and swapped.goal == pytest.approx(b)
    assert case.init != swapped.init  # the original is unchanged
    assert swapped.source.endswith("(init and goal replaced)")
    # As a file with those poses: the same plan.
    document = read_json(PAPER)
    paper = parkstack.load_scenario(PAPER)
    init = (document["init"]["x"] + 0.5, document["init"]["y"], document["init"]["heading"])
    document["init"] = {"x": init[0], "y": init[1], "heading": init[2]}
    (tmp_path / "moved.json").write_text(json.dumps(document))
    moved = parkstack.plan(paper.with_poses(init, paper.goal), seed=3, max_iterations=20000)
    as_file = parkstack.plan(parkstack.load_scenario(tmp_path / "moved.json"), seed=3, max_iterations=20000)
    assert moved.path.tolist() == as_file.path.tolist()
    with pytest.raises(parkstack.InputError, match=r"Scenario.with_poses\(\): goal: not a finite pose"):
        case.with_poses(a, (0.0, float("nan"), 0.0))
    with pytest.raises(parkstack.InputError, match=r"init: \(x, y, heading\) expected"):
        case.with_poses((1.0, 2.0), b)


def test_plan_equals_the_clis_plan_json(paper, tmp_path):
    cli("plan", PAPER, "--iterations", 20000, "--seed", 3, "-o", tmp_path / "plan.json")
    expected = read_json(tmp_path / "plan.json")
    p = parkstack.plan(paper, seed=3, max_iterations=20000)
    assert p.found and p.failure is None
    assert without_timing(p.to_dict()) == without_timing(expected)
    assert p.path[:, :4].tolist() == expected["path"]
    assert p.path[:, 4].tolist() == expected["curvature"]
    assert p.path_before_opt[:, :4].tolist() == expected["path_before_opt"]
    assert p.cost_m == expected["cost_m"] and p["cusps"] == expected["cusps"]
    assert p.provenance["scenario_sha256"] == paper.sha256


def test_plan_options_reach_the_planner(paper, tmp_path):
    cli("plan", PAPER, "--iterations", 20000, "--seed", 4, "--nn", "reeds_shepp_same_heading", "--opt", "smart",
        "--node-spacing", 0.3, "-o", tmp_path / "plan.json")
    expected = read_json(tmp_path / "plan.json")
    p = parkstack.plan(paper, seed=4, max_iterations=20000, nn="reeds_shepp_same_heading", opt="smart", node_spacing_m=0.3)
    assert without_timing(p.to_dict()) == without_timing(expected)
    assert p.config["planner"]["nn"] == "reeds_shepp_same_heading"


def test_hybrid_astar_options_reach_the_planner(paper, tmp_path):
    cli("plan", PAPER, "--planner", "hybrid-astar", "--cell-size", 0.2, "--from-tighter-end", "false",
        "-o", tmp_path / "plan.json")
    expected = read_json(tmp_path / "plan.json")
    p = parkstack.plan(paper, planner="hybrid-astar", cell_size_m=0.2, from_tighter_end=False)
    assert without_timing(p.to_dict()) == without_timing(expected)
    assert p.config["planner"]["cell_size_m"] == 0.2 and p.config["planner"]["from_tighter_end"] is False
    with pytest.raises(parkstack.InputError, match=r"/planner/cell_size_m: applies to planner hybrid-astar or portfolio only"):
        parkstack.plan(paper, cell_size_m=0.2)


def test_every_planner_setting_is_a_keyword_in_the_docstrings(paper):
    # The keys the committed schema lists (a C++ test holds it to the table) are Python's keywords.
    schema = json.loads((SOURCE / "runner/experiment.schema.json").read_text())
    keys = set(schema["properties"]["configurations"]["items"]["properties"]["planner"]["properties"]) - {"quality"}
    assert {s["key"] for s in parkstack.PLANNER_SETTINGS} == keys
    for setting in parkstack.PLANNER_SETTINGS:
        key = setting["key"]
        for entry in (parkstack, parkstack.plan, parkstack.run, parkstack.execute):
            assert f"    {key}: " in entry.__doc__, (key, entry)
        # Each is taken, with its default, with a planner it applies to.
        default = setting["default"]
        value = default if setting["type"] == "name" else None if default == "none" else json.loads(default)
        planner = "arrt" if setting["applies_to"] == "every planner" else setting["applies_to"].split(", ")[0]
        options = {"planner": planner, "max_iterations": 1, key: value}
        assert parkstack.plan(paper, seed=1, **options).status in ("found", "timeout", "no_path"), key


def test_a_failed_plan_says_why(paper):
    p = parkstack.plan(paper, seed=1, max_iterations=5)
    assert not p.found and p.status == "timeout" and p.path.shape == (0, 5)
    assert p.failure.startswith("no path within 5 iterations")
    r = parkstack.run(paper, seed=1, max_iterations=5, quality=False)  # the quality mode's Hybrid A* stage would find it
    assert not r.passed and not r.driven and r.trace.shape == (0, len(parkstack.TRACE_COLUMNS))
    assert r.plan.failure.startswith("no path within 5 iterations")
    assert r.reasons[0].startswith("no path: ")


def test_run_equals_the_clis_verdict_and_trace(paper, tmp_path):
    cli("run", PAPER, "--iterations", 20000, "--seed", 3, "--noise-position", 0.01, "--delay", 0.05,
        "--out", tmp_path)
    verdict = read_json(tmp_path / "verdict.json")
    r = parkstack.run(paper, seed=3, max_iterations=20000, position_noise_m=0.01, actuation_delay_s=0.05)
    assert without_timing(r.to_dict()) == without_timing(verdict)
    assert r.passed == verdict["pass"] and r["pass"] == verdict["pass"]
    cli_plan = without_timing(read_json(tmp_path / "plan.json"))
    del cli_plan["tree"]  # `run --out` records the tree for its pictures
    assert without_timing(r.plan.to_dict()) == cli_plan
    # trace.csv holds 10 significant digits; the array holds the doubles.
    expected = trace_csv(tmp_path / "trace.csv")
    assert r.trace.shape == expected.shape
    np.testing.assert_allclose(r.trace, expected, rtol=1e-9, atol=1e-9)
    assert parkstack.TRACE_COLUMNS == ("t", "x", "y", "heading", "speed", "steer", "gear", "clearance", "contact",
                                       "steer_cmd", "cross_track", "heading_error", "replans")


def test_report_writes_the_clis_report(paper, tmp_path):
    small = ("--width", 320, "--height", 240, "--fps", 5)
    cli("run", PAPER, "--iterations", 20000, "--seed", 3, "--report", tmp_path / "cli", *small)
    r = parkstack.run(paper, seed=3, max_iterations=20000, tree=True)
    index = parkstack.report(r, tmp_path / "py", width=320, height=240, fps=5)
    assert index == str(tmp_path / "py" / "index.html")
    made = lambda d: sorted(str(p.relative_to(d)) for p in d.rglob("*"))
    assert made(tmp_path / "py") == made(tmp_path / "cli")
    for name in ("plan.json", "verdict.json"):
        assert without_timing(read_json(tmp_path / "py" / name)) == without_timing(read_json(tmp_path / "cli" / name))
    assert (tmp_path / "py/trace.csv").read_bytes() == (tmp_path / "cli/trace.csv").read_bytes()
    page = (tmp_path / "py/index.html").read_text()
    assert "PASS" in page and "run.mp4" in page and "parkstack.run() from Python" in page
    assert (tmp_path / "py/run.mp4").stat().st_size > 0


def test_report_rejects_what_the_video_cannot_take(paper, tmp_path):
    r = parkstack.run(paper, seed=3, max_iterations=20000)
    with pytest.raises(parkstack.InputError, match=r"^parkstack.report\(\): width/height: yuv420p video needs an even"):
        parkstack.report(r, tmp_path, width=321)
    with pytest.raises(parkstack.InputError, match=r"^parkstack.report\(\): fps: must be from 1 to 120, got 0"):
        parkstack.report(r, tmp_path, fps=0)
    with pytest.raises(parkstack.InputError, match=r"^parkstack.report\(\): backend: must be osmesa or egl"):
        parkstack.report(r, tmp_path, backend="vulkan")
    with pytest.raises(parkstack.InputError, match=r"result: must be a RunResult"):
        parkstack.report(parkstack.plan(paper, seed=3), tmp_path)
    assert list(tmp_path.iterdir()) == []  # checked before anything is written


def test_run_plans_in_the_quality_mode_as_the_cli_does_and_quality_false_is_paper_mode(paper, tmp_path):
    default = parkstack.run(paper, seed=2, max_iterations=1)
    assert default.plan.to_dict()["config"]["planner"]["refine_iterations"] == 5000
    assert parkstack.plan(paper, seed=2, max_iterations=1).to_dict()["config"]["planner"]["refine_iterations"] == 0
    cli("run", PAPER, "--iterations", 20000, "--seed", 4, "--paper-mode", "--out", tmp_path)
    r = parkstack.run(paper, seed=4, max_iterations=20000, quality=False)
    assert r.plan.to_dict()["config"]["planner"]["refine_iterations"] == 0
    assert without_timing(r.to_dict()) == without_timing(read_json(tmp_path / "verdict.json"))


def test_execute_a_plan_equals_run_with_plan(paper, tmp_path):
    cli("plan", PAPER, "--iterations", 20000, "--seed", 5, "-o", tmp_path / "plan.json")
    cli("run", PAPER, "--plan", tmp_path / "plan.json", "--out", tmp_path / "run")
    verdict = read_json(tmp_path / "run/verdict.json")
    p = parkstack.plan(paper, seed=5, max_iterations=20000)
    r = parkstack.execute(paper, p)
    expected = without_timing(verdict)
    assert without_timing(r.to_dict()) == expected
    assert r.plan is None and r.plan_source == "file"
    np.testing.assert_allclose(r.trace, trace_csv(tmp_path / "run/trace.csv"), rtol=1e-9, atol=1e-9)


def test_execute_poses_equals_run_with_a_csv_plan(paper, tmp_path):
    p = parkstack.plan(paper, seed=6, max_iterations=20000)
    poses = p.path[:, :3]
    np.savetxt(tmp_path / "plan.csv", poses, delimiter=",", header="x,y,heading", comments="", fmt="%.17g")
    cli("run", PAPER, "--plan", tmp_path / "plan.csv", "--strict", "--out", tmp_path / "run")
    r = parkstack.execute(paper, poses, strict=True)
    assert without_timing(r.to_dict()) == without_timing(read_json(tmp_path / "run/verdict.json"))


def test_scenario_from_python_values_plans_as_its_file_does(paper):
    document = read_json(PAPER)
    built = parkstack.scenario(document)
    assert built.name == paper.name and built.source == "parkstack.scenario()"
    a = parkstack.plan(built, seed=3, max_iterations=20000)
    b = parkstack.plan(paper, seed=3, max_iterations=20000)
    assert a.path.tolist() == b.path.tolist()
    moved = parkstack.scenario(document, name="renamed")
    assert moved.name == "renamed"


def test_bad_input_raises_the_clis_one_line_messages(paper, tmp_path):
    with pytest.raises(parkstack.InputError, match=r"^parkstack\.plan\(\): /planner/nn: unknown name \(known: "):
        parkstack.plan(paper, nn="nearest")
    with pytest.raises(ValueError, match=r"^parkstack\.run\(\): /controller/lookahead_min_m: must be in \(0, 20\] m, got -1$"):
        parkstack.run(paper, lookahead_min_m=-1)
    with pytest.raises(parkstack.InputError, match=r"^parkstack\.run\(\): /planner/no_such_option: "):
        parkstack.run(paper, no_such_option=1)
    with pytest.raises(parkstack.InputError, match=r"^parkstack\.execute\(\): path: must be an array of shape"):
        parkstack.execute(paper, np.zeros((4, 2)))
    with pytest.raises(parkstack.InputError, match=r"^parkstack\.execute\(\): path row 1: direction must be 1 or -1$"):
        parkstack.execute(paper, np.array([[0, 0, 0, 1], [1, 0, 0, 0.5]]))
    missing = tmp_path / "missing.json"
    expected = cli("validate", missing, check=False).stderr.strip().removeprefix("parkstack: ")  # the CLI names itself
    with pytest.raises(parkstack.InputError) as error:
        parkstack.load_scenario(missing)
    assert str(error.value) == expected
    document = read_json(PAPER)
    document["car"]["wheelbase_m"] = -1
    with pytest.raises(parkstack.InputError, match=r"^parkstack\.scenario\(\): /car/wheelbase_m: "):
        parkstack.scenario(document)
    # A seed that is no seed is the package's InputError, not a binding's TypeError.
    for seed in (-1, 2**64, 1.5, "3", True):
        with pytest.raises(parkstack.InputError, match=r"^parkstack\.plan\(\): seed: must be a whole number from 0 to "):
            parkstack.plan(paper, seed=seed, max_iterations=5)
    with pytest.raises(parkstack.InputError, match=r"^parkstack\.run\(\): seed: "):
        parkstack.run(paper, seed=-1)


def test_without_numpy_the_import_says_so(tmp_path):
    # A numpy that cannot be imported, ahead of the real one on the path.
    (tmp_path / "numpy").mkdir()
    (tmp_path / "numpy" / "__init__.py").write_text("raise ImportError('no numpy here')\n")
    path = os.pathsep.join([str(tmp_path), os.environ.get("PYTHONPATH", "")])
    done = subprocess.run([sys.executable, "-c", "import parkstack"], capture_output=True, text=True,
                          env={**os.environ, "PYTHONPATH": path})
    assert done.returncode != 0
    assert "ImportError: parkstack needs numpy: paths and traces are numpy arrays" in done.stderr, done.stderr


def test_a_thread_pool_gives_the_sequential_results(paper):
    seeds = [1, 2, 3, 4]
    sequential = [parkstack.run(paper, seed=s, max_iterations=20000) for s in seeds]
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        parallel = list(pool.map(lambda s: parkstack.run(paper, seed=s, max_iterations=20000), seeds))
    for a, b in zip(sequential, parallel):
        assert without_timing(a.to_dict()) == without_timing(b.to_dict())
        assert np.array_equal(a.trace, b.trace)


def test_the_gil_is_released_while_planning(paper):
    # While one thread plans (an unreachable iteration budget: 300,000 iterations
    # without stopping at a path), this thread must be able to run Python. If
    # the plan held the GIL, the loop below could not start before it returned.
    started = threading.Event()
    result = {}

    def long_plan():
        started.set()
        result["plan"] = parkstack.plan(paper, seed=1, max_iterations=300000, anytime=True, time_budget_s=300)

    worker = threading.Thread(target=long_plan)
    worker.start()
    started.wait()
    worker.join(timeout=0.2)  # lets the worker enter the planner
    sum(1 for _ in range(100000))  # Python bytecode on this thread, while the plan runs
    alive_after_python_ran = worker.is_alive()
    worker.join()
    assert alive_after_python_ran, "the main thread ran only after the plan finished: the GIL was held"
    assert result["plan"].iterations == 300000


def test_version_matches_the_cli():
    assert cli("--version").stdout.strip() == "parkstack " + parkstack.__version__


def test_the_example_sweep_draws_its_plot(tmp_path):
    import subprocess
    import sys
    out = tmp_path / "sweep.png"
    done = subprocess.run([sys.executable, str(SOURCE / "examples/python/sweep_noise.py"), PAPER, "--noise", "0,0.02",
                           "--seeds", "2", "--iterations", "3000", "--jobs", "2", "--out", str(out)],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "noise  0.0 cm: pass" in done.stdout and "noise  2.0 cm: pass" in done.stdout
    with open(out, "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"
