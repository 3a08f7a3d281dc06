// The pipeline through the real binary, as a user meets it: settings from the
// scenario and the flags, plans from other programs, honest failures,
// provenance checked against independent tools (sha256sum, git).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../stack/hand_plans.hpp"
#include "parkstack/core/number_text.hpp"
#include "parkstack/planner/quality_mode.hpp"
#include "run_cli.hpp"
#include "test_support.hpp"

using namespace parkstack;
using nlohmann::json;

namespace {

const std::string kPaper = (test::kScenarioRoot / "paper/parallel_no_obstacle.json").string();

class Pipeline : public ::testing::Test {
 protected:
  std::filesystem::path dir = std::filesystem::temp_directory_path() / ("parkstack_pipeline_" + std::to_string(::getpid()));
  void SetUp() override { std::filesystem::create_directories(dir); }
  void TearDown() override { std::filesystem::remove_all(dir); }
  std::string file(const std::string& name, const std::string& text) {
    std::ofstream(dir / name, std::ios::binary) << text;
    return (dir / name).string();
  }
  json read_json(const std::filesystem::path& p) { return json::parse(slurp(p)); }
};

// In range and unlike the default: a value for the scenario, another for the flag.
double scenario_value(double lo, double hi) { return lo + 0.25 * (hi - lo); }
double flag_value(double lo, double hi) { return lo + 0.5 * (hi - lo); }

TEST_F(Pipeline, EveryParameterIsSetByTheScenarioAndTheFlagWins) {
  // The table as `parkstack params` prints it: pointer, flag, default, range.
  const CliResult params = run_cli("params");
  ASSERT_EQ(params.exit_code, 0);
  struct Entry {
    std::string section, key, flag;
    bool boolean;
    double lo, hi;
  };
  std::vector<Entry> entries;
  std::istringstream lines(params.out);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream f(line);
    std::string pointer, flag, def, lo, hi;  // a range reads "(0, 10] m/s", or "true | false"
    f >> pointer >> flag >> def >> lo >> hi;
    Entry e{pointer.substr(1, pointer.find('/', 1) - 1), pointer.substr(pointer.find('/', 1) + 1), flag, lo == "true", 0, 0};
    if (!e.boolean) {
      e.lo = std::stod(lo.substr(1));
      e.hi = std::stod(hi);
    }
    entries.push_back(e);
  }
  ASSERT_GE(entries.size(), 15u);
  json scenario = json::parse(slurp(kPaper));
  std::string flags;
  for (const auto& e : entries) {
    if (e.boolean) {
      scenario[e.section][e.key] = false;  // the default is true
      flags += " " + e.flag;
    } else {
      scenario[e.section][e.key] = scenario_value(e.lo, e.hi);
      flags += " " + e.flag + " " + core::exact_text(flag_value(e.lo, e.hi));  // a count's "50", not "50.000000"
    }
  }
  const std::string path = file("every.json", scenario.dump());
  // One iteration: nothing is driven, but verdict.json records the configuration in force.
  const CliResult from_file = run_cli("run " + path + " --iterations 1 --out " + (dir / "a").string());
  ASSERT_EQ(from_file.exit_code, 1) << from_file.err;
  const CliResult from_flags = run_cli("run " + path + " --iterations 1 --out " + (dir / "b").string() + flags);
  ASSERT_EQ(from_flags.exit_code, 1) << from_flags.err;
  const json a = read_json(dir / "a/verdict.json")["config"], b = read_json(dir / "b/verdict.json")["config"];
  for (const auto& e : entries) {
    if (e.boolean) {
      EXPECT_EQ(a[e.section][e.key], false) << e.key;
      EXPECT_EQ(b[e.section][e.key], true) << e.key;
    } else {
      EXPECT_NEAR(a[e.section][e.key].get<double>(), scenario_value(e.lo, e.hi), 1e-9) << e.key;
      EXPECT_NEAR(b[e.section][e.key].get<double>(), flag_value(e.lo, e.hi), 1e-5) << e.key;
    }
  }
  const CliResult negated = run_cli("run " + kPaper + " --iterations 1 --no-steer-in-place --out " + (dir / "c").string());
  EXPECT_EQ(read_json(dir / "c/verdict.json")["config"]["controller"]["steer_in_place"], false);
  const CliResult out_of_range = run_cli("run " + kPaper + " --cruise-speed 0");
  EXPECT_EQ(out_of_range.exit_code, 2);
  EXPECT_EQ(out_of_range.err, "parkstack: command line: --cruise-speed: must be in (0, 10] m/s, got 0\n");
}

