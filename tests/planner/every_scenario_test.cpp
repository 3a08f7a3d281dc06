// Every path returned, by every planner, for every scenario in scenarios/ and
// 20 seeds each: starts at init, ends within the goal tolerance, and passes
// core's swept check at 0.01 m; ours also with goal-biased sampling. OMPL's budgets are short so the suite stays
// fast (a run that finds nothing has nothing to check); ours must find one, and so must
// each OMPL planner on the open TPCAP cases (EveryOmplPlanner below), so that an OMPL
// planner that never finds a path fails rather than passes with nothing checked.
#include <gtest/gtest.h>

#include "parkstack/planner/quality_mode.hpp"
#include "planner_test_util.hpp"
#include "test_support.hpp"

using namespace parkstack;

namespace {


struct Param {
  std::string file;
  planner::PlannerKind planner;
  double goal_bias = 0.0;  // arrt only
};

std::vector<Param> params() {
  std::vector<Param> out;
  for (const auto& f : test::shipped_scenarios()) {
    for (auto p : {planner::PlannerKind::arrt, planner::PlannerKind::ompl_rrtconnect, planner::PlannerKind::ompl_rrtstar,
                   planner::PlannerKind::ompl_informed_rrtstar, planner::PlannerKind::ompl_bitstar})
      out.push_back({f, p});
    out.push_back({f, planner::PlannerKind::arrt, test::kTightSlotGoalBias});
  }
  return out;
}

void PrintTo(const Param& p, std::ostream* os) {
  *os << p.file << " " << planner::to_string(p.planner) << " goal_bias " << p.goal_bias;
}

class EveryScenario : public ::testing::TestWithParam<Param> {};

TEST_P(EveryScenario, PathsAreValidFor20Seeds) {
  const core::Scenario s = scenarios::load(GetParam().file);
  // Ours must find a path, except with the paper's uniform sampling on a slot
  // it rarely solves: there it gets a short budget and only its paths are checked.
  const bool arrt = GetParam().planner == planner::PlannerKind::arrt;
  const bool rarely_solved = arrt && GetParam().goal_bias == 0.0 && test::needs_goal_bias(GetParam().file);
  const bool ours = arrt && !rarely_solved;
  int found = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    planner::PlannerOptions o;
    o.planner = GetParam().planner;
    o.arrt.goal_bias = GetParam().goal_bias;
    o.seed = seed;
    // Ours runs to an iteration budget, so the outcome does not depend on the
    // machine's load; the time budget only guards against a hang.
    if (arrt) o.max_iterations = rarely_solved ? 2000 : 1000000;
    o.time_budget_s = arrt ? 300.0 : 0.1;
    const auto r = planner::plan(s, o);
    if (r.status != planner::PlanStatus::found) continue;
    ++found;
    expect_valid_path(s, r.path, s.name + " seed " + std::to_string(seed));
    expect_valid_path(s, r.path_before_opt, s.name + " before opt, seed " + std::to_string(seed));
  }
  if (ours && GetParam().goal_bias == 0.0) {
    EXPECT_EQ(found, 20) << s.name;
  } else if (ours) {
    // Goal-biased sampling is held to issue 12's bar, 95 % of 20 seeds: on TPCAP
    // Case20 seed 10 its tree stops growing (10^6 iterations in 13 s, no path).
    EXPECT_GE(found, 19) << s.name;
  }
  RecordProperty("found", found);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, EveryScenario, ::testing::ValuesIn(params()), [](const auto& p) {
  std::string name = std::filesystem::path(p.param.file).stem().string() + "_" +
                     planner::to_string(p.param.planner) + (p.param.goal_bias > 0.0 ? "_goal_bias" : "");
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
});

// Ours with an iteration budget (the outcome does not depend on the machine's load).
planner::PlannerOptions budgeted(std::uint64_t seed) {
  planner::PlannerOptions o;
  o.seed = seed;
  o.max_iterations = 1000000;
  o.time_budget_s = 300.0;
  return o;
}

}  // namespace

// Each OMPL planner, by a count (the same outcome on any machine), on the two TPCAP
// cases with open space between start and goal (the Accelerated RRT* finds them in
// 1 and 5 iterations): it must find a valid path on each seed.
TEST(EveryOmplPlanner, FindsAValidPathOnTheOpenCases) {
  for (const auto planner : {planner::PlannerKind::ompl_rrtconnect, planner::PlannerKind::ompl_rrtstar,
                             planner::PlannerKind::ompl_informed_rrtstar, planner::PlannerKind::ompl_bitstar})
    for (const char* file : {"tpcap_benchmark/Case11.csv", "tpcap_benchmark/Case17.csv"}) {
      const core::Scenario s = scenarios::load((test::kScenarioRoot / file).string());
      for (std::uint64_t seed = 1; seed <= 2; ++seed) {
        planner::PlannerOptions o = budgeted(seed);
        o.planner = planner;
        o.max_iterations = 500;  // termination checks: 0.1 to 1.1 s here
        const auto r = planner::plan(s, o);
        const std::string what = std::string(planner::to_string(planner)) + " " + file + " seed " + std::to_string(seed);
        ASSERT_EQ(r.status, planner::PlanStatus::found) << what;
        EXPECT_FALSE(r.stats.stopped_by_clock) << what;
        expect_valid_path(s, r.path, what);
      }
    }
}

