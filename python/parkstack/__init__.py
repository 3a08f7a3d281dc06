"""parkstack from Python: load or build a scenario, plan, run in closed loop, execute a plan.

    import parkstack
    s = parkstack.load_scenario("scenarios/paper/parallel_no_obstacle.json")
    p = parkstack.plan(s, seed=3, nn="euclidean", max_iterations=20000)
    r = parkstack.run(s, seed=3, position_noise_m=0.02, tree=True)
    print(p.status, p.cost_m, r.passed, r.reasons, r.trace[-1])
    parkstack.report(r, "report")  # report/index.html, as `parkstack run --report report`

Options are keyword arguments named as in an experiment file (runner/README.md):
the planner's keys (PLANNER_SETTINGS below, from the planner's one settings table, and
quality=True/False for the quality mode's preset) and every key of `parkstack params`
(lookahead_min_m, position_noise_m, dt_s, ...), plus `seed`.
Results carry the fields of plan.json and verdict.json as attributes (`pass` is
`passed`, a Python keyword); paths and traces are numpy arrays in the scenario
file's coordinates (PATH_COLUMNS, TRACE_COLUMNS). Bad input raises
parkstack.InputError (a ValueError) with the CLI's one-line message. The GIL is
released while planning and driving: a thread pool runs runs in parallel.
"""
import json as _json
import numbers as _numbers
import os as _os

try:
    import numpy as _numpy  # noqa: F401  (paths and traces are numpy arrays)
except ImportError as _missing:
    raise ImportError("parkstack needs numpy: paths and traces are numpy arrays "
                      "(Debian: apt-get install python3-numpy; scripts/install-deps installs it)") from _missing

from . import _parkstack
from ._parkstack import EnvironmentError, InputError, Scenario  # noqa: F401  (re-exported)

__all__ = ["load_scenario", "scenario", "plan", "run", "execute", "report", "PlanResult", "RunResult", "Scenario",
           "InputError", "EnvironmentError", "PATH_COLUMNS", "TRACE_COLUMNS", "PLANNER_SETTINGS", "__version__"]

__version__ = _parkstack.version()
PATH_COLUMNS = ("x", "y", "heading", "direction", "curvature")
TRACE_COLUMNS = tuple(_parkstack.trace_columns.split(","))
_SECTION_OF = _parkstack.parameter_sections()  # closed-loop key -> its section; other keys are the planner's
PLANNER_SETTINGS = tuple(_parkstack.planner_settings())  # key, doc, unit, type, range, applies_to, default


def _planner_keywords_doc():
    lines = []
    for s in PLANNER_SETTINGS:
        unit = f"{s['unit']}; " if s["unit"] else ""
        lines.append(f"    {s['key']}: {s['doc']} [{unit}{s['range']}; {s['applies_to']}; default {s['default']}]")
    return "\n".join(lines)


__doc__ += "\nPlanner keywords:\n" + _planner_keywords_doc() + "\n"


class _Fields:
    """A JSON document's fields as attributes; `to_dict()` gives the document."""

    def __init__(self, document):
        self._document = document
        for key, value in document.items():
            setattr(self, "passed" if key == "pass" else key, value)

    def __getitem__(self, key):
        return self._document[key]

    def to_dict(self):
        return _json.loads(_json.dumps(self._document))

    def __repr__(self):
        shown = {k: v for k, v in self._document.items() if not isinstance(v, (list, dict))}
        return f"{type(self).__name__}({shown})"


class PlanResult(_Fields):
    """plan.json's fields; `path` and `path_before_opt` as (N, 5) arrays (PATH_COLUMNS)."""

    def __init__(self, out):
        super().__init__(_json.loads(out["plan_json"]))
        self.path = out["path"]
        self.path_before_opt = out["path_before_opt"]
        self.found = self.status == "found"
        self.failure = out["failure"] or None  # e.g. "no path within 25000 iterations (6.1 s)"


