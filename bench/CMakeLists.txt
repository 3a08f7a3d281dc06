find_package(benchmark REQUIRED)

add_executable(micro_bench micro_bench.cpp)
target_link_libraries(micro_bench PRIVATE parkstack::stack benchmark::benchmark_main)
target_compile_definitions(micro_bench PRIVATE PARKSTACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
parkstack_warnings(micro_bench)

# The video's frame rate: render alone and render + encode (`build/release/bench/render_bench`).
add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE parkstack::report benchmark::benchmark_main)
target_compile_definitions(render_bench PRIVATE PARKSTACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
parkstack_warnings(render_bench)
