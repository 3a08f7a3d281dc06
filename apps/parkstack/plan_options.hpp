#pragma once
// The planner flags shared by `plan`, `run` and `bench`: one per row of
// planner::planner_settings() (a toggle's --flag and --no-flag), plus --seed,
// --quality and --paper-mode. The rows name, document and bound them; here
// they are only registered and, when given, handed to planner::apply_settings.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "parkstack/planner/planner_settings.hpp"
#include "parkstack/stack/run_config.hpp"

namespace parkstack::app {

/// The subcommand the planner flags are registered for: it decides their defaults.
enum class PlanCommand { plan, run, bench };

struct PlanFlags {
  PlanCommand command = PlanCommand::plan;
  std::optional<std::uint64_t> seed;
  /// A row's flags: its option (a value), or its pair --flag / --no-flag (a toggle).
  struct RowFlags {
    std::string key;
    const CLI::Option* value = nullptr;
    const CLI::Option* on = nullptr;
    const CLI::Option* off = nullptr;
  };
  std::vector<RowFlags> rows;
  const CLI::Option* quality = nullptr;     // --quality: planner::apply_quality_mode, then the flags given
  const CLI::Option* paper_mode = nullptr;  // --paper-mode: not the quality mode `run` defaults to
  /// The planner settings given on the command line ("quality" first when --quality or --paper-mode is).
  std::vector<planner::GivenSetting> given() const;
};

/// How a plan was made, for the first line a person reads: "arrt, quality mode,
/// 25000 iterations a stage, 60 s cap" or "arrt, paper's mode, 10 s".
std::string mode_text(const planner::PlannerOptions& options);

/// Registers the flags, in the Planner group of --help with their defaults for the
/// command; `with_seed` false leaves --seed out (bench has --first-seed).
void add_plan_flags(CLI::App& app, PlanFlags& flags, bool with_seed, PlanCommand command);

/// Applies the flags given over the configuration, by `plan`'s rule (the paper's mode)
/// or `run`'s (the quality mode with arrt and the closed loop's deterministic budget).
/// Throws core::InputError naming the flag: a value out of range, a flag of another planner.
void apply_plan_flags(const PlanFlags& flags, stack::RunConfig& config);

/// The flag that sets a key of the table ("quality": --quality).
std::string flag_of(const std::string& key);

}  // namespace parkstack::app
