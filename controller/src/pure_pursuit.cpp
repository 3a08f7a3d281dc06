#include "parkstack/controller/pure_pursuit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "parkstack/core/geometry.hpp"
#include "parkstack/core/kinematics.hpp"

namespace parkstack::controller {

namespace {
// m either side of a change of curvature whose least clearance sets its transition:
// the ramp itself and the metres in which pure pursuit takes out its offset.
constexpr double kTransitionClearanceWindow = 2.0;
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
                         bool steer_first, const ClearanceQuery& clearance)
    : car_(car), params_(params) {
  for (std::size_t i = 0; i < path.points.size(); ++i) {
    const auto& pt = path.points[i];
    const int gear = static_cast<int>(pt.direction);
    if (pieces_.empty() || pieces_.back().gear != gear) {
      pieces_.push_back({{}, {}, gear, {}, {}});
      // A cusp point appears once per direction; the new piece starts there.
    }
    Piece& p = pieces_.back();
    p.s.push_back(p.points.empty() ? 0.0 : p.s.back() + core::distance(p.points.back().pose, pt.pose));
    p.points.push_back(pt);
  }
  std::erase_if(pieces_, [](const Piece& p) { return p.points.size() < 2 || p.length() <= 0.0; });
  for (Piece& p : pieces_) plan_pace(p, clearance);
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
    if (const Transition* ramp = transition_at(p, proj.s)) {
      // On a transition the car strays off the path on purpose (speed_profile.hpp):
      // pursuit would pull it back and undo the ramp, so the ramp is driven as it
      // is, and pursuit takes out the small offset it leaves once it ends.
      const double share = (proj.s - (ramp->s - ramp->half_m)) / (2.0 * ramp->half_m);
      curvature = ramp->curvature_from + share * (ramp->curvature_to - ramp->curvature_from);
    } else {
      // The path's pose and curvature at the projection; on the path the two
      // pursuit terms cancel and the car steers exactly the path's curvature.
      curvature += curvature_at(p, proj.s + kFeedforwardPreview) -
                   pursuit_curvature(pose_at(p, proj.index, proj.s), target);
    }
  }
  const double max_steer = car_.max_steer_rad();
  return std::clamp(std::atan(car_.wheelbase * curvature), -max_steer, max_steer);
}

double PurePursuit::curvature_at(const Piece& p, double s) const {
  // A point's curvature is that of the path arriving at it.
  const auto it = std::lower_bound(p.s.begin(), p.s.end(), s);
  return it == p.s.end() ? p.points.back().curvature : p.points[static_cast<std::size_t>(it - p.s.begin())].curvature;
}

void PurePursuit::plan_pace(Piece& p, const ClearanceQuery& clearance) const {
  const std::size_t n = p.points.size();
  std::vector<double> clear(n, 0.0);
  if (clearance) {
    for (std::size_t i = 0; i < n; ++i) clear[i] = clearance(p.points[i].pose);
  }
  const double cruise = p.gear > 0 ? params_.cruise_speed_mps : params_.reverse_speed_mps;
  std::vector<double> limit(n);
  for (std::size_t i = 0; i < n; ++i) {
    limit[i] = std::min({cruise, lateral_accel_speed_limit(p.points[i].curvature, params_.max_lateral_accel_mps2),
                         proximity_speed_limit(clear[i], params_.proximity_distance_m, params_.walking_speed_mps,
                                               cruise)});
  }
  // The changes of curvature: point j's curvature is that of the path arriving
  // at it, so the change is at j when the next point's differs.
  std::vector<std::size_t> changes;
  for (std::size_t j = 1; j + 1 < n; ++j) {
    if (std::abs(p.points[j + 1].curvature - p.points[j].curvature) >= kStraight) changes.push_back(j);
  }
  const double reach = core::max_corner_radius(car_);
  const double least_allowed = params_.steer_lag_heading_budget_rad * reach;
  std::vector<SpeedZone> zones;
  for (std::size_t c = 0; c < changes.size(); ++c) {
    const std::size_t j = changes[c];
    const double at = p.s[j];
    // The least clearance around the change.
    const auto first = std::lower_bound(p.s.begin(), p.s.end(), at - kTransitionClearanceWindow) - p.s.begin();
    const auto last = std::upper_bound(p.s.begin(), p.s.end(), at + kTransitionClearanceWindow) - p.s.begin();
    const double room = *std::min_element(clear.begin() + first, clear.begin() + last);
    // (In the open the room is infinite: the cap holds, even at a nil share.)
    const double share = std::isinf(room) ? params_.max_transition_deviation_m
                                          : params_.transition_clearance_share * room;
    const double allowed = std::max(least_allowed, std::min(share, params_.max_transition_deviation_m));
    const double gap = p.points[j + 1].curvature - p.points[j].curvature;
    double length = transition_length_limit(gap, reach, allowed);
    // Ramps neither overlap nor leave the piece: the wheels stand at the first
    // curvature at its start and the car stops at its end.
    length = std::min({length, 2.0 * at, 2.0 * (p.length() - at)});
    if (c > 0) length = std::min(length, at - p.s[changes[c - 1]]);
    if (c + 1 < changes.size()) length = std::min(length, p.s[changes[c + 1]] - at);
    const double speed = transition_speed_limit(length, gap, car_.wheelbase, params_.max_steer_rate_radps);
    p.transitions.push_back({at, 0.5 * length, p.points[j].curvature, p.points[j + 1].curvature});
    zones.push_back({at - 0.5 * length, at + 0.5 * length, speed});
  }
  p.pace = SpeedProfile(p.s, std::move(limit), zones, params_.max_decel_mps2);
}

