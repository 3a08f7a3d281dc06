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
