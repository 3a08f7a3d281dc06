#!/usr/bin/env python3
"""experiments/paper/run's plan of work, checked without running it (--dry-run):
every bench names an experiment file that exists and, with --only and --scenarios,
configurations and scenarios that file has; each mode covers every file; nothing is
written; docs/img is touched only with --update-docs; bad usage exits 2 with a
one-line message. Usage: paper_run_test.py SOURCE_DIR"""
import json, os, subprocess, sys, tempfile

src = sys.argv[1]
script = os.path.join(src, "experiments/paper/run")
files = set(subprocess.run([sys.executable, os.path.join(src, "experiments/paper/make_experiments.py"), "--names"],
                           check=True, capture_output=True, text=True).stdout.split())


def dry(*args):
    return subprocess.run([script, *args, "--dry-run"], capture_output=True, text=True)


def scenario_names(experiment):
    names = set()
    for s in experiment["scenarios"]:
        names.add(s["generator"] if isinstance(s, dict) else os.path.splitext(os.path.basename(s))[0])
    return names


with tempfile.TemporaryDirectory() as tmp:
    out = os.path.join(tmp, "paper")
    for mode in ("quick", "full"):
        r = dry(mode, out)
        assert r.returncode == 0, (mode, r.stderr)
        lines = r.stdout.splitlines()
        benched = set()
        for line in lines:
            words = line.split()
            if len(words) < 3 or words[1] != "bench" or not words[2].startswith("experiments/"):
                continue
            path = os.path.join(src, words[2])
            assert os.path.exists(path), line
            experiment = json.load(open(path))
            name = os.path.splitext(os.path.basename(path))[0]
            benched.add(name)
            assert f"--results {out}/{name}.jsonl" in line, line
            if "--only" in words:
                configurations = {c["name"] for c in experiment["configurations"]}
                for c in words[words.index("--only") + 1].split(","):
                    assert c in configurations, (line, c)
            if "--scenarios" in words:
                for s in words[words.index("--scenarios") + 1].split(","):
                    assert s in scenario_names(experiment), (line, s)
        assert benched == files, (mode, benched)
        for f in files:
            assert f"bench report {out}/{f}.jsonl -o {out}/{f}_report" in r.stdout, (mode, f)
        assert lines[-1] == f"figures {out}/img", lines[-1]
        assert not os.path.exists(out), "a dry run writes nothing"
    with_docs = dry("quick", out, "--update-docs")
    assert with_docs.returncode == 0 and with_docs.stdout.splitlines()[-1] == "figures docs/img", with_docs.stdout
    for args, message in ((["fast"], "mode must be quick or full, got 'fast'"),
                          (["--bogus"], "unknown option '--bogus'"),
                          (["quick", out, "extra"], "one mode and one OUT at most")):
        r = subprocess.run([script, *args], capture_output=True, text=True)
        assert r.returncode == 2 and message in r.stderr and r.stderr.count("\n") == 1, (args, r.returncode, r.stderr)
print("paper_run_test: the plan of work of quick and full checks out")