TEST_F(Pipeline, HandWrittenPlansAreCheckedDrivenAndJudged) {
  const std::string scenario = file("corridor.json", test::corridor_json(false));
  const std::string good = file("good.csv", test::to_csv(test::straight_plan(), false));
  const CliResult check = run_cli("check " + scenario + " --plan " + good);
  EXPECT_EQ(check.exit_code, 0) << check.out;
  const CliResult run = run_cli("run " + scenario + " --plan " + good + " --out " + (dir / "good").string());
  EXPECT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_TRUE(read_json(dir / "good/verdict.json")["pass"].get<bool>());
  EXPECT_FALSE(std::filesystem::exists(dir / "good/plan.json"));  // nothing was planned
  EXPECT_EQ(read_json(dir / "good/verdict.json")["plan_source"], "file");

  struct Bad {
    std::string name;
    core::Path path;
    std::string rule;
  };
  core::Path backwards = test::straight_plan();
  for (auto& p : backwards.points) p.direction = core::Direction::reverse;
  const std::vector<Bad> bad = {{"tight", test::bump_plan(3.0), "curvature: 0.333 1/m > limit 0.200 1/m"},
                                {"late", test::integrate({0.5, 0, 0}, {{0.0, 11.5}}), "start: first pose 0.500 m"},
                                {"backwards", backwards, "heading: "}};
  for (const auto& b : bad) {
    const std::string plan = file(b.name + ".csv", test::to_csv(b.path, true));
    const CliResult c = run_cli("check " + scenario + " --plan " + plan);
    EXPECT_EQ(c.exit_code, 1) << b.name;
    EXPECT_NE(c.out.find(b.rule), std::string::npos) << b.name << ": " << c.out;
    // Driven anyway (to see what happens), and the verdict names the rule.
    const auto out = dir / b.name;
    const CliResult r = run_cli("run " + scenario + " --plan " + plan + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 1) << b.name;
    const json v = read_json(out / "verdict.json");
    EXPECT_FALSE(v["pass"].get<bool>());
    EXPECT_TRUE(v["driven"].get<bool>());
    EXPECT_NE(v["plan_check"]["reasons"][0].get<std::string>().find(b.rule), std::string::npos) << v.dump();
    EXPECT_TRUE(std::filesystem::exists(out / "trace.csv"));
  }
  // Through an obstacle; with --strict it is not driven.
  const std::string blocked = file("blocked.json", test::corridor_json(true));
  const CliResult strict = run_cli("run " + blocked + " --plan " + good + " --strict --out " + (dir / "strict").string());
  EXPECT_EQ(strict.exit_code, 1);
  const json v = read_json(dir / "strict/verdict.json");
  EXPECT_FALSE(v["driven"].get<bool>());
  EXPECT_NE(v["plan_check"]["reasons"][0].get<std::string>().find("collision: at pose"), std::string::npos);
  EXPECT_NE(v["plan_check"]["reasons"][0].get<std::string>().find("/circles/0 by"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "strict/trace.csv"));
  EXPECT_TRUE(v["final_position_error_m"].is_null());
}

