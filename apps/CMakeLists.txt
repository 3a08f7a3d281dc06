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
  parkstack/media_flags.cpp
  parkstack/command_line.cpp
  parkstack/usage_errors.cpp)
target_link_libraries(parkstack PRIVATE parkstack_cli_flags parkstack::stack parkstack::runner parkstack::report CLI11::CLI11
  nlohmann_json::nlohmann_json)
parkstack_warnings(parkstack)