class RunResult(_Fields):
    """verdict.json's fields; `trace` as an (N, 13) array (TRACE_COLUMNS); `plan` a PlanResult when planned."""

    def __init__(self, out):
        super().__init__(_json.loads(out["verdict_json"]))
        self.trace = out["trace"]
        self.plan = PlanResult(out) if "plan_json" in out else None
        self._run = out["run"]  # the C++ result, which report() draws


def load_scenario(path):
    """A scenario file: our JSON format or a TPCAP case (.csv), checked as the CLI checks it."""
    return _parkstack.load_scenario(_os.fspath(path))


def scenario(values=None, **fields):
    """A scenario from Python values in our JSON format (scenarios/README.md): a dict, keywords, or both."""
    document = {**(values or {}), **fields}
    return _parkstack.parse_scenario(_json.dumps(document), "parkstack.scenario()")


def _options(options, planner_only=False):
    config = {}
    for key, value in options.items():
        section = "planner" if planner_only else _SECTION_OF.get(key, "planner")
        config.setdefault(section, {})[key] = value
    return _json.dumps(config)


def _seed(seed, where):
    """The seed as the C++ side takes it (a whole number from 0 to 2^64 - 1), or InputError."""
    if seed is None:
        return None
    if isinstance(seed, bool) or not isinstance(seed, _numbers.Integral) or not 0 <= seed < 2**64:
        raise InputError(f"{where}: seed: must be a whole number from 0 to 18446744073709551615, got {seed!r}")
    return int(seed)


def plan(scenario, seed=None, tree=False, **options):
    """Plans from the scenario's init to its goal (as `parkstack plan`); returns a PlanResult.
    tree=True keeps the planner's tree in plan.json (as `--tree`)."""
    return PlanResult(_parkstack.plan(scenario, _options(options, planner_only=True), _seed(seed, "parkstack.plan()"),
                                      bool(tree)))


def run(scenario, seed=None, tree=False, **config):
    """Plans, checks and drives in closed loop (as `parkstack run`); returns a RunResult. Like
    `parkstack run`, it plans in the quality mode when the planner is arrt (quality=False is the
    paper's mode, `--paper-mode`), by the closed loop's deterministic budget unless max_iterations
    or time_budget_s say otherwise. tree=True keeps the planner's tree for report() to draw
    (`parkstack run --report` always keeps it); it changes no plan."""
    return RunResult(_parkstack.run(scenario, _options(config), _seed(seed, "parkstack.run()"), bool(tree)))


def execute(scenario, path, seed=None, strict=False, **config):
    """Checks and drives a given path (as `parkstack run --plan`): an (N, 3), (N, 4) or (N, 5)
    array of x, y, heading[, direction[, curvature]] in the scenario file's coordinates (without
    curvatures they are estimated, as for a CSV plan), or a PlanResult."""
    if isinstance(path, PlanResult):
        path = path.path
    return RunResult(_parkstack.execute(scenario, path, _options(config), _seed(seed, "parkstack.execute()"), strict))


def report(result, directory, width=1280, height=720, fps=30.0, playback_speed=2.0, grid=False, backend="osmesa"):
    """Writes a RunResult's HTML report into `directory` (made if missing), as `parkstack run --report`
    does: the verdict and why, the video, the pictures, the trace plots, the metrics, the provenance,
    plan.json, trace.csv and verdict.json. Returns the path of its index.html. Rendered off-screen
    (OSMesa, or backend="egl"); width and height even, in pixels; fps in 1/s; playback_speed
    simulated seconds per video second."""
    if not isinstance(result, RunResult):
        raise InputError(f"parkstack.report(): result: must be a RunResult (from run() or execute()), got {type(result).__name__}")
    return _parkstack.report(result._run, _os.fspath(directory), int(width), int(height), float(fps),
                             float(playback_speed), bool(grid), str(backend))


# The planner's keywords in each entry point's own help, from the same table as the CLI's flags.
for _entry in (plan, run, execute):
    _entry.__doc__ += "\n\nPlanner keywords (and quality=True/False):\n" + _planner_keywords_doc()
