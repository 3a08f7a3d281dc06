#pragma once
// Reeds-Shepp motions checked against the scenario: the one place the planner
// (ours and the OMPL baselines) asks "is this piece of path collision-free?".
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "parkstack/core/collision.hpp"
#include "parkstack/core/scenario.hpp"
#include "parkstack/planner/reeds_shepp.hpp"

namespace parkstack::planner {

namespace detail {
class ClearanceCache;
}

/// A path piece: a start pose and the RS path driven from it.
struct Piece {
  core::Pose start;
  RsPath rs;
};

/// Checks poses with the car's footprint grown by half the sweep step (on top
/// of its safety margin), which makes the discrete check along a path cover
/// the continuous sweep: a path it passes touches nothing at any resolution.
class MotionChecker {
 public:
  /// `cover_discs`: how many discs, in a row along the car, cover its footprint for the
  /// quick "surely free" test (1: one disc about the whole car, as before issue 32).
  /// `hull_run`: the most poses one box may clear at once (kHullLeaf or fewer: every
  /// pose checked on its own, as before the boxes). Either gives the same answers.
  MotionChecker(const core::Scenario& scenario, double sweep_step_m, RsSolver solver = RsSolver::ours,
                int cover_discs = kCoverDiscs, int hull_run = kHullRun);
  ~MotionChecker();
  /// Three discs of about 1.2 m cover a car 4.5 m x 1.8 m, where one disc needs 2.4 m:
  /// between parked cars the three are clear far more often (docs/planner.md, "Scaling").
  static constexpr int kCoverDiscs = 3;
  /// A run of at most kHullRun poses is cleared by one box when it can be; runs of
  /// kHullLeaf or fewer are checked pose by pose (chosen: docs/planner.md, "Scaling").
  static constexpr int kHullRun = 8, kHullLeaf = 2;

  RsPath solve(const core::Pose& a, const core::Pose& b) {
    ++rs_solves_;
    return rs_.solve(a, b);
  }
  /// The path only if shorter than bound_m (else infinite length): the
  /// question Connect and Rewire ask, answered early by our solver.
  RsPath solve_below(const core::Pose& a, const core::Pose& b, double bound_m) {
    ++rs_solves_;
    return rs_.solve_below(a, b, bound_m);
  }
  /// solve and solve_below given cos and sin of a's heading: the same paths.
  RsPath solve(const PoseTrig& a, const core::Pose& b) {
    ++rs_solves_;
    return rs_.solve(a, b);
  }
  RsPath solve_below(const PoseTrig& a, const core::Pose& b, double bound_m) {
    ++rs_solves_;
    return rs_.solve_below(a, b, bound_m);
  }
  RsPath solve_cheapest(const core::Pose& a, const core::Pose& b, const ManoeuvreCost& cost) {
    ++rs_solves_;
    return rs_.solve_cheapest(a, b, cost);
  }
  double distance_below(const core::Pose& a, const core::Pose& b, double bound_m) {
    ++rs_solves_;
    return rs_.distance_below(a, b, bound_m);
  }
  bool pose_free(const core::Pose& p) {
    ++collision_checks_;
    return !checker_.collides(p);
  }
  /// The same, given cos and sin of p.heading.
  bool pose_free(const core::Pose& p, double cos_heading, double sin_heading) {
    ++collision_checks_;
    return !checker_.collides(p, cos_heading, sin_heading);
  }
  /// Distance from the (grown) footprint to the nearest obstacle; 0 when touching.
  double clearance(const core::Pose& p) const { return checker_.clearance(p); }
  /// Checks the poses after `start` along the path, on the true arcs, so that
  /// no footprint corner moves more than the sweep step between checked poses.
  /// Poses whose footprint lies in discs known to be clear are passed without
  /// the footprint check (the answer is the same as checking every one).
  bool piece_free(const core::Pose& start, const RsPath& path) { return !first_contact(start, path); }
  /// The same, given cos and sin of the start's heading.
  bool piece_free(const PoseTrig& start, const RsPath& path) { return !first_contact(start, path); }
  bool piece_free(const Piece& p) { return piece_free(p.start, p.rs); }
  /// piece_free's answer, with the walk's pose nearest arc length first_m (in [0, the
  /// path's length]) asked first: cheaper where the caller knows where a blocked piece
  /// is most likely blocked, one look-up or check dearer where it is free. The goal
  /// expansion asks its pieces' ends first (nearly all of its blocked pieces on the
  /// paper's slot are blocked there), a steer the stop it found in collision.
  bool piece_free_asking_first(const core::Pose& start, const RsPath& path, double first_m) {
    return piece_free_asking_first(PoseTrig(start), path, first_m);
  }
  /// The same, given cos and sin of the start's heading.
  bool piece_free_asking_first(const PoseTrig& start, const RsPath& path, double first_m);
  /// Where piece_free's walk along a blocked piece stopped: the arc length of the
  /// first pose that touches something, and of the pose before it, which is free
  /// with every pose up to it (0: the start). None: the piece is free.
  struct Contact {
    double last_free_m, first_blocked_m;
  };
  std::optional<Contact> first_contact(const core::Pose& start, const RsPath& path) {
    return first_contact(PoseTrig(start), path);
  }
  /// The same, given cos and sin of the start's heading.
  std::optional<Contact> first_contact(const PoseTrig& start, const RsPath& path);

