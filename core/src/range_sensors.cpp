#include "parkstack/core/range_sensors.hpp"

#include <cmath>
#include <numbers>

namespace parkstack::core {

std::vector<RangeSensor> ultrasonic_ring(const CarParams& car, const UltrasonicParams& p) {
  const FootprintBox b = footprint_box(without_margin(car));
  const double half_width = 0.5 * (b.y_max - b.y_min), pi = std::numbers::pi;
  auto sensor = [&](double x, double y, double axis) {
    return RangeSensor{{x, y}, axis, p.beam_half_angle_rad, 5, p.min_range_m, p.max_range_m, true};
  };
  std::vector<RangeSensor> out;
  // Bumpers: across the width at 0.35 and 0.8 of the half width, the outer pair turned 55 degrees out.
  for (const double sign : {1.0, -1.0}) {
    const double x = sign > 0 ? b.x_max : b.x_min, ahead = sign > 0 ? 0.0 : pi;
    const double inner = 0.35 * half_width, outer = 0.8 * half_width, turn = 55.0 * pi / 180.0;
    out.push_back(sensor(x, -outer, ahead - sign * turn));
    out.push_back(sensor(x, -inner, ahead - sign * 0.1));
    out.push_back(sensor(x, inner, ahead + sign * 0.1));
    out.push_back(sensor(x, outer, ahead + sign * turn));
  }
  // Flanks: 0.6 m in from each bumper, straight out.
  for (const double side : {1.0, -1.0}) {
    out.push_back(sensor(b.x_max - 0.6, side * half_width, side * 0.5 * pi));
    out.push_back(sensor(b.x_min + 0.6, side * half_width, side * 0.5 * pi));
  }
  return out;
}

std::vector<RangeSensor> lidar_beams(const CarParams& car, const LidarParams& p) {
  const FootprintBox b = footprint_box(without_margin(car));
  const Eigen::Vector2d roof(0.5 * (b.x_min + b.x_max), 0.5 * (b.y_min + b.y_max));
  const int n = static_cast<int>(p.beams);
  std::vector<RangeSensor> out;
  for (int k = 0; k < n; ++k)
    out.push_back({roof, 2.0 * std::numbers::pi * k / n, 0.0, 1, 0.0, p.max_range_m, false});
  return out;
}

std::vector<RangeSensor> car_sensors(const CarParams& car, const SensingParams& p) {
  std::vector<RangeSensor> out;
  if (p.ultrasonic.enabled) out = ultrasonic_ring(car, p.ultrasonic);
  if (p.lidar.enabled) {
    const auto beams = lidar_beams(car, p.lidar);
    out.insert(out.end(), beams.begin(), beams.end());
  }
  return out;
}

Eigen::Vector2d sensor_origin(const RangeSensor& s, const Pose& car) {
  const double c = std::cos(car.heading), sn = std::sin(car.heading);
  return {car.x + c * s.mount_m.x() - sn * s.mount_m.y(), car.y + sn * s.mount_m.x() + c * s.mount_m.y()};
}

double ray_angle(const RangeSensor& s, const Pose& car, int ray) {
  const double offset = s.rays > 1 ? s.half_angle_rad * (2.0 * ray / (s.rays - 1) - 1.0) : 0.0;
  return car.heading + s.axis_rad + offset;
}

}  // namespace parkstack::core
