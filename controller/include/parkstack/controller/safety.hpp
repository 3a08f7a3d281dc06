#pragma once
// The safety layer: the car never drives faster than it can stop, at
// max_decel and after the sensors' latency, short of anything it has seen in
// the space it will sweep along its path. As Nav2's collision monitor's
// approach polygon, it looks along the motion ahead for the first pose that
// would touch a point and limits the speed to stop a standoff before it; here
// the motion is the path itself, not the current velocity held. Small pure
// functions; the tracker (tracker.hpp) applies them every step.
#include <span>

#include <Eigen/Core>

#include "parkstack/core/car.hpp"
#include "parkstack/core/pose.hpp"

namespace parkstack::controller {

/// The settings in stack's parameter table (section "safety").
struct SafetyParams {
  bool enabled = true;             // with sensors: limit the speed by what they see
  double standoff_m = 0.5;         // stop this far short of a seen object
  double lateral_margin_m = 0.15;  // the swept footprint is this much wider on each side
  double horizon_m = 8.0;          // how far along the path to look
  double replan_after_s = 10.0;    // blocked this long by something standing: replan around it
  double release_s = 0.5;          // the speed limit is the least of this long: a way that clears for
                                   // a blink (an echo lost, a beam gone by) does not start the car
};

/// The highest speed from which the car, reacting after `latency_s` and then
/// braking at `decel_mps2`, stops within `free_m` (0 when there is no room).
double stop_within_speed_limit(double free_m, double decel_mps2, double latency_s);

/// A pose along the path ahead and its arc length from the car (m).
struct PoseAhead {
  core::Pose pose;
  double s_m = 0.0;
};

/// The arc length to the first pose ahead whose footprint, widened by
/// `lateral_margin_m` each side, holds a point; +infinity when none does.
double free_distance(std::span<const PoseAhead> ahead, std::span<const Eigen::Vector2d> points,
                     const core::CarParams& car, double lateral_margin_m);

}  // namespace parkstack::controller
