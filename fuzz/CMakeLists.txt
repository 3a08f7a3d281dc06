# libFuzzer targets for every reader of files people hand us (the `fuzz`
# preset: clang, ASan + UBSan). `fuzz/run SECONDS` runs each, seeded with the
# shipped files. A reader may load its input or throw core::InputError; a
# crash, a sanitizer report, another exception or a hang is a finding.
set(parkstack_fuzzers scenario_json tpcap plan trace experiment)
foreach(name IN LISTS parkstack_fuzzers)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${name} PRIVATE PARKSTACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
target_link_libraries(fuzz_scenario_json PRIVATE parkstack::scenarios)
target_link_libraries(fuzz_tpcap PRIVATE parkstack::scenarios)
target_link_libraries(fuzz_plan PRIVATE parkstack::stack)
target_link_libraries(fuzz_trace PRIVATE parkstack::stack)
target_link_libraries(fuzz_experiment PRIVATE parkstack::runner)
list(TRANSFORM parkstack_fuzzers PREPEND fuzz_ OUTPUT_VARIABLE parkstack_fuzz_targets)
add_custom_target(fuzzers DEPENDS ${parkstack_fuzz_targets})
