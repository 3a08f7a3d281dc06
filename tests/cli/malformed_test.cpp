// A catalogue of malformed scenario files: each must give exit 2 and one line
// on stderr that names the file and the field at fault.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "run_cli.hpp"

namespace {

const std::string kValid = R"({
  "name": "base",
  "seed": 3,
  "car": {"length": 4.5, "width": 1.8, "wheelbase": 2.7, "rear_overhang": 0.9, "min_turning_radius": 5.0},
  "bounds": {"x_min": -10, "x_max": 30, "y_min": -10, "y_max": 10},
  "init": {"x": 0, "y": 0, "heading": 0},
  "goal": {"x": 20, "y": 0, "heading": 0},
  "goal_tolerance": {"position_m": 0.1, "heading_rad": 0.1},
  "circles": [{"x": 10, "y": 5, "radius": 1}],
  "segments": [{"x1": -10, "y1": -5, "x2": 30, "y2": -5}],
  "polygons": [{"points": [[10, -3], [12, -3], [11, -1]]}]
})";

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  if (at == std::string::npos) throw std::logic_error("test case replaces text that is not there: " + from);
  return s.replace(at, from.size(), to);
}

struct Case {
  std::string name;
  std::string content;
  std::string expected;  // must appear in the one-line message
};

std::vector<Case> catalogue() {
  const std::string car = R"("car": {"length": 4.5, "width": 1.8, "wheelbase": 2.7, "rear_overhang": 0.9, "min_turning_radius": 5.0})";
  auto car_with = [&](const std::string& from, const std::string& to) { return replace(kValid, from, to); };
  return {
      {"empty", "", "(root): invalid JSON"},
      {"truncated", kValid.substr(0, kValid.size() / 2), "(root): invalid JSON"},
      {"binary_garbage", std::string("\x7f" "ELF\x02\x01\x01\0\0\xff\xfe\n\x01", 14), "(root): invalid JSON"},
      {"top_level_array", "[1, 2]", "(root): must be an object"},
      {"nan_literal", replace(kValid, "\"x\": 0,", "\"x\": NaN,"), "invalid JSON"},
      {"overflowing_number", replace(kValid, "\"x\": 0,", "\"x\": 1e400,"), "invalid JSON"},
      {"unknown_top_key", replace(kValid, "\"seed\"", "\"sead\""), "/sead: unknown key"},
      {"car_key_typo", car_with("\"length\"", "\"lenght\""), "/car/lenght: unknown key"},
      {"missing_car", replace(kValid, car + ",", ""), "/car: is required but missing"},
      {"missing_bounds", replace(kValid, R"("bounds": {"x_min": -10, "x_max": 30, "y_min": -10, "y_max": 10},)", ""), "/bounds: is required"},
      {"car_not_object", replace(kValid, car, "\"car\": [4.5]"), "/car: must be an object"},
      {"negative_width", car_with("\"width\": 1.8", "\"width\": -1.8"), "/car/width: must be positive"},
      {"length_is_string", car_with("\"length\": 4.5", "\"length\": \"4.5\""), "/car/length: must be a number"},
      {"zero_wheelbase", car_with("\"wheelbase\": 2.7", "\"wheelbase\": 0"), "/car/wheelbase: must be positive"},
      {"negative_overhang", car_with("\"rear_overhang\": 0.9", "\"rear_overhang\": -0.1"), "/car/rear_overhang: must not be negative"},
      {"inconsistent_car", car_with("\"wheelbase\": 2.7", "\"wheelbase\": 4.0"), "/car: wheelbase + rear_overhang"},
      {"zero_turning_radius", car_with("\"min_turning_radius\": 5.0", "\"min_turning_radius\": 0"), "/car/min_turning_radius: must be positive"},
      {"huge_margin", car_with("\"min_turning_radius\": 5.0", "\"min_turning_radius\": 5.0, \"safety_margin\": 1.0"), "/car/safety_margin"},
      {"bounds_inverted", replace(kValid, "\"x_max\": 30", "\"x_max\": -20"), "/bounds/x_max: must be greater"},
      {"bounds_huge", replace(kValid, "\"x_max\": 30", "\"x_max\": 1e300"), "/bounds/x_max: magnitude above 1e6"},
      {"bounds_bool", replace(kValid, "\"y_min\": -10", "\"y_min\": true"), "/bounds/y_min: must be a number"},
      {"init_missing_heading", replace(kValid, R"("init": {"x": 0, "y": 0, "heading": 0})", R"("init": {"x": 0, "y": 0})"), "/init/heading: is required"},
      {"init_outside_bounds", replace(kValid, R"("init": {"x": 0,)", R"("init": {"x": -9.5,)"), "/init: the car's footprint is not strictly inside the bounds"},
      {"goal_in_obstacle", replace(kValid, R"("goal": {"x": 20, "y": 0,)", R"("goal": {"x": 9, "y": 4.5,)"), "/goal: the car's footprint touches or overlaps /circles/0 by 1.400 m"},
      {"circle_zero_radius", replace(kValid, "\"radius\": 1", "\"radius\": 0"), "/circles/0/radius: must be positive"},
      {"circles_not_array", replace(kValid, R"([{"x": 10, "y": 5, "radius": 1}])", R"({"x": 10})"), "/circles: must be an array"},
      {"circle_nested_arrays", replace(kValid, R"([{"x": 10, "y": 5, "radius": 1}])", "[[[[[[[[1]]]]]]]]"), "/circles/0: must be an object"},
      {"circle_missing_y", replace(kValid, R"({"x": 10, "y": 5, "radius": 1})", R"({"x": 10, "radius": 1})"), "/circles/0/y: is required"},
      {"segment_zero_length", replace(kValid, R"("x2": 30, "y2": -5)", R"("x2": -10, "y2": -5)"), "/segments/0: has zero length"},
      {"polygon_two_points", replace(kValid, "[[10, -3], [12, -3], [11, -1]]", "[[10, -3], [12, -3]]"), "/polygons/0/points: needs at least 3 points"},
      {"polygon_bow_tie", replace(kValid, "[[10, -3], [12, -3], [11, -1]]", "[[10, -3], [12, -1], [12, -3], [10, -1]]"), "/polygons/0/points: edges cross"},
      {"polygon_point_3d", replace(kValid, "[12, -3]", "[12, -3, 0]"), "/polygons/0/points/1: must be a point"},
      {"polygon_collinear", replace(kValid, "[[10, -3], [12, -3], [11, -1]]", "[[10, -3], [11, -3], [12, -3]]"), "/polygons/0/points"},
      {"seed_negative", replace(kValid, "\"seed\": 3", "\"seed\": -3"), "/seed: must be a non-negative integer"},
      {"seed_float", replace(kValid, "\"seed\": 3", "\"seed\": 3.5"), "/seed: must be a non-negative integer"},
      {"name_number", replace(kValid, "\"name\": \"base\"", "\"name\": 7"), "/name: must be a string"},
      {"tolerance_too_wide", replace(kValid, "\"heading_rad\": 0.1", "\"heading_rad\": 4"), "/goal_tolerance/heading_rad: must be at most pi"},
      {"tolerance_zero", replace(kValid, "\"position_m\": 0.1", "\"position_m\": 0"), "/goal_tolerance/position_m: must be positive"},
      {"controller_unknown_key", replace(kValid, "\"seed\": 3", "\"seed\": 3, \"controller\": {\"cruise_speed\": 1}"), "/controller/cruise_speed: unknown key"},
      {"controller_negative", replace(kValid, "\"seed\": 3", "\"seed\": 3, \"controller\": {\"cruise_speed_mps\": -1}"), "/controller/cruise_speed_mps: must be in (0, 10] m/s, got -1"},
      {"steer_in_place_number", replace(kValid, "\"seed\": 3", "\"seed\": 3, \"controller\": {\"steer_in_place\": 1}"), "/controller/steer_in_place: must be true or false"},
      {"imperfection_negative", replace(kValid, "\"seed\": 3", "\"seed\": 3, \"imperfections\": {\"speed_lag_s\": -0.1}"), "/imperfections/speed_lag_s: must be in [0, 5] s, got -0.1"},
      {"settings_unknown_key", replace(kValid, "\"seed\": 3", "\"seed\": 3, \"controller\": {\"cruise\": 1}"), "/controller/cruise: unknown key (allowed here: lookahead_min_m"},
      {"settings_bool_for_number", replace(kValid, "\"seed\": 3", "\"seed\": 3, \"tracking\": {\"plan_margin_m\": true}"), "/tracking/plan_margin_m: must be a number, not a boolean"},
      {"settings_number_for_bool", replace(kValid, "\"seed\": 3", "\"seed\": 3, \"controller\": {\"steer_in_place\": 1}"), "/controller/steer_in_place: must be true or false"},
      {"settings_not_object", replace(kValid, "\"seed\": 3", "\"seed\": 3, \"simulation\": 3"), "/simulation: must be an object"},
      {"settings_out_of_range", replace(kValid, "\"seed\": 3", "\"seed\": 3, \"simulation\": {\"dt_s\": 0.5}"), "/simulation/dt_s: must be in [0.0001, 0.1] s, got 0.5"},
      {"lookahead_min_above_max", replace(kValid, "\"seed\": 3", "\"seed\": 3, \"controller\": {\"lookahead_min_m\": 2, \"lookahead_max_m\": 1}"), "/controller/lookahead_min_m: must not exceed lookahead_max_m"},
      {"control_chars_in_key", replace(kValid, "\"seed\"", "\"se\\ned\""), "unknown key"},
  };
}

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class Malformed : public ::testing::TestWithParam<Case> {};

