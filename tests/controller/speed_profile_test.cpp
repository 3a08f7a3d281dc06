// The pace's limits (controller/speed_profile.hpp), each against numbers
// worked by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "parkstack/controller/speed_profile.hpp"

using namespace parkstack::controller;

TEST(SpeedProfile, LateralAccelerationOnAnArc) {
  // v^2 k = a: on a 5 m radius at 1 m/s^2, sqrt(5) m/s.
  EXPECT_NEAR(lateral_accel_speed_limit(0.2, 1.0), std::sqrt(5.0), 1e-12);
  EXPECT_NEAR(lateral_accel_speed_limit(-0.2, 1.0), std::sqrt(5.0), 1e-12);
  EXPECT_EQ(lateral_accel_speed_limit(0.0, 1.0), std::numeric_limits<double>::infinity());
}

TEST(SpeedProfile, ProximityIsWalkingPaceNearAndCruiseInTheOpen) {
  EXPECT_EQ(proximity_speed_limit(0.0, 1.0, 1.0, 2.0), 1.0);
  EXPECT_EQ(proximity_speed_limit(1.0, 1.0, 1.0, 2.0), 1.0);
  EXPECT_NEAR(proximity_speed_limit(1.5, 1.0, 1.0, 2.0), 1.5, 1e-12);  // half-way up the ramp
  EXPECT_EQ(proximity_speed_limit(2.0, 1.0, 1.0, 2.0), 2.0);
  EXPECT_EQ(proximity_speed_limit(9.0, 1.0, 1.0, 2.0), 2.0);
}

TEST(SpeedProfile, TransitionDeviationAndItsInverse) {
  // dk = 0.4 /m over 1 m, corner 4 m from the rear axle: 0.4 * 4 / 8 + 0.4 / 24.
  EXPECT_NEAR(transition_deviation(0.4, 1.0, 4.0), 0.2 + 0.4 / 24.0, 1e-12);
  for (double allowed : {0.001, 0.02, 0.25}) {
    const double length = transition_length_limit(-0.4, 4.0, allowed);
    EXPECT_NEAR(transition_deviation(0.4, length, 4.0), allowed, 1e-12) << allowed;
  }
  EXPECT_EQ(transition_length_limit(0.4, 4.0, 0.0), 0.0);
  EXPECT_EQ(transition_length_limit(0.0, 4.0, 0.1), std::numeric_limits<double>::infinity());
}

TEST(SpeedProfile, TransitionSpeedLetsTheWheelsKeepUp) {
  // 0.4 /m on a 2.5 m wheelbase over 0.5 m: the wheel angle moves up to
  // 2.5 * 0.4 / 0.5 = 2 rad per metre, so 1 rad/s allows 0.5 m/s.
  EXPECT_NEAR(transition_speed_limit(0.5, 0.4, 2.5, 1.0), 0.5, 1e-12);
  EXPECT_NEAR(transition_speed_limit(0.5, -0.4, 2.5, 0.5), 0.25, 1e-12);
  EXPECT_EQ(transition_speed_limit(0.5, 0.0, 2.5, 1.0), std::numeric_limits<double>::infinity());
  // The wheel angle's own rate on that ramp, where the curvature is nil: d atan(L k) / ds = L dk / l.
  const double h = 1e-6;
  EXPECT_NEAR((std::atan(2.5 * 0.4 * h / 0.5) - std::atan(0.0)) / h, 2.0, 1e-6);
}

TEST(SpeedProfile, BrakesToRestAtTheEndOfAStraight) {
  std::vector<double> s, limit;
  for (int i = 0; i <= 10; ++i) {
    s.push_back(i);
    limit.push_back(2.0);
  }
  const std::vector<double> v = speed_profile(s, limit, 1.0);
  EXPECT_EQ(v[10], 0.0);
  EXPECT_NEAR(v[9], std::sqrt(2.0), 1e-12);  // sqrt(2 a d) one metre from the end
  EXPECT_EQ(v[8], 2.0);                      // sqrt(4) = 2: the limit again
  EXPECT_EQ(v[0], 2.0);
}

TEST(SpeedProfile, AZoneHoldsOverItselfAndIsBrakedFor) {
  // A 10 m straight at 2 m/s with a transition at 0.3 m/s over [4.9, 5.1].
  const SpeedProfile pace({0.0, 10.0}, {2.0, 2.0}, {{4.9, 5.1, 0.3}}, 1.0);
  EXPECT_NEAR(pace.at(5.0), 0.3, 1e-12);
  EXPECT_NEAR(pace.at(4.0), std::sqrt(0.09 + 2.0 * 0.9), 1e-12);  // braking for the zone
  EXPECT_EQ(pace.at(2.0), 2.0);
  EXPECT_NEAR(pace.at(9.5), 1.0, 1e-12);  // braking to rest: sqrt(2 * 0.5)
  EXPECT_EQ(pace.at(10.0), 0.0);
  EXPECT_EQ(pace.at(11.0), 0.0);
}

TEST(SpeedProfile, BetweenTwoPointsTheLesserLimitHolds) {
  const SpeedProfile pace({0.0, 1.0, 2.0, 20.0}, {2.0, 1.0, 2.0, 2.0}, {}, 1.0);
  EXPECT_EQ(pace.at(0.5), 1.0);
  EXPECT_EQ(pace.at(1.5), 1.0);
  EXPECT_EQ(pace.at(2.5), 2.0);
}