const PurePursuit::Transition* PurePursuit::transition_at(const Piece& p, double s) const {
  for (const Transition& t : p.transitions) {
    if (t.half_m > 0.0 && std::abs(s - t.s) < t.half_m) return &t;
  }
  return nullptr;
}

core::Pose PurePursuit::pose_at(const Piece& p, std::size_t i, double s) const {
  const double span = p.s[i + 1] - p.s[i];
  const double t = span > 0.0 ? std::clamp((s - p.s[i]) / span, 0.0, 1.0) : 0.0;
  const core::Pose& a = p.points[i].pose;
  const core::Pose& b = p.points[i + 1].pose;
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.heading + t * core::normalize_angle(b.heading - a.heading)};
}

double PurePursuit::lookahead(double speed_mps) const {
  return std::clamp(params_.lookahead_gain_s * std::abs(speed_mps), params_.lookahead_min_m, params_.lookahead_max_m);
}

std::optional<double> PurePursuit::steer_along(const core::Pose& pose, double speed_mps) const {
  if (piece_ >= pieces_.size() || waiting_for_wheels_) return std::nullopt;
  const Piece& p = pieces_[piece_];
  const Projection proj = project(p, pose.position(), hint_);
  return steer_towards(p, proj, pose, point_at(p, proj.s + lookahead(speed_mps)));
}

core::Pose PurePursuit::pose_along(const core::Pose& pose, double distance_m) const {
  return poses_along(pose, distance_m, distance_m).back().pose;
}

std::vector<PoseAhead> PurePursuit::poses_along(const core::Pose& pose, double step_m, double horizon_m) const {
  if (piece_ >= pieces_.size()) return {{pose, 0.0}};
  const Piece& p = pieces_[piece_];
  const Projection proj = project(p, pose.position(), hint_);
  // The car's offset from the path where it is, in the path's frame, carried
  // to the path's pose further on (on the piece: the car stops at its end).
  const auto on_path = [&](double along) {  // the path's pose `along` the piece
    const double at = std::clamp(along, 0.0, p.length());
    const auto after = std::upper_bound(p.s.begin(), p.s.end(), at) - p.s.begin();
    return pose_at(p, std::min(static_cast<std::size_t>(std::max<std::ptrdiff_t>(1, after)), p.points.size() - 1) - 1, at);
  };
  const core::Pose here = on_path(proj.s);
  const Eigen::Vector2d normal(-std::sin(here.heading), std::cos(here.heading));
  const double lateral = (pose.position() - here.position()).dot(normal);
  const double heading_error = core::normalize_angle(pose.heading - here.heading);
  std::vector<PoseAhead> out;
  for (int k = 0;; ++k) {
    const double d = step_m > 0.0 ? std::min(k * step_m, horizon_m) : horizon_m;
    const core::Pose there = on_path(proj.s + d);
    const Eigen::Vector2d there_normal(-std::sin(there.heading), std::cos(there.heading));
    out.push_back({{there.x + lateral * there_normal.x(), there.y + lateral * there_normal.y(), there.heading + heading_error}, d});
    if (d >= horizon_m || proj.s + d >= p.length()) break;
  }
  return out;
}

PathError PurePursuit::path_error(const core::Pose& pose) const {
  if (piece_ >= pieces_.size()) return {};
  const Piece& p = pieces_[piece_];
  const Projection proj = project(p, pose.position(), hint_ > kErrorSearchBack ? hint_ - kErrorSearchBack : 0);
  const std::size_t nearer = proj.s - p.s[proj.index] <= p.s[proj.index + 1] - proj.s ? proj.index : proj.index + 1;
  return {proj.distance, core::heading_difference(pose.heading, p.points[nearer].pose.heading)};
}

Command PurePursuit::update(const core::Pose& pose, double speed_mps, double steer_rad, double dt_s,
                            double speed_cap_mps) {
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
  cmd.lookahead = point_at(p, proj.s + lookahead(speed_mps));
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

  // The piece's profile, limited so that max_decel stops the car on the piece's end.
  // A creep speed keeps the last millimetres from taking forever.
  const double braking = braking_speed_limit(std::max(0.0, to_end), speed_mps, params_.max_decel_mps2, params_.speed_lag_s);
  const double limit = std::min(braking, p.pace.at(proj.s));
  double target = at_end ? 0.0 : std::min(std::max(limit, params_.creep_speed_mps), speed_cap_mps);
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
