# A project of its own that uses an installed parkstack:
#   cmake -S examples/cpp -B /tmp/park_example -DCMAKE_PREFIX_PATH=<parkstack's prefix>
#   cmake --build /tmp/park_example && /tmp/park_example/park_one scenarios/paper/parallel_no_obstacle.json
cmake_minimum_required(VERSION 3.25)
project(park_one LANGUAGES CXX)

find_package(parkstack 0.1 REQUIRED)

add_executable(park_one park_one.cpp)
target_compile_features(park_one PRIVATE cxx_std_20)
target_link_libraries(park_one PRIVATE parkstack::stack)
