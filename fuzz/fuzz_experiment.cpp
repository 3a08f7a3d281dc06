// libFuzzer: the experiment-file reader takes any bytes and either reads an
// experiment or throws InputError. Relative scenario paths start in the shipped
// experiments/paper folder, so seeds that name real scenarios load them.
#include <cstddef>
#include <cstdint>
#include <string>

#include "parkstack/core/error.hpp"
#include "parkstack/runner/experiment.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)parkstack::runner::parse_experiment(std::string(reinterpret_cast<const char*>(data), size),
                                              PARKSTACK_SOURCE_DIR "/experiments/paper/fuzz.json");
  } catch (const parkstack::core::InputError&) {
  }
  return 0;
}
