// The scenario format's agents: read as written, written back exactly, added
// from a file to a recentred TPCAP case, and every mistake a one-line error
// naming the file and the JSON pointer.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "parkstack/core/error.hpp"
#include "parkstack/core/number_text.hpp"
#include "parkstack/scenarios/load.hpp"
#include "test_support.hpp"

using namespace parkstack;

namespace {

const char* kBase = R"({
  "car": {"length": 4.5, "width": 1.8, "wheelbase": 2.7, "rear_overhang": 0.9, "min_turning_radius": 5.0},
  "bounds": {"x_min": -20, "x_max": 20, "y_min": -10, "y_max": 10},
  "init": {"x": 0, "y": 0, "heading": 0}, "goal": {"x": 10, "y": 0, "heading": 0},
  "agents": [AGENTS]})";

std::string with_agents(const std::string& agents) {
  std::string s = kBase;
  s.replace(s.find("AGENTS"), 6, agents);
  return s;
}

const char* kWalker = R"({"name": "w", "kind": "pedestrian", "radius_m": 0.25,
  "waypoints": [{"x": 5, "y": -5}, {"x": 5, "y": 5, "speed_mps": 1.4, "wait_s": 2}], "start": {"ego_gear": "reverse", "delay_s": 1.5},
  "at_end": "leave"})";

