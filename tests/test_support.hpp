#pragma once
// Helpers shared by the test executables.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "parkstack/core/car.hpp"

namespace parkstack::test {

inline const std::filesystem::path kScenarioRoot = std::filesystem::path(PARKSTACK_SOURCE_DIR) / "scenarios";

/// The mid-size car of scenarios/examples.
inline core::CarParams mid_size_car() { return core::mid_size_car(); }

/// Every scenario file shipped (paper, examples, tpcap), sorted.
inline std::vector<std::string> shipped_scenarios() {
  std::vector<std::string> out;
  for (const char* dir : {"paper", "examples", "tpcap"})
    for (const auto& e : std::filesystem::directory_iterator(kScenarioRoot / dir)) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

/// Shipped scenarios that the paper's uniform sampling rarely solves (a slot
/// 1.2x the car: 5 % of 10 s runs, docs/planner.md "Completeness on tight
/// slots"). Tests that need a path plan them with goal-biased sampling.
inline bool needs_goal_bias(const std::string& file) { return file.find("parallel_short_slot") != std::string::npos; }
inline constexpr double kTightSlotGoalBias = 0.5;

}  // namespace parkstack::test
