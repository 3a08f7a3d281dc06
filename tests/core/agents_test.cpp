// An agent's motion along its waypoints, against positions worked out by hand,
// and each kind of trigger.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "parkstack/core/agents.hpp"

using namespace parkstack;
using core::Agent;
using core::AgentTrigger;

namespace {
// Stands 1 s at (0, 0), walks east 4 m at 2 m/s, waits 3 s, walks north 3 m at 1 m/s.
Agent walker() {
  Agent a;
  a.name = "walker";
  a.heading_rad = 0.5;
  a.waypoints = {{{0.0, 0.0}, 0.0, 1.0, false}, {{4.0, 0.0}, 2.0, 3.0, false}, {{4.0, 3.0}, 1.0, 0.0, false}};
  return a;
}
}  // namespace

TEST(AgentMotion, FollowsItsLegsAndWaitsAsWorkedOutByHand) {
  const Agent a = walker();
  struct Expect {
    double t, x, y, heading, speed;
  };
  for (const Expect e : {Expect{-5.0, 0.0, 0.0, 0.5, 0.0}, Expect{0.5, 0.0, 0.0, 0.5, 0.0}, Expect{2.0, 2.0, 0.0, 0.0, 2.0},
                         Expect{3.5, 4.0, 0.0, 0.0, 0.0}, Expect{5.9, 4.0, 0.0, 0.0, 0.0},
                         Expect{7.5, 4.0, 1.5, std::numbers::pi / 2, 1.0}, Expect{100.0, 4.0, 3.0, std::numbers::pi / 2, 0.0}}) {
    const core::AgentState s = core::agent_state(a, e.t);
    EXPECT_NEAR(s.pose.x, e.x, 1e-12) << e.t;
    EXPECT_NEAR(s.pose.y, e.y, 1e-12) << e.t;
    EXPECT_NEAR(s.pose.heading, e.heading, 1e-12) << e.t;
    EXPECT_DOUBLE_EQ(s.speed_mps, e.speed) << e.t;
    EXPECT_TRUE(s.present) << e.t;
  }
  EXPECT_DOUBLE_EQ(core::agent_duration_s(a), 1.0 + 2.0 + 3.0 + 3.0);
}

TEST(AgentMotion, LeavesAfterItsLastWaypointWhenTold) {
  Agent a = walker();
  a.leaves = true;
  EXPECT_TRUE(core::agent_state(a, 8.99).present);
  EXPECT_FALSE(core::agent_state(a, 9.01).present);
}

TEST(AgentMotion, AReverseLegPointsTheBodyBackwards) {
  Agent car;
  car.kind = core::AgentKind::car;
  car.length_m = 4.5;
  car.width_m = 1.8;
  car.heading_rad = -std::numbers::pi / 2;
  car.waypoints = {{{0.0, 0.0}, 0.0, 0.0, false}, {{0.0, 5.0}, 1.0, 0.0, true}, {{10.0, 5.0}, 2.0, 0.0, false}};
  EXPECT_NEAR(core::agent_state(car, 2.0).pose.heading, -std::numbers::pi / 2, 1e-12);  // moving north, nose south
  EXPECT_NEAR(core::agent_state(car, 2.0).pose.y, 2.0, 1e-12);
  EXPECT_NEAR(core::agent_state(car, 6.0).pose.heading, 0.0, 1e-12);  // then forward, east
  // Its outline: the rectangle about its centre, long side along the heading.
  const auto outline = core::agent_outline(car, {0.0, 0.0, 0.0});
  ASSERT_EQ(outline.polygons.size(), 1u);
  for (const auto& p : outline.polygons[0].points) {
    EXPECT_DOUBLE_EQ(std::abs(p.x()), 2.25);
    EXPECT_DOUBLE_EQ(std::abs(p.y()), 0.9);
  }
  EXPECT_DOUBLE_EQ(core::agent_bounding_radius(car), 0.5 * std::hypot(4.5, 1.8));
}

TEST(AgentTriggers, EachKindHoldsWhenItShould) {
  AgentTrigger time;
  time.time_s = 3.0;
  EXPECT_FALSE(core::trigger_holds(time, 2.99, {}, 1));
  EXPECT_TRUE(core::trigger_holds(time, 3.0, {}, 1));

  AgentTrigger near;
  near.kind = AgentTrigger::Kind::ego_near;
  near.point = {10.0, 0.0};
  near.distance_m = 2.0;
  EXPECT_FALSE(core::trigger_holds(near, 0.0, {7.9, 0.0, 0.0}, 1));
  EXPECT_TRUE(core::trigger_holds(near, 0.0, {8.0, 0.0, 0.0}, 1));

  AgentTrigger gear;
  gear.kind = AgentTrigger::Kind::ego_gear;
  gear.gear = -1;
  EXPECT_FALSE(core::trigger_holds(gear, 0.0, {}, 1));
  EXPECT_TRUE(core::trigger_holds(gear, 0.0, {}, -1));
}

TEST(AgentKinds, NamesRoundTrip) {
  for (const auto kind : {core::AgentKind::pedestrian, core::AgentKind::cyclist, core::AgentKind::car})
    EXPECT_EQ(core::agent_kind_from_name(core::agent_kind_name(kind)), kind);
  EXPECT_FALSE(core::agent_kind_from_name("bus"));
}
