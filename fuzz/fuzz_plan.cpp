// libFuzzer: the plan readers (plan.json when the input starts with '{', the
// CSV plan otherwise) take any bytes and either read a plan or throw InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "parkstack/core/error.hpp"
#include "parkstack/core/scenario.hpp"
#include "parkstack/stack/files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const parkstack::core::Scenario scenario = [] {
    parkstack::core::Scenario s;
    s.origin_offset = {10.0, -5.0};  // the recentring is undone on the way in
    return s;
  }();
  const std::string text(reinterpret_cast<const char*>(data), size);
  const bool json = !text.empty() && text[0] == '{';
  try {
    (void)parkstack::stack::parse_plan(text, json ? "fuzz.json" : "fuzz.csv", scenario, /*allow_no_path=*/size % 2 == 0);
  } catch (const parkstack::core::InputError&) {
  }
  return 0;
}
