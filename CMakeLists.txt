cmake_minimum_required(VERSION 3.25)
project(parkstack VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(PARKSTACK_WERROR "Treat warnings as errors on project code" ON)
option(PARKSTACK_BUILD_TESTS "Build the tests" ON)
option(PARKSTACK_BUILD_BENCH "Build the benchmarks" ON)

include(cmake/project_warnings.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)

add_subdirectory(core)
add_subdirectory(scenarios)
add_subdirectory(planner)
add_subdirectory(controller)
add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(stack)
add_subdirectory(apps)

if(PARKSTACK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PARKSTACK_BUILD_BENCH)
  add_subdirectory(bench)
endif()
