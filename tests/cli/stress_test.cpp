// Stress: a scene of 10,000 obstacles, numbers at the format's limits, and
// time budgets of 0 and 1e-6 s each end in a result or a clear error, never a
// crash or a hang.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "run_cli.hpp"

namespace {

const std::string kCar =
    R"("car": {"length": 4.5, "width": 1.8, "wheelbase": 2.7, "rear_overhang": 0.9, "min_turning_radius": 5.0})";

// 10,000 obstacles (circles, segments, triangles, a third each) on a grid over
// a 120 m x 120 m field, except a 9 m street through its middle where the car
// drives 40 m.
std::string crowded_scenario() {
  std::ostringstream circles, segments, polygons;
  int n = 0;
  const double step = 1.1;
  for (double y = -59.0; y < 59.0 && n < 10000; y += step)
    for (double x = -59.0; x < 59.0 && n < 10000; x += step) {
      if (std::abs(y) < 4.5) continue;
      std::ostringstream& out = n % 3 == 0 ? circles : n % 3 == 1 ? segments : polygons;
      if (out.tellp() > 0) out << ",";
      if (n % 3 == 0) out << R"({"x": )" << x << R"(, "y": )" << y << R"(, "radius": 0.3})";
      if (n % 3 == 1) out << R"({"x1": )" << x << R"(, "y1": )" << y << R"(, "x2": )" << x + 0.5 << R"(, "y2": )" << y + 0.3 << "}";
      if (n % 3 == 2)
        out << R"({"points": [[)" << x << "," << y << "],[" << x + 0.4 << "," << y << "],[" << x << "," << y + 0.4 << "]]}";
      ++n;
    }
  EXPECT_EQ(n, 10000);
  return R"({"name": "crowded", )" + kCar +
         R"(, "bounds": {"x_min": -60, "x_max": 60, "y_min": -60, "y_max": 60},
  "init": {"x": -20, "y": 0, "heading": 0}, "goal": {"x": 20, "y": 0, "heading": 0},
  "circles": [)" + circles.str() + R"(], "segments": [)" + segments.str() + R"(], "polygons": [)" + polygons.str() + "]}";
}

}  // namespace

TEST(Stress, TenThousandObstaclesLoadPlanByTheCountsAndDrive) {
  const auto file = write_temp("crowded.json", crowded_scenario());
  const CliResult info = run_cli("info " + file.string());
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("3334 circles, 3333 segments, 3333 polygons"), std::string::npos) << info.out;
  const auto out = helper_dir("cli") / "crowded_run";
  const CliResult r = run_cli("run " + file.string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto plan = nlohmann::json::parse(slurp(out / "plan.json"));
  // Planned by the closed loop's counts, not cut by the wall clock: the same plan on a busy machine
  // (how long it takes is bench/micro_bench's to measure, not a test's to assert).
  EXPECT_FALSE(plan["stopped_by_clock"].get<bool>());
  const auto verdict = nlohmann::json::parse(slurp(out / "verdict.json"));
  EXPECT_EQ(plan["status"], "found");
  EXPECT_TRUE(verdict["pass"].get<bool>()) << verdict["reasons"].dump();
}

// A zero budget would plan nothing: refused. A microsecond is a budget, and the
// wall clock ends it: said as a wall-clock timeout, apart from a count used up.
TEST(Stress, AZeroTimeBudgetIsRefusedAndAMicrosecondIsAWallClockTimeout) {
  const std::string scenario = std::string(PARKSTACK_SOURCE_DIR) + "/scenarios/paper/parallel_circle_2.json";
  const CliResult zero = run_cli("plan " + scenario + " --time-budget 0");
  EXPECT_EQ(zero.exit_code, 2);
  EXPECT_EQ(zero.err, "parkstack: command line: --time-budget: must be above 0\n");
  const CliResult plan = run_cli("plan " + scenario + " --time-budget 1e-6");
  EXPECT_EQ(plan.exit_code, 1) << plan.err;  // no path
  EXPECT_NE(plan.out.find("no path (timeout (wall clock): the 0.0 s cap was reached after "), std::string::npos) << plan.out;
  const CliResult run = run_cli("run " + scenario + " --time-budget 1e-6");
  EXPECT_NE(run.out.find("FAIL: no path: timeout (wall clock)"), std::string::npos) << run.out << run.err;
}

TEST(Stress, NumbersAtTheFormatsLimitsGiveAResult) {
  // Magnitudes just inside the loader's 1e6 bound, a radius of 1e-300, the
  // largest seed: loaded and planned (or a clear no-path), never a crash.
  const std::string far = R"({"name": "far", )" + kCar +
                          R"(, "bounds": {"x_min": 999970, "x_max": 999999, "y_min": -999999, "y_max": -999980},
    "init": {"x": 999975, "y": -999990, "heading": 0}, "goal": {"x": 999990, "y": -999990, "heading": 0},
    "circles": [{"x": 999980, "y": -999985, "radius": 1e-300}], "seed": 18446744073709551615})";
  const auto file = write_temp("far.json", far);
  const CliResult r = run_cli("plan " + file.string() + " --iterations 20000");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("found"), std::string::npos) << r.out;
}
