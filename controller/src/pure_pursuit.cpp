#include "parkstack/controller/pure_pursuit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "parkstack/core/geometry.hpp"
#include "parkstack/core/kinematics.hpp"

namespace parkstack::controller {

namespace {
constexpr double kSteerPreview = 3.0;          // m of path ahead scanned for curvature changes
constexpr std::size_t kProjectionWindow = 200; // path samples searched ahead of the last projection
// The last projection is of the pose predicted over the actuation delay: the
// car itself may still be this many samples behind it.
constexpr std::size_t kErrorSearchBack = 60;
constexpr double kStraight = 1e-9;             // 1/m: a curvature below this is a straight line
constexpr double kMinTargetDistance2 = 1e-6;   // m^2: keeps the pursuit arc finite at the target
constexpr double kEndPlaneRange = 0.5;         // m from a piece's end where its end plane counts
constexpr double kEndReached = 0.0005;         // m: this close to a piece's end (beyond the distance braking takes), the car stops there
// The feedforward curvature is the path's this far ahead of the car: a car
// stopped just short of a change of curvature steers to the new one.
constexpr double kFeedforwardPreview = 0.005;  // m
}  // namespace

PurePursuit::PurePursuit(const core::Path& path, const core::CarParams& car, const ControllerParams& params,
                         bool steer_first)
    : car_(car), params_(params) {
  for (std::size_t i = 0; i < path.points.size(); ++i) {
    const auto& pt = path.points[i];
    const int gear = static_cast<int>(pt.direction);
    if (pieces_.empty() || pieces_.back().gear != gear) {
      pieces_.push_back({{}, {}, gear});
      // A cusp point appears once per direction; the new piece starts there.
    }
    Piece& p = pieces_.back();
    p.s.push_back(p.points.empty() ? 0.0 : p.s.back() + core::distance(p.points.back().pose, pt.pose));
    p.points.push_back(pt);
  }
  std::erase_if(pieces_, [](const Piece& p) { return p.points.size() < 2 || p.length() <= 0.0; });
  waiting_for_wheels_ = steer_first && params.steer_in_place && !pieces_.empty();
}

double stopping_distance(double speed_mps, double decel_mps2, double speed_lag_s) {
  // A first-order lag of tau under a command that ramps down at a: the car
  // covers v tau more than the ramp's v^2 / 2a.
  const double v = std::abs(speed_mps);
  return v * speed_lag_s + v * v / (2.0 * decel_mps2);
}

double braking_speed_limit(double distance_m, double speed_mps, double decel_mps2, double speed_lag_s) {
  // The command that ramps to zero on what is left once the lag has been driven
  // out at the car's own speed (not the command's: under a lag it is the higher).
  const double left = std::max(0.0, distance_m - std::abs(speed_mps) * speed_lag_s);
  return std::sqrt(2.0 * decel_mps2 * left);
}

double steering_lag_speed_limit(double steer_gap_rad, double curvature_gap_per_m, double steer_rate_radps,
                                double heading_budget_rad) {
  // The wheels close the gap in gap / rate seconds, the curvature error falling
  // about linearly meanwhile: the heading lost is v (gap / rate) curvature_gap / 2.
  const double cost = std::abs(steer_gap_rad) * std::abs(curvature_gap_per_m);
  if (cost <= 0.0) return std::numeric_limits<double>::infinity();
  return 2.0 * heading_budget_rad * steer_rate_radps / cost;
}

PurePursuit::Projection PurePursuit::project(const Piece& p, const Eigen::Vector2d& q, std::size_t from) const {
  Projection best{from, p.s[from], std::numeric_limits<double>::infinity()};
  // Search a window ahead of the last projection: the path may pass near itself.
  const std::size_t last = std::min(p.points.size() - 1, from + kProjectionWindow);
  for (std::size_t i = from; i < last; ++i) {
    const core::SegmentProjection sp =
        core::project_on_segment(q, p.points[i].pose.position(), p.points[i + 1].pose.position());
    if (sp.distance < best.distance) best = {i, p.s[i] + sp.t * (p.s[i + 1] - p.s[i]), sp.distance};
  }
  return best;
}

Eigen::Vector2d PurePursuit::point_at(const Piece& p, double s) const {
  if (s >= p.length()) {
    // Beyond the end the piece runs on with its end curvature (RS pieces end on
    // arcs or straights), so a piece shorter than the lookahead is still followed
    // along its own curve and the target never degenerates near a stop.
    const core::Pose& end = p.points.back().pose;
    const double k = p.points.back().curvature;
    const double u = p.gear * (s - p.length());  // signed arc length, as in the path's sampling
    if (std::abs(k) < kStraight) return end.position() + u * Eigen::Vector2d(std::cos(end.heading), std::sin(end.heading));
    const double h = end.heading + k * u;
    return end.position() + Eigen::Vector2d(std::sin(h) - std::sin(end.heading), std::cos(end.heading) - std::cos(h)) / k;
  }
  const auto it = std::upper_bound(p.s.begin(), p.s.end(), s);
  const std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(1, it - p.s.begin())) - 1;
  const double span = p.s[i + 1] - p.s[i];
  const double t = span > 0.0 ? (s - p.s[i]) / span : 0.0;
  return p.points[i].pose.position() + t * (p.points[i + 1].pose.position() - p.points[i].pose.position());
}

