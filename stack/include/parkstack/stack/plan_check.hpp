#pragma once
// Is a path, from any planner, one the car can drive? Rules, each with a
// name that leads its reasons (verdict.json's plan_check.reasons):
//   start      the first pose is within the goal tolerance of init
//   spacing    consecutive poses at most max_spacing_m apart
//   heading    each step moves along the heading (forward) or against it (reverse)
//   curvature  within the car's limit 1 / min_turning_radius, plus a tolerance
//   collision  core's swept check with the car's own footprint and safety margin
//   goal       the last pose is within the goal tolerance
#include <string>
#include <vector>

#include "parkstack/core/path.hpp"
#include "parkstack/core/scenario.hpp"

namespace parkstack::stack {

struct PlanCheckLimits {
  double max_spacing_m = 0.2;
  double heading_tolerance_rad = 0.1;  // between a step's chord and the mean heading of its ends
  // The curvature is estimated from heading changes (each step taken as a
  // circular arc, so that an exact arc gives its exact curvature) over at least
  // curvature_window_m of arc (less only where a piece is shorter), so that the
  // rounding of a plan file's headings does not count; it may exceed the limit
  // by curvature_tolerance (relative) plus curvature_tolerance_abs_per_m.
  double curvature_window_m = 0.1;
  double curvature_tolerance = 0.02;
  double curvature_tolerance_abs_per_m = 0.002;
  double min_step_m = 1e-3;             // shorter steps say nothing of heading or curvature
  double sweep_step_m = 0.02;           // most a footprint corner moves between checked poses
};

struct PlanCheck {
  bool pass = false;
  std::vector<std::string> reasons;  // "<rule>: ..." for each failed rule: its worst offence, and how many
};

PlanCheck check_plan(const core::Scenario& scenario, const core::Path& path, const PlanCheckLimits& limits = {});

/// Fills each point's curvature (1/m, signed, + turns left) from the headings,
/// the way the planner samples them: a point carries the curvature of the step
/// that reaches it, a piece's first point that of the step that leaves it.
void estimate_curvature(core::Path& path, double min_step_m = 1e-3);

}  // namespace parkstack::stack
