#include "parkstack/scenarios/car_park.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "parkstack/core/random.hpp"

namespace parkstack::scenarios {

namespace {

constexpr double kHalfPi = std::numbers::pi / 2.0;

// A bay: the centre of its open end on the aisle and the heading into it.
struct Bay {
  double x, y_open, into;  // into: +pi/2 (north) or -pi/2 (south)
};

void check(const CarParkLayout& l) {
  auto fail = [](const std::string& field, const std::string& what) {
    throw std::invalid_argument(field + ": " + what);
  };
  if (!(l.aisles >= 1 && l.aisles <= 50)) fail("aisles", "must be from 1 to 50");
  if (!(l.bay_width_m >= 2.0 && l.bay_width_m <= 5.0)) fail("bay_width_m", "must be from 2 to 5 m");
  if (!(l.bay_depth_m >= 4.6 && l.bay_depth_m <= 8.0)) fail("bay_depth_m", "must be from 4.6 to 8 m (the car is 4.5 m long)");
  if (!(l.aisle_width_m >= 3.0 && l.aisle_width_m <= 20.0)) fail("aisle_width_m", "must be from 3 to 20 m");
  if (!(l.cross_aisle_m >= 3.0 && l.cross_aisle_m <= 20.0)) fail("cross_aisle_m", "must be from 3 to 20 m");
  if (!(l.width_m >= l.cross_aisle_m + l.bay_width_m && l.width_m <= 2000.0))
    fail("width_m", "must hold the cross aisle and a bay, and be at most 2000 m");
  if (!(l.occupancy >= 0.0 && l.occupancy <= 1.0)) fail("occupancy", "must be from 0 to 1");
  if (!(l.min_goal_distance_m >= 0.0 && l.min_goal_distance_m <= l.max_goal_distance_m))
    fail("min_goal_distance_m", "must be from 0 to the largest goal distance");
}

}  // namespace

core::Scenario car_park(std::uint64_t seed, const CarParkLayout& l) {
  check(l);
  core::Scenario s;
  s.name = "car_park_" + std::to_string(seed);
  s.seed = seed;
  s.car = core::mid_size_car();
  const double block_m = 2.0 * l.bay_depth_m + l.aisle_width_m;  // a row, an aisle, a row
  const double height_m = l.aisles * block_m;
  // Bounds 0.3 m beyond the walls, so that the walls, not the bounds, stop the car.
  s.bounds = {-0.3, l.width_m + 0.3, -0.3, height_m + 0.3};
  auto wall = [&](double ax, double ay, double bx, double by) { s.obstacles.segments.push_back({{ax, ay}, {bx, by}}); };
  wall(0.0, 0.0, l.width_m, 0.0);
  wall(l.width_m, 0.0, l.width_m, height_m);
  wall(l.width_m, height_m, 0.0, height_m);
  wall(0.0, height_m, 0.0, 0.0);

  // The bays: per aisle, the south row opens north onto it, the north row opens south.
  const auto per_row = static_cast<int>(std::floor((l.width_m - l.cross_aisle_m) / l.bay_width_m));
  std::vector<Bay> bays;
  for (int a = 0; a < l.aisles; ++a) {
    const double y0 = a * block_m;  // the south row's back
    const double aisle_south = y0 + l.bay_depth_m, aisle_north = aisle_south + l.aisle_width_m;
    for (int k = 0; k < per_row; ++k) {
      const double x = l.cross_aisle_m + (k + 0.5) * l.bay_width_m;
      bays.push_back({x, aisle_south, -kHalfPi});
      bays.push_back({x, aisle_north, kHalfPi});
    }
    // The back-to-back rows of neighbouring aisles: a kerb between them.
    if (a > 0) wall(l.cross_aisle_m, y0, l.width_m, y0);
  }

  // Init: at the entry, the south end of the cross aisle, heading north.
  s.init = {0.5 * l.cross_aisle_m, 1.0 + s.car.rear_overhang, kHalfPi};
  core::Rng rng(seed);
  // The goal bay first (among those at the goal distances), then the cars in the others.
  std::vector<std::size_t> candidates;
  for (std::size_t i = 0; i < bays.size(); ++i) {
    const double d = std::hypot(bays[i].x - s.init.x, bays[i].y_open - s.init.y);
    if (d >= l.min_goal_distance_m && d <= l.max_goal_distance_m) candidates.push_back(i);
  }
  if (candidates.empty())
    throw std::invalid_argument("min_goal_distance_m: no bay lies within the goal distances of the entry");
  const std::size_t goal_bay = candidates[static_cast<std::size_t>(rng.next() % candidates.size())];
  {
    const Bay& b = bays[goal_bay];
    // The rear axle where a car 0.3 m short of the bay's back stands.
    const double back = b.into > 0 ? b.y_open + l.bay_depth_m : b.y_open - l.bay_depth_m;
    const double dir = b.into > 0 ? 1.0 : -1.0;  // into the bay along y
    const double front_y = back - dir * 0.3, rear_y = front_y - dir * s.car.length;
    if (l.nose_in) s.goal = {b.x, rear_y + dir * s.car.rear_overhang, b.into};
    else s.goal = {b.x, front_y - dir * s.car.rear_overhang, b.into + std::numbers::pi};
    s.goal.heading = std::remainder(s.goal.heading, 2.0 * std::numbers::pi);
  }
  for (std::size_t i = 0; i < bays.size(); ++i) {
    const double lateral = rng.uniform(-0.15, 0.15), depth = rng.uniform(0.2, 0.5), turn = rng.uniform(-0.03, 0.03);
    const bool taken = rng.uniform01() < l.occupancy;  // every bay draws the same numbers, taken or not
    if (i == goal_bay || !taken) continue;
    const Bay& b = bays[i];
    const double dir = b.into > 0 ? 1.0 : -1.0;
    // The parked car's centre: `depth` short of the bay's back, off its centre line by `lateral`.
    const double cy = b.y_open + dir * (l.bay_depth_m - depth - 0.5 * s.car.length), cx = b.x + lateral;
    const double h = b.into + turn, c = std::cos(h), sn = std::sin(h);
    core::Polygon car;
    for (const auto& [u, v] : {std::pair{0.5, 0.5}, {-0.5, 0.5}, {-0.5, -0.5}, {0.5, -0.5}})
      car.points.emplace_back(cx + u * s.car.length * c - v * s.car.width * sn, cy + u * s.car.length * sn + v * s.car.width * c);
    s.obstacles.polygons.push_back(std::move(car));
  }
  return s;
}

}  // namespace parkstack::scenarios
