find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per module; labels pick them: `ctest -L unit`, `ctest -L integration`.
# OMPL's own benchmark-log tools, kept outside the repository (not copied in).
set(PARKSTACK_OMPL_TOOLS "${PROJECT_SOURCE_DIR}/../shared/ompl" CACHE PATH "OMPL's benchmark_statistics.py and its parser")
if(NOT EXISTS "${PARKSTACK_OMPL_TOOLS}/benchmark_statistics.py" AND EXISTS "/work/shared/ompl/benchmark_statistics.py")
  set(PARKSTACK_OMPL_TOOLS "/work/shared/ompl" CACHE PATH "" FORCE)
endif()

function(parkstack_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    PARKSTACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PARKSTACK_BINARY="$<TARGET_FILE:parkstack>"
    PARKSTACK_VERSION="${PROJECT_VERSION}"
    PARKSTACK_OMPL_TOOLS="${PARKSTACK_OMPL_TOOLS}")
  parkstack_warnings(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
  set_property(GLOBAL APPEND PROPERTY PARKSTACK_TESTS_${label} ${name})
endfunction()

parkstack_test(core_tests unit core/geometry_test.cpp core/collision_test.cpp core/collision_property_test.cpp
  core/shell_test.cpp core/agents_test.cpp)
target_link_libraries(core_tests PRIVATE parkstack::core)

parkstack_test(scenarios_tests unit scenarios/loader_test.cpp scenarios/tpcap_test.cpp scenarios/generate_test.cpp
  scenarios/agents_format_test.cpp)
target_link_libraries(scenarios_tests PRIVATE parkstack::scenarios)

parkstack_test(cli_tests integration cli/malformed_test.cpp cli/robustness_test.cpp cli/pipeline_test.cpp cli/bench_test.cpp
  cli/usage_test.cpp
  cli/stress_test.cpp)
target_link_libraries(cli_tests PRIVATE parkstack::core parkstack::planner nlohmann_json::nlohmann_json)  # planner: the --quality preset
add_dependencies(cli_tests parkstack)

parkstack_test(planner_tests unit planner/reeds_shepp_test.cpp planner/rs_oracle_test.cpp planner/y_index_test.cpp
  planner/optimize_test.cpp planner/polish_test.cpp planner/plan_test.cpp planner/hybrid_astar_test.cpp planner/motion_test.cpp
  planner/cell_map_test.cpp planner/chunked_vector_test.cpp planner/two_threads_test.cpp planner/pinned_searches_test.cpp
  planner/occupied_cells_test.cpp)
target_link_libraries(planner_tests PRIVATE parkstack::planner parkstack::scenarios)
target_include_directories(planner_tests PRIVATE ${PROJECT_SOURCE_DIR}/planner/src)  # cell_map.hpp, internal

# The Reeds-Shepp oracle test at its full count (10^6 pairs): `ctest -L long`.
parkstack_test(planner_long_tests long planner/rs_oracle_test.cpp)
target_compile_definitions(planner_long_tests PRIVATE PARKSTACK_RS_ORACLE_PAIRS=1000000)
target_link_libraries(planner_long_tests PRIVATE parkstack::planner)

# Every surface of the planner settings table, the CLI's flags in process.
parkstack_test(settings_tests unit planner/settings_surfaces_test.cpp)
target_link_libraries(settings_tests PRIVATE parkstack_cli_flags parkstack::runner parkstack::stack parkstack::scenarios
  nlohmann_json::nlohmann_json)

parkstack_test(planner_integration_tests integration planner/every_scenario_test.cpp planner/hybrid_astar_scenarios_test.cpp
  planner/portfolio_test.cpp planner/forward_approach_test.cpp)
target_link_libraries(planner_integration_tests PRIVATE parkstack::planner parkstack::scenarios)

parkstack_test(sim_tests unit sim/tracking_test.cpp sim/world_test.cpp sim/verdict_test.cpp sim/manoeuvre_test.cpp
  sim/sensing_test.cpp)
target_link_libraries(sim_tests PRIVATE parkstack::sim parkstack::planner)

parkstack_test(controller_tests unit controller/estimation_test.cpp controller/speed_profile_test.cpp)
target_link_libraries(controller_tests PRIVATE parkstack::sim)

parkstack_test(closed_loop_integration_tests integration integration/closed_loop_test.cpp
  integration/robustness_test.cpp)
target_link_libraries(closed_loop_integration_tests PRIVATE parkstack::stack)
add_dependencies(closed_loop_integration_tests parkstack)

# Labelled apart from "unit": Mesa and LLVM keep allocations to exit, which
# LeakSanitizer would report in the asan run; our own code is covered there by
# the other suites.
parkstack_test(render_tests render render/render_test.cpp)
target_link_libraries(render_tests PRIVATE parkstack::render)
parkstack_test(scene_layout_tests render render/scene_layout_test.cpp)
target_link_libraries(scene_layout_tests PRIVATE parkstack::render)
parkstack_test(media_tests render render/media_test.cpp)
target_link_libraries(media_tests PRIVATE parkstack::core)
add_dependencies(media_tests parkstack)

parkstack_test(stack_tests unit stack/parameters_test.cpp stack/plan_check_test.cpp stack/run_test.cpp
  stack/files_test.cpp stack/fuzz_regressions_test.cpp)
target_link_libraries(stack_tests PRIVATE parkstack::stack nlohmann_json::nlohmann_json)

parkstack_test(runner_tests unit runner/runner_test.cpp)
target_link_libraries(runner_tests PRIVATE parkstack::runner nlohmann_json::nlohmann_json)

# A one-node Slurm cluster started on this machine (root; slurm-wlm, munge and
# GNU parallel from scripts/install-deps): the shards of a job array, merged,
# equal a one-shot run. `ctest -L cluster`.
add_test(NAME Cluster.SlurmArrayAndGnuParallelEqualAOneShotRun
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cluster/slurm_test.sh $<TARGET_FILE:parkstack> ${PROJECT_SOURCE_DIR})
set_tests_properties(Cluster.SlurmArrayAndGnuParallelEqualAOneShotRun PROPERTIES LABELS cluster TIMEOUT 600)

# The same verdict and trace on an idle machine and on one whose cores are busy
# (deterministic budgets: planner/closed_loop_budget.hpp): every shipped scenario
# and TPCAP case, twice, and both equal to the hashes pinned in tests/load/pinned.tsv
# (with the paper's-mode and Hybrid A* plans). Alone, so that its idle pass is idle. `ctest -L load`.
add_test(NAME Load.TheSameVerdictAndTraceOnABusyMachine
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/load/same_verdict_under_load.sh $<TARGET_FILE:parkstack> ${PROJECT_SOURCE_DIR})
set_tests_properties(Load.TheSameVerdictAndTraceOnABusyMachine PROPERTIES LABELS load RUN_SERIAL TRUE TIMEOUT 1500)

# The Python bindings against the CLI (pytest), and the Python example.
if(PARKSTACK_PYTHON)
  set(python_test_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python" PYTHONDONTWRITEBYTECODE=1 MPLBACKEND=Agg
      "PARKSTACK_BINARY=$<TARGET_FILE:parkstack>" "PARKSTACK_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  add_test(NAME Python.BindingsMatchTheCli
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(Python.BindingsMatchTheCli PROPERTIES LABELS python ENVIRONMENT "${python_test_env}" TIMEOUT 900)
endif()

# The run report as a reader meets it: headless Chromium (chromium-headless-shell) over the
# DevTools pipe, tidy, and the time-series plots of every shipped scenario. `ctest -L report`.
if(Python3_EXECUTABLE)
  add_test(NAME Report.OpensInABrowserValidAndPlotted
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/report)
  set_tests_properties(Report.OpensInABrowserValidAndPlotted PROPERTIES LABELS report TIMEOUT 900
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg;PARKSTACK_BINARY=$<TARGET_FILE:parkstack>;PARKSTACK_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()

# Every scenario with agents runs with the outcome written in scenarios/agents/expected.tsv,
# and its contacts and least distances agree with a checker that moves the agents itself.
if(Python3_EXECUTABLE)
  add_test(NAME Agents.EachScenarioHasItsOutcomeAndTheOraclesContacts
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/agents)
  set_tests_properties(Agents.EachScenarioHasItsOutcomeAndTheOraclesContacts PROPERTIES LABELS integration TIMEOUT 900
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PARKSTACK_BINARY=$<TARGET_FILE:parkstack>;PARKSTACK_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()

# experiments/paper/run's plan of work, checked by a dry run (every bench's file,
# configurations and scenarios exist; nothing written; usage errors).
if(Python3_EXECUTABLE)
  add_test(NAME PaperRun.TheDryRunsPlanOfWorkChecksOut
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/experiments/paper_run_test.py ${PROJECT_SOURCE_DIR})
  set_tests_properties(PaperRun.TheDryRunsPlanOfWorkChecksOut PROPERTIES LABELS unit)
  # The paper tables' statistics, censoring and calibration search against hand-worked values.
  add_test(NAME PaperStatistics.HandWorkedValuesAndASmallCalibration
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
            ${CMAKE_CURRENT_SOURCE_DIR}/experiments/test_paper_statistics.py)
  set_tests_properties(PaperStatistics.HandWorkedValuesAndASmallCalibration PROPERTIES LABELS unit
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PARKSTACK_BINARY=$<TARGET_FILE:parkstack>;PARKSTACK_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  # experiments/manoeuvre/'s floor of the drive time, best-known table and planning times against hand-worked values.
  add_test(NAME ManoeuvreScripts.HandWorkedFloorsAndBestKnown
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
            ${CMAKE_CURRENT_SOURCE_DIR}/experiments/test_manoeuvre_scripts.py)
  set_tests_properties(ManoeuvreScripts.HandWorkedFloorsAndBestKnown PROPERTIES LABELS unit
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PARKSTACK_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  # docs/experiments.md's tables are the committed results to the digit, the committed
  # summaries are their runs', and the experiment files are make_experiments.py's.
  add_test(NAME Docs.ExperimentsTablesAreTheCommittedResults
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/experiments/docs_test.sh ${PROJECT_SOURCE_DIR})
  set_tests_properties(Docs.ExperimentsTablesAreTheCommittedResults PROPERTIES LABELS docs
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
endif()

# Installed into a fresh prefix and used as a new user would: from another
# CMake project, from Python and by the installed binary; and the .deb CPack makes.
add_test(NAME Install.AFreshPrefixServesACMakeProjectAndPython
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
add_test(NAME Install.TheDebianPackageHasItsFilesAndDependencies
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/deb_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(Install.AFreshPrefixServesACMakeProjectAndPython Install.TheDebianPackageHasItsFilesAndDependencies
  PROPERTIES LABELS install TIMEOUT 600)

# A target per label of the executables above (tests_unit, tests_render, ...), so that a
# build can hold only what it runs: the sanitizer build (CMakePresets.json's asan) builds
# tests_unit and tests_render, which is what .ci/run runs under ASan, not the integration suites.
foreach(label unit render integration long)
  get_property(label_targets GLOBAL PROPERTY PARKSTACK_TESTS_${label})
  add_custom_target(tests_${label} DEPENDS ${label_targets})
endforeach()
