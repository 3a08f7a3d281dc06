#pragma once
// The car: dimensions, derived steering limit, and its rectangular footprint.
#include <array>
#include <cmath>

#include <Eigen/Core>

#include "parkstack/core/pose.hpp"

namespace parkstack::core {

/// Defaults are the paper's car (Section 5); paper_car() names them.
struct CarParams {
  double length = 3.760;              // m, bumper to bumper
  double width = 1.625;               // m
  double wheelbase = 2.450;           // m, rear axle to front axle
  double rear_overhang = 0.655;       // m, rear axle to rear bumper (chosen, see paper_car())
  double min_turning_radius = 10.820; // m, of the rear-axle midpoint
  double safety_margin = 0.0;         // m, added on every side of the footprint

  /// Steering angle that gives the minimum turning radius (bicycle model).
  double max_steer_rad() const { return std::atan(wheelbase / min_turning_radius); }
  double max_curvature() const { return 1.0 / min_turning_radius; }
};

/// The car of the paper's experiments, the one definition of it: length, width,
/// wheelbase and turning radius from Section 5; the rear overhang is chosen
/// (half of the 1.31 m of total overhang).
inline CarParams paper_car() { return CarParams{}; }

/// The mid-size car of scenarios/examples and scenarios/lots: 4.5 m x 1.8 m,
/// wheelbase 2.7 m, rear overhang 0.9 m, turning radius 5 m.
inline CarParams mid_size_car() {
  CarParams c;
  c.length = 4.5;
  c.width = 1.8;
  c.wheelbase = 2.7;
  c.rear_overhang = 0.9;
  c.min_turning_radius = 5.0;
  return c;
}

/// The physical body: the same car with no safety margin (contact, drawing).
inline CarParams without_margin(CarParams car) {
  car.safety_margin = 0.0;
  return car;
}

/// The footprint rectangle in the car frame (origin at the rear-axle midpoint,
/// x forward), including the safety margin.
struct FootprintBox {
  double x_min, x_max, y_min, y_max;
};

inline FootprintBox footprint_box(const CarParams& car) {
  const double m = car.safety_margin;
  return {-car.rear_overhang - m, car.length - car.rear_overhang + m, -0.5 * car.width - m,
          0.5 * car.width + m};
}

/// The largest distance from the rear-axle midpoint to a footprint corner:
/// bounds how far any corner moves when the heading changes.
inline double max_corner_radius(const CarParams& car) {
  const FootprintBox b = footprint_box(car);
  return std::hypot(std::max(-b.x_min, b.x_max), std::max(-b.y_min, b.y_max));
}

/// World-frame corners, counter-clockwise: rear-right, front-right, front-left, rear-left.
/// c and s are cos and sin of p.heading.
inline std::array<Eigen::Vector2d, 4> footprint_corners(const CarParams& car, const Pose& p, double c, double s) {
  const FootprintBox b = footprint_box(car);
  auto to_world = [&](double lx, double ly) {
    return Eigen::Vector2d{p.x + c * lx - s * ly, p.y + s * lx + c * ly};
  };
  return {to_world(b.x_min, b.y_min), to_world(b.x_max, b.y_min), to_world(b.x_max, b.y_max),
          to_world(b.x_min, b.y_max)};
}
inline std::array<Eigen::Vector2d, 4> footprint_corners(const CarParams& car, const Pose& p) {
  return footprint_corners(car, p, std::cos(p.heading), std::sin(p.heading));
}

}  // namespace parkstack::core
