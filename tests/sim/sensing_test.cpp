// The car's sensors against geometry worked out by hand (a ray to a wall, an
// agent hidden behind one, the edges of an ultrasonic cone, the blind zone,
// latency and dropout), what perception makes of an echo, the safety layer's
// limits, and the closed loop: a car that stops for a pedestrian standing in
// its way, waits, and goes on once they have left.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "parkstack/controller/perception.hpp"
#include "parkstack/controller/safety.hpp"
#include "parkstack/planner/reeds_shepp.hpp"
#include "parkstack/sim/closed_loop.hpp"
#include "parkstack/sim/sensors.hpp"
#include "parkstack/sim/world.hpp"
#include "test_support.hpp"

using namespace parkstack;
using V = Eigen::Vector2d;

namespace {

// The mid-size car in 100 m x 100 m of open ground.
core::Scenario open_ground() {
  core::Scenario s;
  s.car = test::mid_size_car();
  s.bounds = {-50, 50, -50, 50};
  return s;
}

core::Scenario walled(double wall_x) {
  core::Scenario s = open_ground();
  s.obstacles.segments.push_back({{wall_x, -20.0}, {wall_x, 20.0}});
  return s;
}

// Perception with nothing mapped: every echo tells of something new.
controller::Perception seeing_with_no_map(const std::vector<core::RangeSensor>& sensors,
                                          const controller::PerceptionParams& params = {}) {
  return controller::Perception(sensors, params, [](const V&, double, double) { return std::optional<double>{}; });
}

core::Agent pedestrian(const char* name, V at, double radius = 0.3) {
  core::Agent a;
  a.name = name;
  a.radius_m = radius;
  a.waypoints = {{at, 0.0, 0.0, false}};
  return a;
}

core::AgentState standing_at(V at) { return {{at.x(), at.y(), 0.0}, 0.0, true}; }

// A straight path forward from the scenario's init, and the goal at its end.
core::Path straight_ahead(core::Scenario& s, double length_m) {
  planner::RsPath rs;
  rs.segments[0] = {planner::RsSegment::Kind::straight, length_m};
  rs.segment_count = 1;
  rs.length_m = length_m;
  core::Path path;
  planner::ReedsShepp(s.car.min_turning_radius).sample(s.init, rs, 0.05, path.points);
  s.goal = path.points.back().pose;
  return path;
}

}  // namespace

TEST(RayCasts, AWallAtItsDistanceAlongAndAcross) {
  sim::World world(walled(5.0));
  const auto ahead = world.cast_ray({0.0, 0.0}, 0.0, 10.0);
  ASSERT_TRUE(ahead);
  EXPECT_NEAR(ahead->distance_m, 5.0, 1e-5);
  EXPECT_FALSE(ahead->agent);
  const auto slanted = world.cast_ray({0.0, 0.0}, 0.3, 10.0);
  ASSERT_TRUE(slanted);
  EXPECT_NEAR(slanted->distance_m, 5.0 / std::cos(0.3), 1e-5);
  EXPECT_FALSE(world.cast_ray({0.0, 0.0}, 0.0, 4.9));             // out of range
  EXPECT_FALSE(world.cast_ray({0.0, 0.0}, std::numbers::pi, 10.0));  // the other way
}

