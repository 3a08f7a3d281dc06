// Each imperfection against the feature that copes with it: the run passes
// with the feature and fails without it, so the feature is shown to matter.
// Plans come from an iteration budget (independent of the machine's load).
#include <gtest/gtest.h>

#include <string>

#include "parkstack/scenarios/load.hpp"
#include "parkstack/sim/closed_loop.hpp"
#include "parkstack/stack/run.hpp"
#include "parkstack/stack/setup.hpp"
#include "stack/hand_plans.hpp"
#include "test_support.hpp"

using namespace parkstack;

namespace {

const core::Scenario& paper_slot() {
  static const core::Scenario s = stack::load_setup(test::kScenarioRoot / "paper/parallel_no_obstacle.json").scenario;
  return s;
}

stack::RunConfig budgeted(std::uint64_t seed) {
  stack::RunConfig c;
  c.seed = seed;
  c.planner.max_iterations = 100000;
  c.planner.time_budget_s = 300.0;
  return c;
}

std::string why(const stack::RunResult& r) { return r.reasons.empty() ? "passed" : r.reasons.front(); }

constexpr std::uint64_t kSeeds[] = {1, 2};

}  // namespace

TEST(Robustness, TheFilterTakesMeasurementNoise) {
  // Steering on raw 5 cm noise drives into the kerb on most seeds (not on all:
  // noise can be lucky), and always ends further from the goal than with the filter.
  int failed_without = 0;
  for (const std::uint64_t seed : {1, 2, 3}) {
    stack::RunConfig c = budgeted(seed);
    c.sim.imperfections.position_noise_m = 0.05;
    c.sim.imperfections.heading_noise_rad = 0.025;
    c.replanning.enabled = false;  // the filter alone
    // With pursuit's feedback at every step, at a slot's pace (0.7 m/s, 0.8 m/s^2):
    // the default pace drives its transitions open loop (speed_profile.hpp),
    // which takes raw noise better and would hide what the filter does.
    c.controller.cruise_speed_mps = c.controller.reverse_speed_mps = 0.7;
    c.controller.max_accel_mps2 = c.controller.max_decel_mps2 = 0.8;
    c.controller.transition_clearance_share = c.controller.max_transition_deviation_m = 0.0;
    const auto with = stack::run(paper_slot(), c);
    EXPECT_TRUE(with.pass) << "seed " << seed << ": " << why(with);
    c.controller.pose_filter = false;
    const auto without = stack::run(paper_slot(), c);
    ASSERT_TRUE(with.driven() && without.driven());
    EXPECT_GT(without.execution->verdict.final_position_error_m, 3.0 * with.execution->verdict.final_position_error_m)
        << "seed " << seed;
    failed_without += without.pass ? 0 : 1;
  }
  EXPECT_GE(failed_without, 2);
}

TEST(Robustness, DelayCompensationTracksAsIfThereWereNoDelay) {
  for (const auto seed : kSeeds) {
    stack::RunConfig c = budgeted(seed);
    c.replanning.enabled = false;  // the compensation alone
    const auto ideal = stack::run(paper_slot(), c);
    c.sim.imperfections.actuation_delay_s = 0.3;
    const auto with = stack::run(paper_slot(), c);
    ASSERT_TRUE(ideal.driven() && with.driven());
    EXPECT_TRUE(with.pass) << "seed " << seed << ": " << why(with);
    // The prediction is the simulator's model: the same tracking error as with no delay, within 5 mm.
    EXPECT_NEAR(with.execution->verdict.max_cross_track_m, ideal.execution->verdict.max_cross_track_m, 0.005);
    c.controller.delay_compensation = false;
    const auto without = stack::run(paper_slot(), c);
    EXPECT_FALSE(without.pass) << "seed " << seed;
  }
}

TEST(Robustness, SpeedLagIsBrakedFor) {
  for (const auto seed : kSeeds) {
    stack::RunConfig c = budgeted(seed);
    c.sim.imperfections.speed_lag_s = 0.5;
    c.replanning.enabled = false;
    const auto with = stack::run(paper_slot(), c);
    EXPECT_TRUE(with.pass) << "seed " << seed << ": " << why(with);
    c.controller.delay_compensation = false;
    c.replanning.enabled = true;  // replanning alone cannot stop a car that overshoots into the curb
    const auto without = stack::run(paper_slot(), c);
    EXPECT_FALSE(without.pass) << "seed " << seed;
  }
}

