// The manoeuvre metrics (sim/manoeuvre.hpp) of hand-made traces, against the
// values worked out by hand beside each.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "parkstack/sim/manoeuvre.hpp"

using namespace parkstack;

namespace {

core::TraceRow row(double t, double x, double speed, double steer, int gear) {
  core::TraceRow r;
  r.t = t;
  r.pose = {x, 0.0, 0.0};
  r.speed = speed;
  r.steer = steer;
  r.gear = gear;
  return r;
}

}  // namespace

// Half-second steps, wheelbase 2 m: forward 0.75 m, a gear change at rest, 1.5 m in reverse.
TEST(Manoeuvre, TheScoreAndItsTermsOfAHandMadeTrace) {
  core::Trace trace;
  trace.rows = {row(0.0, 0.0, 0.0, 0.0, 1),    row(0.5, 0.25, 1.0, 0.1, 1),  row(1.0, 0.75, 1.0, 0.1, 1),
                row(1.5, 0.75, 0.0, 0.1, -1),  row(2.0, 0.25, -1.0, 0.0, -1), row(2.5, -0.75, -2.0, 0.0, -1)};
  const sim::ManoeuvreMetrics m = sim::manoeuvre_metrics(trace, 2.0);
  // a^2 + (v omega)^2 per step, times 0.5 s: (4 + 0.04), 0, 4, (4 + 0.04), 4.
  EXPECT_NEAR(m.accel_integral, 0.5 * (4.04 + 0.0 + 4.0 + 4.04 + 4.0), 1e-12);
  EXPECT_NEAR(m.steer_integral, 3 * 0.5 * 0.01, 1e-12);  // phi = 0.1 rad for three steps
  EXPECT_EQ(m.gear_changes, 1);
  EXPECT_DOUBLE_EQ(m.drive_time_s, 2.5);
  EXPECT_NEAR(m.tpcap_score, 100 * 2.5 + 10 * 8.04 + 10 * 0.015 + 5 * 1, 1e-9);  // 335.55
  EXPECT_NEAR(m.reverse_distance_m, 1.5, 1e-12);
  EXPECT_NEAR(m.longest_reverse_m, 1.5, 1e-12);
  EXPECT_NEAR(m.reverse_share, 1.5 / 2.25, 1e-12);
  EXPECT_NEAR(m.mean_speed_mps, 2.25 / 2.5, 1e-12);
  EXPECT_NEAR(m.peak_lateral_accel_mps2, std::tan(0.1) / 2.0, 1e-12);  // v = 1 m/s on phi = 0.1 rad
  EXPECT_NEAR(m.peak_jerk_mps3, 4.0, 1e-12);                          // a from 2 to 0 in 0.5 s
}

// Two reverse stretches, 1 m and 0.4 m: the longest is the first, the distance both.
TEST(Manoeuvre, TheLongestReverseIsOneStretchBetweenGearChanges) {
  core::Trace trace;
  trace.rows = {row(0.0, 0.0, 0.0, 0.0, 1),  row(1.0, -1.0, -1.0, 0.0, -1), row(2.0, -1.0, 0.0, 0.0, 1),
                row(3.0, 0.0, 1.0, 0.0, 1),  row(4.0, -0.4, -0.4, 0.0, -1)};
  const sim::ManoeuvreMetrics m = sim::manoeuvre_metrics(trace, 2.5);
  EXPECT_EQ(m.gear_changes, 3);
  EXPECT_NEAR(m.longest_reverse_m, 1.0, 1e-12);
  EXPECT_NEAR(m.reverse_distance_m, 1.4, 1e-12);
  EXPECT_NEAR(m.reverse_share, 1.4 / 2.4, 1e-12);
}

TEST(Manoeuvre, ATraceOfOneRowRatesZero) {
  core::Trace trace;
  trace.rows = {row(0.0, 0.0, 0.0, 0.3, 1)};
  const sim::ManoeuvreMetrics m = sim::manoeuvre_metrics(trace, 2.5);
  EXPECT_EQ(m.tpcap_score, 0.0);
  EXPECT_EQ(m.reverse_share, 0.0);
}

// The table names each metric once, with a doc, and no two rows read the same member:
// every field set to its own value, each row reads a value no other row reads.
TEST(Manoeuvre, TheTableHasEveryMetricOnce) {
  sim::ManoeuvreMetrics m;
  m.tpcap_score = 1;
  m.drive_time_s = 2;
  m.accel_integral = 3;
  m.steer_integral = 4;
  m.gear_changes = 5;
  m.reverse_distance_m = 6;
  m.longest_reverse_m = 7;
  m.reverse_share = 8;
  m.mean_speed_mps = 9;
  m.peak_lateral_accel_mps2 = 10;
  m.peak_jerk_mps3 = 11;
  std::set<std::string> keys;
  std::set<double> read;
  for (const sim::ManoeuvreMetric& row : sim::manoeuvre_metric_table()) {
    EXPECT_TRUE(keys.insert(row.key).second) << row.key;
    EXPECT_TRUE(read.insert(row.get(m)).second) << row.key << " reads another row's member";
    EXPECT_FALSE(std::string(row.doc).empty()) << row.key;
  }
  EXPECT_EQ(read, (std::set<double>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}));  // every field set above has its row
}