TEST(RayCasts, AnAgentBehindAWallIsNotSeenAndTheMapLooksThroughAgents) {
  core::Scenario s = walled(5.0);
  s.agents.push_back(pedestrian("hidden", {7.0, 0.0}));
  s.agents.push_back(pedestrian("in_front", {3.0, 8.0}));
  sim::World world(s);
  world.place_agent(0, standing_at({7.0, 0.0}));
  world.place_agent(1, standing_at({3.0, 8.0}));
  const auto to_hidden = world.cast_ray({0.0, 0.0}, 0.0, 10.0);
  ASSERT_TRUE(to_hidden);
  EXPECT_FALSE(to_hidden->agent);  // the wall, at 5 m
  EXPECT_NEAR(to_hidden->distance_m, 5.0, 1e-5);
  const double towards = std::atan2(8.0, 3.0);
  const auto seen = world.cast_ray({0.0, 0.0}, towards, 20.0);
  ASSERT_TRUE(seen);
  ASSERT_TRUE(seen->agent);
  EXPECT_EQ(*seen->agent, 1u);
  EXPECT_NEAR(seen->distance_m, std::hypot(3.0, 8.0) - 0.3, 1e-4);
  // The known map has no agents: the same ray goes on to the wall beyond, or nothing.
  const auto map = world.cast_map_ray({0.0, 0.0}, towards, 20.0);
  ASSERT_TRUE(map);
  EXPECT_NEAR(*map, 5.0 / std::cos(towards), 1e-4);
  // Gone: not seen at all.
  world.place_agent(1, {{3.0, 8.0, 0.0}, 0.0, false});
  EXPECT_NEAR(world.cast_ray({0.0, 0.0}, towards, 20.0)->distance_m, 5.0 / std::cos(towards), 1e-4);
}

TEST(UltrasonicCone, SeesOnItsEdgeRaysNotBeyondThemAndNothingInItsBlindZone) {
  core::SensingParams p;
  p.ultrasonic.noise_m = 0.0;
  p.ultrasonic.dropout = 0.0;
  p.ultrasonic.latency_s = 0.0;
  core::Scenario s = open_ground();
  s.agents.push_back(pedestrian("pole", {0.0, 0.0}, 0.05));
  sim::World world(s);
  sim::SensorSimulator sensors(s.car, p, 0.01, 1, 0.15);
  const core::RangeSensor& front = sensors.sensors()[1];  // front bumper, inner right
  ASSERT_TRUE(front.ultrasonic);
  const core::Pose car{0.0, 0.0, 0.0};
  const V origin = core::sensor_origin(front, car);
  auto echo_of_pole_at = [&](double off_axis_rad, double range_m) {
    const double a = front.axis_rad + off_axis_rad;
    const V at = origin + (range_m + 0.05) * V(std::cos(a), std::sin(a));
    world.place_agent(0, standing_at(at));
    for (const auto& e : sensors.step(world, 0, 0.0, car))
      if (e.sensor == 1) return e.range_m;
    return std::optional<double>{};
  };
  const auto on_edge = echo_of_pole_at(p.ultrasonic.beam_half_angle_rad, 2.0);
  ASSERT_TRUE(on_edge);
  EXPECT_NEAR(*on_edge, 2.0, 1e-4);
  EXPECT_FALSE(echo_of_pole_at(p.ultrasonic.beam_half_angle_rad + 0.1, 2.0));  // outside the cone
  EXPECT_FALSE(echo_of_pole_at(0.0, 0.1));                                      // in the blind zone
  EXPECT_NEAR(*echo_of_pole_at(0.0, 4.0), 4.0, 1e-4);
  EXPECT_FALSE(echo_of_pole_at(0.0, 5.5));  // beyond its range
}

TEST(UltrasonicTiming, AnEchoArrivesALatencyLaterAndALostOneSaysNothing) {
  core::SensingParams p;
  p.ultrasonic.noise_m = 0.0;
  p.ultrasonic.dropout = 0.0;
  p.ultrasonic.latency_s = 0.05;
  const core::Scenario s = walled(5.0);
  sim::World world(s);
  sim::SensorSimulator sensors(s.car, p, 0.01, 1, 0.15);
  const core::Pose car{0.0, 0.0, 0.0};
  EXPECT_TRUE(sensors.step(world, 0, 0.0, car).empty());  // fired, in flight
  for (int k = 1; k < 5; ++k) EXPECT_TRUE(sensors.step(world, k, 0.01 * k, car).empty()) << k;
  const auto arrived = sensors.step(world, 5, 0.05, car);  // fired again, and the first firing arrives
  ASSERT_EQ(arrived.size(), 12u);
  EXPECT_DOUBLE_EQ(arrived[0].measured_at_s, 0.0);
  // Inner right in front, its axis 0.1 rad right: the wall is 5 - 3.6 m ahead of the bumper, and the
  // nearest of its five rays (from -0.45 to +0.25 rad) is the one 0.075 rad left.
  const auto& ahead = arrived[1];
  ASSERT_TRUE(ahead.range_m);
  EXPECT_NEAR(*ahead.range_m, 1.4 / std::cos(0.075), 1e-5);

  p.ultrasonic.dropout = 1.0;  // every echo lost
  sim::World near_wall(walled(4.0));
  sim::SensorSimulator deaf(s.car, p, 0.01, 1, 0.15);
  (void)deaf.step(near_wall, 0, 0.0, car);
  for (const auto& e : deaf.step(near_wall, 5, 0.05, car)) EXPECT_FALSE(e.range_m);
}

