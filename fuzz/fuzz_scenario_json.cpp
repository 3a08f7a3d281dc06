// libFuzzer: the scenario JSON loader takes any bytes and either loads them or
// throws InputError (a one-line error); anything else is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "parkstack/core/error.hpp"
#include "parkstack/scenarios/load.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)parkstack::scenarios::parse_json_file(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
  } catch (const parkstack::core::InputError&) {
  }
  return 0;
}
