// The controller tracks straight lines, arcs and a single cusp within stated
// error bounds, in closed loop through the simulator with no obstacles.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "parkstack/controller/speed_profile.hpp"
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

// A slot's pace: 0.7 m/s, 0.8 m/s^2, and changes of curvature steered as
// slowly as where nothing is to spare (no transition beyond the least).
sim::RunResult drive_with(core::Scenario& s, const core::Path& path, bool feedforward) {
  s.goal = path.points.back().pose;
  controller::ControllerParams params;
  params.curvature_feedforward = feedforward;
  params.cruise_speed_mps = params.reverse_speed_mps = 0.7;
  params.max_accel_mps2 = params.max_decel_mps2 = 0.8;
  params.transition_clearance_share = 0.0;
  params.max_transition_deviation_m = 0.0;
  return sim::run_closed_loop(s, path, params, {});
}
}  // namespace

// Plain pure pursuit cuts each change of curvature by about its lookahead; with
// the path's curvature fed forward, and the car slowed where the wheels lag,
// the rear axle stays within a few millimetres of the path while it drives
// (where it stands at the cusp, the error is the stop's, along the path). Both
// are asserted, so the feature is shown to matter.
namespace {
double max_cross_track_moving(const sim::RunResult& r) {
  double worst = 0.0;
  for (const auto& row : r.trace.rows) {
    if (std::abs(row.speed) > 0.05) worst = std::max(worst, std::abs(row.cross_track));
  }
  return worst;
}
}  // namespace

TEST(Tracking, CurvatureFeedforwardHoldsChangesOfCurvatureToAFewMillimetres) {
  core::Scenario s = open_field();
  const core::Path path =
      planned_path(s, {{K::left, 3.0}, {K::straight, 2.0}, {K::right, 3.0}, {K::left, -3.0}, {K::straight, -2.0}});
  const auto with = drive_with(s, path, true);
  const auto without = drive_with(s, path, false);
  EXPECT_TRUE(with.verdict.pass) << (with.verdict.reasons.empty() ? "" : with.verdict.reasons.front());
  EXPECT_LT(max_cross_track_moving(with), 0.004);
  EXPECT_LT(with.verdict.final_heading_error_rad, 0.005);
  EXPECT_GT(max_cross_track_moving(without), 2.0 * max_cross_track_moving(with));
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

// The pace (controller/speed_profile.hpp), driven: each limit reached and kept,
// against the limit worked out from the car and the settings.
namespace {
double peak_speed(const sim::RunResult& r) {
  double peak = 0.0;
  for (const auto& row : r.trace.rows) peak = std::max(peak, std::abs(row.speed));
  return peak;
}
}  // namespace

TEST(Pace, CruiseForwardAndReverseOnAStraightInTheOpen) {
  const controller::ControllerParams defaults;
  for (double len : {20.0, -20.0}) {
    core::Scenario s = open_field();
    const auto r = drive(s, segments_path(s, {{K::straight, len}}));
    ASSERT_TRUE(r.verdict.pass) << (r.verdict.reasons.empty() ? "" : r.verdict.reasons.front());
    const double cruise = len > 0 ? defaults.cruise_speed_mps : defaults.reverse_speed_mps;
    EXPECT_NEAR(peak_speed(r), cruise, 0.01 * cruise) << len;
    // Up at max_accel, along at cruise, down at max_decel: 20 / v + v / a, with
    // a = 1 m/s^2; the last centimetres' creep and the stop add a little.
    const double by_hand = 20.0 / cruise + cruise / 1.0;
    EXPECT_GE(r.verdict.duration_s, by_hand) << len;
    EXPECT_LT(r.verdict.duration_s, by_hand + 1.0) << len;
  }
}

TEST(Pace, LateralAccelerationOnAnArc) {
  core::Scenario s = open_field();
  const core::Path path = planned_path(s, {{K::left, 12.0}});
  s.goal = path.points.back().pose;
  controller::ControllerParams params;
  params.max_lateral_accel_mps2 = 0.5;
  const auto r = sim::run_closed_loop(s, path, params, {});
  ASSERT_TRUE(r.verdict.pass) << (r.verdict.reasons.empty() ? "" : r.verdict.reasons.front());
  const double curvature = 1.0 / (1.1 * s.car.min_turning_radius);  // as planned_path plans
  const double by_hand = std::sqrt(0.5 / curvature);                   // v^2 k = a
  EXPECT_LT(peak_speed(r), by_hand * 1.01);
  EXPECT_GT(peak_speed(r), by_hand * 0.97);
}

// A straight into a full-lock arc: the wheels turn through the change while
// the car rolls, at the speed that lets them keep up over the longest ramp a
// 2 cm deviation allows; the car strays no more than the ramp's own offset.
TEST(Pace, AChangeOfCurvatureIsSteeredWhileRolling) {
  core::Scenario s = open_field();
  const core::Path path = planned_path(s, {{K::straight, 8.0}, {K::left, 8.0}, {K::straight, 3.0}});
  s.goal = path.points.back().pose;
  controller::ControllerParams params;
  params.max_transition_deviation_m = 0.02;  // as near something: the ramp sets the speed
  const auto r = sim::run_closed_loop(s, path, params, {});
  ASSERT_TRUE(r.verdict.pass) << (r.verdict.reasons.empty() ? "" : r.verdict.reasons.front());
  const double curvature = 1.0 / (1.1 * s.car.min_turning_radius);
  const double length = controller::transition_length_limit(curvature, core::max_corner_radius(s.car),
                                                            params.max_transition_deviation_m);
  const double by_hand =
      controller::transition_speed_limit(length, curvature, s.car.wheelbase, params.max_steer_rate_radps);
  ASSERT_LT(by_hand, params.cruise_speed_mps);  // else the ramp would not limit anything
  // The row nearest the change (8 m along): the car passes it near the ramp's speed, not stopped.
  const auto& rows = r.trace.rows;
  std::size_t at = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (std::abs(rows[i].pose.x - 8.0) < std::abs(rows[at].pose.x - 8.0)) at = i;
  }
  EXPECT_LT(std::abs(rows[at].speed), by_hand * 1.02);
  EXPECT_GT(std::abs(rows[at].speed), by_hand * 0.9);
  const double offset = curvature * length * length / 24.0;  // the rear axle's, for a centred ramp
  EXPECT_LT(max_cross_track_moving(r), offset + 0.01);  // and the tracker's centimetre
}

TEST(Pace, WalkingPaceBesideAWall) {
  core::Scenario s = open_field();
  const core::Path path = segments_path(s, {{K::straight, 20.0}});
  // A wall 0.5 m beside the car's right side, along the whole straight.
  const double side = -0.5 * s.car.width - 0.5;
  s.obstacles.segments.push_back({{-10.0, side}, {30.0, side}});
  const auto r = drive(s, path);
  ASSERT_TRUE(r.verdict.pass) << (r.verdict.reasons.empty() ? "" : r.verdict.reasons.front());
  const controller::ControllerParams defaults;
  EXPECT_NEAR(peak_speed(r), defaults.walking_speed_mps, 0.01);
}
