// The searches' results pinned to the bit, as Box2D's determinism test pins a hash
// of its world: a change meant only for speed must leave every tree and path as
// it was (issue 32). Each case hashes the whole tree (every edge's sampled poses),
// the path, its cost and the search's counts; a change that is meant to alter the
// search updates the table below with the hashes the failure prints, and says why
// in its commit. bench/same_search.sh compares two builds on many more seeds.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "planner_test_util.hpp"

using namespace parkstack;

namespace {

// FNV-1a, 64 bits, over the values' bits.
class Fnv1a {
 public:
  void add(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) {
      h_ ^= (v >> (8 * i)) & 0xffU;
      h_ *= 0x100000001b3ULL;
    }
  }
  void add(double v) { add(std::bit_cast<std::uint64_t>(v)); }
  void add(const core::Pose& p) {
    add(p.x);
    add(p.y);
    add(p.heading);
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ULL;
};

std::uint64_t hash_of(const planner::PlanResult& r) {
  Fnv1a h;
  h.add(static_cast<std::uint64_t>(r.status));
  h.add(static_cast<std::uint64_t>(r.stats.iterations));
  h.add(static_cast<std::uint64_t>(r.stats.tree_size));
  h.add(r.cost_m.value_or(-1.0));
  h.add(r.cost_before_opt_m.value_or(-1.0));
  for (const auto& point : r.path.points) h.add(point.pose);
  for (const auto& edge : r.tree_edges) {
    h.add(static_cast<std::uint64_t>(edge.size()));
    for (const auto& pose : edge) h.add(pose);
  }
  return h.value();
}

std::string hex(std::uint64_t v) {
  char text[19];
  std::snprintf(text, sizeof text, "0x%016llx", static_cast<unsigned long long>(v));
  return text;
}

struct Pinned {
  const char* scenario;  // under scenarios/
  planner::PlannerKind planner;
  std::uint64_t seed;
  std::uint64_t hash;
};

// The paper's mode (first path, Dijkstra over the cusps) on the paper's slot at
// seeds about its median (3, 8: about 500 iterations), its p95 (2, 18, 149: 2,400-2,800)
// and its slowest of 200 (157: 4,529), and on TPCAP Case4; Hybrid A* on Case4 and on a
// car park. Pinned at a30b1ef.
constexpr Pinned kPinned[] = {
    {"paper/parallel_no_obstacle.json", planner::PlannerKind::arrt, 1, 0xf9f59eeef3bc2625},
    {"paper/parallel_no_obstacle.json", planner::PlannerKind::arrt, 2, 0xc3d4af9becd4cd87},
    {"paper/parallel_no_obstacle.json", planner::PlannerKind::arrt, 3, 0xfd30fab230f27c8d},
    {"paper/parallel_no_obstacle.json", planner::PlannerKind::arrt, 8, 0x525d57b351157264},
    {"paper/parallel_no_obstacle.json", planner::PlannerKind::arrt, 18, 0x3f1a9725c683cac0},
    {"paper/parallel_no_obstacle.json", planner::PlannerKind::arrt, 149, 0x806d74c968cf0e5e},
    {"paper/parallel_no_obstacle.json", planner::PlannerKind::arrt, 157, 0x67985b7dd87acebd},
    {"tpcap/Case4.csv", planner::PlannerKind::arrt, 1, 0xed3571cea0bddd93},
    {"tpcap/Case4.csv", planner::PlannerKind::hybrid_astar, 1, 0xd54b826c12b9eac3},
    {"lots/lot_two_aisles_far.json", planner::PlannerKind::hybrid_astar, 1, 0x10419293149da89b},
};

}  // namespace

TEST(PinnedSearches, EveryTreeAndPathIsAsPinned) {
  for (const Pinned& p : kPinned) {
    const core::Scenario s = scenarios::load(kScenarioDir / p.scenario);
    planner::PlannerOptions o;
    o.planner = p.planner;
    o.seed = p.seed;
    o.max_iterations = 1'000'000;  // the search's own end decides, not the machine's load
    o.time_budget_s = 600.0;
    o.record_tree = true;
    const planner::PlanResult r = planner::plan(s, o);
    ASSERT_EQ(r.status, planner::PlanStatus::found) << p.scenario << " seed " << p.seed;
    ASSERT_FALSE(r.tree_edges.empty()) << p.scenario;
    EXPECT_EQ(hex(hash_of(r)), hex(p.hash))
        << p.scenario << " " << planner::to_string(p.planner) << " seed " << p.seed << ": " << r.stats.iterations
        << " iterations, " << r.stats.tree_size << " nodes";
  }
}

TEST(PinnedSearches, TheHashSeesOneBitOfOnePose) {
  // The oracle's own check: a path that differs in the last bit of one heading hashes differently.
  planner::PlanResult r;
  r.status = planner::PlanStatus::found;
  r.path.points.push_back({});
  r.path.points.push_back({});
  r.path.points[1].pose = {1.0, 2.0, 0.5};
  const std::uint64_t before = hash_of(r);
  r.path.points[1].pose.heading = std::nextafter(0.5, 1.0);
  EXPECT_NE(hash_of(r), before);
}
