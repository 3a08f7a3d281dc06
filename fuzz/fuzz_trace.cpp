// libFuzzer: the trace.csv reader takes any bytes and either reads a trace or throws InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "parkstack/core/error.hpp"
#include "parkstack/core/scenario.hpp"
#include "parkstack/stack/files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const parkstack::core::Scenario scenario;
  try {
    (void)parkstack::stack::parse_trace_csv(std::string(reinterpret_cast<const char*>(data), size), "fuzz.csv", scenario);
  } catch (const parkstack::core::InputError&) {
  }
  return 0;
}
