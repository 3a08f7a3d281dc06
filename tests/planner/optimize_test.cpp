// Property: path optimisation never increases the cost and never returns a
// colliding path, on many first paths of several scenarios.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "parkstack/planner/optimize.hpp"
#include "planner_test_util.hpp"

using namespace parkstack;

TEST(Optimize, DijkstraAndSmartNeverWorseNeverColliding) {
  int improved = 0, runs = 0;
  for (const char* name : {"paper/parallel_no_obstacle.json", "paper/parallel_circle_2.json", "examples/alley_turnaround.json",
                           "tpcap/Case1.csv", "tpcap/Case9.csv"}) {
    const core::Scenario s = scenarios::load(kScenarioDir / name);
    for (std::uint64_t seed = 1; seed <= 12; ++seed) {
      for (auto opt : {planner::Optimization::dijkstra, planner::Optimization::smart}) {
        planner::PlannerOptions o;
        o.seed = seed;
        o.opt = opt;
        o.max_iterations = 20000;
        o.time_budget_s = 300.0;  // the iteration budget decides, not the load
        const auto r = planner::plan(s, o);
        if (r.status != planner::PlanStatus::found) continue;
        ++runs;
        EXPECT_LE(*r.cost_m, *r.cost_before_opt_m + 1e-9) << name << " seed " << seed;
        improved += *r.cost_m < *r.cost_before_opt_m - 1e-6;
        expect_valid_path(s, r.path, std::string(name) + " " + planner::to_string(opt));
        EXPECT_NEAR(r.path.length(), *r.cost_m, 0.02 * *r.cost_m + 0.05);  // the samples follow the pieces
      }
    }
  }
  EXPECT_GE(runs, 100);
  EXPECT_GT(improved, runs / 4);  // it does something
}

TEST(Optimize, DijkstraShortcutsAWastefulDetour) {
  // init -> far away -> back to the goal: the optimiser must find the direct RS path.
  core::Scenario s;
  s.car.min_turning_radius = 5.0;
  s.bounds = {-50, 50, -50, 50};
  s.init = {0, 0, 0};
  s.goal = {10, 0, 0};
  planner::MotionChecker motion(s, 0.05);
  const core::Pose detour{5, 20, 1.0};
  const planner::PiecewisePath path{{s.init, motion.solve(s.init, detour)}, {detour, motion.solve(detour, s.goal)}};
  const auto best = planner::optimize_dijkstra(path, motion);
  EXPECT_NEAR(planner::cost(best), 10.0, 1e-6);
  EXPECT_LT(planner::cost(best), planner::cost(path));
}

