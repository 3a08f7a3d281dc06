#pragma once
// A surface car park, as a new user would draw one: aisles along x with a row of
// perpendicular bays on each side, the rows of neighbouring aisles back to back,
// a cross aisle at the west end joining the aisles, the entry at its south end.
// Most bays hold a parked car (a rectangle, placed a little off the bay's centre);
// the goal is a free bay at least min_goal_distance_m from the entry. For the
// closed loop's whole-lot runs (issue 30) and the planners' scaling (issue 32).
#include <cstdint>

#include "parkstack/core/scenario.hpp"

namespace parkstack::scenarios {

/// The car park's layout; lengths in metres. Defaults: a lot 60 m x 33 m.
struct CarParkLayout {
  double width_m = 60.0;         // x extent of the lot, cross aisle included
  int aisles = 2;                // each with a row of bays on either side
  double bay_width_m = 2.6;      // along the aisle
  double bay_depth_m = 5.0;      // across it
  double aisle_width_m = 6.5;    // between the bays' open ends
  double cross_aisle_m = 7.0;    // the west aisle that joins the others
  double occupancy = 0.85;       // share of bays with a car parked, drawn per bay
  double min_goal_distance_m = 25.0;  // straight-line distance from init to the goal bay
  double max_goal_distance_m = 70.0;
  bool nose_in = true;           // the goal faces into the bay (else reversed in, facing out)
};

/// The car park of `seed` (which bays are taken, where each car stands, the goal bay).
/// Same seed and layout, the same scenario. The car: 4.5 m x 1.8 m, wheelbase 2.7 m,
/// turning radius 5 m (the examples' car). Throws std::invalid_argument, "FIELD: what is
/// wrong", for a layout that cannot be drawn (no bay, no free bay within the goal distances).
core::Scenario car_park(std::uint64_t seed, const CarParkLayout& layout = {});

}  // namespace parkstack::scenarios