TEST_F(Pipeline, MalformedPlanFilesExitTwoNamingTheFileAndTheLine) {
  const std::string scenario = file("corridor.json", test::corridor_json(false));
  const std::string csv = file("bad.csv", "x,y,heading\n0,0,0\n1,0\n");
  const CliResult r = run_cli("run " + scenario + " --plan " + csv);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "parkstack: " + csv + ": line 3: expected 3 comma-separated finite numbers\n");
  const std::string js = file("bad.json", R"({"path": [[0, 0, 0, 1], [0.1, 0, 0, 0]]})");
  const CliResult j = run_cli("check " + scenario + " --plan " + js);
  EXPECT_EQ(j.exit_code, 2);
  EXPECT_EQ(j.err, "parkstack: " + js + ": /path/1/3: direction must be 1 or -1\n");
}

TEST_F(Pipeline, APlanFromRunExecutesToTheSameTrace) {
  const auto a = dir / "a", b = dir / "b";
  ASSERT_EQ(run_cli("run " + kPaper + " --iterations 100000 --time-budget 300 --out " + a.string()).exit_code, 0);
  const CliResult again = run_cli("run " + kPaper + " --plan " + (a / "plan.json").string() + " --out " + b.string());
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(slurp(a / "trace.csv"), slurp(b / "trace.csv"));
  EXPECT_EQ(run_cli("check " + kPaper + " --plan " + (a / "plan.json").string()).exit_code, 0);
}

TEST_F(Pipeline, AnUnsolvableScenarioFailsHonestly) {
  // A wall across the whole corridor between init and goal.
  json s = json::parse(test::corridor_json(false));
  s["segments"] = json::array({{{"x1", 6.5}, {"y1", -6.5}, {"x2", 6.5}, {"y2", 6.5}}});
  const std::string scenario = file("walled.json", s.dump());
  const auto out = dir / "walled";
  const CliResult r = run_cli("run " + scenario + " --iterations 300 --time-budget 300 --out " + out.string() +
                              " --report " + (dir / "report").string() + " --width 320 --height 180");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.out.find("corridor: FAIL: no path: no path within "), std::string::npos) << r.out;
  const json verdict = read_json(out / "verdict.json");
  EXPECT_FALSE(verdict["pass"].get<bool>());
  EXPECT_EQ(verdict["reasons"][0].get<std::string>().rfind("no path: no path within ", 0), 0u);
  for (const char* key : {"final_position_error_m", "final_heading_error_rad", "min_clearance_m", "duration_s"})
    EXPECT_TRUE(verdict[key].is_null()) << key;
  const json plan = read_json(out / "plan.json");
  EXPECT_EQ(plan["status"], "timeout");
  EXPECT_TRUE(plan["cost_m"].is_null());
  EXPECT_TRUE(plan["time_to_first_path_s"].is_null());
  EXPECT_GT(plan["tree"].size(), 10u);  // the tree that was grown is there to be drawn
  EXPECT_FALSE(std::filesystem::exists(out / "trace.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "report/plan.png"));
  EXPECT_NE(slurp(dir / "report/index.html").find("no path: no path within "), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "report/run.mp4"));
  const CliResult plan_only = run_cli("plan " + scenario + " --iterations 300");
  EXPECT_EQ(plan_only.exit_code, 1);
  EXPECT_EQ(plan_only.out.rfind("corridor: no path (no path within 300 iterations (", 0), 0u) << plan_only.out;
}

