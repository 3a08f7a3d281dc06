#include <gtest/gtest.h>

#include <algorithm>

#include "planner_test_util.hpp"

using namespace parkstack;

namespace {
core::Scenario paper() { return scenarios::load(kScenarioDir / "paper/parallel_no_obstacle.json"); }
}  // namespace

TEST(Plan, PaperDefaultsFindAValidPath) {
  const core::Scenario s = paper();
  planner::PlannerOptions o;
  o.max_iterations = 50000;
  o.time_budget_s = 300.0;  // the iteration budget decides, not the load
  const auto r = planner::plan(s, o);
  ASSERT_EQ(r.status, planner::PlanStatus::found);
  expect_valid_path(s, r.path, "paper");
  expect_valid_path(s, r.path_before_opt, "paper before opt");
  EXPECT_GT(r.stats.rs_solves, 0);
  EXPECT_GT(r.stats.collision_checks, 0);
  EXPECT_GE(r.stats.time_to_first_path_s, 0.0);
  EXPECT_GT(r.path.cusp_count(), 0);  // a parallel manoeuvre with this turning radius needs reversing
}

TEST(Plan, SameSeedAndIterationBudgetGiveTheIdenticalPath) {
  const core::Scenario s = paper();
  for (auto nn : {planner::NearestNeighbor::euclidean, planner::NearestNeighbor::reeds_shepp_same_heading}) {
    planner::PlannerOptions o;
    o.seed = 11;
    o.arrt.nn = nn;
    o.max_iterations = 3000;
    o.time_budget_s = 300.0;
    o.anytime = true;  // runs the whole budget, so the test covers rewiring too
    const auto a = planner::plan(s, o);
    const auto b = planner::plan(s, o);
    ASSERT_EQ(a.path.points.size(), b.path.points.size());
    for (std::size_t i = 0; i < a.path.points.size(); ++i) ASSERT_EQ(a.path.points[i].pose, b.path.points[i].pose);
    EXPECT_EQ(a.stats.tree_size, b.stats.tree_size);
    EXPECT_EQ(a.cost_m, b.cost_m);
    o.seed = 12;
    const auto c = planner::plan(s, o);
    EXPECT_NE(a.stats.tree_size, c.stats.tree_size);  // the seed matters
  }
}

TEST(Plan, AnytimeNeverEndsCostlierThanTheFirstPath) {
  const core::Scenario s = paper();
  planner::PlannerOptions o;
  o.seed = 4;
  o.max_iterations = 3000;
  o.time_budget_s = 300.0;
  o.opt = planner::Optimization::none;
  const auto first = planner::plan(s, o);
  o.anytime = true;
  const auto anytime = planner::plan(s, o);
  ASSERT_EQ(first.status, planner::PlanStatus::found);
  ASSERT_EQ(anytime.status, planner::PlanStatus::found);
  EXPECT_LE(*anytime.cost_m, *first.cost_m + 1e-9);
  EXPECT_GE(anytime.stats.iterations, first.stats.iterations);
}

TEST(Plan, QualityModeRefinesForItsIterationsAfterTheFirstPath) {
  // The first path is found at the same iteration as in the paper's mode (same seed, same
  // tree until then); refining runs exactly refine_iterations more; the first path as found
  // is among the paths optimised, so the result never costs more than the paper's mode; and
  // the same seed gives the same path again. With the goal tree too: the forward tree goes
  // on after the trees meet, the path where they met among those optimised.
  const core::Scenario s = scenarios::load(kScenarioDir / "tpcap/Case1.csv");
  for (const bool goal_tree : {false, true}) {
    int shorter = 0;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const std::string what = std::string(goal_tree ? "goal tree" : "one tree") + ", seed " + std::to_string(seed);
      planner::PlannerOptions o;
      o.seed = seed;
      o.max_iterations = 200000;
      o.time_budget_s = 300.0;
      o.arrt.goal_tree = goal_tree;
      const auto paper_mode = planner::plan(s, o);
      ASSERT_EQ(paper_mode.status, planner::PlanStatus::found) << what;
      o.refine_iterations = 2000;
      const auto refined = planner::plan(s, o);
      ASSERT_EQ(refined.status, planner::PlanStatus::found) << what;
      EXPECT_EQ(refined.stats.iterations, paper_mode.stats.iterations + 2000) << what;
      EXPECT_TRUE(refined.stats.time_to_first_path_s.has_value()) << what;
      EXPECT_LE(*refined.cost_m, *paper_mode.cost_m + 1e-9) << what;
      shorter += *refined.cost_m < *paper_mode.cost_m - 1e-6;
      expect_valid_path(s, refined.path, "refined, " + what);
      const auto again = planner::plan(s, o);
      ASSERT_EQ(again.path.points.size(), refined.path.points.size()) << what;
      for (std::size_t i = 0; i < again.path.points.size(); ++i)
        ASSERT_EQ(again.path.points[i].pose, refined.path.points[i].pose) << what;
      o.cusp_penalty_m = 2.0;  // and counting cusps: never dearer than the paper's path, counted so
      const auto quality = planner::plan(s, o);
      EXPECT_LE(*planner::manoeuvre_cost_m(quality, {2.0}), *planner::manoeuvre_cost_m(paper_mode, {2.0}) + 1e-9) << what;
    }
    EXPECT_GE(shorter, 2) << "refining finds shorter paths on some seeds";
  }
}

