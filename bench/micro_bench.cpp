// Micro-benchmarks of the planner's building blocks (Google Benchmark).
// Run: build/release/bench/micro_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <filesystem>
#include <numbers>
#include <vector>

#include "parkstack/core/collision.hpp"
#include "parkstack/core/random.hpp"
#include "parkstack/planner/motion.hpp"
#include "parkstack/planner/plan.hpp"
#include "parkstack/planner/reeds_shepp.hpp"
#include "parkstack/planner/y_index.hpp"
#include "parkstack/scenarios/load.hpp"

using namespace parkstack;

namespace {

core::Scenario paper() {
  return scenarios::load(std::filesystem::path(PARKSTACK_SOURCE_DIR) / "scenarios/paper/parallel_no_obstacle.json");
}

std::vector<core::Pose> random_poses(const core::Scenario& s, std::size_t n, std::uint64_t seed) {
  core::Rng rng(seed);
  std::vector<core::Pose> out;
  for (std::size_t i = 0; i < n; ++i)
    out.push_back({rng.uniform(s.bounds.x_min, s.bounds.x_max), rng.uniform(s.bounds.y_min, s.bounds.y_max),
                   rng.uniform(-std::numbers::pi, std::numbers::pi)});
  return out;
}

planner::RsSolver solver_arg(benchmark::State& state) {
  const auto solver = state.range(0) == 0 ? planner::RsSolver::ours : planner::RsSolver::ompl;
  state.SetLabel(solver == planner::RsSolver::ours ? "ours" : "ompl");
  return solver;
}

// One RS question per iteration over the same 1024 pairs, ours (Arg 0) against OMPL's (Arg 1).
template <typename Ask>
void rs_benchmark(benchmark::State& state, Ask ask) {
  const core::Scenario s = paper();
  const planner::ReedsShepp rs(s.car.min_turning_radius, solver_arg(state));
  const auto poses = random_poses(s, 1024, 1);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ask(rs, poses[i % 1024], poses[(i + 1) % 1024]));
    ++i;
  }
}

// The length only (Cost, NearNodes).
void BM_RsDistance(benchmark::State& state) {
  rs_benchmark(state, [](const planner::ReedsShepp& rs, const core::Pose& a, const core::Pose& b) {
    return rs.distance(a, b);
  });
}
BENCHMARK(BM_RsDistance)->Arg(0)->Arg(1);

// The path itself (Steer): segments, kinds and lengths.
void BM_RsSolve(benchmark::State& state) {
  rs_benchmark(state, [](const planner::ReedsShepp& rs, const core::Pose& a, const core::Pose& b) {
    return rs.solve(a, b);
  });
}
BENCHMARK(BM_RsSolve)->Arg(0)->Arg(1);

// "Can it beat this?" with a bound of 1.2x the cheap lower bound, as Rewire
// and Connect ask: ours stops early, OMPL's solves in full.
void BM_RsDistanceBelow(benchmark::State& state) {
  rs_benchmark(state, [](const planner::ReedsShepp& rs, const core::Pose& a, const core::Pose& b) {
    return rs.distance_below(a, b, 1.2 * rs.lower_bound(a, b));
  });
}
BENCHMARK(BM_RsDistanceBelow)->Arg(0)->Arg(1);

void BM_SteerSolveAndSample(benchmark::State& state) {
  const core::Scenario s = paper();
  const planner::ReedsShepp rs(s.car.min_turning_radius);
  const auto poses = random_poses(s, 1024, 2);
  std::vector<core::PathPoint> pts;
  std::size_t i = 0, samples = 0;
  for (auto _ : state) {
    pts.clear();
    rs.sample(poses[i % 1024], rs.solve(poses[i % 1024], poses[(i + 1) % 1024]), 0.05, pts);
    samples += pts.size();
    ++i;
  }
  state.counters["samples_per_path"] = static_cast<double>(samples) / static_cast<double>(i);
}
BENCHMARK(BM_SteerSolveAndSample);

