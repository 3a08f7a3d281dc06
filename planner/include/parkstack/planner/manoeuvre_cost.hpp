#pragma once
// What a manoeuvre costs, the measure the quality mode minimises (not in the
// paper, whose cost is the Reeds-Shepp length): a metre forward costs a metre, a
// metre in reverse reverse_factor metres, and every change of gear
// cusp_penalty_m. Nav2's Smac Hybrid-A* charges reverse x2 by default
// (reverse_penalty) and Autoware's A* has a reverse weight; no driver accepts
// reversing through an aisle the car could drive forward. A stretch reversed
// further than long_reverse_m (between two changes of gear) may be charged
// long_reverse_penalty per metre beyond it on top: the forward approach's
// choice (planner/src/forward_approach.hpp) charges it, the optimisers do not
// (with it they would cut a long stretch by gear changes of no length).
#include <span>

namespace parkstack::planner {

struct ManoeuvreCost {
  double cusp_penalty_m = 0.0;  // m per change of gear; 0: none
  double reverse_factor = 1.0;  // >= 1; 1: reverse costs what forward does (the paper)
  // A driver reverses out of a bay or into one, about a car park's aisle width
  // and a car length or two; issue 30 allows 10 m, and the closed loop drives a
  // little further than the plan.
  double long_reverse_m = 9.5;        // m of one reverse stretch that cost nothing extra
  double long_reverse_penalty = 0.0;  // per metre of a stretch beyond long_reverse_m; 0: none

  /// The paper's cost: the length alone.
  bool is_length() const { return cusp_penalty_m == 0.0 && reverse_factor == 1.0 && long_reverse_penalty == 0.0; }
  /// The metres by which the reverse stretches (each one's length) go beyond long_reverse_m.
  double beyond_long_reverse_m(std::span<const double> stretches_m) const {
    double beyond = 0.0;
    for (double s : stretches_m)
      if (s > long_reverse_m) beyond += s - long_reverse_m;
    return beyond;
  }
  /// The cost of length_m metres, reverse_m of them in reverse, with `cusps` changes of gear
  /// and reverse stretches of stretches_m. A term that is off adds nothing, so that the
  /// length alone is exactly the length.
  double of(double length_m, double reverse_m, int cusps, std::span<const double> stretches_m = {}) const {
    double c = length_m;
    if (reverse_factor != 1.0) c += (reverse_factor - 1.0) * reverse_m;
    if (cusp_penalty_m > 0.0) c += cusp_penalty_m * cusps;
    if (long_reverse_penalty > 0.0) c += long_reverse_penalty * beyond_long_reverse_m(stretches_m);
    return c;
  }
};

}  // namespace parkstack::planner
