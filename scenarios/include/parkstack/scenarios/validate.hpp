#pragma once
// Semantic checks shared by every scenario source: sizes, consistency, and
// init and goal inside the bounds and collision-free.
#include <string>

#include "parkstack/core/scenario.hpp"

namespace parkstack::scenarios {

/// Largest coordinate magnitude accepted (m); larger ones must be recentred.
inline constexpr double kMaxCoordinate = 1e6;
/// Largest extent of the search space along x or y (m).
inline constexpr double kMaxBoundsExtent = 1e4;

/// Throws core::InputError naming `where` and the field at fault.
void validate(const core::Scenario& scenario, const std::string& where);

}  // namespace parkstack::scenarios
