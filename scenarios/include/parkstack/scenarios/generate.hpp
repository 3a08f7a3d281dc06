#pragma once
// Generators: the paper's parallel-parking family (Section 5), with and
// without a circle obstacle on the street; and the table of every generator by
// name, where `generate`, the experiments and the matrix find them.
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "parkstack/core/scenario.hpp"

namespace parkstack::scenarios {

/// The paper's parallel slot. The slot spans x in [0, slot_length] and
/// y in [0, slot_width]; the street lies above it, y in [slot_width, slot_width + street_width].
/// Numbers the paper leaves out are chosen here and explained in scenarios/README.md.
struct ParallelLayout {
  double slot_length = 6.5;
  double slot_width = 2.2;
  double street_width = 2.75;
  double street_before = 8.0;   // m of street behind the slot (x < 0) in the search space
  double street_after = 15.5;   // m of street ahead of the slot
  double init_gap = 1.0;        // m between the slot's front end and the car's rear bumper at init
};

/// The paper's parallel-parking scenario, optionally with one circle obstacle.
core::Scenario paper_parallel(const std::optional<core::Circle>& circle, const ParallelLayout& layout = {});

/// The paper's random family: a circle of diameter 0.5 m at a uniformly random
/// place on the street near the slot (x within 2 m of the slot's ends),
/// redrawn until init and goal are collision-free. Same seed, same scenario.
core::Scenario paper_random_circle(std::uint64_t seed, const ParallelLayout& layout = {});

/// A generator by name, with its defaults: the scenario of a seed.
struct Generator {
  const char* name;  // as an experiment's scenarios and bench's inputs say it
  const char* doc;
  core::Scenario (*make)(std::uint64_t seed);
};
std::span<const Generator> generators();
/// The generator of this name; nullptr for none.
const Generator* find_generator(const std::string& name);
/// The names, "a, b, c", for messages and help.
std::string generator_names_text();

}  // namespace parkstack::scenarios
