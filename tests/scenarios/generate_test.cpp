#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "parkstack/core/collision.hpp"
#include "parkstack/scenarios/car_park.hpp"
#include "parkstack/scenarios/generate.hpp"
#include "parkstack/scenarios/load.hpp"
#include "parkstack/scenarios/validate.hpp"

using namespace parkstack;

TEST(Generate, PaperGeometryMatchesSection5) {
  const core::Scenario s = scenarios::paper_parallel(std::nullopt);
  EXPECT_DOUBLE_EQ(s.car.length, 3.76);
  EXPECT_DOUBLE_EQ(s.car.min_turning_radius, 10.82);
  // The goal is centred in the 6.5 x 2.2 m slot.
  const auto corners = core::footprint_corners(s.car, s.goal);
  EXPECT_NEAR(corners[0].x() + corners[1].x(), 6.5, 1e-12);
  EXPECT_NEAR(corners[0].y() + corners[3].y(), 2.2, 1e-12);
  EXPECT_NO_THROW(scenarios::validate(s, "generated"));
}

TEST(Generate, RandomCircleIsSeededAndValid) {
  const core::Scenario a = scenarios::paper_random_circle(7);
  const core::Scenario b = scenarios::paper_random_circle(7);
  const core::Scenario c = scenarios::paper_random_circle(8);
  ASSERT_EQ(a.obstacles.circles.size(), 1u);
  EXPECT_EQ(a.obstacles.circles[0].center, b.obstacles.circles[0].center);
  EXPECT_NE(a.obstacles.circles[0].center, c.obstacles.circles[0].center);
  EXPECT_DOUBLE_EQ(a.obstacles.circles[0].radius, 0.25);
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const core::Scenario s = scenarios::paper_random_circle(seed);
    EXPECT_NO_THROW(scenarios::validate(s, "generated")) << seed;
    const auto& center = s.obstacles.circles[0].center;
    EXPECT_GE(center.y(), 2.2 + 0.25);  // on the street
    EXPECT_LE(center.y(), 4.95 - 0.25);
    EXPECT_GE(center.x(), -2.0);         // near the slot: within 2 m of its ends
    EXPECT_LE(center.x(), 6.5 + 2.0);
    // Never on the car at init or at the goal (core's exact check, margin-free body too).
    const core::CollisionChecker body(core::without_margin(s.car), s.bounds, s.obstacles);
    EXPECT_GT(body.clearance(s.init), 0.0) << seed;
    EXPECT_GT(body.clearance(s.goal), 0.0) << seed;
  }
}

TEST(Generate, TheFarStartIsTheGeneratorsWithASevenMetreGap) {
  const core::Scenario file =
      scenarios::load(std::filesystem::path(PARKSTACK_SOURCE_DIR) / "scenarios/paper/parallel_no_obstacle_far.json");
  scenarios::ParallelLayout far;
  far.init_gap = 7.0;
  core::Scenario gen = scenarios::paper_parallel(std::nullopt, far);
  gen.name = file.name;
  EXPECT_EQ(scenarios::to_json(file), scenarios::to_json(gen));
}

TEST(Generate, CommittedPaperFileMatchesTheGenerator) {
  const core::Scenario file =
      scenarios::load(std::filesystem::path(PARKSTACK_SOURCE_DIR) / "scenarios/paper/parallel_no_obstacle.json");
  core::Scenario gen = scenarios::paper_parallel(std::nullopt);
  gen.name = file.name;
  EXPECT_EQ(scenarios::to_json(file), scenarios::to_json(gen));
}

// The committed lots are the generator's, each with the layout its description names.
TEST(Generate, CommittedLotsMatchTheCarParkGenerator) {
  scenarios::CarParkLayout three_aisles;
  three_aisles.width_m = 75.0;
  three_aisles.aisles = 3;
  three_aisles.nose_in = false;
  const std::pair<const char*, std::pair<std::uint64_t, scenarios::CarParkLayout>> lots[] = {
      {"lot_two_aisles_far", {5, {}}},
      {"lot_reverse_in_far", {2, three_aisles}},
      {"lot_reverse_in_near", {4, three_aisles}},
      {"lot_reverse_in_mid", {6, three_aisles}}};
  for (const auto& [name, made] : lots) {
    const core::Scenario file =
        scenarios::load(std::filesystem::path(PARKSTACK_SOURCE_DIR) / "scenarios/lots" / (std::string(name) + ".json"));
    core::Scenario gen = scenarios::car_park(made.first, made.second);
    gen.name = file.name;
    EXPECT_EQ(scenarios::to_json(file), scenarios::to_json(gen)) << name;
  }
}

// Every car park a seed draws is valid: init and goal free (core's exact check, the body
// without margin), the goal within the distances asked, the parked cars inside the lot.
TEST(Generate, CarParksAreSeededValidAndTheirGoalsFree) {
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    const core::Scenario s = scenarios::car_park(seed);
    EXPECT_NO_THROW(scenarios::validate(s, "generated")) << seed;
    const core::CollisionChecker body(core::without_margin(s.car), s.bounds, s.obstacles);
    EXPECT_GT(body.clearance(s.init), 0.0) << seed;
    EXPECT_GT(body.clearance(s.goal), 0.2) << seed;  // between two parked cars, with room on both sides
    const double d = std::hypot(s.goal.x - s.init.x, s.goal.y - s.init.y);
    EXPECT_GE(d, 25.0 - 3.0) << seed;  // the bay's open end is 25-70 m away; the car stands in it
    EXPECT_LE(d, 70.0 + 3.0) << seed;
    EXPECT_EQ(scenarios::to_json(s), scenarios::to_json(scenarios::car_park(seed)));
  }
  EXPECT_NE(scenarios::to_json(scenarios::car_park(1)), scenarios::to_json(scenarios::car_park(2)));
  scenarios::CarParkLayout none;
  none.min_goal_distance_m = 500.0;
  none.max_goal_distance_m = 600.0;
  EXPECT_THROW(scenarios::car_park(1, none), std::invalid_argument);
  EXPECT_TRUE(scenarios::find_generator("car-park"));
  EXPECT_EQ(scenarios::generator_names_text(), "paper-no-obstacle, paper-random-circle, car-park");
}