TEST_P(Malformed, ExitTwoWithOneLineNamingTheField) {
  const Case& c = GetParam();
  const auto file = write_temp(c.name + ".json", c.content);
  const CliResult r = run_cli("validate " + file.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(line_count(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("parkstack: " + file.string() + ": ", 0), 0u) << "message must start with the file: " << r.err;
  EXPECT_NE(r.err.find(c.expected), std::string::npos) << "expected '" << c.expected << "' in: " << r.err;
}

INSTANTIATE_TEST_SUITE_P(Catalogue, Malformed, ::testing::ValuesIn(catalogue()),
                         [](const auto& p) { return p.param.name; });

TEST(Validate, ValidBaseIsAccepted) {
  const auto file = write_temp("valid.json", kValid);
  const CliResult r = run_cli("validate " + file.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty());
}

TEST(Validate, OneLinePerBadFileAmongGoodOnes) {
  const auto good = write_temp("good.json", kValid);
  const auto bad1 = write_temp("bad1.json", "{");
  const auto bad2 = write_temp("bad2.csv", "1,2,x");
  const CliResult r = run_cli("validate " + good.string() + " " + bad1.string() + " " + bad2.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(line_count(r.err), 2) << r.err;
  EXPECT_NE(r.out.find(good.string() + ": ok"), std::string::npos);
}

TEST(Validate, UsageErrorsExitTwo) {
  EXPECT_EQ(run_cli("validate").exit_code, 2);
  EXPECT_EQ(run_cli("no-such-command").exit_code, 2);
  EXPECT_EQ(run_cli("plan x.json --nn bogus").exit_code, 2);
  EXPECT_EQ(run_cli("plan x.json --rs bogus").exit_code, 2);
  EXPECT_EQ(run_cli("plan x.json --time-budget -1").exit_code, 2);
  const CliResult help = run_cli("validate --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("files"), std::string::npos);
}

}  // namespace
