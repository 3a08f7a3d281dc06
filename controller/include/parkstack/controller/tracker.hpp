#pragma once
// The controller as the car runs it, one step at a time: filter the measured
// pose (pose_filter.hpp), predict it over the actuation delay
// (delay_compensator.hpp), follow the path with pure pursuit, and stop to ask
// for a new path when the car leaves the corridor around it or stops off a
// cusp or the goal (replanning.hpp). Whoever owns the planner answers the
// request with replace_path() or keep_path().
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "parkstack/controller/delay_compensator.hpp"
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
};

class Tracker {
 public:
  Tracker(const core::Path& path, const core::Scenario& scenario, const TrackerParams& params, ClearanceQuery clearance);

  Command update(const Measurement& measurement);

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
};

}  // namespace parkstack::controller