// The paper's planner with OMPL's Reeds-Shepp solver (--rs ompl) instead of
// ours: the same guarantees on every scenario (fewer seeds: it is the slower one).
TEST(EveryScenarioWithOmplsSolver, PathsAreValidFor3Seeds) {
  for (const auto& file : test::shipped_scenarios()) {
    const core::Scenario s = scenarios::load(file);
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      planner::PlannerOptions o = budgeted(seed);
      o.rs = planner::RsSolver::ompl;
      if (test::needs_goal_bias(file)) o.arrt.goal_bias = test::kTightSlotGoalBias;
      const auto r = planner::plan(s, o);
      ASSERT_EQ(r.status, planner::PlanStatus::found) << s.name << " seed " << seed;
      expect_valid_path(s, r.path, s.name + " (rs ompl) seed " + std::to_string(seed));
    }
  }
}

// The bidirectional search (--goal-tree, with goal-biased sampling): a path on
// every scenario whose paths pass the same checks, joined exactly at the bridge
// between the trees; and the same seed and budget give the identical path.
TEST(EveryScenarioWithAGoalTree, PathsAreValidFor3SeedsAndDeterministic) {
  for (const auto& file : test::shipped_scenarios()) {
    const core::Scenario s = scenarios::load(file);
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      planner::PlannerOptions o = budgeted(seed);
      o.arrt.goal_tree = true;
      o.arrt.goal_bias = test::kTightSlotGoalBias;
      const auto r = planner::plan(s, o);
      ASSERT_EQ(r.status, planner::PlanStatus::found) << s.name << " seed " << seed;
      expect_valid_path(s, r.path, s.name + " (goal tree) seed " + std::to_string(seed));
      expect_valid_path(s, r.path_before_opt, s.name + " (goal tree) before opt, seed " + std::to_string(seed));
      if (seed == 1) {
        const auto again = planner::plan(s, o);
        ASSERT_EQ(again.path.points.size(), r.path.points.size()) << s.name;
        for (std::size_t i = 0; i < r.path.points.size(); ++i) {
          ASSERT_EQ(again.path.points[i].pose.x, r.path.points[i].pose.x) << s.name;
          ASSERT_EQ(again.path.points[i].pose.y, r.path.points[i].pose.y) << s.name;
        }
      }
    }
  }
}

// Quality mode (--quality: refinement with the goal tree, the cusp penalty and the
// reverse factor, the Hybrid A* stage, the polish and the forward approach): a path on every scenario, passing the same
// checks, and never a dearer manoeuvre than the path it started from.
TEST(EveryScenarioInQualityMode, PathsAreValidAndNoDearerThanTheFirstPath) {
  for (const auto& file : test::shipped_scenarios()) {
    const core::Scenario s = scenarios::load(file);
    planner::PlannerOptions o = budgeted(1);
    planner::apply_quality_mode(o);
    const auto r = planner::plan(s, o);
    ASSERT_EQ(r.status, planner::PlanStatus::found) << s.name;
    expect_valid_path(s, r.path, s.name + " (quality mode)");
    int cusps_before = 0;  // a cusp is sampled twice, once in each direction
    const auto& before = r.path_before_opt.points;
    for (std::size_t i = 1; i < before.size(); ++i) cusps_before += before[i].direction != before[i - 1].direction;
    // The manoeuvre's cost, reverse metres weighted and a long reverse charged (the forward
    // approach trades length for it: TPCAP Case10's path is longer, but no longer reversed
    // 26 m); lengths from the samples' chords, which differ from the arcs the planner
    // weighs by well under a millimetre.
    const planner::ManoeuvreCost cost = o.manoeuvre_cost_with_long_reverse();
    const double before_cost = cost.of(*r.cost_before_opt_m, planner::reverse_length_m(r.path_before_opt), cusps_before,
                                       planner::reverse_stretches_m(r.path_before_opt));
    EXPECT_LE(*planner::manoeuvre_cost_m(r, cost), before_cost + 1e-3) << s.name;
  }
}
