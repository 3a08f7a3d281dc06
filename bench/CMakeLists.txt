find_package(benchmark REQUIRED)

add_executable(micro_bench micro_bench.cpp)
target_link_libraries(micro_bench PRIVATE parkstack::stack benchmark::benchmark_main)
target_compile_definitions(micro_bench PRIVATE PARKSTACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
parkstack_warnings(micro_bench)
