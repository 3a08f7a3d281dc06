#!/usr/bin/env bash
# `cmake --install` into a fresh temporary prefix, then used as a new user
# would (use_prefix.sh).  install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build="$1" source="$2"
work=$(mktemp -d "${TMPDIR:-/tmp}/parkstack_install_XXXXXX")
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
# The binary, the libraries and the Python module find each other by relative RPATHs.
"$work/prefix/bin/parkstack" --version
"$(dirname "$0")/use_prefix.sh" "$work/prefix" "$source" "$work"
# The installed binary's bench report runs the installed report script (marked here).
scenario="$work/prefix/share/parkstack/scenarios/paper/parallel_no_obstacle.json"
"$work/prefix/bin/parkstack" bench "$scenario" --runs 2 --iterations 3000 --quiet --results "$work/r.jsonl" > /dev/null || [ $? -eq 1 ]
echo 'open(sys.argv[2] + "/made-by-the-installed-script", "w").close()' >> "$work/prefix/share/parkstack/report.py"
"$work/prefix/bin/parkstack" bench report "$work/r.jsonl" -o "$work/report" > /dev/null
[ -f "$work/report/index.html" ] && [ -f "$work/report/made-by-the-installed-script" ] \
  || { echo "install_test: the report was not made by the installed script"; exit 1; }
echo "install_test: passed"
