// The verdict can fail: through an obstacle, stopping short, out of time; and it passes a good run.
#include <gtest/gtest.h>

#include "parkstack/planner/reeds_shepp.hpp"
#include "parkstack/sim/closed_loop.hpp"
#include "test_support.hpp"

using namespace parkstack;

namespace {

core::Scenario corridor() {
  core::Scenario s;
  s.car = test::mid_size_car();
  s.bounds = {-10, 30, -10, 10};
  s.init = {0, 0, 0};
  s.goal = {12, 0, 0};
  return s;
}

core::Path straight(double length) {
  planner::RsPath rs;
  rs.segments[0] = {planner::RsSegment::Kind::straight, length};
  rs.segment_count = 1;
  rs.length_m = length;
  core::Path path;
  planner::ReedsShepp(5.0).sample({0, 0, 0}, rs, 0.05, path.points);
  return path;
}

bool has_reason(const sim::Verdict& v, const std::string& word) {
  for (const auto& r : v.reasons)
    if (r.find(word) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST(Verdict, AGoodRunPasses) {
  const auto r = sim::run_closed_loop(corridor(), straight(12.0), {}, {});
  EXPECT_TRUE(r.verdict.pass);
  EXPECT_TRUE(r.verdict.reasons.empty());
  EXPECT_EQ(r.verdict.contacts, 0);
  EXPECT_NEAR(r.verdict.distance_driven_m, 12.0, 0.05);
  EXPECT_GT(r.trace.rows.size(), 100u);
  EXPECT_EQ(r.trace.rows.size(), r.lookahead.size());
}

TEST(Verdict, DrivingThroughAnObstacleFailsWithAContact) {
  core::Scenario s = corridor();
  s.obstacles.circles.push_back({{7.0, 0.5}, 0.3});
  const auto r = sim::run_closed_loop(s, straight(12.0), {}, {});
  EXPECT_FALSE(r.verdict.pass);
  EXPECT_GT(r.verdict.contacts, 0);
  EXPECT_EQ(r.verdict.min_clearance_m, 0.0);
  EXPECT_TRUE(has_reason(r.verdict, "contact"));
}

TEST(Verdict, StoppingShortFailsOnTheGoalError) {
  const auto r = sim::run_closed_loop(corridor(), straight(11.0), {}, {});
  EXPECT_FALSE(r.verdict.pass);
  EXPECT_NEAR(r.verdict.final_position_error_m, 1.0, 0.05);
  EXPECT_TRUE(has_reason(r.verdict, "final position error"));
  EXPECT_EQ(r.verdict.contacts, 0);
}

TEST(Verdict, AnImpossibleTimeLimitFailsAsStuck) {
  sim::SimParams params;
  params.time_limit_s = 2.0;
  const auto r = sim::run_closed_loop(corridor(), straight(12.0), {}, params);
  EXPECT_FALSE(r.verdict.pass);
  EXPECT_TRUE(has_reason(r.verdict, "stuck"));
  EXPECT_NEAR(r.verdict.duration_s, 2.0, 0.011);
}

TEST(Verdict, ImperfectionsAreSeeded) {
  sim::SimParams params;
  params.imperfections.position_noise_m = 0.01;
  params.imperfections.heading_noise_rad = 0.005;
  params.imperfections.actuation_delay_s = 0.05;
  params.imperfections.speed_lag_s = 0.2;
  params.imperfections.seed = 3;
  const auto a = sim::run_closed_loop(corridor(), straight(12.0), {}, params);
  const auto b = sim::run_closed_loop(corridor(), straight(12.0), {}, params);
  ASSERT_EQ(a.trace.rows.size(), b.trace.rows.size());
  EXPECT_EQ(a.trace.rows.back().pose, b.trace.rows.back().pose);
  params.imperfections.seed = 4;
  const auto c = sim::run_closed_loop(corridor(), straight(12.0), {}, params);
  EXPECT_NE(a.trace.rows.back().pose, c.trace.rows.back().pose);
}