std::string error_of(const std::string& agents) {
  try {
    (void)scenarios::parse_json(with_agents(agents), "s.json");
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(AgentsFormat, ReadsWhatIsWrittenAndWritesItBackExactly) {
  const core::Scenario s = scenarios::parse_json(with_agents(kWalker), "s.json");
  ASSERT_EQ(s.agents.size(), 1u);
  const core::Agent& a = s.agents[0];
  EXPECT_EQ(a.name, "w");
  EXPECT_EQ(a.kind, core::AgentKind::pedestrian);
  EXPECT_DOUBLE_EQ(a.radius_m, 0.25);
  ASSERT_EQ(a.waypoints.size(), 2u);
  EXPECT_DOUBLE_EQ(a.waypoints[1].speed_mps, 1.4);
  EXPECT_DOUBLE_EQ(a.waypoints[1].wait_s, 2.0);
  EXPECT_NEAR(a.heading_rad, 1.5707963267948966, 1e-15);  // along the first leg
  EXPECT_EQ(a.trigger.kind, core::AgentTrigger::Kind::ego_gear);
  EXPECT_EQ(a.trigger.gear, -1);
  EXPECT_DOUBLE_EQ(a.trigger.delay_s, 1.5);
  EXPECT_TRUE(a.leaves);
  const std::string text = scenarios::to_json(s);
  EXPECT_EQ(scenarios::to_json(scenarios::parse_json(text, "round-trip")), text);
}

TEST(AgentsFormat, EachMistakeIsOneLineNamingTheField) {
  struct Case {
    const char* agents;
    const char* says;
  };
  const Case cases[] = {
      {R"({"name": "a", "kind": "bus", "waypoints": [{"x": 5, "y": 5}]})", "s.json: /agents/0/kind: must be \"pedestrian\", \"cyclist\" or \"car\""},
      {R"({"name": "a", "kind": "car", "radius_m": 1, "waypoints": [{"x": 5, "y": 5}]})", "/agents/0/radius_m: a car is a rectangle"},
      {R"({"name": "a", "kind": "car", "length_m": 4.5, "waypoints": [{"x": 5, "y": 5}]})", "/agents/0/width_m: is required but missing"},
      {R"({"name": "a", "kind": "pedestrian", "waypoints": []})", "/agents/0/waypoints: needs at least one waypoint"},
      {R"({"name": "a", "kind": "pedestrian", "waypoints": [{"x": 5, "y": 5}, {"x": 6, "y": 5}]})", "/agents/0/waypoints/1/speed_mps: is required but missing"},
      {R"({"name": "a", "kind": "pedestrian", "waypoints": [{"x": 5, "y": 5, "speed_mps": 1}]})", "/agents/0/waypoints/0/speed_mps: the first waypoint"},
      {R"({"name": "a", "kind": "pedestrian", "waypoints": [{"x": 5, "y": 5}, {"x": 5, "y": 5, "speed_mps": 1}]})", "/agents/0/waypoints/1: repeats the previous waypoint"},
      {R"({"name": "a", "kind": "pedestrian", "waypoints": [{"x": 5, "y": 5}, {"x": 6, "y": 5, "speed_mps": 1, "reverse": true}]})", "/agents/0/waypoints/1/reverse: only a car drives backwards"},
      {R"({"name": "a", "kind": "pedestrian", "waypoints": [{"x": 5, "y": 5}, {"x": 6, "y": 5, "speed_mps": 40}]})", "/agents/0/waypoints/1/speed_mps: must be at most 30"},
      {R"({"name": "a", "kind": "pedestrian", "waypoints": [{"x": 5, "y": 5}], "start": {"time_s": 1, "ego_gear": "reverse"}})", "/agents/0/start: needs exactly one of"},
      {R"({"name": "a", "kind": "pedestrian", "waypoints": [{"x": 5, "y": 5}], "start": {"ego_gear": "park"}})", "/agents/0/start/ego_gear: must be \"forward\" or \"reverse\""},
      {R"({"name": "a", "kind": "pedestrian", "waypoints": [{"x": 5, "y": 5}], "start": {"ego_near": [1, 2]}})", "/agents/0/start/distance_m: is required but missing"},
      {R"({"name": "a", "kind": "pedestrian", "waypoints": [{"x": 5, "y": 5}], "at_end": "vanish"})", "/agents/0/at_end: must be \"stay\" or \"leave\""},
      {R"({"name": "a", "kind": "pedestrian", "waypoints": [{"x": 5, "y": 5}], "speed": 1})", "/agents/0/speed: unknown key"},
      {R"({"name": "a", "kind": "pedestrian", "waypoints": [{"x": 50, "y": 5}]})", "/agents/0/waypoints/0: lies outside the bounds"},
      {R"({"name": "a", "kind": "pedestrian", "waypoints": [{"x": 1, "y": 0}]})", "/agents/0: stands where the ego car starts"},
      {R"({"name": "a", "kind": "pedestrian", "waypoints": [{"x": 5, "y": 5}]}, {"name": "a", "kind": "pedestrian", "waypoints": [{"x": 6, "y": 6}]})", "/agents/1/name: \"a\" is the name of agent 0 too"},
  };
  for (const Case& c : cases) {
    const std::string e = error_of(c.agents);
    EXPECT_NE(e.find(c.says), std::string::npos) << c.agents << "\n  said: " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

// A post (a circle of 1 m at (5, 5)) and a parked car's box ([-7, -5] x [4, 6]).
TEST(AgentsFormat, AnAgentThatStartsInsideAnObstacleIsRefusedNamingIt) {
  std::string base = with_agents("AGENTS");
  base.replace(base.find("\"agents\""), 8,
               R"("circles": [{"x": 5, "y": 5, "radius": 1}], "polygons": [{"points": [[-7, 4], [-5, 4], [-5, 6], [-7, 6]]}], "agents")");
  const auto error = [&](const std::string& agent) {
    std::string text = base;
    text.replace(text.find("AGENTS"), 6, agent);
    try {
      (void)scenarios::parse_json(text, "s.json");
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error(R"({"name": "a", "kind": "pedestrian", "radius_m": 0.3, "waypoints": [{"x": 5, "y": 6.2}]})")
                .find("s.json: /agents/0/waypoints/0: the agent's outline there overlaps /circles/0"),
            std::string::npos);
  EXPECT_EQ(error(R"({"name": "a", "kind": "pedestrian", "radius_m": 0.3, "waypoints": [{"x": 5, "y": 6.4}]})"), "no error");
  EXPECT_NE(error(R"({"name": "a", "kind": "car", "length_m": 4.5, "width_m": 1.8, "waypoints": [{"x": -8, "y": 5}]})")
                .find("/agents/0/waypoints/0: the agent's outline there overlaps /polygons/0"),
            std::string::npos);
  EXPECT_EQ(error(R"({"name": "a", "kind": "car", "length_m": 4.5, "width_m": 1.8, "waypoints": [{"x": -10, "y": 5}]})"),
            "no error");  // 0.25 m clear of the box
}

TEST(AgentsFormat, AnAgentsFileLoadedAsAScenarioSaysWhatItIs) {
  try {
    (void)scenarios::parse_json(R"({"agents": []})", "a.agents.json");
    ADD_FAILURE() << "an agents file loaded as a scenario";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a.agents.json: (root): is an agents file, not a scenario"), std::string::npos) << e.what();
  }
}

TEST(AgentsFormat, AnAgentsFileJoinsATpcapCaseInTheCasesOwnFrame) {
  const auto file = std::filesystem::temp_directory_path() / "parkstack_agents_format_test.agents.json";
  core::Scenario s = scenarios::load(test::kScenarioRoot / "tpcap/Case1.csv");
  ASSERT_NE(s.origin_offset, Eigen::Vector2d::Zero());
  const Eigen::Vector2d where = s.origin_offset + Eigen::Vector2d(-3.0, 4.0);  // 5 m from the recentred init
  {
    std::ofstream out(file);
    out << R"({"agents": [{"name": "p", "kind": "pedestrian", "waypoints": [{"x": )" << core::exact_text(where.x())
        << R"(, "y": )" << core::exact_text(where.y()) << "}]}]}";
  }
  scenarios::add_agents_file(s, file);
  ASSERT_EQ(s.agents.size(), 1u);
  EXPECT_NEAR(s.agents[0].waypoints[0].position.x(), -3.0, 1e-6);
  EXPECT_NEAR(s.agents[0].waypoints[0].position.y(), 4.0, 1e-6);
  try {  // the same name again
    scenarios::add_agents_file(s, file);
    ADD_FAILURE() << "a repeated name was accepted";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/agents/1/name"), std::string::npos) << e.what();
  }
  std::filesystem::remove(file);
}
