// MotionChecker::piece_free passes the poses whose footprint lies in a disc it
// knows to be clear without the footprint check; its answer must be the answer
// of checking every pose, and first_contact's stop the first pose that touches.
// Oracle: each pose of the piece, placed by ReedsShepp::pose_at at the same arc
// lengths, checked by core's exact check with the same grown footprint. The walk
// also clears runs of poses with one box that holds them: the grazing test.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>

#include "parkstack/core/random.hpp"
#include "parkstack/planner/motion.hpp"
#include "planner_test_util.hpp"
#include "test_support.hpp"

using namespace parkstack;

namespace {

constexpr double kSweepStepM = 0.05;

// The arc length of the first pose that touches something, and of the pose before it;
// none when every pose is free.
std::optional<planner::MotionChecker::Contact> first_pose_blocked(const core::Scenario& s,
                                                                  const planner::ReedsShepp& rs,
                                                                  const core::Pose& start,
                                                                  const planner::RsPath& path, int& poses) {
  core::CarParams grown = s.car;
  grown.safety_margin += 0.5 * kSweepStepM;
  const core::CollisionChecker checker(grown, s.bounds, s.obstacles);
  const double arc_step = kSweepStepM / (1.0 + checker.corner_radius() / s.car.min_turning_radius);
  double at = 0.0;
  for (int i = 0; i < path.segment_count; ++i) {
    const planner::RsSegment& seg = path.segments[static_cast<std::size_t>(i)];
    const double len = std::abs(seg.length_m);
    const double step = seg.kind == planner::RsSegment::Kind::straight ? kSweepStepM : arc_step;
    const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
    for (int k = 1; k <= n; ++k) {
      ++poses;
      if (checker.collides(rs.pose_at(start, path, at + len * k / n)))
        return planner::MotionChecker::Contact{at + len * (k - 1) / n, at + len * k / n};
    }
    at += len;
  }
  return std::nullopt;
}

}  // namespace

// With one, three or five cover discs, among the paper's circle, TPCAP's parked cars,
// a yard of posts and a car park's rows of cars.
TEST(MotionChecker, PieceFreeAnswersAsCheckingEveryPose) {
  std::int64_t checks_by_discs[6] = {};
  for (const int discs : {1, 3, 5}) {
    int free = 0, blocked = 0, oracle_poses = 0;
    std::int64_t checks = 0;
    for (const char* name : {"paper/parallel_circle_2.json", "tpcap/Case4.csv", "examples/obstacle_field.json",
                             "lots/lot_reverse_in_far.json"}) {
      const core::Scenario s = scenarios::load(kScenarioDir / name);
      planner::MotionChecker motion(s, kSweepStepM, planner::RsSolver::ours, discs);
      const planner::ReedsShepp& rs = motion.rs();
      core::Rng rng(17);
      const auto random_pose = [&] {
        return core::Pose{rng.uniform(s.bounds.x_min, s.bounds.x_max), rng.uniform(s.bounds.y_min, s.bounds.y_max),
                          rng.uniform(-std::numbers::pi, std::numbers::pi)};
      };
      for (int i = 0; i < 1500; ++i) {
        core::Pose a = random_pose();
        while (!motion.pose_free(a)) a = random_pose();  // pieces start where the planner's do: free
        // Pieces of up to about 12 m: in a car park a longer one is nearly always blocked.
        const core::Pose b{a.x + rng.uniform(-8.0, 8.0), a.y + rng.uniform(-8.0, 8.0), rng.uniform(-std::numbers::pi, std::numbers::pi)};
        const planner::RsPath path = rs.solve(a, b);
        const std::int64_t before = motion.collision_checks();
        const bool got = motion.piece_free(a, path);
        checks += motion.collision_checks() - before;
        const auto want_contact = first_pose_blocked(s, rs, a, path, oracle_poses);
        const bool want = !want_contact;
        ASSERT_EQ(got, want) << name << " piece " << i << ", " << discs << " discs";
        if (want_contact) {  // and the walk stops where the oracle's first blocked pose is
          const auto contact = motion.first_contact(a, path);
          ASSERT_TRUE(contact);
          EXPECT_NEAR(contact->first_blocked_m, want_contact->first_blocked_m, 1e-12) << name << " piece " << i;
          EXPECT_NEAR(contact->last_free_m, want_contact->last_free_m, 1e-12) << name << " piece " << i;
        }
        (want ? free : blocked)++;
      }
    }
    // Both answers occur often, and the discs save most footprint checks.
    EXPECT_GT(free, 400) << discs << " discs";
    EXPECT_GT(blocked, 400) << discs << " discs";
    EXPECT_LT(checks, oracle_poses / 2) << discs << " discs";
    checks_by_discs[discs] = checks;
  }
  EXPECT_LT(checks_by_discs[3], checks_by_discs[1]);  // more, smaller discs are clear more often
}

