#pragma once
// Pure pursuit on the rear axle, forward and reverse, with a stop at every
// cusp and at the goal. The path is split at cusps into single-direction pieces,
// each with its speed profile (speed_profile.hpp): a driver's pace, set by the
// car's limits, the curvature and the clearance along the piece.
#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "parkstack/controller/safety.hpp"
#include "parkstack/controller/speed_profile.hpp"
#include "parkstack/core/car.hpp"
#include "parkstack/core/path.hpp"

namespace parkstack::controller {

/// Defaults suit parking speeds. The fields in stack's parameter table (`parkstack
/// params`) are set from a scenario or the CLI; stop_speed_mps,
/// steer_lag_heading_budget_rad and steer_in_place_tolerance_rad are tuned
/// constants, set from C++ only; the actuators' two come from the car.
struct ControllerParams {
  double lookahead_min_m = 0.4;
  double lookahead_max_m = 1.5;
  double lookahead_gain_s = 1.0;   // lookahead = gain * |speed|, within [min, max]
  double cruise_speed_mps = 2.0;   // forward, in the open
  double reverse_speed_mps = 1.0;  // in reverse, in the open
  double max_accel_mps2 = 1.0;
  double max_decel_mps2 = 1.0;
  double max_lateral_accel_mps2 = 1.0;
  // Nav2's proximity rule: walking pace within proximity_distance_m of
  // anything, cruise speed from twice that.
  double walking_speed_mps = 1.0;
  double proximity_distance_m = 1.0;
  // A change of curvature is steered while rolling (speed_profile.hpp): its
  // footprint may stray this share of the clearance around it, at most
  // max_transition_deviation_m (and at least steer_lag_heading_budget_rad at
  // the farthest corner, where the clearance is unknown or nil).
  double transition_clearance_share = 0.25;
  double max_transition_deviation_m = 0.10;
  double max_steer_rate_radps = 1.0;
  double stop_speed_mps = 0.01;    // below this the car counts as stopped
  double creep_speed_mps = 0.05;   // the least speed commanded short of a stop
  bool steer_in_place = true;      // at a cusp, wait until the wheels reach the next piece's curvature
  // Steer the path's own curvature where the car is and let pure pursuit add
  // only its correction (what it commands here less what it would command on
  // the path), and drive no faster than the wheels follow a change of it, down
  // to a stop: plain pure pursuit cuts every change of curvature by about the
  // lookahead, millimetres that a slot with centimetres to spare cannot take.
  bool curvature_feedforward = true;
  double steer_lag_heading_budget_rad = 0.002;  // heading a lagging wheel may cost (feedforward only)
  double steer_in_place_tolerance_rad = 0.02;
  bool pose_filter = true;          // steer on the Kalman-filtered pose, not the raw measurement (tracker.hpp)
  bool delay_compensation = true;   // steer for the pose the car has when the command acts,
                                    // and brake for the speed lag
  // The actuators as calibrated (not settings: the closed loop copies them
  // from the car it drives when delay_compensation is on).
  double actuation_delay_s = 0.0;
  double speed_lag_s = 0.0;  // first-order time constant of the speed's response
};

/// How far (m) the car at `speed_mps` drives once the command ramps down to
/// zero at `decel_mps2`, when its speed lags the command by `speed_lag_s`.
double stopping_distance(double speed_mps, double decel_mps2, double speed_lag_s);
/// The speed to command so that the car at `speed_mps` still stops within
/// `distance_m` (the inverse of stopping_distance for a car at its command).
double braking_speed_limit(double distance_m, double speed_mps, double decel_mps2, double speed_lag_s);
/// The speed at which wheels `steer_gap_rad` from their command, turning at
/// `steer_rate_radps`, while the curvature is `curvature_gap_per_m` off, turn
/// the car at most `heading_budget_rad` off its path before they catch up
/// (about half the gap's curvature over the distance driven meanwhile).
double steering_lag_speed_limit(double steer_gap_rad, double curvature_gap_per_m, double steer_rate_radps,
                                double heading_budget_rad);

struct Command {
  double speed_mps = 0.0;  // signed target speed: negative in reverse
  double steer_rad = 0.0;  // target front-wheel angle
  int gear = 1;
  Eigen::Vector2d lookahead{0.0, 0.0};
  bool finished = false;   // stopped at the end of the last piece
  // Set on the step the car stopped at the end of a piece (a cusp, or the
  // path's end when `finished`): the pose it was to stop at.
  std::optional<core::Pose> stopped_at;
};

/// How far the car is off its path: the supervisor's view (replanning.hpp).
struct PathError {
  double cross_track_m = 0.0;      // to the current piece
  double heading_error_rad = 0.0;  // against the path's heading at the nearest point
};

/// Clearance (m) of the footprint at a pose, from the map.
using ClearanceQuery = std::function<double(const core::Pose&)>;

class PurePursuit {
 public:
  /// `steer_first`: before moving, turn the wheels to the path's first
  /// curvature (a path planned from a standing car, e.g. after a replan).
  /// `clearance` sets the pace along the path; without it every point counts
  /// as touching something (walking pace, the least transitions).
  PurePursuit(const core::Path& path, const core::CarParams& car, const ControllerParams& params,
              bool steer_first = false, const ClearanceQuery& clearance = {});

