#include "parkstack/scenarios/generate.hpp"

#include <stdexcept>
#include <string>

#include "parkstack/core/collision.hpp"
#include "parkstack/core/random.hpp"
#include "parkstack/scenarios/car_park.hpp"
#include "parkstack/scenarios/validate.hpp"

namespace parkstack::scenarios {

core::Scenario paper_parallel(const std::optional<core::Circle>& circle, const ParallelLayout& l) {
  core::Scenario s;
  s.name = circle ? "paper_parallel_circle" : "paper_parallel_no_obstacle";
  s.car = core::paper_car();
  const double x0 = -l.street_before, x1 = l.slot_length + l.street_after;
  const double street_top = l.slot_width + l.street_width;
  // Bounds sit 0.3 m beyond the walls so the walls, not the bounds, stop the car.
  s.bounds = {x0, x1, -0.3, street_top + 0.3};
  auto wall = [&](double ax, double ay, double bx, double by) {
    s.obstacles.segments.push_back({{ax, ay}, {bx, by}});
  };
  wall(0.0, 0.0, l.slot_length, 0.0);                    // curb at the back of the slot
  wall(0.0, 0.0, 0.0, l.slot_width);                     // car parked behind the slot
  wall(l.slot_length, 0.0, l.slot_length, l.slot_width); // car parked ahead of the slot
  wall(x0, l.slot_width, 0.0, l.slot_width);             // the row of parked cars, behind
  wall(l.slot_length, l.slot_width, x1, l.slot_width);   // and ahead
  wall(x0, street_top, x1, street_top);                  // the far side of the street
  if (circle) s.obstacles.circles.push_back(*circle);

  const double ro = s.car.rear_overhang;
  // Goal: centred in the slot, heading along the street.
  s.goal = {0.5 * (l.slot_length - s.car.length) + ro, 0.5 * l.slot_width, 0.0};
  // Init: in the middle of the street, stopped just ahead of the slot, where a
  // driver begins a reverse parallel manoeuvre.
  s.init = {l.slot_length + l.init_gap + ro, l.slot_width + 0.5 * l.street_width, 0.0};
  return s;
}

core::Scenario paper_random_circle(std::uint64_t seed, const ParallelLayout& l) {
  constexpr double radius = 0.25;
  core::Rng rng(seed);
  for (int attempt = 0; attempt < 10000; ++attempt) {
    const core::Circle c{{rng.uniform(-2.0, l.slot_length + 2.0),
                          rng.uniform(l.slot_width + radius, l.slot_width + l.street_width - radius)},
                         radius};
    core::Scenario s = paper_parallel(c, l);
    const core::CollisionChecker checker(s.car, s.bounds, s.obstacles);
    if (checker.collides(s.init) || checker.collides(s.goal)) continue;
    s.name = "paper_random_circle_" + std::to_string(seed);
    s.seed = seed;
    return s;
  }
  throw std::logic_error("paper_random_circle: no free circle placement (layout too tight)");
}

std::span<const Generator> generators() {
  static const Generator table[] = {
      {"paper-no-obstacle", "The paper's parallel slot, no obstacle (the seed is the run's alone)",
       [](std::uint64_t) { return paper_parallel(std::nullopt); }},
      {"paper-random-circle", "The paper's parallel slot with a circle of 0.5 m at a random place on the street near the slot",
       [](std::uint64_t seed) { return paper_random_circle(seed); }},
      {"car-park", "A surface car park 60 m x 33 m, two aisles, 85 % of the bays taken, the goal a free bay 25-70 m from the entry",
       [](std::uint64_t seed) { return car_park(seed); }},
  };
  return table;
}

const Generator* find_generator(const std::string& name) {
  for (const Generator& g : generators())
    if (name == g.name) return &g;
  return nullptr;
}

std::string generator_names_text() {
  std::string out;
  for (const Generator& g : generators()) out += (out.empty() ? "" : ", ") + std::string(g.name);
  return out;
}

}  // namespace parkstack::scenarios