TEST(Perception, AnEchoTheMapExplainsGivesNoPointAnUnmappedOneGivesItsArc) {
  core::Scenario s = walled(6.0);
  s.agents.push_back(pedestrian("p", {0.0, 0.0}));
  sim::World world(s);
  const auto sensors = core::ultrasonic_ring(s.car, {});
  const controller::Perception seeing(sensors, {}, [&](const V& from, double a, double r) { return world.cast_map_ray(from, a, r); });
  const core::Pose car{0.0, 0.0, 0.0};
  const core::RangeSensor& front = sensors[1];
  const double wall_range = 6.0 - core::sensor_origin(front, car).x();  // along the axis, about 10 cm off it
  EXPECT_TRUE(seeing.unexplained_points({1, 0.0, wall_range}, car).empty());
  const auto arc = seeing.unexplained_points({1, 0.0, 1.0}, car);  // something 1 m ahead, before the wall
  ASSERT_EQ(arc.size(), 5u);  // on every ray of the cone
  for (const V& p : arc) EXPECT_NEAR((p - core::sensor_origin(front, car)).norm(), 1.0, 1e-12);
  EXPECT_TRUE(seeing.unexplained_points({1, 0.0, std::nullopt}, car).empty());
}

TEST(SafetyLimits, StopWithinTheFreeDistanceByHand) {
  EXPECT_DOUBLE_EQ(controller::stop_within_speed_limit(0.0, 1.0, 0.1), 0.0);
  EXPECT_DOUBLE_EQ(controller::stop_within_speed_limit(-1.0, 1.0, 0.1), 0.0);
  EXPECT_NEAR(controller::stop_within_speed_limit(2.0, 1.0, 0.0), 2.0, 1e-12);  // v^2 / 2a = 2 m
  const double v = controller::stop_within_speed_limit(2.0, 1.0, 0.2);
  EXPECT_NEAR(v * 0.2 + v * v / 2.0, 2.0, 1e-12);  // reaction, then braking

  const core::CarParams car = test::mid_size_car();  // rear overhang 0.9, length 4.5, width 1.8
  std::vector<controller::PoseAhead> ahead;
  for (int k = 0; k <= 100; ++k) ahead.push_back({{0.1 * k, 0.0, 0.0}, 0.1 * k});
  const std::vector<V> in_the_way{{8.0, 0.5}}, beside{{8.0, 1.2}};
  EXPECT_NEAR(controller::free_distance(ahead, in_the_way, car, 0.15), 8.0 - 3.6, 1e-9);  // the front bumper meets it
  EXPECT_TRUE(std::isinf(controller::free_distance(ahead, beside, car, 0.15)));          // 0.3 m beside the car
  EXPECT_NEAR(controller::free_distance(ahead, beside, car, 0.35), 8.0 - 3.6, 1e-9);     // within a wider margin
}

