#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "parkstack/core/error.hpp"
#include "parkstack/scenarios/load.hpp"

using namespace parkstack;

namespace {
const std::filesystem::path kTpcap = std::filesystem::path(PARKSTACK_SOURCE_DIR) / "scenarios/tpcap";
}

TEST(Tpcap, AllEightCasesLoadWithTheExpectedCounts) {
  // Polygon counts read off the files' seventh value.
  const std::pair<const char*, std::size_t> expected[] = {{"Case1", 3}, {"Case2", 3},   {"Case3", 3},
                                                          {"Case4", 33}, {"Case9", 2},  {"Case10", 5},
                                                          {"Case16", 11}, {"Case20", 16}};
  for (const auto& [name, polygons] : expected) {
    const core::Scenario s = scenarios::load(kTpcap / (std::string(name) + ".csv"));
    EXPECT_EQ(s.obstacles.polygons.size(), polygons) << name;
    EXPECT_EQ(s.name, name);
    EXPECT_EQ(s.init.x, 0.0);  // recentred on the initial pose
    EXPECT_EQ(s.init.y, 0.0);
    EXPECT_NEAR(s.car.min_turning_radius, 2.8 / std::tan(0.7), 1e-12);
    EXPECT_TRUE(s.obstacles.circles.empty());
  }
}

TEST(Tpcap, Case1ValuesAndOffset) {
  const core::Scenario s = scenarios::load(kTpcap / "Case1.csv");
  EXPECT_NEAR(s.origin_offset.x(), -16.0199004975124, 1e-12);
  EXPECT_NEAR(s.goal.x + s.origin_offset.x(), -11.3930348258706, 1e-12);
  EXPECT_NEAR(s.goal.heading, 0.379494743668899, 1e-15);
  EXPECT_EQ(s.obstacles.polygons[0].points.size(), 4u);
}

TEST(Tpcap, FarCoordinatesUnnormalisedHeadingsAndConcavePolygons) {
  // A case 1e9 m from the origin, heading -6.12, a concave L-shaped obstacle.
  const double o = 1e9;
  std::ostringstream csv;
  csv.precision(17);
  csv << o << "," << o << ",-6.12\r\n" << o + 10 << "," << o << ",0.1\r\n1\r\n6\r\n";
  const double l[][2] = {{3, 3}, {7, 3}, {7, 4}, {4, 4}, {4, 7}, {3, 7}};
  for (const auto& p : l) csv << o + p[0] << "," << o + p[1] << ",";
  std::string text = csv.str();
  text.pop_back();
  const core::Scenario s = scenarios::parse_tpcap(text, "far.csv");
  EXPECT_NEAR(s.init.heading, -6.12 + 2 * std::numbers::pi, 1e-12);
  EXPECT_NEAR(s.goal.x, 10.0, 1e-6);
  EXPECT_NEAR(s.obstacles.polygons[0].points[2].x(), 7.0, 1e-6);
  EXPECT_NEAR(s.origin_offset.x(), o, 1e-6);
}

TEST(Tpcap, MalformedCasesNameTheValue) {
  auto message = [](const std::string& text) {
    try {
      (void)scenarios::parse_tpcap(text, "bad.csv");
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("1,2,3").find("header"), std::string::npos);
  EXPECT_NE(message("0,0,0,10,0,0,1.5,3").find("value 7"), std::string::npos);
  EXPECT_NE(message("0,0,0,10,0,0,1,2,1,1,2,2").find("value 8"), std::string::npos);  // 2 vertices
  EXPECT_NE(message("0,0,0,10,0,0,1,3,1,1,2,2").find("vertices"), std::string::npos);  // too few values
  EXPECT_NE(message("0,0,abc,10,0,0,0").find("value 3"), std::string::npos);
  EXPECT_NE(message("0,0,nan,10,0,0,0").find("value 3"), std::string::npos);
}

// The benchmark's other cases carry polygons with repeated consecutive
// vertices, a closing vertex equal to the first and collinear runs: they load,
// cleaned, and the notes say so; a polygon that really crosses itself does not.
TEST(Tpcap, BenchmarkPolygonsAsTheyAreAreCleanedAndSelfIntersectionsRejected) {
  auto tpcap = [](const std::vector<std::vector<std::pair<double, double>>>& polygons) {
    std::ostringstream csv;
    csv << "0,0,0,10,0,0," << polygons.size();
    for (const auto& poly : polygons) csv << "," << poly.size();
    for (const auto& poly : polygons)
      for (const auto& [x, y] : poly) csv << "," << x << "," << y;
    return csv.str();
  };
  const std::vector<std::pair<double, double>> clean{{3, 3}, {5, 3}, {5, 5}, {3, 5}};
  const std::vector<std::pair<double, double>> as_is{{3, -5}, {5, -5}, {5, -5}, {7, -5}, {7, -3}, {3, -3}, {3, -4}, {3, -5}};
  const scenarios::ScenarioFile f = scenarios::parse_tpcap_file(tpcap({clean, as_is}), "case.csv");
  ASSERT_EQ(f.scenario.obstacles.polygons.size(), 2u);
  EXPECT_EQ(f.scenario.obstacles.polygons[0].points.size(), 4u);
  EXPECT_EQ(f.scenario.obstacles.polygons[1].points.size(), 4u);  // (3,-5) (7,-5) (7,-3) (3,-3)
  ASSERT_EQ(f.notes.size(), 1u);
  EXPECT_EQ(f.notes[0], "polygon 2 (/polygons/1/points): 1 repeated vertex, the closing vertex (equal to the first) and "
                        "2 collinear vertices removed");

  auto error_of = [&](const std::vector<std::vector<std::pair<double, double>>>& polygons) {
    try {
      (void)scenarios::parse_tpcap_file(tpcap(polygons), "case.csv");
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::vector<std::pair<double, double>> bow_tie{{3, -5}, {5, -3}, {5, -5}, {3, -3}};
  EXPECT_EQ(error_of({clean, bow_tie}), "case.csv: /polygons/1/points: edges cross, repeat a vertex or fold back (not a simple polygon)");
  const std::vector<std::pair<double, double>> one_point{{3, -5}, {3, -5}, {3, -5}};
  EXPECT_EQ(error_of({one_point}), "case.csv: /polygons/0/points: fewer than 3 distinct vertices (polygon 1 of the file)");
}

// The benchmark's other twelve cases, as published (scenarios/tpcap_benchmark/):
// every one loads; three carry polygons the importer cleans (Case19 did not
// load before: its polygons repeat their vertices).
TEST(Tpcap, TheBenchmarksOtherTwelveCasesLoadAsPublished) {
  struct Expected {
    const char* name;
    std::size_t polygons, cleaned;
  };
  const Expected expected[] = {{"Case5", 53, 0},  {"Case6", 29, 0},  {"Case7", 3, 0},   {"Case8", 3, 0},
                               {"Case11", 5, 0},  {"Case12", 5, 0},  {"Case13", 4, 0},  {"Case14", 4, 0},
                               {"Case15", 4, 0},  {"Case17", 10, 1}, {"Case18", 12, 2}, {"Case19", 37, 29}};
  const std::filesystem::path dir = kTpcap.parent_path() / "tpcap_benchmark";
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, std::size(expected));
  for (const auto& [name, polygons, cleaned] : expected) {
    const scenarios::ScenarioFile f = scenarios::load_file(dir / (std::string(name) + ".csv"));
    EXPECT_EQ(f.scenario.obstacles.polygons.size(), polygons) << name;
    EXPECT_EQ(f.notes.size(), cleaned) << name;
  }
}
