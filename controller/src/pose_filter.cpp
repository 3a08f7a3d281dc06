#include "parkstack/controller/pose_filter.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

#include "parkstack/core/kinematics.hpp"

namespace parkstack::controller {

namespace {
double square(double v) { return v * v; }
}  // namespace

PoseFilter::PoseFilter(const core::Pose& first, const PoseFilterParams& params) : params_(params), pose_(first) {
  measurement_noise_ = Eigen::Vector3d(square(params.position_sigma_m), square(params.position_sigma_m),
                                       square(params.heading_sigma_rad))
                           .asDiagonal();
  covariance_ = measurement_noise_;
}

void PoseFilter::predict(double speed_mps, double steer_rad, double wheelbase_m, double dt_s) {
  const double ds = speed_mps * dt_s;
  const double h = pose_.heading;
  pose_ = core::drive_arc(pose_, ds, core::steer_curvature(steer_rad, wheelbase_m));
  // Jacobian of the motion in the state (heading moves the position).
  Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
  F(0, 2) = -ds * std::sin(h);
  F(1, 2) = ds * std::cos(h);
  const double qp = square(params_.odometry_position_sigma_per_m * std::abs(ds)) + square(params_.position_sigma_per_step_m);
  const double qh = square(params_.odometry_heading_sigma_per_m * std::abs(ds)) + square(params_.heading_sigma_per_step_rad);
  covariance_ = F * covariance_ * F.transpose() + Eigen::Matrix3d(Eigen::Vector3d(qp, qp, qh).asDiagonal());
}

void PoseFilter::correct(const core::Pose& z) {
  if (measurement_noise_.isZero()) {  // a perfect sensor: the gain is the identity
    pose_ = z;
    covariance_.setZero();
    return;
  }
  const Eigen::Vector3d innovation(z.x - pose_.x, z.y - pose_.y, core::normalize_angle(z.heading - pose_.heading));
  const Eigen::Matrix3d gain = covariance_ * (covariance_ + measurement_noise_).inverse();
  const Eigen::Vector3d d = gain * innovation;
  pose_ = {pose_.x + d.x(), pose_.y + d.y(), core::normalize_angle(pose_.heading + d.z())};
  covariance_ = (Eigen::Matrix3d::Identity() - gain) * covariance_;
}

}  // namespace parkstack::controller