TEST(SafetyLimits, WhatOverlapsTheCarNowIsNotAheadOfItAndWhatIsBesideItCountsOnceThePathTurnsIntoIt) {
  const core::CarParams car = test::mid_size_car();  // body x in [-0.9, 3.6], y in [-0.9, 0.9]
  std::vector<controller::PoseAhead> straight, drifting_left;
  for (int k = 0; k <= 80; ++k) {
    straight.push_back({{0.1 * k, 0.0, 0.0}, 0.1 * k});
    drifting_left.push_back({{0.1 * k, 0.02 * k, 0.0}, 0.1 * k});
  }
  const std::vector<V> in_the_car{{1.0, 0.0}}, beside{{2.0, 1.0}};  // beside: 0.1 m off the flank
  EXPECT_TRUE(std::isinf(controller::free_distance(straight, in_the_car, car, 0.15)));
  EXPECT_TRUE(std::isinf(controller::free_distance(straight, beside, car, 0.15)));
  // 2 cm left a step: the flank reaches it after 5 steps, 0.5 m.
  EXPECT_NEAR(controller::free_distance(drifting_left, beside, car, 0.15), 0.5, 1e-9);
}

TEST(SafetyLimits, AWalkerWhoCrossesAheadIsMetOneAlongsideOrAtTheEndTheCarLeavesIsNot) {
  const core::CarParams car = test::mid_size_car();
  std::vector<controller::PoseAhead> ahead;
  for (int k = 0; k <= 80; ++k) ahead.push_back({{0.1 * k, 0.0, 0.0}, 0.1 * k});
  // Crossing 6 m ahead of the rear axle at 1.4 m/s: on the path's line after about 2.1 s, when the front
  // bumper (3.6 m + 1 m/s x 2.1 s, or more speeding up) is there or beyond.
  const std::vector<V> crossing{{6.0, -3.0}};
  EXPECT_TRUE(controller::may_meet_driving_on(ahead, crossing, {0.0, 1.4}, 3.0, 1.0, 1.0, car, 0.15));
  // The same walker, 2 s later across: the car has passed by then.
  const std::vector<V> later{{6.0, -5.8}};
  EXPECT_FALSE(controller::may_meet_driving_on(ahead, later, {0.0, 1.4}, 3.0, 1.0, 0.0, car, 0.15));
  // Alongside, 0.4 m off the flank at the car's own speed.
  const std::vector<V> alongside{{1.0, 1.3}};
  EXPECT_FALSE(controller::may_meet_driving_on(ahead, alongside, {1.0, 0.0}, 3.0, 1.0, 1.0, car, 0.15));
  // Walking at the front bumper from 1.4 m ahead of it: the end a reversing car leaves, the end one
  // going forward drives into.
  const std::vector<V> at_the_front{{5.0, 0.0}};
  EXPECT_TRUE(controller::walks_into_trailing_end({0.0, 0.0, 0.0}, false, at_the_front, {-1.4, 0.0}, 3.0, car, 0.15));
  EXPECT_FALSE(controller::walks_into_trailing_end({0.0, 0.0, 0.0}, true, at_the_front, {-1.4, 0.0}, 3.0, car, 0.15));
  const std::vector<V> away{{8.0, 0.0}};  // walking off: never meets the car
  EXPECT_FALSE(controller::walks_into_trailing_end({0.0, 0.0, 0.0}, false, away, {1.4, 0.0}, 3.0, car, 0.15));
}

