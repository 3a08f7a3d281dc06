#pragma once
// An extended Kalman filter over the rear axle's pose (x, y, heading): it
// predicts with odometry (the measured speed and wheel angle through the
// bicycle model) and corrects with the noisy pose measurement, so the tracker
// does not steer on raw noise. Told the sensor's noise, as a datasheet would;
// with a noise-free sensor its gain is 1 and the estimate is the measurement.
#include <Eigen/Core>

#include "parkstack/core/pose.hpp"

namespace parkstack::controller {

struct PoseFilterParams {
  double position_sigma_m = 0.0;    // std dev of the measured position (the sensor's)
  double heading_sigma_rad = 0.0;   // std dev of the measured heading
  // Odometry's own error, the process noise: std dev per metre driven, and a
  // floor per step that keeps the filter listening while the car stands.
  double odometry_position_sigma_per_m = 0.02;
  double odometry_heading_sigma_per_m = 0.01;   // rad/m
  double position_sigma_per_step_m = 1e-4;
  double heading_sigma_per_step_rad = 1e-4;
};

class PoseFilter {
 public:
  PoseFilter(const core::Pose& first_measurement, const PoseFilterParams& params);

  /// Odometry over one step: drive `speed_mps` for dt at wheel angle `steer_rad`.
  void predict(double speed_mps, double steer_rad, double wheelbase_m, double dt_s);
  /// Corrects with a measured pose.
  void correct(const core::Pose& measured);

  const core::Pose& estimate() const { return pose_; }

 private:
  PoseFilterParams params_;
  core::Pose pose_;
  Eigen::Matrix3d covariance_;
  Eigen::Matrix3d measurement_noise_;
};

}  // namespace parkstack::controller
