// The controller's models against independent oracles: the pose filter against
// the truth it was fed noise of, the delay prediction against the simulator's
// own integration of the same commands, the replanning triggers at their bounds.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "parkstack/controller/delay_compensator.hpp"
#include "parkstack/controller/pose_filter.hpp"
#include "parkstack/controller/replanning.hpp"
#include "parkstack/core/kinematics.hpp"
#include "parkstack/core/random.hpp"
#include "parkstack/sim/car_model.hpp"
#include "test_support.hpp"

using namespace parkstack;

namespace {

// A car driving a slow left curve at 0.7 m/s for 20 s, sampled at 100 Hz, by
// the simulator's model (the truth).
struct Drive {
  std::vector<sim::CarState> states;
};

Drive curve_drive(const core::CarParams& car) {
  Drive d;
  sim::CarState s;
  const sim::Actuators act{1.0, 0.0};
  for (int k = 0; k < 2000; ++k) {
    s = sim::step(s, 0.7, 0.1, car, act, 0.01);
    d.states.push_back(s);
  }
  return d;
}

double rms_position_error(const std::vector<core::Pose>& a, const std::vector<sim::CarState>& truth, std::size_t from) {
  double sum = 0.0;
  for (std::size_t i = from; i < a.size(); ++i) sum += std::pow(core::distance(a[i], truth[i].pose), 2);
  return std::sqrt(sum / static_cast<double>(a.size() - from));
}

}  // namespace

TEST(PoseFilter, AveragesNoiseAwayWithOdometry) {
  const core::CarParams car = test::mid_size_car();
  const Drive d = curve_drive(car);
  controller::PoseFilterParams fp;
  fp.position_sigma_m = 0.03;
  fp.heading_sigma_rad = 0.02;
  core::Rng rng(7);
  std::vector<core::Pose> measured, estimated;
  std::optional<controller::PoseFilter> filter;
  for (std::size_t i = 0; i < d.states.size(); ++i) {
    const auto& s = d.states[i];
    const core::Pose z{s.pose.x + fp.position_sigma_m * rng.normal(), s.pose.y + fp.position_sigma_m * rng.normal(),
                       core::normalize_angle(s.pose.heading + fp.heading_sigma_rad * rng.normal())};
    if (!filter) {
      filter.emplace(z, fp);
    } else {
      const auto& p = d.states[i - 1];
      filter->predict(0.5 * (p.speed_mps + s.speed_mps), 0.5 * (p.steer_rad + s.steer_rad), car.wheelbase, 0.01);
      filter->correct(z);
    }
    measured.push_back(z);
    estimated.push_back(filter->estimate());
  }
  const double raw = rms_position_error(measured, d.states, 200);
  const double filtered = rms_position_error(estimated, d.states, 200);
  EXPECT_NEAR(raw, std::sqrt(2.0) * fp.position_sigma_m, 0.005);  // the noise is what was asked for
  EXPECT_LT(filtered, 0.25 * raw) << "raw " << raw << " m, filtered " << filtered << " m";
}

TEST(PoseFilter, PassesAPerfectSensorThrough) {
  controller::PoseFilter f({1, 2, 0.3}, {});
  f.predict(0.7, 0.2, 2.7, 0.01);
  const core::Pose z{1.5, 2.5, 0.4};
  f.correct(z);
  EXPECT_EQ(f.estimate(), z);
}

TEST(DelayCompensator, PredictsWhatTheSimulatorDrives) {
  // Oracle: the simulator's RK4 model run on the same in-flight commands.
  const core::CarParams car = test::mid_size_car();
  const sim::Actuators act{1.0, 0.0};
  const std::size_t delay = 15;  // 150 ms at 100 Hz
  controller::DelayCompensator comp(delay, 0.01, car, act.max_steer_rate_radps);
  sim::CarState truth;
  truth.speed_mps = 0.5;
  std::vector<std::pair<double, double>> issued;
  for (int k = 0; k < (int)delay; ++k) {
    const double speed = 0.5 + 0.01 * k, steer = (k % 2 ? 0.4 : -0.1);  // steering-rate limited
    comp.issued(speed, steer);
    issued.emplace_back(speed, steer);
  }
  const controller::VehicleState predicted = comp.predict(truth);  // the same type as the simulator's state
  for (const auto& [speed, steer] : issued) truth = sim::step(truth, speed, steer, car, act, 0.01);
  EXPECT_LT(core::distance(predicted.pose, truth.pose), 1e-4);
  EXPECT_LT(core::heading_difference(predicted.pose.heading, truth.pose.heading), 1e-4);
  EXPECT_NEAR(predicted.speed_mps, truth.speed_mps, 1e-12);
  EXPECT_NEAR(predicted.steer_rad, truth.steer_rad, 1e-12);
}

TEST(DelayCompensator, WithoutDelayPredictsTheStateItself) {
  controller::DelayCompensator comp(0, 0.01, test::mid_size_car(), 1.0);
  comp.issued(1.0, 0.5);
  const controller::VehicleState now{{1, 2, 3}, 0.4, 0.1};
  const auto p = comp.predict(now);
  EXPECT_EQ(p.pose, now.pose);
  EXPECT_EQ(p.speed_mps, now.speed_mps);
}

TEST(Replanning, EachTriggerFiresJustBeyondItsBound) {
  const controller::ReplanParams p;
  EXPECT_FALSE(controller::corridor_exit({p.max_cross_track_m, p.max_heading_error_rad, p.min_clearance_m}, p));
  EXPECT_TRUE(controller::corridor_exit({p.max_cross_track_m + 1e-6, 0, 1}, p));
  EXPECT_TRUE(controller::corridor_exit({0, p.max_heading_error_rad + 1e-6, 1}, p));
  EXPECT_TRUE(controller::corridor_exit({0, 0, p.min_clearance_m - 1e-6}, p));
  const core::Pose cusp{3, 4, 1};
  EXPECT_FALSE(controller::missed_cusp({3 + p.cusp_position_error_m * 0.99, 4, 1}, cusp, p));
  EXPECT_TRUE(controller::missed_cusp({3 + p.cusp_position_error_m * 1.01, 4, 1}, cusp, p));
  EXPECT_TRUE(controller::missed_cusp({3, 4, 1 + p.cusp_heading_error_rad * 1.01}, cusp, p));
  const core::GoalTolerance tol;
  const double d = p.goal_tolerance_fraction * tol.position_m;
  EXPECT_FALSE(controller::missed_goal({d * 0.99, 0, 0}, {}, tol, p));
  const auto why = controller::missed_goal({d * 1.01, 0, 0}, {}, tol, p);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("from the goal"), std::string::npos) << *why;
}
