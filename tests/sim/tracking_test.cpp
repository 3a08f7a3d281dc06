// The controller tracks straight lines, arcs and a single cusp within stated
// error bounds, in closed loop through the simulator with no obstacles.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "parkstack/planner/reeds_shepp.hpp"
#include "parkstack/sim/closed_loop.hpp"
#include "test_support.hpp"

using namespace parkstack;

namespace {

core::Scenario open_field() {
  core::Scenario s;
  s.car = test::mid_size_car();
  s.bounds = {-50, 50, -50, 50};
  return s;
}

// A path made of RS-style segments from the origin.
core::Path segments_path(const core::Scenario& s, std::initializer_list<planner::RsSegment> segs) {
  planner::RsPath rs;
  for (const auto& seg : segs) {
    rs.segments[static_cast<std::size_t>(rs.segment_count++)] = seg;
    rs.length_m += std::abs(seg.length_m);
  }
  planner::ReedsShepp solver(s.car.min_turning_radius);
  core::Path path;
  solver.sample(s.init, rs, 0.05, path.points);
  return path;
}

sim::RunResult drive(core::Scenario& s, const core::Path& path) {
  s.goal = path.points.back().pose;
  return sim::run_closed_loop(s, path, {}, {});
}

using K = planner::RsSegment::Kind;

}  // namespace

TEST(Tracking, StraightForwardAndReverse) {
  for (double len : {10.0, -10.0}) {
    core::Scenario s = open_field();
    const auto r = drive(s, segments_path(s, {{K::straight, len}}));
    EXPECT_TRUE(r.verdict.pass) << (r.verdict.reasons.empty() ? "" : r.verdict.reasons.front());
    EXPECT_LT(r.verdict.max_cross_track_m, 0.01);
    EXPECT_LT(r.verdict.final_position_error_m, 0.02);
    EXPECT_EQ(r.verdict.gear_changes, 0);
  }
}

TEST(Tracking, ArcsAtMaximumCurvatureBothGears) {
  for (auto kind : {K::left, K::right})
    for (double len : {6.0, -6.0}) {
      core::Scenario s = open_field();
      const auto r = drive(s, segments_path(s, {{K::straight, std::copysign(2.0, len)}, {kind, len}}));
      EXPECT_TRUE(r.verdict.pass) << (r.verdict.reasons.empty() ? "" : r.verdict.reasons.front());
      EXPECT_LT(r.verdict.max_cross_track_m, 0.10);
      EXPECT_LT(r.verdict.final_position_error_m, 0.05);
      EXPECT_LT(r.verdict.final_heading_error_rad, 0.05);
    }
}

TEST(Tracking, SingleCusp) {
  core::Scenario s = open_field();
  const auto r = drive(s, segments_path(s, {{K::straight, 3.0}, {K::left, 3.0}, {K::right, -4.0}, {K::straight, -2.0}}));
  EXPECT_TRUE(r.verdict.pass) << (r.verdict.reasons.empty() ? "" : r.verdict.reasons.front());
  EXPECT_EQ(r.verdict.gear_changes, 1);
  EXPECT_LT(r.verdict.max_cross_track_m, 0.10);
  EXPECT_LT(r.verdict.final_position_error_m, 0.05);
}

namespace {
// As a run plans: on a turning radius 1.1x the car's, so the tracker has steering left to correct with.
core::Path planned_path(const core::Scenario& s, std::initializer_list<planner::RsSegment> segs) {
  core::Scenario planning = s;
  planning.car.min_turning_radius *= 1.1;
  return segments_path(planning, segs);
}

sim::RunResult drive_with(core::Scenario& s, const core::Path& path, bool feedforward) {
  s.goal = path.points.back().pose;
  controller::ControllerParams params;
  params.curvature_feedforward = feedforward;
  return sim::run_closed_loop(s, path, params, {});
}
}  // namespace

// Plain pure pursuit cuts each change of curvature by about its lookahead; with
// the path's curvature fed forward, and the car slowed where the wheels lag,
// the rear axle stays within a few millimetres of the path. Both are asserted, so
// the feature is shown to matter.
TEST(Tracking, CurvatureFeedforwardHoldsChangesOfCurvatureToAFewMillimetres) {
  core::Scenario s = open_field();
  const core::Path path =
      planned_path(s, {{K::left, 3.0}, {K::straight, 2.0}, {K::right, 3.0}, {K::left, -3.0}, {K::straight, -2.0}});
  const auto with = drive_with(s, path, true);
  const auto without = drive_with(s, path, false);
  EXPECT_TRUE(with.verdict.pass) << (with.verdict.reasons.empty() ? "" : with.verdict.reasons.front());
  EXPECT_LT(with.verdict.max_cross_track_m, 0.004);
  EXPECT_LT(with.verdict.final_heading_error_rad, 0.005);
  EXPECT_GT(without.verdict.max_cross_track_m, 2.0 * with.verdict.max_cross_track_m);
}

// A tight slot is left in moves of a few centimetres: each must end where it
// was planned to (the car brakes so that it stops on a piece's end, not short
// of it), or the errors add up over tens of cusps.
TEST(Tracking, CentimetreShufflesEndWhereTheyWerePlanned) {
  core::Scenario s = open_field();
  core::Path path;
  for (int move = 0; move < 8; ++move) {  // one RS path per move, each from the last one's end
    core::Scenario from = s;
    if (!path.points.empty()) from.init = path.points.back().pose;
    const core::Path piece = planned_path(from, {move % 2 == 0 ? planner::RsSegment{K::left, 0.03}
                                                              : planner::RsSegment{K::right, -0.03}});
    path.points.insert(path.points.end(), piece.points.begin(), piece.points.end());
  }
  const auto r = drive_with(s, path, true);
  EXPECT_TRUE(r.verdict.pass) << (r.verdict.reasons.empty() ? "" : r.verdict.reasons.front());
  EXPECT_EQ(r.verdict.gear_changes, 7);
  EXPECT_LT(r.verdict.final_position_error_m, 0.003);
  EXPECT_LT(r.verdict.final_heading_error_rad, 0.003);
}
