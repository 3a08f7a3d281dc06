#pragma once
// What the car makes of its echoes. The static map is known (it is what the
// planner planned in), so an echo tells of something new only where it comes
// back shorter than the map predicts from the car's estimated pose; those
// echoes become points (an ultrasonic echo only gives a range: every ray of its
// cone that the map leaves free at that range gets a point), the points of one
// firing are grouped by distance, and groups are followed from firing to
// firing by nearest neighbour with an alpha-beta velocity (a group's centre is
// where two ultrasonic arcs in it cross inside both cones, if any do: an arc's
// own middle sits on its sensor's axis and moves with the car). A track keeps the
// points of its last firings (each kind of sensor fires at its own rate) until
// it is dropped; a moving one's are moved on by its velocity. An object that
// stood for a second and then was lost without being seen to move (a sensor's
// blind zone hides it, the car has passed it) leaves its points remembered,
// one a 10 cm cell, until beams that reach past them without an echo have seen
// their place free three times, as a costmap's obstacle layer marks and
// clears: the car does not drive into a child it has stopped for because the
// child is now too near to see. Chosen as the
// simplest tracker that gives the safety layer (safety.hpp) what it needs: the
// points, where they are now and how fast they move, never the class of an object.
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "parkstack/core/range_sensors.hpp"

namespace parkstack::controller {

/// The known map's nearest obstacle on a ray from `from` at `angle_rad` within `range_m`, if any (m).
using MapRayQuery = std::function<std::optional<double>(const Eigen::Vector2d& from, double angle_rad, double range_m)>;

/// Tuned constants (set from C++ only), documented where chosen.
struct PerceptionParams {
  double map_tolerance_m = 0.15;      // an echo this much shorter than the map's is the map's (noise, pose error);
                                      // the closed loop widens it to 0.1 m + 3 sigma of the sensors' noise
  double cluster_distance_m = 0.7;    // points nearer than this are one object
  double track_gate_m = 1.0;          // a group this near a track's predicted centre continues it
  double track_timeout_s = 1.0;       // a track unseen this long is dropped
  double velocity_gain = 0.3;         // alpha-beta's beta: how fast the velocity follows the centre
  double max_speed_mps = 5.0;         // a track's velocity is bounded by this
  double point_memory_s = 0.25;       // a track keeps the points seen this long before it was last seen
                                      // (more than a lidar period)
  double moving_speed_mps = 0.3;      // a track slower than this counts as standing (its velocity is noise)
  double remember_after_s = 1.0;      // a track lost after standing this long is remembered
  int clear_after_free = 3;           // a remembered point is forgotten once seen free this often (a lost echo
                                      // looks free once; three in a row are rare)
};

struct TrackedObject {
  int id = 0;
  Eigen::Vector2d centre{0.0, 0.0};    // of its points, when last seen
  Eigen::Vector2d velocity{0.0, 0.0};  // m/s
  struct Point {
    Eigen::Vector2d position;
    double seen_s;
  };
  std::vector<Point> points;           // as seen (see the file's comment for which are kept)
  double first_seen_s = 0.0, last_seen_s = 0.0;
  double standing_since_s = 0.0;       // slower than moving_speed since then
};

class Perception {
 public:
  Perception(std::vector<core::RangeSensor> sensors, const PerceptionParams& params, MapRayQuery map);

  /// The echoes of one firing, measured when the car's estimated pose was `pose_then`.
  void observe(std::span<const core::RangeReturn> echoes, const core::Pose& pose_then, double measured_at_s);
  /// Drops the tracks unseen since before now - timeout.
  void expire(double now_s);
  const std::vector<TrackedObject>& objects() const { return tracks_; }
  /// Whether a track moves (else its velocity is taken for noise).
  bool moving(const TrackedObject& track) const { return track.velocity.norm() >= params_.moving_speed_mps; }
  /// What standing objects left, not yet seen free (see the file's comment).
  std::vector<Eigen::Vector2d> remembered() const;
  /// Every tracked point where it was seen, and for a moving track also moved on
  /// by its velocity to now and on to `predict_s` from now (s); then the remembered ones.
  std::vector<Eigen::Vector2d> points_now(double now_s, double predict_s = 0.0) const;
  /// One track's points, as points_now gives them.
  std::vector<Eigen::Vector2d> track_points(const TrackedObject& track, double now_s, double predict_s) const;
  /// The 10 cm cell a point lies in: what stood is kept one point a cell.
  static std::pair<long, long> cell_of(const Eigen::Vector2d& p);
  /// The new points an echo gives (empty when the map explains it).
  std::vector<Eigen::Vector2d> unexplained_points(const core::RangeReturn& echo, const core::Pose& pose_then) const;

 private:
  void keep_points(TrackedObject& track) const;
  void remember(const TrackedObject& track);
  void clear_remembered(const core::RangeReturn& echo, const core::Pose& pose_then);

  struct Remembered {
    Eigen::Vector2d position;
    int seen_free = 0;
  };

  std::vector<core::RangeSensor> sensors_;
  PerceptionParams params_;
  MapRayQuery map_;
  std::vector<TrackedObject> tracks_;
  std::map<std::pair<long, long>, Remembered> remembered_;  // ordered: the same points in the same order every run
  int next_id_ = 1;
};

}  // namespace parkstack::controller
