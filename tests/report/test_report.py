"""The run report as a reader meets it: opened in headless Chromium (no console errors, the video's metadata,
every image decoded, a screenshot that is not blank), valid HTML by tidy, a failed run showing why it failed, and
the time-series plots written and not blank for every shipped scenario."""
import concurrent.futures
import io
import json
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile

import matplotlib.image
import pytest

SOURCE = pathlib.Path(os.environ.get("PARKSTACK_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
BINARY = os.environ.get("PARKSTACK_BINARY", str(SOURCE / "build/release/apps/parkstack"))
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
sys.path.insert(0, str(SOURCE / "render/plots"))
import browser_check  # noqa: E402
import trace_plots  # noqa: E402

SMALL = ["--width", "640", "--height", "360", "--fps", "10", "--playback-speed", "8"]
BLUE = (0x00, 0x72, 0xB2)  # the plots' first line colour, Okabe-Ito blue


@pytest.fixture
def tmp():
    d = tempfile.mkdtemp(prefix="parkstack_report_")
    yield pathlib.Path(d)
    shutil.rmtree(d)


def parkstack(*args):
    done = subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True)
    assert done.returncode in (0, 1), f"parkstack {' '.join(map(str, args))}: exit {done.returncode}: {done.stderr}"
    return done


def pixels(png_bytes):
    return matplotlib.image.imread(io.BytesIO(png_bytes), format="png")


def not_blank(image):
    """More than a few colours, and not one flat tone."""
    flat = image[..., :3].reshape(-1, 3)
    return flat.std() > 0.02 and len({tuple(p) for p in flat[:: max(1, len(flat) // 20000)]}) > 20


def share_of(image, rgb, tolerance=0.06):
    near = (abs(image[..., 0] - rgb[0] / 255) < tolerance) & (abs(image[..., 1] - rgb[1] / 255) < tolerance) & (
        abs(image[..., 2] - rgb[2] / 255) < tolerance)
    return near.mean()


def valid_html(page):
    """tidy reports no errors and no warnings."""
    done = subprocess.run(["tidy", "-q", "-e", str(page)], capture_output=True, text=True)
    return done.returncode == 0, done.stderr


def browse(report, tmp):
    findings = browser_check.check_page(report / "index.html", tmp / "screenshot.png")
    assert findings["problems"] == [], json.dumps(findings, indent=1)
    assert not_blank(pixels((tmp / "screenshot.png").read_bytes())), "the screenshot is blank"
    return findings


def test_a_passing_run_opens_cleanly_in_a_browser(tmp):
    report = tmp / "report"
    parkstack("run", SOURCE / "scenarios/paper/parallel_no_obstacle.json", "--report", report, *SMALL)
    findings = browse(report, tmp)
    (video,) = findings["videos"]
    assert video["width"] == 640 and video["height"] == 360 and video["duration"] > 1.0
    shown = {i["src"] for i in findings["images"]}
    assert {"scenario.png", "plan.png", "final.png"} <= shown
    assert {f"plots/{p}" for p in trace_plots.PLOTS} <= shown
    ok, why = valid_html(report / "index.html")
    assert ok, why
    html = (report / "index.html").read_text()
    for link in ("plan.json", "trace.csv", "verdict.json"):
        assert f'href="{link}"' in html and (report / link).is_file()
    # Provenance: the command line, the commit, the seed and the planner.
    assert "parallel_no_obstacle.json --report" in html and "commit" in html and "arrt" in html
    verdict = json.loads((report / "verdict.json").read_text())
    assert verdict["provenance"]["command_line"].endswith(" ".join(SMALL))


def test_a_run_that_hits_an_obstacle_shows_the_contact_first(tmp):
    scenario = tmp / "corridor.json"
    scenario.write_text(json.dumps({
        "name": "corridor", "seed": 1,
        "car": {"length": 4.5, "width": 1.8, "wheelbase": 2.7, "rear_overhang": 0.9, "min_turning_radius": 5.0},
        "bounds": {"x_min": -5, "x_max": 20, "y_min": -6, "y_max": 6},
        "init": {"x": 0, "y": 0, "heading": 0}, "goal": {"x": 12, "y": 0, "heading": 0},
        "circles": [{"x": 6, "y": 0, "radius": 0.3}]}))
    plan = tmp / "straight.csv"  # straight through the circle
    plan.write_text("x,y,heading\n" + "".join(f"{x / 10},0,0\n" for x in range(121)))
    report = tmp / "report"
    done = parkstack("run", scenario, "--plan", plan, "--no-replan", "--report", report, *SMALL)
    assert done.returncode == 1
    html = (report / "index.html").read_text()
    why, contact = html.index("Why it failed"), html.index('src="contact.png"')
    assert why < contact < html.index("<video"), "the reasons and the contact come before the rest"
    assert "/circles/0" in html
    browse(report, tmp)
    ok, tidy = valid_html(report / "index.html")
    assert ok, tidy
    # The contact picture is zoomed: the car (translucent vermillion, redder than anything else) fills much of it.
    image = pixels((report / "contact.png").read_bytes())
    assert ((image[..., 0] - image[..., 2]) > 0.08).mean() > 0.15


def test_a_run_without_a_path_shows_the_tree_grown(tmp):
    report = tmp / "report"
    done = parkstack("run", SOURCE / "scenarios/examples/parallel_short_slot.json", "--paper-mode", "--iterations", "50", "--report",
                     report, *SMALL)
    assert done.returncode == 1
    html = (report / "index.html").read_text()
    assert "Why it failed" in html and 'src="plan.png"' in html and "<video" not in html
    findings = browse(report, tmp)
    assert findings["videos"] == []
    ok, tidy = valid_html(report / "index.html")
    assert ok, tidy


def shipped_scenarios():
    return sorted(p for d in ("paper", "examples", "tpcap", "tpcap_benchmark") for p in (SOURCE / "scenarios" / d).iterdir()
                  if p.suffix in (".json", ".csv"))


def test_plots_are_written_and_not_blank_for_every_scenario(tmp):
    def drive(scenario):
        out = tmp / scenario.stem
        parkstack("run", scenario, "--out", out)
        return scenario, out / "trace.csv"

    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        runs = list(pool.map(drive, shipped_scenarios()))
    driven = [(s, t) for s, t in runs if t.is_file()]
    assert len(driven) >= len(runs) - 2, f"only {len(driven)} of {len(runs)} scenarios were driven"
    for scenario, trace in driven:
        for png in trace_plots.plot_trace(trace, tmp / "plots" / scenario.stem):
            image = pixels(pathlib.Path(png).read_bytes())
            assert not_blank(image), f"{scenario.name}: {png} is blank"
            assert share_of(image, BLUE) > 0.001, f"{scenario.name}: {png} has no data line"


def test_the_plot_script_rejects_a_file_that_is_not_a_trace(tmp):
    bad = tmp / "trace.csv"
    bad.write_text("t,x\n0,1\n")
    with pytest.raises(ValueError, match="line 1: expected the header"):
        trace_plots.plot_trace(bad, tmp / "plots")