// The front sensor's echoes of something 1.5 m ahead with nothing mapped: one firing each 50 ms.
TEST(Perception, WhatStoodAndWasLostIsRememberedUntilBeamsSeeItsPlaceFreeThreeTimes) {
  const core::CarParams car = test::mid_size_car();
  const auto sensors = core::ultrasonic_ring(car, {});
  const controller::PerceptionParams params;
  controller::Perception seeing = seeing_with_no_map(sensors, params);
  const core::Pose pose{0.0, 0.0, 0.0};
  double t = 0.0;
  for (; t < 1.5; t += 0.05) {
    const core::RangeReturn echo{1, t, 1.5};
    seeing.observe({&echo, 1}, pose, t);
    seeing.expire(t);
  }
  ASSERT_EQ(seeing.objects().size(), 1u);
  EXPECT_FALSE(seeing.moving(seeing.objects().front()));
  EXPECT_TRUE(seeing.remembered().empty());  // seen: a track, not a memory
  t += params.track_timeout_s + 0.1;          // lost (too near to see, say)
  seeing.expire(t);
  EXPECT_TRUE(seeing.objects().empty());
  ASSERT_FALSE(seeing.remembered().empty());
  for (const V& p : seeing.remembered()) EXPECT_NEAR((p - core::sensor_origin(sensors[1], pose)).norm(), 1.5, 1e-9);
  EXPECT_EQ(seeing.points_now(t).size(), seeing.remembered().size());
  // A beam of another sensor (the rear) sees nothing of it; the front's own sees past it twice, then a third time.
  const core::RangeReturn rear{6, t, std::nullopt}, past{1, t, 4.0};
  seeing.observe({&rear, 1}, pose, t);
  seeing.observe({&past, 1}, pose, t);
  seeing.observe({&past, 1}, pose, t);
  EXPECT_FALSE(seeing.remembered().empty());
  seeing.observe({&past, 1}, pose, t);
  EXPECT_TRUE(seeing.remembered().empty());
}