// Scenario (Arg 0: the paper's 6 segments, 1: TPCAP Case4's 33 polygons, 2: Case19's 37)
// and broad phase (Arg 1: every edge, the baseline, or the grid), both in one run.
core::CollisionChecker checker_args(benchmark::State& state, core::Scenario& s) {
  constexpr const char* kCases[] = {"scenarios/tpcap/Case4.csv", "scenarios/tpcap_benchmark/Case19.csv"};
  s = state.range(0) == 0 ? paper()
                          : scenarios::load(std::filesystem::path(PARKSTACK_SOURCE_DIR) / kCases[state.range(0) - 1]);
  const auto broad_phase = state.range(1) == 0 ? core::BroadPhase::every_edge : core::BroadPhase::grid;
  state.SetLabel(s.name + (broad_phase == core::BroadPhase::grid ? " grid" : " every edge"));
  return core::CollisionChecker(s.car, s.bounds, s.obstacles, broad_phase);
}

void BM_FootprintCheck(benchmark::State& state) {
  core::Scenario s;
  const core::CollisionChecker checker = checker_args(state, s);
  const auto poses = random_poses(s, 1024, 3);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(checker.collides(poses[i++ % 1024]));
}
BENCHMARK(BM_FootprintCheck)->ArgsProduct({{0, 1, 2}, {0, 1}});

// The swept check's free disc: distance from a point to the nearest obstacle.
void BM_FreeDistance(benchmark::State& state) {
  core::Scenario s;
  const core::CollisionChecker checker = checker_args(state, s);
  const auto poses = random_poses(s, 1024, 4);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(checker.free_distance(poses[i++ % 1024].position()));
}
BENCHMARK(BM_FreeDistance)->ArgsProduct({{0, 1, 2}, {0, 1}});

void BM_SweptCheckOneMetre(benchmark::State& state) {
  // A collision-free 1 m reverse arc in the street, checked at the planner's step.
  const core::Scenario s = paper();
  planner::MotionChecker motion(s, 0.02);
  const core::Pose a = s.init;
  const planner::RsPath piece = motion.solve(a, motion.rs().pose_at(a, motion.solve(a, {a.x - 1.0, a.y, a.heading}), 1.0));
  for (auto _ : state) benchmark::DoNotOptimize(motion.piece_free(a, piece));
}
BENCHMARK(BM_SweptCheckOneMetre);

// Hybrid A*'s question, in a crowded place: a primitive of 0.5-1.5 m (full left, straight
// or full right, forward or reverse) from a free pose, checked at the planner's 5 cm
// step with one cover disc (Arg 1 = 1, the check before issue 32) against three (the
// default) or five, each pose on its own (Arg 2 = 1, before the run boxes) or with runs
// of up to 8 poses cleared by one box (8, the default); TPCAP Case4 (Arg 0 = 0) and a
// 75 m car park (Arg 0 = 1). The answers are the same (tests/planner/motion_test.cpp);
// the counter is the exact checker's calls per piece, poses and boxes.
void BM_SweptCheckPrimitives(benchmark::State& state) {
  constexpr const char* kScenes[] = {"scenarios/tpcap/Case4.csv", "scenarios/lots/lot_reverse_in_far.json"};
  const core::Scenario s = scenarios::load(std::filesystem::path(PARKSTACK_SOURCE_DIR) / kScenes[state.range(0)]);
  const int discs = static_cast<int>(state.range(1)), hull_run = static_cast<int>(state.range(2));
  planner::MotionChecker motion(s, 0.05, planner::RsSolver::ours, discs, hull_run);
  state.SetLabel(s.name + ", " + std::to_string(discs) + (discs == 1 ? " disc" : " discs") + ", runs of " +
                 std::to_string(hull_run));
  core::Rng rng(5);
  std::vector<planner::Piece> pieces;
  while (pieces.size() < 1024) {
    const core::Pose a{rng.uniform(s.bounds.x_min, s.bounds.x_max), rng.uniform(s.bounds.y_min, s.bounds.y_max),
                       rng.uniform(-std::numbers::pi, std::numbers::pi)};
    if (!motion.pose_free(a)) continue;
    planner::RsPath p;
    const auto kind = static_cast<planner::RsSegment::Kind>(rng.next() % 3);
    p.segments[0] = {kind, (rng.next() % 2 ? 1.0 : -1.0) * rng.uniform(0.5, 1.5)};
    p.segment_count = 1;
    p.length_m = std::abs(p.segments[0].length_m);
    pieces.push_back({a, p});
  }
  const std::int64_t before = motion.collision_checks();
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(motion.piece_free(pieces[i++ % pieces.size()]));
  state.counters["checks_per_piece"] =
      static_cast<double>(motion.collision_checks() - before) / static_cast<double>(std::max<std::size_t>(i, 1));
}
BENCHMARK(BM_SweptCheckPrimitives)->ArgsProduct({{0, 1}, {1, 3, 5}, {1, 8}});

