#pragma once
// Everything a closed-loop run is configured by, typed. Defaults < the
// scenario file's settings < command-line flags (stack/parameters.hpp is the
// one table that names, documents and bounds the settable members).
#include <cstdint>
#include <string>

#include "parkstack/controller/pure_pursuit.hpp"
#include "parkstack/controller/replanning.hpp"
#include "parkstack/core/scenario.hpp"
#include "parkstack/planner/plan.hpp"
#include "parkstack/sim/closed_loop.hpp"

namespace parkstack::stack {

/// How much harder a path is planned than the car needs: Reeds-Shepp paths
/// drive at full lock, and a tracker at full lock has no steering left to
/// correct with; the margin leaves it room to err.
///
/// Where space is short the margin costs moves (issue 30, part 3): TPCAP Case7's slot,
/// 1.11 car lengths, takes 97 changes of gear at 5 cm and 41 at 2 cm, where the
/// closest approach of its twenty runs kept 6 mm (docs/closed_loop.md, "Margins that
/// adapt to the space"). So a plan with more changes of gear than
/// short_space_gear_changes is planned again at short_space_margin_m and
/// short_space_cusp_penalty_m, and the cheaper manoeuvre drives. The radius factor
/// stays: at full lock, with no steering left, Case7 planned at 1.0 and 3 cm touched.
struct TrackingMargins {
  double radius_factor = 1.1;    // plan with the turning radius times this
  double extra_margin_m = 0.05;  // and with this much more safety margin on every side (m)
  double short_space_margin_m = 0.02;  // the extra margin where space is short (m)
  double short_space_gear_changes = 6;  // a whole number: more in a plan means space is short
  // In the plan where space is short, and its replans, a change of gear costs at least
  // this (m): there the moves, not the metres, are what the manoeuvre costs (Case7: 41
  // changes at 2, 37 at 5, with 2.1 cm of clearance left instead of 6 mm; docs/closed_loop.md).
  // A plan that charges none (the paper's mode) keeps none.
  double short_space_cusp_penalty_m = 5.0;
};

struct RunConfig {
  /// The run's one seed: the planner's and the imperfections'. The seeds inside
  /// `planner` and `sim.imperfections` are overwritten with it.
  std::uint64_t seed = 1;
  planner::PlannerOptions planner;
  TrackingMargins tracking;
  controller::ControllerParams controller;
  controller::ReplanParams replanning;
  sim::SimParams sim;
};

/// The scenario the planner sees in a closed-loop run: the car turns wider and
/// is larger by the tracking margins.
core::Scenario planning_scenario(const core::Scenario& scenario, const TrackingMargins& margins);

/// The planner options with the run's seed in force.
planner::PlannerOptions planner_options(const RunConfig& config);
/// The simulation settings with the run's seed in force.
sim::SimParams sim_params(const RunConfig& config);

/// Relations no single range expresses (lookahead_min_m <= lookahead_max_m);
/// throws core::InputError naming `where`.
void check_consistency(const RunConfig& config, const std::string& where);

}  // namespace parkstack::stack
