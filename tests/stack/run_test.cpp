// The pipeline in process: run and execute agree bit for bit, a failure is
// reported and not faked, external plans are driven, OMPL runs are reproducible.
#include <gtest/gtest.h>

#include "hand_plans.hpp"
#include "parkstack/scenarios/load.hpp"
#include "parkstack/stack/run.hpp"
#include "parkstack/stack/setup.hpp"

using namespace parkstack;

namespace {

stack::RunConfig budgeted(std::int64_t iterations) {
  stack::RunConfig c;
  c.planner.max_iterations = iterations;
  c.planner.time_budget_s = 300.0;  // the iteration budget decides, not the machine's load
  return c;
}

bool same_trace(const core::Trace& a, const core::Trace& b) {
  if (a.rows.size() != b.rows.size()) return false;
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    const auto &x = a.rows[i], &y = b.rows[i];
    if (x.t != y.t || x.pose != y.pose || x.speed != y.speed || x.steer != y.steer || x.gear != y.gear ||
        x.clearance != y.clearance || x.contact != y.contact)
      return false;
  }
  return true;
}

TEST(Run, ExecuteOfRunsOwnPlanGivesTheIdenticalTrace) {
  for (const char* file : {"paper/parallel_no_obstacle.json", "examples/garage.json"}) {
    stack::Setup setup = stack::load_setup(test::kScenarioRoot / file);
    stack::RunConfig config = budgeted(100000);
    config.sim.imperfections.position_noise_m = 0.01;  // seeded noise too must repeat
    const stack::RunResult planned = stack::run(setup.scenario, config);
    ASSERT_TRUE(planned.pass) << file << ": " << planned.reasons.front();
    const stack::RunResult executed = stack::execute(setup.scenario, planned.plan->path, config);
    ASSERT_TRUE(executed.driven());
    EXPECT_FALSE(executed.plan.has_value());
    EXPECT_TRUE(same_trace(planned.execution->trace, executed.execution->trace)) << file;
    EXPECT_EQ(planned.execution->verdict.final_position_error_m, executed.execution->verdict.final_position_error_m);
  }
}

TEST(Run, NoPathIsAReasonNotNumbers) {
  stack::Setup setup = stack::load_setup(test::kScenarioRoot / "paper/parallel_no_obstacle.json");
  const stack::RunResult r = stack::run(setup.scenario, budgeted(3));
  EXPECT_FALSE(r.pass);
  EXPECT_FALSE(r.driven());
  ASSERT_TRUE(r.plan.has_value());
  EXPECT_EQ(r.plan->status, planner::PlanStatus::timeout);
  EXPECT_FALSE(r.plan->cost_m.has_value());
  EXPECT_FALSE(r.plan->stats.time_to_first_path_s.has_value());
  ASSERT_EQ(r.reasons.size(), 1u);
  // The iteration budget, not the clock, ended it: said apart from a wall-clock timeout.
  EXPECT_FALSE(r.plan->stats.stopped_by_clock);
  EXPECT_EQ(r.reasons[0], "no path: no path within 3 iterations (" + r.reasons[0].substr(r.reasons[0].rfind('(') + 1));
}

TEST(Run, TheTrackingMarginsShapeThePlanNotTheCar) {
  stack::Setup setup = stack::load_setup(test::kScenarioRoot / "paper/parallel_no_obstacle.json");
  const core::Scenario planning = stack::planning_scenario(setup.scenario, {1.5, 0.2});
  EXPECT_DOUBLE_EQ(planning.car.min_turning_radius, 1.5 * setup.scenario.car.min_turning_radius);
  EXPECT_DOUBLE_EQ(planning.car.safety_margin, setup.scenario.car.safety_margin + 0.2);
  // The plan of a run keeps 1 / (1.1 R) of curvature: the car's own limit is never reached.
  const stack::RunResult r = stack::run(setup.scenario, budgeted(100000));
  ASSERT_TRUE(r.plan && r.plan->status == planner::PlanStatus::found);
  for (const auto& p : r.plan->path.points)
    EXPECT_LE(std::abs(p.curvature), setup.scenario.car.max_curvature() / 1.1 + 1e-12);
}