// Hybrid A* whole, as `parkstack plan --planner hybrid-astar` runs it (issue 32's
// expansions per second): TPCAP Case4 (Arg 0), a two-aisle car park with the bay
// 56 m from the entry (1) and the three-aisle one reversed into 61 m away (2),
// each in one run of the binary. Counters: expansions per second, and per plan.
void BM_HybridAstarPlan(benchmark::State& state) {
  constexpr const char* kScenes[] = {"scenarios/tpcap/Case4.csv", "scenarios/lots/lot_two_aisles_far.json",
                                     "scenarios/lots/lot_reverse_in_far.json"};
  const core::Scenario s = scenarios::load(std::filesystem::path(PARKSTACK_SOURCE_DIR) / kScenes[state.range(0)]);
  planner::PlannerOptions o;
  o.planner = planner::PlannerKind::hybrid_astar;
  o.max_iterations = 2'000'000;
  o.time_budget_s = 600.0;
  state.SetLabel(s.name);
  std::int64_t expansions = 0, plans = 0;
  for (auto _ : state) {
    const planner::PlanResult r = planner::plan(s, o);
    if (r.status != planner::PlanStatus::found) state.SkipWithError("no path");
    expansions += r.stats.iterations;
    ++plans;
  }
  state.counters["expansions_per_s"] = benchmark::Counter(static_cast<double>(expansions), benchmark::Counter::kIsRate);
  state.counters["expansions"] = static_cast<double>(expansions) / static_cast<double>(std::max<std::int64_t>(plans, 1));
}
BENCHMARK(BM_HybridAstarPlan)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

void BM_NearestNeighbour(benchmark::State& state) {
  const core::Scenario s = paper();
  const auto n = static_cast<std::size_t>(state.range(0));
  planner::YBucketIndex index(s.bounds.y_min, s.bounds.y_max, 0.5);
  const auto nodes = random_poses(s, n, 4);
  for (std::size_t i = 0; i < n; ++i) index.add(static_cast<std::int32_t>(i), nodes[i].position());
  const auto queries = random_poses(s, 1024, 5);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(index.nearest(queries[i++ % 1024].position()));
}
BENCHMARK(BM_NearestNeighbour)->Arg(1000)->Arg(10000)->Arg(100000);

void BM_NearestNeighbourBruteForce(benchmark::State& state) {
  // The baseline the index is measured against, in the same run.
  const core::Scenario s = paper();
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto nodes = random_poses(s, n, 4);
  const auto queries = random_poses(s, 1024, 5);
  std::size_t i = 0;
  for (auto _ : state) {
    const Eigen::Vector2d q = queries[i++ % 1024].position();
    double best = 1e300;
    std::size_t arg = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const double d = (nodes[k].position() - q).squaredNorm();
      if (d < best) {
        best = d;
        arg = k;
      }
    }
    benchmark::DoNotOptimize(arg);
  }
}
BENCHMARK(BM_NearestNeighbourBruteForce)->Arg(1000)->Arg(10000)->Arg(100000);

}  // namespace

#include "parkstack/stack/run.hpp"

namespace {

// Headless closed-loop speed: simulated seconds per wall-clock second, for
// stack::execute (the plan check and the drive) of the paper scenario's plan.
void BM_ClosedLoopPaperScenario(benchmark::State& state) {
  const core::Scenario s = paper();
  stack::RunConfig config;
  config.planner.max_iterations = 100000;
  const stack::RunResult planned = stack::run(s, config);
  double simulated = 0.0;
  for (auto _ : state) {
    const stack::RunResult r = stack::execute(s, planned.plan->path, config);
    simulated += r.execution->verdict.duration_s;
    benchmark::DoNotOptimize(r.pass);
  }
  state.counters["sim_s_per_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ClosedLoopPaperScenario)->Unit(benchmark::kMillisecond);

}  // namespace
