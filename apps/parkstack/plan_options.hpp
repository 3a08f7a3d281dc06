#pragma once
// The planner flags shared by `plan`, `run` and `bench`.
#include <cstdint>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "parkstack/planner/hybrid_settings.hpp"
#include "parkstack/planner/quality_settings.hpp"
#include "parkstack/stack/run_config.hpp"

namespace parkstack::app {

using planner::DefaultMode;  // `run` plans in DefaultMode::quality (--paper-mode: the paper's)

/// The subcommand the planner flags are registered for: it decides their defaults.
enum class PlanCommand { plan, run, bench };

struct PlanFlags {
  DefaultMode default_mode = DefaultMode::paper;
  // A closed-loop run (`run`, `bench --mode run`): planner::apply_closed_loop_budget
  // under the --iterations and --time-budget given.
  bool closed_loop = false;
  std::optional<std::uint64_t> seed;
  double time_budget_s = planner::PlannerOptions{}.time_budget_s;
  std::optional<std::int64_t> iterations;
  std::string planner = planner::to_string(planner::PlannerOptions{}.planner);
  std::string opt = planner::to_string(planner::PlannerOptions{}.opt);
  bool anytime = false;
  std::string rs = planner::to_string(planner::PlannerOptions{}.rs);
  // The arrt-only flags: rejected with another planner rather than ignored.
  std::string nn = planner::to_string(planner::ArrtOptions{}.nn);
  double node_spacing_m = planner::ArrtOptions{}.node_spacing_m;
  double near_radius_max_m = planner::ArrtOptions{}.near_radius_max_m;
  bool nn_brute_force = false;
  double goal_bias = planner::ArrtOptions{}.goal_bias;
  bool goal_tree = false;
  bool quality_mode = false;  // --quality: planner::apply_quality_mode, then the flags given
  bool paper_mode = false;    // --paper-mode (run only): not the quality mode run defaults to
  // The options as registered: which were given, and their names for messages.
  struct Given {
    const CLI::Option *time_budget, *iterations, *planner, *opt, *rs, *anytime, *nn, *node_spacing, *near_radius, *nn_brute_force, *goal_bias, *goal_tree,
        *quality_mode;
    const CLI::Option* paper_mode;  // null where the command has no --paper-mode
  } option{};
  std::vector<const CLI::Option*> arrt_only;
  // The hybrid-astar-only flags, one per row of planner::kHybridSettings, as typed.
  std::vector<std::string> hybrid_values = std::vector<std::string>(std::size(planner::kHybridSettings));
  std::vector<const CLI::Option*> hybrid_only;
  // The quality-mode flags, one per row of planner::kQualitySettings, as typed.
  std::vector<std::string> quality_values = std::vector<std::string>(std::size(planner::kQualitySettings));
  std::vector<const CLI::Option*> quality;
  /// The planner flags given on the command line, as they would be typed again.
  std::string given_text() const;
};

/// How a plan was made, for the first line a person reads: "arrt, quality mode,
/// 25000 iterations a stage, 60 s cap" or "arrt, paper's mode, 10 s".
std::string mode_text(const planner::PlannerOptions& options);

/// Registers the flags, in the Planner group of --help with their defaults for the
/// command; `with_seed` false leaves --seed out (bench has --first-seed); `run`, whose
/// default is the quality mode, also gets --paper-mode.
void add_plan_flags(CLI::App& app, PlanFlags& flags, bool with_seed, PlanCommand command);
/// Applies the flags to the configuration: the planner options, and the seed
/// when --seed was given; with `only_given`, only the flags on the command line
/// (over a configuration that set others). Throws core::InputError for a flag
/// of one planner (arrt, hybrid-astar) given with another, or a value out of range.
/// With `closed_loop`, the closed loop's budget for the planner (over a configuration
/// with `only_given`: when --planner is given and changes what one iteration counts).
void apply_plan_flags(const PlanFlags& flags, stack::RunConfig& config, bool only_given = false);

}  // namespace parkstack::app