TEST(Run, AHandWrittenPlanIsCheckedAndDriven) {
  const core::Scenario s = scenarios::parse_json(test::corridor_json(false), "corridor.json");
  const stack::RunResult good = stack::execute(s, test::straight_plan(), {});
  EXPECT_TRUE(good.check.pass);
  EXPECT_TRUE(good.pass) << good.reasons.front();
  // Through an obstacle: still driven (to see what happens), unless strict.
  // Without replanning the car drives into the circle, and the run ends there.
  const core::Scenario blocked = scenarios::parse_json(test::corridor_json(true), "corridor.json");
  stack::RunConfig no_replan;
  no_replan.replanning.enabled = false;
  const stack::RunResult loose = stack::execute(blocked, test::straight_plan(), no_replan);
  EXPECT_TRUE(loose.driven());
  EXPECT_FALSE(loose.pass);
  const sim::Verdict& crash = loose.execution->verdict;
  EXPECT_EQ(crash.contacts, 1);  // the drive confirms the check, and stops at the contact
  ASSERT_TRUE(crash.contact_time_s.has_value());
  EXPECT_EQ(crash.contact_obstacle, "/circles/0");
  EXPECT_EQ(*crash.contact_time_s, loose.execution->trace.rows.back().t);
  EXPECT_TRUE(loose.execution->trace.rows.back().contact);
  // The front bumper (3.6 m ahead of the rear axle) meets the circle at x = 5.7: the axle stops near 2.1 m.
  EXPECT_NEAR(loose.execution->trace.rows.back().pose.x, 5.7 - 3.6, 0.05);
  EXPECT_EQ(loose.reasons.back().rfind("contact with /circles/0 at t = ", 0), 0u) << loose.reasons.back();
  EXPECT_EQ(crash.reasons.size(), 1u);  // nothing else is asked of a crashed run
  // With replanning (the default) the tracker stops short of the circle and drives round it.
  const stack::RunResult around = stack::execute(blocked, test::straight_plan(), {});
  EXPECT_TRUE(around.driven());
  EXPECT_EQ(around.execution->verdict.contacts, 0);
  EXPECT_GE(around.execution->verdict.replans, 1);
  EXPECT_TRUE(around.execution->verdict.pass) << around.reasons.back();  // the drive; the plan still failed its check
  EXPECT_FALSE(around.pass);
  const stack::RunResult strict = stack::execute(blocked, test::straight_plan(), {}, {.strict = true});
  EXPECT_FALSE(strict.driven());
  EXPECT_EQ(strict.reasons.back(), "not driven: the plan failed its check (--strict)");
}

TEST(Run, AnOmplSeedGivesTheSameRunAloneOrAfterOthers) {
  stack::Setup setup = stack::load_setup(test::kScenarioRoot / "examples/garage.json");
  auto plan_with = [&](planner::PlannerKind kind, std::uint64_t seed) {
    planner::PlannerOptions o;
    o.planner = kind;
    o.seed = seed;
    o.max_iterations = 3000;
    o.time_budget_s = 300.0;
    return planner::plan(setup.scenario, o);
  };
  for (const auto kind : {planner::PlannerKind::ompl_rrtconnect, planner::PlannerKind::ompl_rrtstar}) {
    const planner::PlanResult first = plan_with(kind, 3);
    (void)plan_with(kind, 4);
    (void)plan_with(planner::PlannerKind::ompl_bitstar, 5);
    const planner::PlanResult again = plan_with(kind, 3);
    ASSERT_EQ(first.status, again.status) << planner::to_string(kind);
    EXPECT_EQ(first.stats.tree_size, again.stats.tree_size) << planner::to_string(kind);
    EXPECT_EQ(first.path.poses(), again.path.poses()) << planner::to_string(kind);
    const planner::PlanResult other = plan_with(kind, 4);
    EXPECT_NE(first.stats.tree_size, other.stats.tree_size) << "the seed must matter";
  }
}

}  // namespace
