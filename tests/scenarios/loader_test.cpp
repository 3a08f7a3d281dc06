#include <gtest/gtest.h>

#include <filesystem>

#include "parkstack/core/error.hpp"
#include "parkstack/scenarios/load.hpp"

using namespace parkstack;

namespace {
const std::filesystem::path kScenarios = std::filesystem::path(PARKSTACK_SOURCE_DIR) / "scenarios";
}

TEST(Loader, EveryShippedScenarioLoads) {
  int count = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(kScenarios)) {
    const auto ext = entry.path().extension();
    if (entry.path().string().find(".schema.") != std::string::npos) continue;
    if (entry.path().string().ends_with(".agents.json")) continue;  // agents for a scenario (tests/agents), not one
    if ((ext == ".json" || ext == ".csv") && entry.path().parent_path().filename() != "src") {
      EXPECT_NO_THROW((void)scenarios::load(entry.path())) << entry.path();
      ++count;
    }
  }
  EXPECT_GE(count, 16);
}

TEST(Loader, JsonRoundTripIsExact) {
  for (const char* name : {"paper/parallel_circle_2.json", "examples/obstacle_field.json", "tpcap/Case4.csv"}) {
    const core::Scenario a = scenarios::load(kScenarios / name);
    const std::string text = scenarios::to_json(a);
    const core::Scenario b = scenarios::parse_json(text, "round-trip");
    EXPECT_EQ(scenarios::to_json(b), text) << name;
    EXPECT_EQ(a.init, b.init);
    EXPECT_EQ(a.goal, b.goal);
    EXPECT_EQ(a.obstacles.polygons.size(), b.obstacles.polygons.size());
    EXPECT_EQ(a.obstacles.circles.size(), b.obstacles.circles.size());
    EXPECT_EQ(a.obstacles.segments.size(), b.obstacles.segments.size());
    EXPECT_DOUBLE_EQ(a.car.min_turning_radius, b.car.min_turning_radius);
  }
}

TEST(Loader, SettingsSectionsAreReadAsTheyAreAndLeftToTheirOwner) {
  std::string text = scenarios::to_json(scenarios::load(kScenarios / "examples/garage.json"));
  text = text.substr(0, text.rfind('}')) + R"(, "controller": {"cruise_speed_mps": 0.5, "steer_in_place": false},
      "imperfections": {"actuation_delay_s": 0.1}})";
  const scenarios::ScenarioFile f = scenarios::parse_json_file(text, "settings.json");
  ASSERT_EQ(f.settings.size(), 3u);
  EXPECT_EQ(f.settings[0].pointer(), "/controller/cruise_speed_mps");
  EXPECT_EQ(std::get<double>(f.settings[0].value), 0.5);
  EXPECT_EQ(f.settings[1].pointer(), "/controller/steer_in_place");
  EXPECT_EQ(std::get<bool>(f.settings[1].value), false);
  EXPECT_EQ(f.settings[2].pointer(), "/imperfections/actuation_delay_s");
  // A value that is neither a number nor a boolean is the loader's to refuse.
  const std::string bad = text.substr(0, text.rfind('}')) + R"(, "tracking": {"plan_margin_m": "wide"}})";
  EXPECT_THROW(scenarios::parse_json_file(bad, "bad.json"), core::InputError);
}

TEST(Loader, HeadingsAreNormalised) {
  const core::Scenario s = scenarios::load(kScenarios / "examples/alley_turnaround.json");
  EXPECT_GT(s.goal.heading, -std::numbers::pi);
  EXPECT_LE(s.goal.heading, std::numbers::pi);
}

TEST(Loader, AHeadingInDegreesIsRefusedAsSuch) {
  const std::string text = R"({"car": {"length": 4.5, "width": 1.8, "wheelbase": 2.7, "rear_overhang": 0.9, "min_turning_radius": 5},
    "bounds": {"x_min": -5, "x_max": 20, "y_min": -6, "y_max": 6},
    "init": {"x": 0, "y": 0, "heading": 0}, "goal": {"x": 12, "y": 0, "heading": HEADING}})";
  auto load_with = [&](const std::string& heading) {
    std::string t = text;
    t.replace(t.find("HEADING"), 7, heading);
    return scenarios::parse_json(t, "deg.json");
  };
  try {
    (void)load_with("90");
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(), "deg.json: /goal/heading: is 90, which looks like degrees: headings are in radians (90 degrees is 1.5708)");
  }
  EXPECT_THROW((void)load_with("-7.3"), core::InputError);
  EXPECT_NEAR(load_with("-6.12").goal.heading, -6.12 + 2 * std::numbers::pi, 1e-12);  // within a turn and a radian: normalised
}

TEST(Loader, ErrorNamesFileFieldAndProblem) {
  try {
    (void)scenarios::parse_json(R"({"car": 3})", "x.json");
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(), "x.json: /car: must be an object, not number");
  }
}

TEST(Loader, UnknownExtensionAndMissingFile) {
  EXPECT_THROW((void)scenarios::load("nope.yaml"), core::InputError);
  EXPECT_THROW((void)scenarios::load("/definitely/not/here.json"), core::InputError);
  EXPECT_THROW((void)scenarios::load(kScenarios), core::InputError);  // a directory
}
