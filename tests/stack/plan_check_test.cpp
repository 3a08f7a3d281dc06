// The plan check on plans written by hand: each broken rule gets its own named
// reason, and a good plan none.
#include <gtest/gtest.h>

#include "hand_plans.hpp"
#include "parkstack/scenarios/load.hpp"
#include "parkstack/stack/plan_check.hpp"

using namespace parkstack;

namespace {

core::Scenario corridor(bool obstacle_on_line = false) {
  return scenarios::parse_json(test::corridor_json(obstacle_on_line), "corridor.json");
}

// The rules named by the reasons, in order.
std::vector<std::string> rules(const stack::PlanCheck& c) {
  std::vector<std::string> out;
  for (const auto& r : c.reasons) out.push_back(r.substr(0, r.find(':')));
  return out;
}

using Rules = std::vector<std::string>;

TEST(PlanCheck, AStraightPlanWithinTheLimitsPasses) {
  const auto c = stack::check_plan(corridor(), test::straight_plan());
  EXPECT_TRUE(c.pass);
  EXPECT_TRUE(c.reasons.empty()) << c.reasons.front();
  // At the turning limit exactly (R = 5 m) still passes; the estimate must not add noise.
  EXPECT_TRUE(stack::check_plan(corridor(), test::bump_plan(5.0)).pass);
}

TEST(PlanCheck, CurvatureAboveTheLimitIsNamedWithThePose) {
  const auto c = stack::check_plan(corridor(), test::bump_plan(3.0));
  EXPECT_EQ(rules(c), Rules{"curvature"});
  EXPECT_NE(c.reasons[0].find("0.333 1/m > limit 0.200 1/m at pose"), std::string::npos) << c.reasons[0];
}

TEST(PlanCheck, AStartAwayFromInit) {
  core::Path p = test::integrate({0.5, 0, 0}, {{0.0, 11.5}});
  const auto c = stack::check_plan(corridor(), p);
  EXPECT_EQ(rules(c), Rules{"start"});
  EXPECT_NE(c.reasons[0].find("first pose 0.500 m / 0.0000 rad from init"), std::string::npos) << c.reasons[0];
}

TEST(PlanCheck, APlanThroughAnObstacleNamesIt) {
  const auto c = stack::check_plan(corridor(true), test::straight_plan());
  EXPECT_EQ(rules(c), Rules{"collision"});
  EXPECT_NE(c.reasons[0].find("/circles/0"), std::string::npos) << c.reasons[0];
}

// The first contact along the path grazes circle 0 (a few centimetres); circle 1,
// on the line further on, is met head-on. The report names the deep one.
TEST(PlanCheck, CollisionNamesTheDeepestContactNotTheFirst) {
  std::string json = test::corridor_json(false);
  json.replace(json.find(R"({"x": 6, "y": 5, "radius": 0.3})"), std::string(R"({"x": 6, "y": 5, "radius": 0.3})").size(),
               R"({"x": 5, "y": 1.17, "radius": 0.3}, {"x": 9.5, "y": 0, "radius": 0.3})");
  const core::Scenario s = scenarios::parse_json(json, "two_contacts.json");
  const auto c = stack::check_plan(s, test::straight_plan());
  ASSERT_EQ(rules(c), Rules{"collision"});
  EXPECT_NE(c.reasons[0].find("/circles/1 by"), std::string::npos) << c.reasons[0];
  EXPECT_EQ(c.reasons[0].find("/circles/0"), std::string::npos) << c.reasons[0];
  // The depth named is the deepest along the whole path: at least the circle's diameter.
  const double depth = std::stod(c.reasons[0].substr(c.reasons[0].find(" by ") + 4));
  EXPECT_GE(depth, 0.6) << c.reasons[0];
}

// A motion that touches only between two poses is measured at the deepest of the
// poses the swept check tried, not reported as "an obstacle" without a size. Poses
// 6 m apart: the car (from 0.9 m behind the axle to 3.6 m ahead) covers x in
// [-0.9, 3.6] at the first and [5.1, 9.6] at the second, so the small circle at
// x = 4.35 is touched only on the way.
TEST(PlanCheck, AContactBetweenPosesIsMeasured) {
  std::string json = test::corridor_json(false);
  json.replace(json.find(R"({"x": 6, "y": 5, "radius": 0.3})"), std::string(R"({"x": 6, "y": 5, "radius": 0.3})").size(),
               R"({"x": 4.35, "y": 0, "radius": 0.1})");
  const core::Scenario s = scenarios::parse_json(json, "between.json");
  const core::Path sparse = test::integrate({0, 0, 0}, {{0.0, 12.0}}, 6.0);
  const auto c = stack::check_plan(s, sparse, {.max_spacing_m = 10.0});
  ASSERT_EQ(rules(c), Rules{"collision"});
  EXPECT_NE(c.reasons[0].find("between poses 0 and 1"), std::string::npos) << c.reasons[0];
  EXPECT_NE(c.reasons[0].find("/circles/0 by "), std::string::npos) << c.reasons[0];
}

TEST(PlanCheck, AHeadingThatContradictsTheDirection) {
  core::Path p = test::straight_plan();
  for (auto& pt : p.points) pt.direction = core::Direction::reverse;  // drives +x with the heading +x, in reverse
  const auto c = stack::check_plan(corridor(), p);
  EXPECT_EQ(rules(c), Rules{"heading"});
  EXPECT_NE(c.reasons[0].find("off the reverse motion at pose 1"), std::string::npos) << c.reasons[0];
}

TEST(PlanCheck, SpacingAndGoal) {
  core::Path sparse = test::integrate({0, 0, 0}, {{0.0, 12.0}}, 0.5);
  EXPECT_EQ(rules(stack::check_plan(corridor(), sparse)), Rules{"spacing"});
  core::Path short_of_goal = test::integrate({0, 0, 0}, {{0.0, 11.0}});
  const auto c = stack::check_plan(corridor(), short_of_goal);
  EXPECT_EQ(rules(c), Rules{"goal"});
  EXPECT_NE(c.reasons[0].find("last pose 1.000 m"), std::string::npos) << c.reasons[0];
  EXPECT_EQ(rules(stack::check_plan(corridor(), {})), Rules{"empty"});
}

TEST(PlanCheck, CurvatureEstimateMatchesTheArcsItCameFrom) {
  core::Path p = test::bump_plan(5.0);
  const core::Path exact = p;
  stack::estimate_curvature(p);
  for (std::size_t i = 1; i < p.points.size(); ++i)
    if (p.points[i].direction == p.points[i - 1].direction && p.points[i].pose != p.points[i - 1].pose) {
      EXPECT_NEAR(p.points[i].curvature, exact.points[i].curvature, 1e-9) << i;
    }
}

}  // namespace
