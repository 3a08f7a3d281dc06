#include "parkstack/controller/perception.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace parkstack::controller {

namespace {
// Single-link groups: a point joins every group it is near, which then merge.
std::vector<std::vector<Eigen::Vector2d>> cluster(const std::vector<Eigen::Vector2d>& points, double link_m) {
  std::vector<int> group(points.size(), -1);
  int groups = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (group[i] >= 0) continue;
    group[i] = groups;
    std::vector<std::size_t> frontier{i};
    while (!frontier.empty()) {
      const std::size_t a = frontier.back();
      frontier.pop_back();
      for (std::size_t b = 0; b < points.size(); ++b)
        if (group[b] < 0 && (points[a] - points[b]).norm() < link_m) {
          group[b] = groups;
          frontier.push_back(b);
        }
    }
    ++groups;
  }
  std::vector<std::vector<Eigen::Vector2d>> out(static_cast<std::size_t>(groups));
  for (std::size_t i = 0; i < points.size(); ++i) out[static_cast<std::size_t>(group[i])].push_back(points[i]);
  return out;
}

// Where two ranges from two sensors meet, inside both cones: the place one
// object at both ranges must be (the two circles' crossings, the one in both).
std::optional<Eigen::Vector2d> crossing_in_both(const core::RangeSensor& a, const core::RangeSensor& b, double ra, double rb,
                                                const core::Pose& pose) {
  const Eigen::Vector2d oa = core::sensor_origin(a, pose), ob = core::sensor_origin(b, pose), d = ob - oa;
  const double dist = d.norm();
  if (dist < 1e-9 || dist > ra + rb || dist < std::abs(ra - rb)) return std::nullopt;
  const double along = (ra * ra - rb * rb + dist * dist) / (2.0 * dist), across = std::sqrt(std::max(0.0, ra * ra - along * along));
  const Eigen::Vector2d mid = oa + along / dist * d, normal(-d.y() / dist, d.x() / dist);
  const auto in_cone = [&](const core::RangeSensor& s, const Eigen::Vector2d& o, const Eigen::Vector2d& q) {
    const double axis = pose.heading + s.axis_rad, bearing = std::atan2(q.y() - o.y(), q.x() - o.x());
    return std::abs(core::normalize_angle(bearing - axis)) <= s.half_angle_rad + 1e-9;
  };
  for (const double side : {1.0, -1.0}) {
    const Eigen::Vector2d q = mid + side * across * normal;
    if (in_cone(a, oa, q) && in_cone(b, ob, q)) return q;
  }
  return std::nullopt;
}

Eigen::Vector2d centre_of(const std::vector<Eigen::Vector2d>& points) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& p : points) c += p;
  return c / static_cast<double>(points.size());
}
}  // namespace

Perception::Perception(std::vector<core::RangeSensor> sensors, const PerceptionParams& params, MapRayQuery map)
    : sensors_(std::move(sensors)), params_(params), map_(std::move(map)) {}