namespace {

// The pieces of a planned path, rebuilt from its waypoints (each piece is the
// shortest RS path between two of them, as the planner's edges are).
planner::PiecewisePath pieces_of(const planner::PlanResult& r, planner::MotionChecker& motion) {
  planner::PiecewisePath out;
  for (std::size_t i = 1; i < r.waypoints.size(); ++i)
    out.push_back({r.waypoints[i - 1], motion.solve(r.waypoints[i - 1], r.waypoints[i])});
  return out;
}

// An independent oracle for Algorithm 3 with a manoeuvre cost: every chain of
// tips (init, each cusp, goal; any subset of the cusps, in order), each link
// the original stretch (between neighbouring tips) or a free RS shortcut (the
// cheapest word by that cost); the least manoeuvre cost among them.
double brute_force_best(const planner::PiecewisePath& path, planner::MotionChecker& motion, const planner::ManoeuvreCost& cost) {
  const planner::PiecewisePath pieces = planner::split_at_cusps(path, motion.rs());
  auto gear = [](const planner::Piece& p) { return p.rs.segments[0].length_m < 0.0; };
  std::vector<std::size_t> tip{0};
  for (std::size_t i = 1; i < pieces.size(); ++i)
    if (gear(pieces[i]) != gear(pieces[i - 1])) tip.push_back(i);
  tip.push_back(pieces.size());
  const std::size_t n = tip.size();
  auto pose = [&](std::size_t k) { return tip[k] < pieces.size() ? pieces[tip[k]].start : planner::end_pose(pieces, motion.rs()); };
  double best = std::numeric_limits<double>::infinity();
  const std::size_t inner = n - 2;
  for (std::size_t mask = 0; mask < (std::size_t{1} << inner); ++mask) {
    std::vector<std::size_t> chain{0};
    for (std::size_t k = 0; k < inner; ++k)
      if (mask & (std::size_t{1} << k)) chain.push_back(k + 1);
    chain.push_back(n - 1);
    // Each link: the original stretch if neighbours, and the shortcut if free; try both where both exist.
    std::vector<std::vector<planner::PiecewisePath>> options(chain.size() - 1);
    for (std::size_t l = 0; l + 1 < chain.size(); ++l) {
      const std::size_t a = chain[l], b = chain[l + 1];
      if (b == a + 1) options[l].push_back({pieces.begin() + static_cast<std::ptrdiff_t>(tip[a]), pieces.begin() + static_cast<std::ptrdiff_t>(tip[b])});
      const planner::RsPath shortcut = motion.solve_cheapest(pose(a), pose(b), cost);
      if (motion.piece_free(pose(a), shortcut)) options[l].push_back({{pose(a), shortcut}});
    }
    // Every combination of the links' options.
    std::vector<std::size_t> pick(options.size(), 0);
    while (true) {
      bool possible = true;
      planner::PiecewisePath whole;
      for (std::size_t l = 0; l < options.size(); ++l) {
        if (options[l].empty()) { possible = false; break; }
        whole.insert(whole.end(), options[l][pick[l]].begin(), options[l][pick[l]].end());
      }
      if (possible) best = std::min(best, planner::manoeuvre_cost(whole, cost));
      std::size_t l = 0;
      while (l < pick.size() && ++pick[l] >= std::max<std::size_t>(1, options[l].size())) pick[l++] = 0;
      if (l == pick.size()) break;
    }
  }
  return best;
}

}  // namespace

TEST(Optimize, DijkstraWithAManoeuvreCostFindsTheCheapestChainOfEveryOne) {
  // Paths with several cusps, unoptimised, from the planner; Dijkstra over (tip, gear)
  // against every chain of tips, at three penalties and two reverse factors.
  int compared = 0, fewer_cusps = 0, less_reverse = 0;
  for (const char* name : {"examples/parallel_tight.json", "tpcap/Case1.csv", "tpcap/Case9.csv", "paper/parallel_no_obstacle.json",
                           "examples/garage.json", "tpcap/Case2.csv"}) {
    const core::Scenario s = scenarios::load(kScenarioDir / name);
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      planner::PlannerOptions o;
      o.seed = seed;
      o.opt = planner::Optimization::none;
      o.max_iterations = 20000;
      o.time_budget_s = 300.0;
      const auto r = planner::plan(s, o);
      if (r.status != planner::PlanStatus::found) continue;
      planner::MotionChecker motion(s, o.sweep_step_m);
      const planner::PiecewisePath path = pieces_of(r, motion);
      if (planner::cusps(path) < 2 || planner::cusps(path) > 11) continue;  // something to choose; 2^10 chains at most
      for (const planner::ManoeuvreCost cost : {planner::ManoeuvreCost{0.0, 1.0}, {2.0, 1.0}, {20.0, 1.0}, {0.0, 3.0}, {2.0, 3.0}}) {
        const planner::PiecewisePath best = planner::optimize_dijkstra(path, motion, cost);
        const double oracle = std::min(brute_force_best(path, motion, cost), planner::manoeuvre_cost(path, cost));
        const std::string what = std::string(name) + " seed " + std::to_string(seed) + " penalty " +
                                 std::to_string(cost.cusp_penalty_m) + " reverse x" + std::to_string(cost.reverse_factor);
        EXPECT_NEAR(planner::manoeuvre_cost(best, cost), oracle, 1e-6) << what;
        EXPECT_LE(planner::manoeuvre_cost(best, cost), planner::manoeuvre_cost(path, cost) + 1e-9) << what;
        for (const auto& piece : best) EXPECT_TRUE(motion.piece_free(piece.start, piece.rs));
        ++compared;
        if (cost.cusp_penalty_m == 20.0)
          fewer_cusps += planner::cusps(best) < planner::cusps(planner::optimize_dijkstra(path, motion, {}));
        if (cost.reverse_factor == 3.0)
          less_reverse += planner::reverse_length(best) <
                          planner::reverse_length(planner::optimize_dijkstra(path, motion, {cost.cusp_penalty_m})) - 1e-6;
      }
    }
  }
  EXPECT_GE(compared, 15);
  EXPECT_GE(fewer_cusps, 1) << "a heavy penalty trades length for fewer cusps somewhere";
  EXPECT_GE(less_reverse, 1) << "a reverse factor trades length for less reversing somewhere";
}

