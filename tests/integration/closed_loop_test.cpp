// Integration: every scenario in scenarios/ is planned and executed in closed
// loop through the real CLI, must pass, and its trace is re-checked
// independently of Box2D: core's exact footprint check on every row, and the
// goal tolerance on the last one.
#include <gtest/gtest.h>

#include <algorithm>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "../cli/run_cli.hpp"
#include "parkstack/core/collision.hpp"
#include "parkstack/scenarios/load.hpp"
#include "parkstack/stack/files.hpp"
#include "test_support.hpp"

using namespace parkstack;

namespace {

const std::filesystem::path kScenarios = std::filesystem::path(PARKSTACK_SOURCE_DIR) / "scenarios";


class ClosedLoop : public ::testing::TestWithParam<std::string> {};

TEST_P(ClosedLoop, PlansExecutesAndPasses) {
  const core::Scenario s = scenarios::load(GetParam());
  const auto out = std::filesystem::temp_directory_path() / ("parkstack_run_" + s.name + "_" + std::to_string(::getpid()));
  // run's defaults: the quality mode, by the closed loop's counts (the same plan under any load).
  const CliResult r = run_cli("run " + GetParam() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("PASS"), std::string::npos) << r.out;
  EXPECT_NE(slurp(out / "verdict.json").find("\"pass\": true"), std::string::npos);

  // Independent re-check of the trace: core's exact footprint check, not Box2D's (read by
  // the one trace.csv reader, which undoes the recentring).
  const core::Trace trace = stack::read_trace_csv(out / "trace.csv", s);
  const core::CollisionChecker checker(core::without_margin(s.car), s.bounds, s.obstacles);
  int rows = 0, colliding = 0;
  for (const auto& row : trace.rows) {
    colliding += checker.collides(row.pose);
    ++rows;
  }
  ASSERT_FALSE(trace.rows.empty());
  const core::Pose last = trace.rows.back().pose;
  EXPECT_GT(rows, 100);
  EXPECT_EQ(colliding, 0);
  EXPECT_TRUE(core::within_goal(s, last)) << last.x << ", " << last.y << ", " << last.heading;
  std::filesystem::remove_all(out);
}

// The numbers of a text file of comma- or space-separated numbers.
std::vector<double> numbers_of(const std::string& text) {
  std::vector<double> out;
  std::string field;
  for (const char c : text + ",")
    if (c == ',' || std::isspace(static_cast<unsigned char>(c))) {
      if (!field.empty()) out.push_back(std::stod(field));
      field.clear();
    } else {
      field += c;
    }
  return out;
}

// TPCAP cases 13-15 lie near (4.5e9, -3.5e8) m. Their traces are checked from
// the files alone, in the files' own coordinates: the obstacles read from the
// case file by this test (not by the importer, which recentres), the car's
// poses from trace.csv's text, core's exact footprint check on every row.
class FarFromTheOrigin : public ::testing::TestWithParam<std::string> {};

TEST_P(FarFromTheOrigin, TheTraceReplaysFromTheFilesAlone) {
  const auto case_file = kScenarios / "tpcap_benchmark" / (GetParam() + ".csv");
  const auto out = std::filesystem::temp_directory_path() / ("parkstack_far_" + GetParam() + "_" + std::to_string(::getpid()));
  const CliResult r = run_cli("run " + case_file.string() + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;

  const std::vector<double> v = numbers_of(slurp(case_file));  // x0 y0 h0 xf yf hf m, m counts, vertices
  const auto m = static_cast<std::size_t>(v.at(6));
  core::Obstacles obstacles;
  std::size_t at = 7 + m;
  for (std::size_t k = 0; k < m; ++k) {
    core::Polygon poly;
    for (std::size_t p = 0; p < static_cast<std::size_t>(v.at(7 + k)); ++p, at += 2) poly.points.push_back({v.at(at), v.at(at + 1)});
    obstacles.polygons.push_back(std::move(poly));
  }
  const core::Bounds far_bounds{-1e13, 1e13, -1e13, 1e13};  // the bounds do not count here: the obstacles do
  const core::Scenario imported = scenarios::load(case_file.string());  // for the car and the tolerance only
  const core::CollisionChecker checker(core::without_margin(imported.car), far_bounds, obstacles);

  std::istringstream trace(slurp(out / "trace.csv"));
  std::string line;
  std::getline(trace, line);  // the header: t,x,y,heading,...
  int rows = 0, colliding = 0;
  core::Pose last;
  while (std::getline(trace, line)) {
    const std::vector<double> row = numbers_of(line);
    ASSERT_EQ(row.size(), stack::kTraceColumnCount) << line;
    last = {row[1], row[2], row[3]};
    colliding += checker.collides(last);
    ++rows;
  }
  EXPECT_GT(rows, 100);
  EXPECT_EQ(colliding, 0) << "of " << rows << " rows";
  // The goal, from the case file's own numbers.
  EXPECT_LE(std::hypot(last.x - v[3], last.y - v[4]), imported.goal_tolerance.position_m) << last.x - v[3] << ", " << last.y - v[4];
  std::filesystem::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(Tpcap, FarFromTheOrigin, ::testing::Values("Case13", "Case14", "Case15"));

TEST(ClosedLoopSettings, ScenarioSettingsApplyAndFlagsOverrideThem) {
  const std::string base = slurp(kScenarios / "examples/perpendicular_reverse.json");
  const std::string slow = base.substr(0, base.rfind('}')) +
                           R"(, "controller": {"cruise_speed_mps": 0.3, "steer_in_place": false}, "imperfections": {"position_noise_m": 0.0}})";
  const auto file = write_temp("slow.json", slow);
  auto duration = [](const std::filesystem::path& dir) {
    const std::string v = slurp(dir / "verdict.json");
    const auto at = v.find("\"duration_s\": ");
    return std::stod(v.substr(at + 14));
  };
  const auto tmp = std::filesystem::temp_directory_path() / ("parkstack_settings_" + std::to_string(::getpid()));
  ASSERT_EQ(run_cli("run " + (kScenarios / "examples/perpendicular_reverse.json").string() + " --out " + (tmp / "a").string()).exit_code, 0);
  ASSERT_EQ(run_cli("run " + file.string() + " --out " + (tmp / "b").string()).exit_code, 0);
  ASSERT_EQ(run_cli("run " + file.string() + " --cruise-speed 1.0 --out " + (tmp / "c").string()).exit_code, 0);
  EXPECT_GT(duration(tmp / "b"), 1.5 * duration(tmp / "a"));  // the scenario's slower cruise speed applies
  EXPECT_LT(duration(tmp / "c"), duration(tmp / "b"));        // and the flag overrides it
  std::filesystem::remove_all(tmp);
}

std::string stem_name(const ::testing::TestParamInfo<std::string>& p) {
  std::string name = std::filesystem::path(p.param).stem().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Scenarios, ClosedLoop, ::testing::ValuesIn(test::shipped_scenarios()), stem_name);

// The car parks: plans, drives and passes (ClosedLoop's checks), and reverses no
// stretch longer than 10 m on its way to a bay it can reach forward (issue 30).
std::vector<std::string> lots() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(kScenarios / "lots")) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}
INSTANTIATE_TEST_SUITE_P(Lots, ClosedLoop, ::testing::ValuesIn(lots()), stem_name);

class LotManoeuvre : public ::testing::TestWithParam<std::string> {};
TEST_P(LotManoeuvre, NoLongReverseStretchOnTheWayToTheBay) {
  const auto out = std::filesystem::temp_directory_path() / ("parkstack_lot_" + std::to_string(::getpid()));
  ASSERT_EQ(run_cli("run " + GetParam() + " --out " + out.string()).exit_code, 0);
  const std::string v = slurp(out / "verdict.json");
  const auto at = v.find("\"longest_reverse_m\": ");
  ASSERT_NE(at, std::string::npos) << v;
  EXPECT_LE(std::stod(v.substr(at + 20)), 10.0) << v;
  std::filesystem::remove_all(out);
}
INSTANTIATE_TEST_SUITE_P(Lots, LotManoeuvre, ::testing::ValuesIn(lots()), stem_name);

// A number of verdict.json, found by its key's text.
double verdict_number(const std::string& verdict, const std::string& key) {
  const auto at = verdict.find("\"" + key + "\": ");
  if (at == std::string::npos) ADD_FAILURE() << key << " not in " << verdict;
  return at == std::string::npos ? std::nan("") : std::stod(verdict.substr(at + key.size() + 4));
}

// Margins that adapt to the space (issue 30, part 3): the parallel slot 1.2 car lengths
// long takes 17 changes of gear at the run's 5 cm, so it is planned again at the
// short-space 2 cm, which takes fewer, and that plan drives (and passes, ClosedLoop's
// checks); the paper's open slot (4) keeps 5 cm. With the short-space margin equal to
// the run's, nothing adapts.
TEST(ShortSpace, ATightSlotIsPlannedAtTheShortSpaceMarginAndAnOpenOneIsNot) {
  const auto out = std::filesystem::temp_directory_path() / ("parkstack_short_" + std::to_string(::getpid()));
  const std::string slot = (kScenarios / "examples/parallel_short_slot.json").string();
  auto verdict_of = [&](const std::string& args) {
    const CliResult r = run_cli("run " + args + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    std::string v = slurp(out / "verdict.json");
    std::filesystem::remove_all(out);
    return v;
  };
  const std::string adapted = verdict_of(slot);
  const std::string fixed = verdict_of(slot + " --short-space-margin 0.05");
  EXPECT_DOUBLE_EQ(verdict_number(adapted, "plan_margin_m"), 0.02);
  EXPECT_DOUBLE_EQ(verdict_number(fixed, "plan_margin_m"), 0.05);
  EXPECT_GT(verdict_number(fixed, "gear_changes"), 6.0);
  EXPECT_LT(verdict_number(adapted, "gear_changes"), verdict_number(fixed, "gear_changes"));
  EXPECT_NE(adapted.find("\"pass\": true"), std::string::npos) << adapted;
  const std::string open = verdict_of((kScenarios / "paper/parallel_no_obstacle.json").string());
  EXPECT_DOUBLE_EQ(verdict_number(open, "plan_margin_m"), 0.05);
}

}  // namespace
