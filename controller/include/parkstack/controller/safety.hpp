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

/// `p` in the frame of the car at `pose` (x forward from the rear axle, y left).
Eigen::Vector2d in_car_frame(const core::Pose& pose, const Eigen::Vector2d& p);

/// Whether `p` is within the car's body at `pose`, widened by the margins on each side and at each end.
bool inside_footprint(const core::Pose& pose, const Eigen::Vector2d& p, const core::CarParams& car, double lateral_margin_m,
                      double longitudinal_margin_m = 0.0);

/// Whether a moving object, at `now_points` now and going at `velocity`, can
/// meet the car within `horizon_s` if the car drives on along `ahead` at
/// `speed_mps` or speeds up at `accel_mps2` (its footprint widened by
/// `margin_m` all round). If not, braking for where the object is going could
/// only hold the car in its way (a pedestrian walking towards the front of a
/// car that reverses away from them): the safety layer then brakes only for
/// where it is now; so too for one that walks into the end the car leaves
/// behind (walks_into_trailing_end), whose predicted motion is often biased
/// by the car's own (an ultrasonic echo is placed on the sensor's axis).
bool may_meet_driving_on(std::span<const PoseAhead> ahead, std::span<const Eigen::Vector2d> now_points,
                         const Eigen::Vector2d& velocity, double horizon_s, double speed_mps, double accel_mps2,
                         const core::CarParams& car, double margin_m);

/// Whether a moving object, at `now_points` now and going at `velocity`, would
/// first meet the car standing at `pose` (widened by `margin_m` all round)
/// within `horizon_s` on its half away from the way it drives (`forward` or
/// not): it walks into the back of a car that is leaving.
bool walks_into_trailing_end(const core::Pose& pose, bool forward, std::span<const Eigen::Vector2d> now_points,
                             const Eigen::Vector2d& velocity, double horizon_s, const core::CarParams& car, double margin_m);

/// The arc length to the first pose ahead whose footprint, widened by
/// `lateral_margin_m` each side, holds a point; +infinity when none does. The
/// first pose is where the car stands: a point inside its footprint there is
/// left out, and one beside it within the margin counts only where a pose's
/// own footprint holds it.
double free_distance(std::span<const PoseAhead> ahead, std::span<const Eigen::Vector2d> points,
                     const core::CarParams& car, double lateral_margin_m);

}  // namespace parkstack::controller