// Something 2 m ahead of the bumper, 0.1 m left of the middle, in both inner front sensors' cones.
TEST(Perception, TwoUltrasonicArcsThatCrossPlaceTheObjectWhereTheyCross) {
  const core::CarParams car = test::mid_size_car();
  const auto sensors = core::ultrasonic_ring(car, {});
  controller::Perception seeing = seeing_with_no_map(sensors);
  const core::Pose pose{0.0, 0.0, 0.0};
  const V object{5.6, 0.1};
  const double r1 = (object - core::sensor_origin(sensors[1], pose)).norm(), r2 = (object - core::sensor_origin(sensors[2], pose)).norm();
  const std::vector<core::RangeReturn> both{{1, 0.0, r1}, {2, 0.0, r2}};
  seeing.observe(both, pose, 0.0);
  ASSERT_EQ(seeing.objects().size(), 1u);
  EXPECT_NEAR((seeing.objects().front().centre - object).norm(), 0.0, 1e-9);
  // The arcs themselves, what the safety layer brakes for, are kept whole: their middle is off by about 0.1 m.
  const auto points = seeing.points_now(0.0);
  V mean = V::Zero();
  for (const V& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  EXPECT_EQ(points.size(), 10u);
  EXPECT_GT((mean - object).norm(), 0.05);
  // One sensor alone: its arc's middle.
  controller::Perception one = seeing_with_no_map(sensors);
  const core::RangeReturn alone{2, 0.0, r2};
  one.observe({&alone, 1}, pose, 0.0);
  ASSERT_EQ(one.objects().size(), 1u);
  EXPECT_GT((one.objects().front().centre - object).norm(), 0.05);
}

TEST(Perception, WhatMovedIsNotRemembered) {
  const core::CarParams car = test::mid_size_car();
  const auto sensors = core::ultrasonic_ring(car, {});
  controller::Perception seeing = seeing_with_no_map(sensors);
  double t = 0.0;
  for (; t < 1.5; t += 0.05) {  // coming at 1 m/s
    const core::RangeReturn echo{1, t, 4.0 - t};
    seeing.observe({&echo, 1}, {0.0, 0.0, 0.0}, t);
  }
  ASSERT_EQ(seeing.objects().size(), 1u);
  EXPECT_TRUE(seeing.moving(seeing.objects().front()));
  seeing.expire(t + 2.0);
  EXPECT_TRUE(seeing.objects().empty());
  EXPECT_TRUE(seeing.remembered().empty());
}

// A pedestrian stands on a straight 20 m path 10 m ahead for 12 s, then walks off sideways.
TEST(SafetyLayer, StopsShortOfAStandingPedestrianWaitsAndGoesOnWhenTheyLeave) {
  core::Scenario s = open_ground();
  const core::Path path = straight_ahead(s, 20.0);
  core::Agent p = pedestrian("standing", {12.0, 0.0});
  p.waypoints[0].wait_s = 12.0;
  p.waypoints.push_back({{12.0, 6.0}, 1.2, 0.0, false});
  p.leaves = true;
  s.agents.push_back(p);

  const sim::RunResult r = sim::run_closed_loop(s, path, {}, {});
  ASSERT_TRUE(r.verdict.pass) << (r.verdict.reasons.empty() ? "" : r.verdict.reasons.front());
  ASSERT_EQ(r.verdict.agents.size(), 1u);
  const sim::AgentOutcome& a = r.verdict.agents[0];
  EXPECT_FALSE(a.contact);
  EXPECT_GT(a.min_distance_m, 0.3);  // the standoff is 0.5 m: stopped short, not touching
  // Seen from the start: 12 m ahead of the rear axle is 8.4 m ahead of the bumper, beyond 5 m, so
  // first once the car has driven 3.4 m or more (at most 2 m/s after 1 m/s^2 from standstill: after 2 s).
  ASSERT_TRUE(a.first_echo_s);
  EXPECT_GT(*a.first_echo_s, 2.0);
  EXPECT_LT(*a.first_echo_s, 6.0);
  EXPECT_GE(r.verdict.safety_stops, 1);
  EXPECT_GT(r.verdict.held_s, 5.0);
  // Still while the pedestrian stood in the way, and moving again only once they had left it.
  const double clear_s = 12.0 + (0.3 + 0.9 + 0.15) / 1.2;  // off the widened footprint's side
  double stood_s = 0.0, moved_before_s = -1.0;
  for (std::size_t k = 0; k < r.trace.rows.size(); ++k) {
    const auto& row = r.trace.rows[k];
    if (row.t > 6.0 && row.t < 12.0 && std::abs(row.speed) < 0.01) stood_s += 0.01;
    if (row.t > 8.0 && row.t < clear_s && row.pose.x > r.trace.rows[k - 1].pose.x + 1e-4) moved_before_s = row.t;
  }
  EXPECT_GT(stood_s, 4.0);
  EXPECT_LT(moved_before_s, 0.0) << "moved at t = " << moved_before_s << " s, before the way was clear";
  EXPECT_NEAR(r.trace.rows.back().pose.x, 20.0, 0.1);
}

TEST(SafetyLayer, WithoutAgentsNothingOfItRuns) {
  core::Scenario s = walled(30.0);
  const core::Path path = straight_ahead(s, 10.0);
  const sim::RunResult r = sim::run_closed_loop(s, path, {}, {});
  EXPECT_TRUE(r.verdict.pass);
  EXPECT_TRUE(r.agent_rows.empty());
  EXPECT_TRUE(r.sensing.empty());
  EXPECT_EQ(r.verdict.safety_stops, 0);
}

// A pedestrian walks head-on down the car's straight path: the car stops short, and they walk into it.
TEST(SafetyLayer, AnAgentThatWalksIntoTheStandingCarIsAContactAndTheReasonSaysTheCarStood) {
  core::Scenario s = open_ground();
  const core::Path path = straight_ahead(s, 20.0);
  core::Agent p = pedestrian("walker", {16.0, 0.0});
  p.waypoints.push_back({{-10.0, 0.0}, 1.0, 0.0, false});
  s.agents.push_back(p);
  const sim::RunResult r = sim::run_closed_loop(s, path, {}, {});
  ASSERT_FALSE(r.verdict.pass);
  ASSERT_EQ(r.verdict.agents.size(), 1u);
  EXPECT_TRUE(r.verdict.agents[0].contact);
  ASSERT_TRUE(r.verdict.agents[0].contact_speed_mps);
  EXPECT_LT(std::abs(*r.verdict.agents[0].contact_speed_mps), 0.05);
  EXPECT_NE(r.verdict.reasons.front().find("contact with agent \"walker\" (/agents/0)"), std::string::npos);
  EXPECT_NE(r.verdict.reasons.front().find("the car standing still for"), std::string::npos) << r.verdict.reasons.front();
  EXPECT_GE(r.verdict.safety_stops, 1);
}