// TPCAP Case1 as the benchmark's other cases carry their polygons (a repeated
// vertex and a closing vertex in its first polygon): `info` says what was
// cleaned, and the case plans exactly as the clean original does.
TEST_F(Pipeline, ATpcapCaseWithRepeatedVerticesIsCleanedAndPlansAsTheOriginal) {
  const std::string original = (test::kScenarioRoot / "tpcap/Case1.csv").string();
  std::vector<std::string> v;
  std::stringstream in(slurp(original));
  for (std::string field; std::getline(in, field, ',');) v.push_back(field);
  const std::size_t m = std::stoul(v[6]), first = 7 + m, n = std::stoul(v[7]);
  std::vector<std::string> out(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(first));
  out[7] = std::to_string(n + 2);
  out.insert(out.end(), {v[first], v[first + 1], v[first], v[first + 1]});  // the first vertex twice
  out.insert(out.end(), v.begin() + static_cast<std::ptrdiff_t>(first + 2), v.begin() + static_cast<std::ptrdiff_t>(first + 2 * n));
  out.insert(out.end(), {v[first], v[first + 1]});  // closing vertex
  out.insert(out.end(), v.begin() + static_cast<std::ptrdiff_t>(first + 2 * n), v.end());
  std::string text;
  for (const auto& field : out) text += (text.empty() ? "" : ",") + field;
  const std::string as_is = file("Case1_as_is.csv", text);

  const CliResult info = run_cli("info " + as_is);
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("cleaned:   polygon 1 (/polygons/0/points): 1 repeated vertex and the closing vertex (equal to "
                          "the first) removed\n"), std::string::npos) << info.out;
  EXPECT_EQ(run_cli("info " + original).out.find("cleaned:"), std::string::npos);
  for (const auto& [scenario, name] : {std::pair{original, "a.json"}, std::pair{as_is, "b.json"}})
    ASSERT_EQ(run_cli("plan " + scenario + " --iterations 20000 --seed 2 -o " + (dir / name).string()).exit_code, 0);
  EXPECT_EQ(read_json(dir / "a.json")["path"], read_json(dir / "b.json")["path"]);
}