  /// One control step from the measured pose and speed (m/s, signed), no faster
  /// than `speed_cap_mps` (the safety layer's; it may stop the car anywhere).
  Command update(const core::Pose& pose, double speed_mps, double steer_rad, double dt_s,
                 double speed_cap_mps = std::numeric_limits<double>::infinity());

  /// Cross-track and heading error of the pose against the current piece.
  PathError path_error(const core::Pose& pose) const;
  /// The wheel angle that keeps the car on the current piece, as update()
  /// steers it, without moving on (for braking along the path); none at a
  /// standstill between pieces.
  std::optional<double> steer_along(const core::Pose& pose, double speed_mps) const;
  /// Where the car, steered along the current piece, stands after `distance_m`
  /// more of it: the path's pose there with the car's offset and heading error
  /// carried over (at most the piece's end).
  core::Pose pose_along(const core::Pose& pose, double distance_m) const;
  /// pose_along at 0, step_m, 2 step_m, ... up to horizon_m or the piece's end, projected once
  /// (a step of 0: at 0 and the horizon).
  std::vector<PoseAhead> poses_along(const core::Pose& pose, double step_m, double horizon_m) const;
  /// The car was stopped by someone else: speed up again from standstill.
  void halted() { speed_cmd_ = 0.0; }

 private:
  // A change of curvature steered as a linear ramp of the curvature, centred on it.
  struct Transition {
    double s;       // arc length of the change
    double half_m;  // the ramp runs from s - half_m to s + half_m
    double curvature_from, curvature_to;  // 1/m
  };
  struct Piece {
    std::vector<core::PathPoint> points;
    std::vector<double> s;  // arc length at each point
    int gear;
    SpeedProfile pace;
    std::vector<Transition> transitions;
    double length() const { return s.back(); }
  };
  struct Projection {
    std::size_t index;  // segment [index, index + 1]
    double s;           // arc length of the projection
    double distance;
  };

  Projection project(const Piece& p, const Eigen::Vector2d& q, std::size_t from) const;
  Eigen::Vector2d point_at(const Piece& p, double s) const;
  double lookahead(double speed_mps) const;
  double pursuit_curvature(const core::Pose& pose, const Eigen::Vector2d& target) const;
  double steer_towards(const Piece& p, const Projection& proj, const core::Pose& pose, const Eigen::Vector2d& target) const;
  double curvature_at(const Piece& p, double s) const;
  const Transition* transition_at(const Piece& p, double s) const;  // the ramp s is on, if any
  core::Pose pose_at(const Piece& p, std::size_t segment, double s) const;  // on [segment, segment + 1]
  // The piece's limits (speed_profile.hpp) from its curvature and clearance, and its transitions.
  void plan_pace(Piece& p, const ClearanceQuery& clearance) const;

  core::CarParams car_;
  ControllerParams params_;
  std::vector<Piece> pieces_;
  std::size_t piece_ = 0;
  std::size_t hint_ = 0;  // projection search starts here: the car moves forward along a piece
  double speed_cmd_ = 0.0;
  bool waiting_for_wheels_ = false;
};

}  // namespace parkstack::controller
