#!/usr/bin/env bash
# Uses an installed parkstack as a new user would, and fails on the first
# thing that does not work:  use_prefix.sh PREFIX SOURCE_DIR WORK_DIR [--same-headers-checked]
#   - every installed header compiles on its own with only the prefix and Eigen,
#     and none includes OMPL, Box2D, GL, EGL, nlohmann or CLI11;
#   - examples/cpp finds the package, builds and parks the car, with the
#     installed binary's verdict;
#   - Python imports the installed package and plans the CLI's path.
set -euo pipefail
prefix="$1" source="$2" work="$3" headers_checked="${4:-}"
fail() { echo "use_prefix: $*" >&2; exit 1; }

headers=$(cd "$prefix/include" && find parkstack -name '*.hpp' | sort)
[ "$(echo "$headers" | wc -l)" -ge 40 ] || fail "too few headers installed: $headers"
if grep -nE '#include <(ompl|box2d|Box2D|GL|EGL|nlohmann|CLI)/' -r "$prefix/include"; then
  fail "an installed header includes a private dependency (above)"
fi
# (The .deb holds the headers cmake --install puts in a prefix: compiled once, there.)
[ "$headers_checked" = --same-headers-checked ] || echo "$headers" | xargs -P "$(nproc)" -I{} sh -c \
  "echo '#include \"{}\"' | g++ -std=c++20 -fsyntax-only -x c++ -I'$prefix/include' -I/usr/include/eigen3 - \
   || { echo 'use_prefix: {} does not compile on its own' >&2; exit 255; }"

scenario="$prefix/share/parkstack/scenarios/paper/parallel_no_obstacle.json"
[ -f "$scenario" ] || fail "no installed scenario at $scenario"
[ -f "$prefix/share/parkstack/scenarios/scenario.schema.json" ] || fail "no installed scenario schema"
cmake -S "$source/examples/cpp" -B "$work/example" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF > "$work/example.log" 2>&1 || { cat "$work/example.log"; fail "configure failed"; }
found=$(grep '^parkstack_DIR' "$work/example/CMakeCache.txt" | cut -d= -f2)
[ "$(realpath "$found")" = "$(realpath "$prefix/lib/cmake/parkstack")" ] || fail "found another parkstack: $found"
cmake --build "$work/example" > "$work/build.log" 2>&1 || { cat "$work/build.log"; fail "the example does not build"; }
out=$("$work/example/park_one" "$scenario" 3) || fail "park_one failed: $out"
echo "park_one: $out"
# park_one plans in the library's default, the paper's mode; `run` in the quality mode unless told.
"$prefix/bin/parkstack" run "$scenario" --paper-mode --iterations 20000 --seed 3 --out "$work/run" > /dev/null
error=$(python3 -c "import json,sys; print('%g' % json.load(open(sys.argv[1]))['final_position_error_m'])" "$work/run/verdict.json")
[[ "$out" == "parallel_no_obstacle: PASS, "*"final position error $error m" ]] || fail "park_one says '$out'; the CLI's error is $error"

"$prefix/bin/parkstack" plan "$scenario" --iterations 20000 --seed 3 -o "$work/plan.json" > /dev/null
PYTHONPATH="$prefix/lib/python3/dist-packages" PYTHONDONTWRITEBYTECODE=1 /usr/bin/python3 - "$prefix" "$scenario" "$work/plan.json" "$work" <<'PY'
import json, os, sys
prefix, scenario, plan_file, work = sys.argv[1:]
import parkstack
assert os.path.realpath(parkstack.__file__).startswith(os.path.realpath(prefix)), parkstack.__file__
p = parkstack.plan(parkstack.load_scenario(scenario), seed=3, max_iterations=20000)
assert p.path[:, :4].tolist() == json.load(open(plan_file))["path"], "Python's path differs from the CLI's"
print("python:", parkstack.__file__, p.status, p.cost_m)
# The installed package makes a run report (its video and trace plots) as the CLI does.
r = parkstack.run(parkstack.load_scenario(scenario), seed=3, max_iterations=20000)
index = parkstack.report(r, os.path.join(work, "pyreport"), width=320, height=240, fps=5)
assert os.path.exists(index) and os.listdir(os.path.join(work, "pyreport", "plots")), "Python's report is incomplete"
PY