TEST(Plan, TheHybridAstarStageKeepsTheCheaperManoeuvreOfTheTwoPlanners) {
  // After the Accelerated RRT*'s path, two bounded Hybrid A* searches on the manoeuvre
  // cost (on cells twice the size, then on the configured ones): the answer is the cheapest
  // manoeuvre (length + the cusp penalty per cusp) of the three, and their work adds up.
  const core::Scenario s = scenarios::load(kScenarioDir / "tpcap/Case1.csv");
  planner::PlannerOptions o;
  o.max_iterations = 400000;
  o.time_budget_s = 300.0;
  o.refine_iterations = 200;
  o.cusp_penalty_m = 2.0;
  planner::PlannerOptions on_manoeuvre_cost = hybrid_astar_options(100000);
  on_manoeuvre_cost.hybrid.reverse_penalty = 1.0;
  on_manoeuvre_cost.hybrid.turn_penalty = 1.0;
  on_manoeuvre_cost.hybrid.gear_change_penalty_m = 2.0;
  on_manoeuvre_cost.hybrid.heuristic_weight = 1.0;  // the stage searches plain A* (kQualitySearchWeight)
  const auto fine = planner::plan(s, on_manoeuvre_cost);
  on_manoeuvre_cost.hybrid.cell_size_m *= 2.0;
  const auto coarse = planner::plan(s, on_manoeuvre_cost);
  ASSERT_EQ(fine.status, planner::PlanStatus::found);
  ASSERT_EQ(coarse.status, planner::PlanStatus::found);
  const double lattice_cost = std::min(*planner::manoeuvre_cost_m(fine, {2.0}), *planner::manoeuvre_cost_m(coarse, {2.0}));
  int lattice_kept = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    o.seed = seed;
    o.hybrid_refine_expansions = 0;
    const auto sampled = planner::plan(s, o);
    ASSERT_EQ(sampled.status, planner::PlanStatus::found);
    o.hybrid_refine_expansions = 100000;
    const auto both = planner::plan(s, o);
    ASSERT_EQ(both.status, planner::PlanStatus::found);
    const double want = std::min(*planner::manoeuvre_cost_m(sampled, {2.0}), lattice_cost);
    EXPECT_DOUBLE_EQ(*planner::manoeuvre_cost_m(both, {2.0}), want) << "seed " << seed;
    EXPECT_EQ(both.stats.iterations, sampled.stats.iterations + coarse.stats.iterations + fine.stats.iterations)
        << "seed " << seed;
    expect_valid_path(s, both.path, "seed " + std::to_string(seed));
    lattice_kept += *planner::manoeuvre_cost_m(both, {2.0}) < *planner::manoeuvre_cost_m(sampled, {2.0});
  }
  EXPECT_GE(lattice_kept, 1) << "on Case1 the lattice's manoeuvre is the cheaper on some seeds";
  // An expansion budget too small for Hybrid A* leaves the Accelerated RRT*'s path. Each
  // stage has its own count: an iteration budget that the Accelerated RRT* used up to the
  // last iteration leaves the Hybrid A* searches their expansions, and the answer is the same.
  o.hybrid_refine_expansions = 10;
  const auto few = planner::plan(s, o);
  o.hybrid_refine_expansions = 0;
  const auto sampled = planner::plan(s, o);
  EXPECT_EQ(few.cost_m, sampled.cost_m);
  o.hybrid_refine_expansions = 100000;
  const auto both = planner::plan(s, o);
  o.max_iterations = sampled.stats.iterations;
  const auto budget_used = planner::plan(s, o);
  EXPECT_EQ(budget_used.cost_m, both.cost_m);
  EXPECT_EQ(budget_used.stats.iterations, both.stats.iterations);
  EXPECT_FALSE(budget_used.stats.stopped_by_clock);
}

