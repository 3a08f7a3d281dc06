#pragma once
// The planner flags shared by `plan`, `run` and `bench`.
#include <cstdint>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "parkstack/stack/run_config.hpp"

namespace parkstack::app {

struct PlanFlags {
  std::optional<std::uint64_t> seed;
  double time_budget_s = planner::PlannerOptions{}.time_budget_s;
  std::optional<std::int64_t> iterations;
  std::string planner = planner::to_string(planner::PlannerOptions{}.planner);
  std::string opt = planner::to_string(planner::PlannerOptions{}.opt);
  bool anytime = false;
  // The arrt-only flags: rejected with another planner rather than ignored.
  std::string nn = planner::to_string(planner::ArrtOptions{}.nn);
  double node_spacing_m = planner::ArrtOptions{}.node_spacing_m;
  double near_radius_max_m = planner::ArrtOptions{}.near_radius_max_m;
  std::vector<const CLI::Option*> arrt_only;
};

/// Registers the flags; `with_seed` false leaves --seed out (bench has --first-seed).
void add_plan_flags(CLI::App& app, PlanFlags& flags, bool with_seed = true);
/// Applies the flags to the configuration: the planner options, and the seed
/// when --seed was given. Throws core::InputError for an arrt-only flag given
/// with an OMPL planner.
void apply_plan_flags(const PlanFlags& flags, stack::RunConfig& config);

}  // namespace parkstack::app