TEST(Robustness, ReplanningFinishesAPlanThatStopsShort) {
  // A plan from another planner that ends 1 m short of the goal: the tracker
  // stops at its end, replans from there and parks.
  const core::Scenario s = scenarios::parse_json(test::corridor_json(false), "corridor.json");
  const core::Path short_plan = test::integrate({0, 0, 0}, {{0.0, 11.0}});
  stack::RunConfig c = budgeted(1);
  const auto with = stack::execute(s, short_plan, c);
  ASSERT_TRUE(with.driven());
  EXPECT_TRUE(with.execution->verdict.pass) << why(with);
  EXPECT_EQ(with.execution->verdict.replans, 1);
  ASSERT_EQ(with.execution->verdict.replan_log.size(), 1u);
  EXPECT_NE(with.execution->verdict.replan_log[0].find("from the goal"), std::string::npos)
      << with.execution->verdict.replan_log[0];
  EXPECT_EQ(with.execution->trace.rows.back().replans, 1);
  c.replanning.enabled = false;
  const auto without = stack::execute(s, short_plan, c);
  EXPECT_FALSE(without.execution->verdict.pass);
  EXPECT_EQ(without.execution->verdict.replans, 0);
}

TEST(Robustness, ReplansAreBounded) {
  // A replanner whose every path again stops 1 m on, short of the goal: the
  // car gives up after max_replans instead of looping.
  const core::Scenario s = scenarios::parse_json(test::corridor_json(false), "corridor.json");
  int calls = 0;
  const sim::Replanner short_hops = [&calls](const core::Pose& from, const core::Obstacles&) -> sim::ReplanOutcome {
    ++calls;
    return {test::integrate(from, {{0.0, 1.0}}), ""};
  };
  controller::ReplanParams replan;
  replan.max_replans = 3;
  const auto r = sim::run_closed_loop(s, test::integrate({0, 0, 0}, {{0.0, 4.0}}), {}, {}, replan, short_hops);
  EXPECT_EQ(calls, 3);
  EXPECT_EQ(r.verdict.replans, 3);
  EXPECT_EQ(r.verdict.replan_log.size(), 3u);
  EXPECT_EQ(r.replanned.size(), 3u);
  EXPECT_FALSE(r.verdict.pass);
  EXPECT_NEAR(r.trace.rows.back().pose.x, 7.0, 0.1);  // 4 m, then three hops of 1 m
}

// TPCAP Case7: a gap 1.07x the car's length, left in 55 moves of a few
// centimetres (Hybrid A* on its finest contact lattice). With modest noise and
// delay the car parks; with plain pure pursuit it cuts the first move's changes
// of curvature, and the slot's 0.17 m of slack is gone before the goal.
TEST(Robustness, CurvatureFeedforwardParksTpcapCase7) {
  const core::Scenario s = stack::load_setup(test::kScenarioRoot / "tpcap_benchmark/Case7.csv").scenario;
  stack::RunConfig c = budgeted(1);
  c.planner.planner = planner::PlannerKind::hybrid_astar;
  c.planner.hybrid.contact_refinement = 10;
  c.sim.imperfections.position_noise_m = 0.02;
  c.sim.imperfections.heading_noise_rad = 0.01;
  c.sim.imperfections.actuation_delay_s = 0.1;
  // At the run's 5 cm margin throughout: at the short-space 2 cm the slot leaves plain
  // pursuit enough room to pass, and the test is of the tracker, not of the margin.
  c.tracking.short_space_margin_m = c.tracking.extra_margin_m;
  const auto with = stack::run(s, c);
  EXPECT_TRUE(with.pass) << why(with);
  c.controller.curvature_feedforward = false;
  const auto without = stack::run(s, c);
  ASSERT_TRUE(with.driven() && without.driven());
  EXPECT_FALSE(without.pass);
}