double PurePursuit::pursuit_curvature(const core::Pose& pose, const Eigen::Vector2d& target) const {
  // The arc through the rear axle, tangent to the car, through the target. Its
  // centre is the instantaneous centre of rotation, the same whichever way the
  // car drives, so one formula serves both gears.
  const Eigen::Vector2d d = target - pose.position();
  const double lateral = -std::sin(pose.heading) * d.x() + std::cos(pose.heading) * d.y();
  const double dist2 = std::max(d.squaredNorm(), kMinTargetDistance2);
  return 2.0 * lateral / dist2;
}

double PurePursuit::steer_towards(const Piece& p, const Projection& proj, const core::Pose& pose,
                                  const Eigen::Vector2d& target) const {
  double curvature = pursuit_curvature(pose, target);
  if (params_.curvature_feedforward) {
    // The path's pose and curvature at the projection; on the path the two
    // pursuit terms cancel and the car steers exactly the path's curvature.
    const std::size_t i = proj.index;
    const double span = p.s[i + 1] - p.s[i];
    const double t = span > 0.0 ? std::clamp((proj.s - p.s[i]) / span, 0.0, 1.0) : 0.0;
    const core::Pose& a = p.points[i].pose;
    const core::Pose& b = p.points[i + 1].pose;
    const core::Pose on_path{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y),
                             a.heading + t * core::normalize_angle(b.heading - a.heading)};
    curvature += curvature_at(p, proj.s + kFeedforwardPreview) - pursuit_curvature(on_path, target);
  }
  const double max_steer = car_.max_steer_rad();
  return std::clamp(std::atan(car_.wheelbase * curvature), -max_steer, max_steer);
}

double PurePursuit::curvature_at(const Piece& p, double s) const {
  // A point's curvature is that of the path arriving at it.
  const auto it = std::lower_bound(p.s.begin(), p.s.end(), s);
  return it == p.s.end() ? p.points.back().curvature : p.points[static_cast<std::size_t>(it - p.s.begin())].curvature;
}

double PurePursuit::steering_speed_limit(const Piece& p, const Projection& proj, double steer_rad,
                                         double speed_mps) const {
  // The wheels turn at a limited rate: arrive at a change of curvature no
  // sooner than they can follow it, or the car leaves the path while they catch up.
  // Only the path's own changes count: where the curvature stays as it is, a
  // wheel angle that differs from it is the tracker correcting, and slowing
  // down for it would only make the car creep along every full-lock arc.
  double limit = params_.cruise_speed_mps;
  const double here = p.points[std::min(proj.index + 1, p.points.size() - 1)].curvature;
  for (std::size_t j = proj.index + 1; j < p.points.size() && p.s[j] - proj.s < kSteerPreview; ++j) {
    if (std::abs(p.points[j].curvature - here) < kStraight) continue;
    const double needed = std::abs(std::atan(car_.wheelbase * p.points[j].curvature) - steer_rad);
    if (needed < params_.steer_in_place_tolerance_rad) continue;
    // With feedforward the change is steered from kFeedforwardPreview before it.
    const double ahead = p.s[j] - proj.s - (params_.curvature_feedforward ? kFeedforwardPreview : 0.0);
    limit = std::min(limit, std::max(ahead, 0.0) * params_.max_steer_rate_radps / needed);
    if (params_.curvature_feedforward) {
      // And only then do the wheels start to turn: arrive there no faster than
      // their lag allows, braking to it at max_decel (speed in proportion to
      // the distance asks for more than that at cruise speed; pure pursuit's
      // lookahead used to hide the late arrival).
      const double curvature_gap = std::abs(p.points[j].curvature - core::steer_curvature(steer_rad, car_.wheelbase));
      const double at_change = steering_lag_speed_limit(needed, curvature_gap, params_.max_steer_rate_radps,
                                                        params_.steer_lag_heading_budget_rad);
      const double left = std::max(0.0, ahead - std::abs(speed_mps) * params_.speed_lag_s);
      limit = std::min(limit, std::sqrt(at_change * at_change + 2.0 * params_.max_decel_mps2 * left));
    }
  }
  return limit;
}

