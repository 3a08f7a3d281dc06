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
  parkstack/run_flags.cpp
  parkstack/plan_options.cpp
  parkstack/flag_checks.cpp)
target_link_libraries(parkstack PRIVATE parkstack::stack parkstack::render CLI11::CLI11)
parkstack_warnings(parkstack)
