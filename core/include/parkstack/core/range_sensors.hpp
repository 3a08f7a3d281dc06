#pragma once
// The ego car's range sensors, as mounted: a ring of ultrasonic sensors in the
// bumpers and flanks (cone-shaped beams, the nearest echo), and an optional 2D
// lidar on the roof (thin beams all round). The simulation casts their rays
// (sim/sensors.hpp); the car reads what comes back (controller/perception.hpp).
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "parkstack/core/car.hpp"
#include "parkstack/core/pose.hpp"

namespace parkstack::core {

/// One sensor in the car's frame (origin the rear-axle centre, x forward).
struct RangeSensor {
  Eigen::Vector2d mount_m{0.0, 0.0};
  double axis_rad = 0.0;        // where the beam points, from the car's heading
  double half_angle_rad = 0.0;  // of its cone; 0 for a single ray
  int rays = 1;                 // cast across the cone, edges included: the nearest hit is the echo
  double min_range_m = 0.0;     // blind below this: nothing nearer is reported
  double max_range_m = 5.0;
  bool ultrasonic = true;       // else a lidar beam
};

/// Defaults: a parking-assist ring (about 0.2-5 m, 20 Hz) and a 10 Hz lidar of 30 m.
struct UltrasonicParams {
  bool enabled = true;
  double min_range_m = 0.2;
  double max_range_m = 5.0;
  double beam_half_angle_rad = 0.35;  // about 20 degrees each side of the axis
  double rate_hz = 20.0;
  double noise_m = 0.02;              // std dev of each echo's range
  double dropout = 0.02;              // chance that an echo is lost
  double latency_s = 0.05;            // from the echo to the controller
};
struct LidarParams {
  bool enabled = false;
  double beams = 360.0;  // a whole number, evenly spread over 360 degrees
  double max_range_m = 30.0;
  double rate_hz = 10.0;
  double noise_m = 0.02;
  double dropout = 0.01;
  double latency_s = 0.1;
};
struct SensingParams {
  UltrasonicParams ultrasonic;
  LidarParams lidar;
};

/// One echo as the car receives it.
struct RangeReturn {
  std::size_t sensor = 0;          // index into car_sensors()
  double measured_at_s = 0.0;      // when the beam went out (it arrives a latency later)
  std::optional<double> range_m;   // none: nothing within range, or the echo was lost
};

/// Twelve ultrasonic sensors: four in each bumper (two ahead, two at the corners,
/// turned outwards) and two in each flank, near the wheels.
std::vector<RangeSensor> ultrasonic_ring(const CarParams& car, const UltrasonicParams& params);
/// The lidar's beams, from the middle of the roof.
std::vector<RangeSensor> lidar_beams(const CarParams& car, const LidarParams& params);

/// Every sensor the car has: the ultrasonic ring (when enabled), then the lidar's beams (when enabled).
std::vector<RangeSensor> car_sensors(const CarParams& car, const SensingParams& params);

/// The direction (world frame, rad) of ray j of a sensor on a car at `car_pose`, and its origin.
Eigen::Vector2d sensor_origin(const RangeSensor& sensor, const Pose& car_pose);
double ray_angle(const RangeSensor& sensor, const Pose& car_pose, int ray);

}  // namespace parkstack::core