TEST(Plan, ACuspPenaltyChoosesAmongTheGoalNodesByLengthAndCusps) {
  // Anytime over the same tree: the penalised choice never has more cusps than the length-only
  // one, and its manoeuvre cost is never higher.
  const core::Scenario s = scenarios::load(kScenarioDir / "examples/parallel_tight.json");
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    planner::PlannerOptions o;
    o.seed = seed;
    o.max_iterations = 6000;
    o.time_budget_s = 300.0;
    o.anytime = true;
    o.opt = planner::Optimization::none;  // the choice alone
    const auto by_length = planner::plan(s, o);
    if (by_length.status != planner::PlanStatus::found) continue;
    o.cusp_penalty_m = 10.0;
    const auto by_cost = planner::plan(s, o);
    ASSERT_EQ(by_cost.status, planner::PlanStatus::found);
    EXPECT_EQ(by_cost.stats.tree_size, by_length.stats.tree_size) << "the penalty changes the choice, not the search";
    EXPECT_LE(by_cost.cusps, by_length.cusps) << "seed " << seed;
    EXPECT_LE(*planner::manoeuvre_cost_m(by_cost, {10.0}), *planner::manoeuvre_cost_m(by_length, {10.0}) + 1e-9);
    EXPECT_EQ(by_cost.cusps, by_cost.path.cusp_count());
  }
}

TEST(Plan, InvalidStartAndGoal) {
  core::Scenario s = paper();
  s.obstacles.circles.push_back({s.init.position(), 0.3});
  EXPECT_EQ(planner::plan(s, {}).status, planner::PlanStatus::invalid_start);
  s = paper();
  s.obstacles.circles.push_back({s.goal.position(), 0.3});
  EXPECT_EQ(planner::plan(s, {}).status, planner::PlanStatus::invalid_goal);
  s = paper();
  s.goal.x = 1000.0;  // outside the bounds
  EXPECT_EQ(planner::plan(s, {}).status, planner::PlanStatus::invalid_goal);
}

TEST(Plan, ZeroBudgetTimesOutCleanly) {
  const core::Scenario s = paper();
  planner::PlannerOptions o;
  o.max_iterations = 0;
  auto r = planner::plan(s, o);
  EXPECT_EQ(r.status, planner::PlanStatus::timeout);
  EXPECT_TRUE(r.path.empty());
  EXPECT_EQ(r.stats.iterations, 0);
  o.max_iterations.reset();
  o.time_budget_s = 0.0;
  r = planner::plan(s, o);
  EXPECT_EQ(r.status, planner::PlanStatus::timeout);
  o.planner = planner::PlannerKind::ompl_rrtconnect;
  EXPECT_EQ(planner::plan(s, o).status, planner::PlanStatus::timeout);
}

TEST(Plan, StartEqualToGoalIsFoundAtOnce) {
  core::Scenario s = paper();
  s.init = s.goal;
  const auto r = planner::plan(s, {});
  ASSERT_EQ(r.status, planner::PlanStatus::found);
  EXPECT_NEAR(r.cost_m.value_or(-1.0), 0.0, 1e-9);
  EXPECT_EQ(r.stats.iterations, 0);
  expect_valid_path(s, r.path, "start = goal");
}

TEST(Plan, EveryNearestNeighbourAndOptimisationVariantRuns) {
  const core::Scenario s = scenarios::load(kScenarioDir / "examples/perpendicular_reverse.json");
  for (auto nn : {planner::NearestNeighbor::euclidean, planner::NearestNeighbor::reeds_shepp,
                  planner::NearestNeighbor::reeds_shepp_same_heading})
    for (auto opt : {planner::Optimization::dijkstra, planner::Optimization::smart, planner::Optimization::none}) {
      planner::PlannerOptions o;
      o.arrt.nn = nn;
      o.opt = opt;
      o.max_iterations = 5000;
      o.time_budget_s = 300.0;
      const auto r = planner::plan(s, o);
      ASSERT_EQ(r.status, planner::PlanStatus::found) << planner::to_string(nn) << " " << planner::to_string(opt);
      expect_valid_path(s, r.path, planner::to_string(nn));
      if (opt == planner::Optimization::none) {
        EXPECT_EQ(r.cost_m, r.cost_before_opt_m);
      }
    }
}

TEST(Plan, NamesRoundTrip) {
  for (const char* n : {"arrt", "ompl-rrtconnect", "ompl-rrtstar", "ompl-informed-rrtstar", "ompl-bitstar", "hybrid-astar"})
    EXPECT_STREQ(planner::to_string(*planner::parse_planner(n)), n);
  EXPECT_FALSE(planner::parse_nn("kd-tree").has_value());
}

