#pragma once
// Semantic checks shared by every scenario source: sizes, consistency, and
// init and goal inside the bounds and collision-free.
#include <string>

#include "parkstack/core/scenario.hpp"

namespace parkstack::scenarios {

/// Largest coordinate magnitude accepted (m); larger ones must be recentred.
inline constexpr double kMaxCoordinate = 1e6;
/// Largest heading magnitude accepted (rad): a full turn and one radian more. Beyond
/// it a heading is refused as "looks like degrees" (any multiple of a turn is allowed
/// below it, as TPCAP's -6.12).
inline constexpr double kMaxHeadingRad = 2.0 * 3.14159265358979323846 + 1.0;
/// Largest extent of the search space along x or y (m).
inline constexpr double kMaxBoundsExtent = 1e4;

/// Throws core::InputError naming `where` and the field at fault.
void validate(const core::Scenario& scenario, const std::string& where);

/// The agents from index `first` on: names unique among all, waypoints inside the
/// bounds, and none touching the ego car where it starts. Errors name /agents/i.
void validate_agents(const core::Scenario& scenario, const std::string& where, std::size_t first = 0);

}  // namespace parkstack::scenarios