  const ReedsShepp& rs() const { return rs_; }
  std::int64_t rs_solves() const { return rs_solves_; }
  /// Calls of the exact check: of single poses (pose_free) and of boxes that hold a run
  /// of them (hull_checks, a part of these).
  std::int64_t collision_checks() const { return collision_checks_; }
  std::int64_t hull_checks() const { return hull_checks_; }

 private:
  ReedsShepp rs_;
  core::CollisionChecker checker_;
  double arc_step_m_;       // arc length between checked poses on a curve
  double straight_step_m_;  // and on a straight
  // Discs that together cover the (grown) footprint: each one's centre in the car's
  // frame, radius, and how far its centre moves per metre the rear axle drives
  // (1 + its distance from the axle / rho, on an arc).
  struct Disc {
    Eigen::Vector2d centre;
    double radius_m;
    double speed;
  };
  std::vector<Disc> discs_;
  double step_angle_ = 0.0, cos_step_ = 1.0, sin_step_ = 0.0;  // the last arc step's turn, and its cos and sin
  std::unique_ptr<detail::ClearanceCache> clearance_;  // the discs' distances, looked up
  // The poses of the segment first_contact walks, with their heading's cos and sin.
  struct SweptPose {
    core::Pose pose;
    double c, s;
  };
  std::vector<SweptPose> poses_;  // [0] is the segment's start; [1..walked_] worked out
  struct SegmentWalk {
    core::Pose from;
    double c0, s0, signed_len, turn;  // turn: 1 left, -1 right, 0 straight
    int n;                            // poses after the start
  };
  SegmentWalk walk_{};
  int walked_ = 0;
  static constexpr double kDiscRoundingM = 1e-9;  // a disc's margin for rounding: far above the poses', far below the step
  /// first_contact's walk; first_segment_begun: the first segment's poses are worked
  /// out already, as far as walked_ (piece_free_asking_first's).
  std::optional<Contact> walk(const PoseTrig& start, const RsPath& path, bool first_segment_begun);
  /// The poses a segment's walk checks after its start, spaced at most the arc or straight step.
  int poses_on(const RsSegment& seg) const;
  /// 1 left, -1 right, 0 straight.
  static double turn_of(const RsSegment& seg);
  /// How far disc d about pose q is from every obstacle, less its radius (a lower bound).
  double disc_margin_m(const SweptPose& q, const Disc& d);
  /// Every disc about q is clear: its footprint is free.
  bool discs_clear(const SweptPose& q);
  void begin_segment(const PoseTrig& from, const RsSegment& seg, int n, double turn);
  void walk_to(int k);
  int first_blocked(int a, int b);
  bool run_box_collides(int a, int b);
  double run_growth_m(int steps);
  int hull_run_;
  std::vector<double> growth_m_;  // per run of 0 .. hull_run_ - 1 steps of step_angle_; < 0: not yet
  static constexpr double kHullRoundingM = 1e-9;  // the boxes' margin for the poses' rounding
  double farthest_corner_from_centre_m_ = 0.0;    // of the footprint, from either turning centre
  std::int64_t rs_solves_ = 0;
  std::int64_t collision_checks_ = 0;
  std::int64_t hull_checks_ = 0;
};

}  // namespace parkstack::planner