// Two hand-built manoeuvres: 10 m straight back, or 14 m forward. The length alone
// picks the first; at a reverse factor of 2 (20 m) the second wins.
TEST(Optimize, TheReverseFactorChangesWhichOfTwoManoeuvresWins) {
  const core::Pose a{0, 0, 0};
  planner::RsPath back, around;
  back.segments[0] = {planner::RsSegment::Kind::straight, -10.0};
  back.segment_count = 1;
  back.length_m = 10.0;
  around.segments[0] = {planner::RsSegment::Kind::left, 9.0};
  around.segments[1] = {planner::RsSegment::Kind::straight, 5.0};
  around.segment_count = 2;
  around.length_m = 14.0;
  const planner::PiecewisePath reversing{{a, back}}, forward{{a, around}};
  EXPECT_DOUBLE_EQ(planner::reverse_length(reversing), 10.0);
  EXPECT_DOUBLE_EQ(planner::reverse_length(forward), 0.0);
  EXPECT_LT(planner::manoeuvre_cost(reversing, {}), planner::manoeuvre_cost(forward, {}));
  EXPECT_DOUBLE_EQ(planner::manoeuvre_cost(reversing, {0.0, 2.0}), 20.0);
  EXPECT_GT(planner::manoeuvre_cost(reversing, {0.0, 2.0}), planner::manoeuvre_cost(forward, {0.0, 2.0}));
  EXPECT_DOUBLE_EQ(planner::manoeuvre_cost(forward, {0.0, 2.0}), 14.0);
}

TEST(Optimize, CuspsAreCountedInsidePiecesAndBetweenThem) {
  core::Scenario s;
  s.car.min_turning_radius = 5.0;
  s.bounds = {-50, 50, -50, 50};
  planner::MotionChecker motion(s, 0.05);
  const core::Pose a{0, 0, 0}, b{3, 0, 0}, c{1, 0, 0}, d{1, 2, 0};
  const planner::PiecewisePath forward_then_back{{a, motion.solve(a, b)}, {b, motion.solve(b, c)}};  // one cusp between
  EXPECT_EQ(planner::cusps(forward_then_back), 1);
  EXPECT_NEAR(planner::manoeuvre_cost(forward_then_back, {2.5}), 3.0 + 2.0 + 2.5, 1e-9);
  const planner::RsPath sideways = motion.solve(a, d);  // a sideways step takes gear changes inside one RS path
  int inner = 0;
  for (int k = 1; k < sideways.segment_count; ++k)
    inner += (sideways.segments[k].length_m < 0) != (sideways.segments[k - 1].length_m < 0) &&
             sideways.segments[k].length_m != 0 && sideways.segments[k - 1].length_m != 0;
  EXPECT_GE(inner, 1);
  EXPECT_EQ(planner::cusps({{a, sideways}}), inner);
}

