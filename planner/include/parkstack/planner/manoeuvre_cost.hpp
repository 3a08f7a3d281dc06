#pragma once
// What a manoeuvre costs, the measure the quality mode minimises (not in the
// paper, whose cost is the Reeds-Shepp length): a metre forward costs a metre, a
// metre in reverse reverse_factor metres, and every change of gear
// cusp_penalty_m. Nav2's Smac Hybrid-A* charges reverse x2 by default
// (reverse_penalty) and Autoware's A* has a reverse weight; no driver accepts
// reversing through an aisle the car could drive forward.
namespace parkstack::planner {

struct ManoeuvreCost {
  double cusp_penalty_m = 0.0;  // m per change of gear; 0: none
  double reverse_factor = 1.0;  // >= 1; 1: reverse costs what forward does (the paper)

  /// The paper's cost: the length alone.
  bool is_length() const { return cusp_penalty_m == 0.0 && reverse_factor == 1.0; }
  /// The cost of length_m metres, reverse_m of them in reverse, with `cusps` changes of gear.
  /// A term that is off adds nothing, so that the length alone is exactly the length.
  double of(double length_m, double reverse_m, int cusps) const {
    double c = length_m;
    if (reverse_factor != 1.0) c += (reverse_factor - 1.0) * reverse_m;
    if (cusp_penalty_m > 0.0) c += cusp_penalty_m * cusps;
    return c;
  }
};

}  // namespace parkstack::planner