// The walk clears a run of poses with one box that holds their footprints (grown
// by the arc's sagitta), where a wrong bound would show first: pieces that graze
// a wall, a post and a parked car by 0 to 10 cm, on arcs both ways, straights,
// forwards and backwards, at the default sweep step and a coarse one. Oracle: as
// above, every pose checked.
TEST(MotionChecker, GrazingPiecesAnswerAsCheckingEveryPose) {
  core::Scenario s;
  s.car = test::mid_size_car();
  s.bounds = {-30.0, 30.0, -30.0, 30.0};
  s.obstacles.segments = {{{-20.0, 5.0}, {20.0, 5.0}}};
  s.obstacles.circles = {{{0.0, -8.0}, 0.3}};
  s.obstacles.polygons = {{{{-4.0, 14.0}, {0.5, 14.0}, {0.5, 15.8}, {-4.0, 15.8}}}};
  int free = 0, blocked = 0;
  for (const double step_m : {0.02, kSweepStepM}) {
    planner::MotionChecker motion(s, step_m, planner::RsSolver::ours);
    core::CarParams grown = s.car;
    grown.safety_margin += 0.5 * step_m;
    const core::CollisionChecker oracle(grown, s.bounds, s.obstacles);
    const double arc_step = step_m / (1.0 + oracle.corner_radius() / s.car.min_turning_radius);
    core::Rng rng(5);
    for (int i = 0; i < 3000; ++i) {
      // A start beside the wall, below the post or beside the car, then a move along it.
      const int near = i % 3;
      const double gap_m = rng.uniform(0.0, 0.1);
      const double side_m = oracle.footprint().y_max + gap_m;
      core::Pose a = near == 0   ? core::Pose{rng.uniform(-10.0, 10.0), 5.0 - side_m, 0.0}
                     : near == 1 ? core::Pose{rng.uniform(-3.0, 3.0), -8.0 + 0.3 + side_m, std::numbers::pi}
                                 : core::Pose{rng.uniform(-6.0, 2.0), 14.0 - side_m, 0.0};
      a.heading += rng.uniform(-0.05, 0.05);
      if (!motion.pose_free(a)) continue;
      planner::RsPath path;
      path.segment_count = 1;
      const auto kind = static_cast<int>(rng.next() % 3);
      path.segments[0] = {kind == 0 ? planner::RsSegment::Kind::left : kind == 1 ? planner::RsSegment::Kind::straight
                                                                                 : planner::RsSegment::Kind::right,
                          rng.uniform(-3.0, 3.0)};
      path.length_m = std::abs(path.segments[0].length_m);
      // The oracle, at this sweep step.
      std::optional<planner::MotionChecker::Contact> want;
      const double len = path.length_m;
      const double step = path.segments[0].kind == planner::RsSegment::Kind::straight ? step_m : arc_step;
      const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
      for (int k = 1; k <= n && !want; ++k)
        if (oracle.collides(motion.rs().pose_at(a, path, len * k / n))) want = planner::MotionChecker::Contact{len * (k - 1) / n, len * k / n};
      const auto got = motion.first_contact(a, path);
      ASSERT_EQ(got.has_value(), want.has_value()) << "piece " << i << " step " << step_m;
      if (want) {
        EXPECT_NEAR(got->first_blocked_m, want->first_blocked_m, 1e-12) << "piece " << i;
        EXPECT_NEAR(got->last_free_m, want->last_free_m, 1e-12) << "piece " << i;
      }
      (want ? blocked : free)++;
    }
    EXPECT_GT(motion.hull_checks(), 0) << step_m;  // the boxes were used
  }
  EXPECT_GT(free, 1000);
  EXPECT_GT(blocked, 1000);
}
