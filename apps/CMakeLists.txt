add_executable(parkstack
  parkstack/main.cpp
  parkstack/cmd_validate.cpp
  parkstack/cmd_generate.cpp
  parkstack/cmd_plan.cpp
  parkstack/cmd_bench.cpp
  parkstack/cmd_run.cpp
  parkstack/cmd_render.cpp
  parkstack/run_media.cpp
  parkstack/plan_options.cpp
  parkstack/plan_io.cpp)
target_link_libraries(parkstack PRIVATE parkstack::core parkstack::scenarios parkstack::planner parkstack::sim parkstack::render
  CLI11::CLI11 nlohmann_json::nlohmann_json)
parkstack_warnings(parkstack)
