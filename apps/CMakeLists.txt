# The planner and closed-loop flags, apart from the commands, so that a test can
# register them in process (tests/planner/settings_surfaces_test.cpp).
add_library(parkstack_cli_flags STATIC
  parkstack/plan_options.cpp
  parkstack/run_flags.cpp
  parkstack/flag_checks.cpp
  parkstack/help_text.cpp)
target_include_directories(parkstack_cli_flags PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/parkstack)
target_link_libraries(parkstack_cli_flags PUBLIC parkstack::stack CLI11::CLI11)
parkstack_warnings(parkstack_cli_flags)

add_executable(parkstack
  parkstack/main.cpp
  parkstack/cmd_validate.cpp
  parkstack/cmd_generate.cpp
  parkstack/cmd_plan.cpp
  parkstack/cmd_bench.cpp
  parkstack/cmd_run.cpp
  parkstack/cmd_check.cpp
  parkstack/cmd_params.cpp
  parkstack/cmd_render.cpp
  parkstack/run_media.cpp
  parkstack/scripts.cpp
  parkstack/command_line.cpp
  parkstack/usage_errors.cpp
  parkstack/run_report.cpp)
target_link_libraries(parkstack PRIVATE parkstack_cli_flags parkstack::stack parkstack::runner parkstack::render CLI11::CLI11
  nlohmann_json::nlohmann_json)
target_compile_definitions(parkstack PRIVATE PARKSTACK_REPORT_SCRIPT="${PROJECT_SOURCE_DIR}/bench/report.py"
                                             PARKSTACK_TRACE_PLOTS_SCRIPT="${PROJECT_SOURCE_DIR}/render/plots/trace_plots.py"
                                             PARKSTACK_INSTALL_DATADIR="${CMAKE_INSTALL_DATADIR}/parkstack")
parkstack_warnings(parkstack)