namespace {
planner::RsPath straights(std::initializer_list<double> lengths_m) {
  planner::RsPath rs;
  for (double l : lengths_m) {
    rs.segments[static_cast<std::size_t>(rs.segment_count++)] = {planner::RsSegment::Kind::straight, l};
    rs.length_m += std::abs(l);
  }
  return rs;
}
}  // namespace

// Straight pieces along x, by hand: forward 2, back 3, a 0.5 mm forward sliver, back 4,
// then (a second piece) forward 1, back 2 and back 6.
TEST(Optimize, ReverseStretchesRunBetweenGearChangesAcrossSlivers) {
  const core::Pose a{0, 0, 0};
  const planner::PiecewisePath path{{a, straights({2.0, -3.0, 0.0005, -4.0})}, {{-4.9995, 0, 0}, straights({1.0, -2.0})},
                                    {{-5.9995, 0, 0}, straights({-6.0})}};
  const auto s = planner::reverse_stretches(path);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_DOUBLE_EQ(s[0].length_m, 7.0);  // the sliver does not split it, nor counts
  EXPECT_EQ(s[0].first.piece, 0u);
  EXPECT_DOUBLE_EQ(s[0].first.along_m, 2.0);
  EXPECT_EQ(s[0].last.piece, 0u);
  EXPECT_DOUBLE_EQ(s[0].last.along_m, 9.0005);
  EXPECT_DOUBLE_EQ(s[1].length_m, 8.0);  // across the pieces
  EXPECT_EQ(s[1].first.piece, 1u);
  EXPECT_DOUBLE_EQ(s[1].first.along_m, 1.0);
  EXPECT_EQ(s[1].last.piece, 2u);
  EXPECT_DOUBLE_EQ(s[1].last.along_m, 6.0);
  // 5 m into the first: 3 m of its first segment, 2 m into the one after the sliver.
  const planner::PathPlace p = planner::place_in_stretch(path, s[0], 5.0);
  EXPECT_EQ(p.piece, 0u);
  EXPECT_DOUBLE_EQ(p.along_m, 2.0 + 3.0 + 0.0005 + 2.0);
  const planner::PathPlace q = planner::place_in_stretch(path, s[1], 3.0);
  EXPECT_EQ(q.piece, 2u);
  EXPECT_DOUBLE_EQ(q.along_m, 1.0);
  // Beyond 5 m: 2 + 3 m, at 4 a metre on top of the reverse factor's 2.
  const planner::ManoeuvreCost charged{0.0, 2.0, 5.0, 4.0};
  EXPECT_DOUBLE_EQ(charged.beyond_long_reverse_m(std::vector<double>{7.0, 8.0}), 5.0);
  EXPECT_NEAR(planner::manoeuvre_cost(path, charged), 18.0005 + 15.0 + 4.0 * 5.0, 1e-12);
  EXPECT_NEAR(planner::manoeuvre_cost(path, {0.0, 2.0, 5.0, 0.0}), 18.0005 + 15.0, 1e-12);  // off: nothing
}

// The same stretches from a sampled path (the closed loop's and the tests' measure).
TEST(Optimize, ReverseStretchesOfASampledPathAgreeWithThePieces) {
  core::Scenario s;
  s.car.min_turning_radius = 5.0;
  s.bounds = {-50, 50, -50, 50};
  const planner::MotionChecker motion(s, 0.05);
  const planner::PiecewisePath path{{{0, 0, 0}, straights({2.0, -3.0, 0.0005, -4.0})},
                                    {{-4.9995, 0, 0}, straights({1.0, -2.0})},
                                    {{-5.9995, 0, 0}, straights({-6.0})}};
  const std::vector<double> sampled = planner::reverse_stretches_m(planner::to_path(path, motion.rs(), 0.05));
  ASSERT_EQ(sampled.size(), 2u);
  EXPECT_NEAR(sampled[0], 7.0, 1e-9);
  EXPECT_NEAR(sampled[1], 8.0, 1e-9);
}