TEST_F(Pipeline, EitherReedsSheppSolverPlansAndIsRecorded) {
  for (const std::string rs : {"ours", "ompl"}) {
    const auto out = dir / ("plan_" + rs + ".json");
    const CliResult r = run_cli("plan " + kPaper + " --seed 3 --iterations 20000 --time-budget 300 --rs " + rs + " -o " +
                                out.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json plan = read_json(out);
    EXPECT_EQ(plan["status"], "found") << rs;
    EXPECT_EQ(plan["config"]["planner"]["rs"], rs);
  }
}

TEST_F(Pipeline, QualitySetsItsPresetAndFlagsGivenWithItOverrideIt) {
  planner::PlannerOptions preset;
  planner::apply_quality_mode(preset);
  const auto out = dir / "quality.json";
  const CliResult r = run_cli("plan " + kPaper + " --quality --polish-tries 10 --seed 3 --iterations 20000 --time-budget 300 -o " +
                              out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json config = read_json(out)["config"]["planner"];
  EXPECT_EQ(config["refine_iterations"], preset.refine_iterations);
  EXPECT_EQ(config["cusp_penalty_m"], preset.cusp_penalty_m);
  EXPECT_EQ(config["hybrid_refine_expansions"], preset.hybrid_refine_expansions);
  EXPECT_EQ(config["goal_bias"], preset.arrt.goal_bias);
  EXPECT_EQ(config["goal_tree"], preset.arrt.goal_tree);
  EXPECT_EQ(config["polish_tries"], 10);  // the flag given, not the preset's
  EXPECT_EQ(read_json(out)["status"], "found");
  const CliResult other = run_cli("plan " + kPaper + " --quality --planner hybrid-astar");
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_EQ(other.err, "parkstack: command line: --quality: applies to --planner arrt only, not hybrid-astar\n");
}

TEST_F(Pipeline, RunPlansInTheQualityModeUnlessThePapersIsAsked) {
  planner::PlannerOptions preset;
  planner::apply_quality_mode(preset);
  // One iteration of the sampling; verdict.json records the planner in force.
  const auto planner_of = [&](const std::string& flags, const std::string& name) {
    const CliResult r = run_cli("run " + kPaper + " --iterations 1 " + flags + " --out " + (dir / name).string());
    EXPECT_LE(r.exit_code, 1) << r.err;
    return read_json(dir / name / "verdict.json")["config"]["planner"];
  };
  const json quality = planner_of("", "default");
  EXPECT_EQ(quality["refine_iterations"], preset.refine_iterations);
  EXPECT_EQ(quality["hybrid_refine_expansions"], preset.hybrid_refine_expansions);
  EXPECT_EQ(quality["goal_tree"], true);
  // The Hybrid A* stage has its own count: after the sampling's one iteration it searched, and found.
  EXPECT_GT(read_json(dir / "default/plan.json")["iterations"].get<int>(), 1);
  EXPECT_EQ(read_json(dir / "default/plan.json")["status"], "found");
  const json paper = planner_of("--paper-mode", "paper");
  EXPECT_EQ(paper["refine_iterations"], 0);
  EXPECT_EQ(paper["hybrid_refine_expansions"], 0);
  EXPECT_EQ(paper["goal_tree"], false);
  // Another planner: no quality preset, and no error for the one not asked for.
  EXPECT_EQ(planner_of("--planner hybrid-astar", "hybrid")["refine_iterations"], 0);
  const CliResult both = run_cli("run " + kPaper + " --paper-mode --quality");
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_EQ(both.err, "parkstack: --quality excludes --paper-mode (see --help)\n");
  // plan is in the paper's mode already: saying so is taken (bench --mode run needs the flag).
  EXPECT_NE(run_cli("plan " + kPaper + " --paper-mode --iterations 300").exit_code, 2);
}

TEST_F(Pipeline, ProvenanceMatchesIndependentTools) {
  const auto out = dir / "p";
  ASSERT_EQ(run_cli("run " + kPaper + " --seed 7 --iterations 100000 --time-budget 300 --out " + out.string()).exit_code, 0);
  const CliResult sum = run_shell("sha256sum " + kPaper);
  ASSERT_EQ(sum.exit_code, 0);
  const std::string sha = sum.out.substr(0, 64);
  const CliResult host = run_shell("hostname");
  for (const char* name : {"plan.json", "verdict.json"}) {
    const json p = read_json(out / name)["provenance"];
    EXPECT_EQ(p["scenario_sha256"], sha) << name;
    EXPECT_EQ(p["scenario_file"], kPaper) << name;
    EXPECT_EQ(p["host"].get<std::string>() + "\n", host.out) << name;
    EXPECT_FALSE(p["cpu_model"].get<std::string>().empty());
    EXPECT_GT(p["wall_time_s"].get<double>(), 0.0);
    EXPECT_EQ(read_json(out / name)["config"]["seed"], 7);
    const CliResult head = run_shell("git -C " + std::string(PARKSTACK_SOURCE_DIR) + " rev-parse HEAD");
    if (head.exit_code == 0) {  // a source tree outside git says "unknown"
      EXPECT_EQ(p["git_commit"].get<std::string>().substr(0, 40), head.out.substr(0, 40))
          << name << ": the binary records the commit it was built at (rebuild after committing)";
    }
  }
  const CliResult version = run_cli("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_EQ(version.out.rfind(std::string("parkstack ") + PARKSTACK_VERSION + " (commit ", 0), 0u) << version.out;
}

TEST_F(Pipeline, ErrorLinesAUserCanActOn) {
  const CliResult missing = run_cli("run " + (dir / "nope.json").string());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(missing.err, "parkstack: " + (dir / "nope.json").string() + ": (root): no such file\n");
  const CliResult directory = run_cli("plan " + dir.string());
  EXPECT_EQ(directory.exit_code, 2);
  EXPECT_EQ(directory.err, "parkstack: " + dir.string() + ": (root): is a directory, not a file\n");
  const CliResult units = run_cli("plan " + kPaper + " --time-budget 1s");
  EXPECT_EQ(units.exit_code, 2);
  EXPECT_EQ(units.err, "parkstack: --time-budget: '1s' is not a number (see --help)\n");
  const CliResult arrt_only = run_cli("plan " + kPaper + " --planner ompl-rrtconnect --node-spacing 0.5");
  EXPECT_EQ(arrt_only.exit_code, 2);
  EXPECT_EQ(arrt_only.err, "parkstack: command line: --node-spacing: applies to --planner arrt or portfolio only, not ompl-rrtconnect\n");
  const CliResult hybrid_only = run_cli("plan " + kPaper + " --cell-size 0.2");
  EXPECT_EQ(hybrid_only.exit_code, 2);
  EXPECT_EQ(hybrid_only.err, "parkstack: command line: --cell-size: applies to --planner hybrid-astar or portfolio only, not arrt\n");
  const CliResult out_of_range = run_cli("plan " + kPaper + " --planner hybrid-astar --heading-bins 2");
  EXPECT_EQ(out_of_range.exit_code, 2);
  EXPECT_EQ(out_of_range.err, "parkstack: command line: --heading-bins: must be in [4, 3600]\n");
  const CliResult fraction = run_cli("plan " + kPaper + " --planner hybrid-astar --heading-bins 72.5");
  EXPECT_EQ(fraction.err, "parkstack: command line: --heading-bins: must be a whole number\n");
  const CliResult anytime = run_cli("plan " + kPaper + " --planner hybrid-astar --anytime");
  EXPECT_EQ(anytime.exit_code, 2);
  EXPECT_EQ(anytime.err, "parkstack: command line: --anytime: Hybrid A* has no anytime mode: its first path is its answer\n");
  const CliResult portfolio_anytime = run_cli("plan " + kPaper + " --planner portfolio --anytime");
  EXPECT_EQ(portfolio_anytime.exit_code, 2);
  EXPECT_EQ(portfolio_anytime.err, "parkstack: command line: --anytime: Hybrid A* has no anytime mode: its first path is its answer\n");
  // The portfolio takes both planners' settings.
  const CliResult portfolio = run_cli("plan " + kPaper + " --planner portfolio --goal-bias 0.5 --cell-size 0.2");
  EXPECT_EQ(portfolio.exit_code, 0) << portfolio.err;
  // The quality-mode flags: each with its one-line error and exit 2.
  const std::pair<const char*, const char*> quality_errors[] = {
      {"--planner hybrid-astar --refine-iterations 100",
       "parkstack: command line: --refine-iterations: applies to --planner arrt only, not hybrid-astar\n"},
      {"--refine-iterations 10.5", "parkstack: command line: --refine-iterations: must be a whole number\n"},
      {"--cusp-penalty -1", "parkstack: command line: --cusp-penalty: must be in [0, 1000]\n"},
      {"--planner portfolio --hybrid-refine-expansions 1000",
       "parkstack: command line: --hybrid-refine-expansions: applies to --planner arrt only, not portfolio\n"},
      {"--hybrid-refine-expansions 1.5", "parkstack: command line: --hybrid-refine-expansions: must be a whole number\n"}};
  for (const auto& [flags, error] : quality_errors) {
    const CliResult r = run_cli("plan " + kPaper + " " + flags);
    EXPECT_EQ(r.exit_code, 2) << flags;
    EXPECT_EQ(r.err, error) << flags;
  }
  const CliResult bench_seed = run_cli("bench " + kPaper + " --seed 3 --runs 1");
  EXPECT_EQ(bench_seed.exit_code, 2);
  EXPECT_NE(bench_seed.err.find("--first-seed"), std::string::npos) << bench_seed.err;
}

TEST_F(Pipeline, VideoWithReportIsRenderedOnce) {
  const auto video = dir / "run.mp4", report = dir / "report";
  const CliResult r = run_cli("run " + kPaper + " --iterations 100000 --time-budget 300 --video " + video.string() +
                              " --report " + report.string() + " --width 320 --height 180 --fps 5 --playback-speed 10");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find("frames at"), std::string::npos) << "one render, for the report: " << r.out;
  EXPECT_EQ(slurp(video), slurp(report / "run.mp4"));
  EXPECT_GT(slurp(video).size(), 1000u);
}

}  // namespace