TEST(Plan, BruteForceReedsSheppNearestNeighbourFindsTheSameTreeWithMoreSolves) {
  // The pruned search skips nodes whose lower bound cannot win: the same nearest node every time.
  const core::Scenario s = scenarios::load(kScenarioDir / "examples/perpendicular_reverse.json");
  for (auto nn : {planner::NearestNeighbor::reeds_shepp, planner::NearestNeighbor::reeds_shepp_same_heading}) {
    planner::PlannerOptions o;
    o.arrt.nn = nn;
    o.max_iterations = 300;
    o.time_budget_s = 300.0;
    const auto pruned = planner::plan(s, o);
    o.arrt.nn_brute_force = true;
    const auto brute = planner::plan(s, o);
    EXPECT_EQ(pruned.status, brute.status);
    EXPECT_EQ(pruned.stats.tree_size, brute.stats.tree_size) << planner::to_string(nn);
    EXPECT_EQ(pruned.path.poses(), brute.path.poses()) << planner::to_string(nn);
    EXPECT_GT(brute.stats.rs_solves, pruned.stats.rs_solves) << planner::to_string(nn);
  }
}

TEST(Plan, ATieInTheReedsSheppNearestNeighbourGoesAsBruteForceTakesIt) {
  // Seed 39 on the calibrated no-obstacle start (experiments/paper/rs_profile.json): at
  // iteration 78 two nodes are 9.96698150971628 m from the sample, one 2 ulps nearer,
  // and that one's lower bound rounds to the other's distance (seen by printing both
  // searches' choices, a scratch change not kept). A pruning on ">=" skipped
  // it and grew another tree (37,349 iterations to the first path against brute force's 145).
  const core::Scenario s = scenarios::load(kScenarioDir / "paper/calibrated_no_obstacle.json");
  planner::PlannerOptions o;
  o.arrt.nn = planner::NearestNeighbor::reeds_shepp;
  o.seed = 39;
  o.max_iterations = 150;
  o.time_budget_s = 300.0;
  const auto pruned = planner::plan(s, o);
  o.arrt.nn_brute_force = true;
  const auto brute = planner::plan(s, o);
  EXPECT_EQ(brute.status, planner::PlanStatus::found);
  EXPECT_EQ(pruned.status, brute.status);
  EXPECT_EQ(pruned.stats.iterations, brute.stats.iterations);
  EXPECT_EQ(pruned.stats.tree_size, brute.stats.tree_size);
  EXPECT_EQ(pruned.path.poses(), brute.path.poses());
}

TEST(Plan, TheGoalExpansionIsNotStoppedByTheNodeItStandsOn) {
  // With nodes closer than GFDIST, every step of the expansion towards the goal
  // is "near" the node it starts from; that node must not count as already
  // expanded, or the expansion stops at its first step and the goal waits for a
  // lucky sample. In an open corridor the first iterations' expansion reaches it.
  const core::Scenario s = scenarios::parse_json(R"({"name": "open",
    "car": {"length": 4.5, "width": 1.8, "wheelbase": 2.7, "rear_overhang": 0.9, "min_turning_radius": 5.0},
    "bounds": {"x_min": -30, "x_max": 40, "y_min": -30, "y_max": 30},
    "init": {"x": 0, "y": 0, "heading": 0}, "goal": {"x": 6, "y": 0, "heading": 0}})", "open.json");
  planner::PlannerOptions o;
  o.arrt.node_spacing_m = 0.04;  // < GFDIST = 0.05
  o.max_iterations = 3;
  o.time_budget_s = 300.0;
  const auto r = planner::plan(s, o);
  EXPECT_EQ(r.status, planner::PlanStatus::found);
  EXPECT_LE(r.stats.iterations, 3);
}

TEST(Plan, TheGoalTreeRecordsTheEdgesOfBothTrees) {
  const core::Scenario s = scenarios::load(kScenarioDir / "tpcap/Case1.csv");
  planner::PlannerOptions o;
  o.max_iterations = 20000;
  o.time_budget_s = 300.0;
  o.arrt.goal_tree = true;
  o.record_tree = true;
  const auto r = planner::plan(s, o);
  ASSERT_EQ(r.status, planner::PlanStatus::found);
  // Each tree has one edge fewer than nodes.
  EXPECT_EQ(static_cast<std::int64_t>(r.tree_edges.size()), r.stats.tree_size - 2);
}
