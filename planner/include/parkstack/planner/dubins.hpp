#pragma once
// The length of the shortest forward-only path of a car with a minimum turning
// radius (L. E. Dubins, "On curves of minimal length with a constraint on
// average curvature...", American Journal of Mathematics 79, 1957): the least of
// the six words LSL, RSR, LSR, RSL, RLR, LRL, in the closed forms of Shkel and
// Lumelsky ("Classification of the Dubins set", 2001). Hybrid A*'s heuristic when
// it drives forward only: no forward path is shorter.
#include "parkstack/core/pose.hpp"

namespace parkstack::planner {

/// Metres, from `a` to `b` driving forward only on arcs of radius at least `rho_m`.
double dubins_length(const core::Pose& a, const core::Pose& b, double rho_m);

/// The same by OMPL's DubinsStateSpace: the oracle of the tests.
double dubins_length_ompl(const core::Pose& a, const core::Pose& b, double rho_m);

}  // namespace parkstack::planner
