# The pipeline: one library call from a scenario to a judged run, its
# configuration table, the plan check, and the run's files.
configure_file(src/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/version.hpp @ONLY)
set(git_commit_cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/git_commit.cpp)
add_custom_target(parkstack_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${git_commit_cpp} -P ${CMAKE_CURRENT_SOURCE_DIR}/git_commit.cmake
  BYPRODUCTS ${git_commit_cpp}
  COMMENT "Recording the git commit")

parkstack_module(stack
  SOURCES src/run_config.cpp src/parameters.cpp src/setup.cpp src/plan_check.cpp src/run.cpp src/files.cpp
          src/provenance.cpp src/sha256.cpp ${git_commit_cpp}
  PUBLIC_DEPS parkstack::core parkstack::scenarios parkstack::planner parkstack::controller parkstack::sim
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
add_dependencies(parkstack_stack parkstack_git_commit)
target_include_directories(parkstack_stack PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
