cmake_minimum_required(VERSION 3.25)
project(parkstack VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(PARKSTACK_WERROR "Treat warnings as errors on project code" ON)
option(PARKSTACK_BUILD_TESTS "Build the tests" ON)
option(PARKSTACK_BUILD_BENCH "Build the benchmarks" ON)
option(PARKSTACK_FUZZ "Build the libFuzzer targets (clang; the fuzz preset)" OFF)
option(BUILD_SHARED_LIBS "Build the module libraries shared (what is installed and packaged)" ON)
option(PARKSTACK_CCACHE "Compile through ccache when it is installed" ON)

find_program(PARKSTACK_CCACHE_PROGRAM ccache)
if(PARKSTACK_CCACHE AND PARKSTACK_CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  # base_dir keys the cache on paths relative to the checkout, so a fresh clone
  # (CI's) reuses what another checkout compiled.
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR} ${PARKSTACK_CCACHE_PROGRAM})
endif()

include(GNUInstallDirs)
# Shared libraries without semantic interposition: calls inside a library stay
# direct and inlinable, as they were in static libraries. Installed binaries
# find the libraries next to them, wherever the prefix is.
add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-fno-semantic-interposition>)
set(CMAKE_INSTALL_RPATH "$ORIGIN;$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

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
add_subdirectory(runner)
add_subdirectory(report)
add_subdirectory(apps)

# Python bindings (docs/library.md): on by default when pybind11 is there.
# Debian's python3, whose numpy, matplotlib and pytest are Debian's: a python3
# earlier on PATH (pyenv, a venv) may lack them.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
set(parkstack_python_default OFF)
if(pybind11_FOUND AND Python3_FOUND)
  set(parkstack_python_default ON)
endif()
option(PARKSTACK_PYTHON "Build the Python module (pybind11)" ${parkstack_python_default})
if(PARKSTACK_PYTHON)
  add_subdirectory(python)
endif()

include(cmake/install.cmake)

if(PARKSTACK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PARKSTACK_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(PARKSTACK_FUZZ)
  add_subdirectory(fuzz)
endif()
