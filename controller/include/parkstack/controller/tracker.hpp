#pragma once
// The controller as the car runs it, one step at a time: filter the measured
// pose (pose_filter.hpp), predict it over the actuation delay
// (delay_compensator.hpp), follow the path with pure pursuit, and stop to ask
// for a new path when the car leaves the corridor around it or stops off a
// cusp or the goal (replanning.hpp). Whoever owns the planner answers the
// request with replace_path() or keep_path(). With sensors (perception.hpp),
// the safety layer (safety.hpp) caps the speed by what they see, holds the car
// while its way is blocked and, blocked by something that stands, asks for a
// path around it.
#include <cstddef>
#include <deque>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "parkstack/controller/delay_compensator.hpp"
#include "parkstack/controller/perception.hpp"
#include "parkstack/controller/pose_filter.hpp"
#include "parkstack/controller/pure_pursuit.hpp"
#include "parkstack/controller/replanning.hpp"
#include "parkstack/core/scenario.hpp"

namespace parkstack::controller {

/// What the sensors report every step.
struct Measurement {
  core::Pose pose;         // noisy
  double speed_mps = 0.0;  // wheel odometry, signed
  double steer_rad = 0.0;  // wheel angle
};

struct TrackerParams {
  ControllerParams controller;
  ReplanParams replan;
  PoseFilterParams filter;          // its sensor noise is the caller's to set
  double dt_s = 0.01;
  SafetyParams safety;
  double sensing_latency_s = 0.0;   // from an echo to a command that acts on it, the caller's to set
};

class Tracker {
 public:
  Tracker(const core::Path& path, const core::Scenario& scenario, const TrackerParams& params, ClearanceQuery clearance);

  Command update(const Measurement& measurement);

  /// Gives the car sensors (a world with agents): the perception's map and layout.
  void enable_sensing(std::vector<core::RangeSensor> sensors, MapRayQuery map, const PerceptionParams& params = {});
  /// The echoes that reached the car at time t (s), before update() at t.
  void perceive(double t_s, std::span<const core::RangeReturn> echoes);
  /// The safety layer holds the car: something it saw stood within reach of the
  /// standoff in the last release_s (the car may creep up to the standoff meanwhile).
  bool held() const { return held_; }
  /// How long it has held the car (0 when it does not).
  double held_for_s() const { return held_ ? now_s_ - held_since_s_ : 0.0; }
  /// What the sensors track and what they saw standing in the way while the car
  /// was held, as circles, for a replan around it.
  core::Obstacles seen_obstacles() const;
  const Perception* perception() const { return perception_ ? &*perception_ : nullptr; }

  /// Set once the car stands still after a replan trigger: why it wants a path.
  const std::optional<std::string>& replan_request() const { return request_; }
  /// A new path from the estimated pose; tracking starts on it.
  void replace_path(const core::Path& path);
  /// No new path: drive on along the old one (the corridor re-arms once the car is back in it).
  void keep_path();

  const core::Pose& estimate() const { return estimate_; }
  /// Errors of a pose (e.g. the true one) against the current path.
  PathError path_error(const core::Pose& pose) const { return pursuit_->path_error(pose); }

 private:
  enum class Mode { tracking, braking, waiting };

  void estimate_pose(const Measurement& m);
  Command brake(const VehicleState& ahead, const Measurement& m);
  void trigger(std::string reason);
  bool may_replan() const;
  double clearance_ahead(const VehicleState& ahead) const;
  double safety_cap(const VehicleState& ahead);
  void remember_standing();

  core::Scenario scenario_;
  TrackerParams params_;
  ClearanceQuery clearance_;
  std::unique_ptr<PurePursuit> pursuit_;
  std::optional<PoseFilter> filter_;
  DelayCompensator compensator_;
  std::optional<Measurement> previous_;
  core::Pose estimate_;
  Mode mode_ = Mode::tracking;
  std::optional<std::string> request_;
  std::string pending_reason_;
  bool corridor_armed_ = true;
  double clearance_bound_;  // min_clearance_m, or less on a path that starts closer
  int attempts_ = 0;
  Command last_;
  // Sensing: the perception, the estimates it places echoes with, and the hold.
  std::optional<Perception> perception_;
  std::deque<std::pair<double, core::Pose>> estimates_;  // (t, estimate) over the last second
  double now_s_ = 0.0;
  std::map<std::pair<long, long>, Eigen::Vector2d> standing_;  // a point a 10 cm cell, seen while held
  std::deque<std::pair<double, double>> caps_;  // (t, the safety layer's speed limit) over release_s
  double last_blocked_s_ = -std::numeric_limits<double>::infinity();
  bool held_ = false;
  double held_since_s_ = 0.0;
};

}  // namespace parkstack::controller