PathError PurePursuit::path_error(const core::Pose& pose) const {
  if (piece_ >= pieces_.size()) return {};
  const Piece& p = pieces_[piece_];
  const Projection proj = project(p, pose.position(), hint_ > kErrorSearchBack ? hint_ - kErrorSearchBack : 0);
  const std::size_t nearer = proj.s - p.s[proj.index] <= p.s[proj.index + 1] - proj.s ? proj.index : proj.index + 1;
  return {proj.distance, core::heading_difference(pose.heading, p.points[nearer].pose.heading)};
}

Command PurePursuit::update(const core::Pose& pose, double speed_mps, double steer_rad, double dt_s) {
  Command cmd;
  if (piece_ >= pieces_.size()) {
    cmd.finished = std::abs(speed_mps) < params_.stop_speed_mps;
    cmd.gear = pieces_.empty() ? 1 : pieces_.back().gear;
    return cmd;
  }
  const Piece& p = pieces_[piece_];
  cmd.gear = p.gear;
  const Projection proj = project(p, pose.position(), hint_);
  hint_ = proj.index;
  const double remaining = p.length() - proj.s;

  // Lookahead grows with speed within [min, max]. It never reaches into the next
  // piece: past the cusp or goal the target runs on along the piece's end curve,
  // which brings the heading in line as the car stops.
  const double lookahead = std::clamp(params_.lookahead_gain_s * std::abs(speed_mps), params_.lookahead_min_m,
                                      params_.lookahead_max_m);
  const double target_s = proj.s + lookahead;
  cmd.lookahead = point_at(p, target_s);
  cmd.steer_rad = steer_towards(p, proj, pose, cmd.lookahead);

  // Where the car projects onto the end of the piece (or past it), it stops.
  const core::Pose& end = p.points.back().pose;
  const Eigen::Vector2d end_dir = p.gear * Eigen::Vector2d(std::cos(end.heading), std::sin(end.heading));
  // The end plane only counts near the end: a curving piece can put the car
  // behind its end tangent long before it gets there.
  const double along_end = (end.position() - pose.position()).dot(end_dir);
  const double to_end = remaining < kEndPlaneRange ? std::min(remaining, along_end) : remaining;
  // Brake where the ramp to zero ends on the piece's end: parking pieces can be
  // centimetres long, and a fixed stopping distance would cut every one short.
  const bool at_end = to_end <= kEndReached + stopping_distance(speed_mps, params_.max_decel_mps2, params_.speed_lag_s);

  if (waiting_for_wheels_) {
    // Steer in place before the next piece: wheels to its first curvature, car still.
    const double max_steer = car_.max_steer_rad();
    cmd.steer_rad = std::clamp(std::atan(car_.wheelbase * p.points.front().curvature), -max_steer, max_steer);
    speed_cmd_ = 0.0;
    cmd.speed_mps = 0.0;
    if (std::abs(steer_rad - cmd.steer_rad) <= params_.steer_in_place_tolerance_rad) waiting_for_wheels_ = false;
    return cmd;
  }

  // Speed profile: cruise, limited so that max_decel stops the car on the piece's end.
  // A creep speed keeps the last millimetres from taking forever.
  const double braking = braking_speed_limit(std::max(0.0, to_end), speed_mps, params_.max_decel_mps2, params_.speed_lag_s);
  const double limit = std::min({params_.cruise_speed_mps, braking, steering_speed_limit(p, proj, steer_rad, speed_mps)});
  double target = at_end ? 0.0 : std::max(limit, params_.creep_speed_mps);
  if (params_.curvature_feedforward) {
    // No creep floor here: where the wheels are far from their command the car
    // waits for them, as it does at a cusp.
    const double gap = cmd.steer_rad - steer_rad;
    const double curvature_gap = (std::tan(cmd.steer_rad) - std::tan(steer_rad)) / car_.wheelbase;
    target = std::min(target, steering_lag_speed_limit(gap, curvature_gap, params_.max_steer_rate_radps,
                                                       params_.steer_lag_heading_budget_rad));
  }
  const double current = std::abs(speed_cmd_);
  const double next = target > current ? std::min(target, current + params_.max_accel_mps2 * dt_s)
                                       : std::max(target, current - params_.max_decel_mps2 * dt_s);
  speed_cmd_ = p.gear * next;
  cmd.speed_mps = speed_cmd_;

  if (at_end && std::abs(speed_mps) < params_.stop_speed_mps) {
    cmd.stopped_at = end;
    ++piece_;
    hint_ = 0;
    speed_cmd_ = 0.0;
    cmd.speed_mps = 0.0;
    if (piece_ < pieces_.size()) waiting_for_wheels_ = params_.steer_in_place;
    else cmd.finished = true;
  }
  return cmd;
}

}  // namespace parkstack::controller
