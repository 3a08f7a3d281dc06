#!/usr/bin/env bash
# docs/experiments.md's generated tables against the committed results, and those
# results against their own runs. Usage: docs_test.sh SOURCE_DIR
set -euo pipefail
cd "$1"
/usr/bin/python3 experiments/paper/make_experiments.py --check
/usr/bin/python3 experiments/paper/summarize.py --check
/usr/bin/python3 experiments/paper/calibrate.py check
/usr/bin/python3 experiments/paper/tables.py --check docs/experiments.md