std::vector<Eigen::Vector2d> Perception::unexplained_points(const core::RangeReturn& echo, const core::Pose& pose) const {
  std::vector<Eigen::Vector2d> out;
  if (!echo.range_m) return out;
  const core::RangeSensor& s = sensors_.at(echo.sensor);
  const double range = *echo.range_m;
  const Eigen::Vector2d from = core::sensor_origin(s, pose);
  std::vector<std::optional<double>> walls;  // the map's nearest obstacle along each ray of the cone
  double map_nearest = std::numeric_limits<double>::infinity();
  for (int j = 0; j < s.rays; ++j) {
    walls.push_back(map_(from, core::ray_angle(s, pose, j), s.max_range_m));
    if (walls.back() && *walls.back() >= s.min_range_m) map_nearest = std::min(map_nearest, *walls.back());
  }
  // The echo is the nearest hit of the cone: if the map's own nearest is as near, the map explains it.
  if (range >= map_nearest - params_.map_tolerance_m) return out;
  for (int j = 0; j < s.rays; ++j) {
    // The map leaves this ray free up to beyond the echo: something unmapped may be here.
    const auto& wall = walls[static_cast<std::size_t>(j)];
    const double angle = core::ray_angle(s, pose, j);
    if (!wall || *wall > range + params_.map_tolerance_m) out.push_back(from + range * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
  }
  return out;
}

void Perception::observe(std::span<const core::RangeReturn> echoes, const core::Pose& pose_then, double t_s) {
  std::vector<Eigen::Vector2d> points;
  std::vector<std::size_t> unexplained;  // the echoes that gave points
  for (std::size_t i = 0; i < echoes.size(); ++i) {
    clear_remembered(echoes[i], pose_then);
    const auto more = unexplained_points(echoes[i], pose_then);
    if (!more.empty()) unexplained.push_back(i);
    points.insert(points.end(), more.begin(), more.end());
  }
  // Where two ultrasonic arcs cross inside both cones the object is placed
  // better than by either arc: the group's centre (what the track follows,
  // and its velocity) is taken from the crossings in it. The arcs' points stay
  // what the safety layer brakes for: a crossing of two objects' arcs may be
  // neither.
  std::vector<Eigen::Vector2d> crossings;
  for (std::size_t a = 0; a < unexplained.size(); ++a)
    for (std::size_t b = a + 1; b < unexplained.size(); ++b) {
      const core::RangeReturn &ea = echoes[unexplained[a]], &eb = echoes[unexplained[b]];
      const core::RangeSensor &sa = sensors_.at(ea.sensor), &sb = sensors_.at(eb.sensor);
      if (!sa.ultrasonic || !sb.ultrasonic) continue;
      if (const auto q = crossing_in_both(sa, sb, *ea.range_m, *eb.range_m, pose_then)) crossings.push_back(*q);
    }
  for (const auto& p : points)
    if (const auto it = remembered_.find(cell_of(p)); it != remembered_.end()) it->second.seen_free = 0;
  std::vector<bool> continued(tracks_.size(), false);
  for (auto& group : cluster(points, params_.cluster_distance_m)) {
    std::vector<Eigen::Vector2d> placed;
    for (const auto& q : crossings)
      if (std::any_of(group.begin(), group.end(), [&](const Eigen::Vector2d& p) { return (p - q).norm() < params_.cluster_distance_m; }))
        placed.push_back(q);
    const Eigen::Vector2d c = centre_of(placed.empty() ? group : placed);
    // The nearest track not yet continued by this firing, within the gate of where it should be now.
    TrackedObject* best = nullptr;
    double best_d = params_.track_gate_m;
    std::size_t best_i = 0;
    for (std::size_t i = 0; i < tracks_.size(); ++i) {
      if (continued[i]) continue;
      const TrackedObject& t = tracks_[i];
      const double d = (t.centre + (t_s - t.last_seen_s) * t.velocity - c).norm();
      if (d < best_d) best_d = d, best = &tracks_[i], best_i = i;
    }
    if (!best) {
      TrackedObject track{next_id_++, c, Eigen::Vector2d::Zero(), {}, t_s, t_s, t_s};
      for (const auto& p : group) track.points.push_back({p, t_s});
      tracks_.push_back(std::move(track));
      continued.push_back(true);
      continue;
    }
    continued[best_i] = true;
    const double dt = t_s - best->last_seen_s;
    if (dt > 0.0) {
      const Eigen::Vector2d predicted = best->centre + dt * best->velocity;
      best->velocity += params_.velocity_gain * (c - predicted) / dt;
      if (best->velocity.norm() > params_.max_speed_mps) best->velocity *= params_.max_speed_mps / best->velocity.norm();
    }
    best->centre = c;
    best->last_seen_s = t_s;
    if (moving(*best)) best->standing_since_s = t_s;
    for (const auto& p : group) best->points.push_back({p, t_s});
    keep_points(*best);
  }
}

void Perception::keep_points(TrackedObject& t) const {
  // The points of its last firings: one firing of each kind of sensor, which fire at their own rates.
  std::erase_if(t.points, [&](const TrackedObject::Point& p) { return t.last_seen_s - p.seen_s > params_.point_memory_s; });
}

void Perception::expire(double now_s) {
  const auto dropped = [&](const TrackedObject& t) { return now_s - t.last_seen_s > params_.track_timeout_s; };
  for (const auto& t : tracks_)
    if (dropped(t)) remember(t);
  std::erase_if(tracks_, dropped);
}

std::pair<long, long> Perception::cell_of(const Eigen::Vector2d& p) {
  constexpr double kCell_m = 0.1;
  return {std::lround(std::floor(p.x() / kCell_m)), std::lround(std::floor(p.y() / kCell_m))};
}

void Perception::remember(const TrackedObject& t) {
  // A moving object is not where it was seen; one only just slower than
  // moving_speed may be a walker whose velocity has not caught up yet.
  if (moving(t) || t.last_seen_s - t.standing_since_s < params_.remember_after_s) return;
  for (const auto& p : t.points) remembered_.insert_or_assign(cell_of(p.position), Remembered{p.position, 0});
}

void Perception::clear_remembered(const core::RangeReturn& echo, const core::Pose& pose) {
  // A beam that reaches past a point by the map's tolerance without an echo
  // has seen its place free: within an ultrasonic cone's sector (its echo is
  // the nearest thing in it), or within this of a single ray.
  constexpr double kOnRay_m = 0.03;
  if (remembered_.empty()) return;
  const core::RangeSensor& s = sensors_.at(echo.sensor);
  const double reach = echo.range_m.value_or(s.max_range_m) - params_.map_tolerance_m;
  const Eigen::Vector2d from = core::sensor_origin(s, pose);
  const double axis = pose.heading + s.axis_rad;
  const Eigen::Vector2d u(std::cos(axis), std::sin(axis));
  for (auto it = remembered_.begin(); it != remembered_.end();) {
    const Eigen::Vector2d d = it->second.position - from;
    const double range = d.norm(), along = u.dot(d), across = std::abs(u.x() * d.y() - u.y() * d.x());
    const bool in_beam = s.half_angle_rad > 0.0 ? std::atan2(across, along) <= s.half_angle_rad + 1e-9 : along > 0.0 && across <= kOnRay_m;
    const bool seen_free = in_beam && range >= s.min_range_m && range < reach;
    it = seen_free && ++it->second.seen_free >= params_.clear_after_free ? remembered_.erase(it) : std::next(it);
  }
}

std::vector<Eigen::Vector2d> Perception::remembered() const {
  std::vector<Eigen::Vector2d> out;
  for (const auto& [cell, r] : remembered_) out.push_back(r.position);
  return out;
}

std::vector<Eigen::Vector2d> Perception::points_now(double now_s, double predict_s) const {
  std::vector<Eigen::Vector2d> out;
  for (const auto& t : tracks_) {
    const auto more = track_points(t, now_s, predict_s);
    out.insert(out.end(), more.begin(), more.end());
  }
  for (const auto& [cell, r] : remembered_) out.push_back(r.position);
  return out;
}

std::vector<Eigen::Vector2d> Perception::track_points(const TrackedObject& t, double now_s, double predict_s) const {
  // Where each point was seen; a moving object's points also where they have
  // moved since (it may be out of every beam by now, beside the car) and where
  // they will be over the next `predict_s`, in steps: the car brakes for a
  // pedestrian walking into its way before they are there.
  constexpr double kPredictionStep_s = 0.25;
  std::vector<Eigen::Vector2d> out;
  for (const auto& p : t.points) {
    out.push_back(p.position);
    if (!moving(t)) continue;
    const Eigen::Vector2d now = p.position + (now_s - p.seen_s) * t.velocity;
    out.push_back(now);
    for (double ahead = kPredictionStep_s; ahead <= predict_s; ahead += kPredictionStep_s)
      out.push_back(now + ahead * t.velocity);
  }
  return out;
}

}  // namespace parkstack::controller
