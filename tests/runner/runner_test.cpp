// The runner's parts in process: statistics against known values, records
// through their JSON line, the results file's torn-line repair, experiment
// files' errors, keys and shards.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "parkstack/core/error.hpp"
#include "parkstack/planner/closed_loop_budget.hpp"
#include "parkstack/planner/planner_settings.hpp"
#include "parkstack/planner/quality_mode.hpp"
#include "parkstack/runner/experiment.hpp"
#include "parkstack/runner/matrix.hpp"
#include "parkstack/runner/pool.hpp"
#include "parkstack/runner/results.hpp"
#include "parkstack/runner/summary.hpp"
#include "test_support.hpp"

using namespace parkstack;

namespace {

class Runner : public ::testing::Test {
 protected:
  std::filesystem::path dir = std::filesystem::temp_directory_path() / ("parkstack_runner_" + std::to_string(::getpid()));
  void SetUp() override { std::filesystem::create_directories(dir); }
  void TearDown() override { std::filesystem::remove_all(dir); }
  std::filesystem::path file(const std::string& name, const std::string& text) {
    std::ofstream(dir / name, std::ios::binary) << text;
    return dir / name;
  }
  std::string error_of(const std::string& text) {
    try {
      (void)runner::load_experiment(file("e.json", text));
    } catch (const core::InputError& e) {
      return e.what();
    }
    return "no error";
  }
};

runner::RunRecord record(std::uint64_t seed, std::optional<double> cost) {
  runner::RunRecord r;
  r.scenario = "s";
  r.configuration = "c";
  r.seed = seed;
  r.mode = "run";
  r.scenario_sha256 = std::string(64, 'a');
  r.config_hash = std::string(64, 'b');
  r.status = cost ? "found" : "timeout";
  r.cost_m = cost;
  r.cost_before_opt_m = cost ? std::optional<double>(*cost * 2) : std::nullopt;
  r.reverse_m = cost ? std::optional<double>(*cost / 4) : std::nullopt;
  r.time_to_first_path_s = cost ? std::optional<double>(0.1 * static_cast<double>(seed)) : std::nullopt;
  r.pass = cost.has_value();
  r.reasons = cost ? std::vector<std::string>{} : std::vector<std::string>{"no path: timeout"};
  r.command = "parkstack run s.json --seed " + std::to_string(seed);
  return r;
}

TEST(Statistics, WilsonIntervalAndNearestRankPercentiles) {
  // Wilson 95%: 0 of 10 -> [0, 0.2775]; 10 of 10 -> [0.7225, 1]; 5 of 10 -> [0.2366, 0.7634].
  auto [lo0, hi0] = runner::wilson_interval(0, 10);
  EXPECT_NEAR(lo0, 0.0, 1e-12);
  EXPECT_NEAR(hi0, 0.27753, 1e-4);
  auto [lo5, hi5] = runner::wilson_interval(5, 10);
  EXPECT_NEAR(lo5, 0.23659, 1e-4);
  EXPECT_NEAR(hi5, 0.76341, 1e-4);
  auto [lo10, hi10] = runner::wilson_interval(10, 10);
  EXPECT_NEAR(lo10, 0.72247, 1e-4);
  EXPECT_NEAR(hi10, 1.0, 1e-12);
  std::vector<double> v;
  for (int i = 1; i <= 100; ++i) v.push_back(i);
  EXPECT_EQ(runner::percentile(v, 0.95), 95.0);
  EXPECT_EQ(runner::percentile(v, 0.5), 50.0);
  EXPECT_EQ(runner::percentile({3.0}, 0.95), 3.0);
  EXPECT_FALSE(runner::percentile({}, 0.5).has_value());
}

TEST(Statistics, SummaryCountsFoundPassAndRatios) {
  std::vector<runner::RunRecord> rs = {record(1, 10.0), record(2, 20.0), record(3, std::nullopt), record(4, 40.0)};
  const auto cells = runner::summarize(rs);
  ASSERT_EQ(cells.size(), 1u);
  EXPECT_EQ(cells[0].runs, 4);
  EXPECT_EQ(cells[0].found, 3);
  EXPECT_EQ(cells[0].passed, 3);
  EXPECT_EQ(cells[0].cost_median_m, 20.0);
  EXPECT_EQ(cells[0].cost_p95_m, 40.0);
  EXPECT_DOUBLE_EQ(*cells[0].ratio_p95, 0.5);
  EXPECT_DOUBLE_EQ(*cells[0].time_max_s, 0.4);
}

TEST_F(Runner, RecordsRoundTripAndATornLastLineIsCutOff) {
  const runner::RunRecord a = record(1, 12.5), b = record(2, std::nullopt);
  const auto back = runner::from_json_line(runner::to_json_line(a));
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(runner::to_json_line(*back), runner::to_json_line(a));
  const std::string whole = runner::to_json_line(a) + "\n" + runner::to_json_line(b) + "\n";
  const auto torn = file("torn.jsonl", whole + runner::to_json_line(record(3, 1.0)).substr(0, 50));
  EXPECT_EQ(runner::read_results(torn, /*repair=*/true).size(), 2u);
  EXPECT_EQ(std::filesystem::file_size(torn), whole.size());  // the torn line is gone, the rest kept
  const auto corrupt = file("corrupt.jsonl", "{not a record}\n" + whole);
  try {
    (void)runner::read_results(corrupt, true);
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()), corrupt.string() + ": line 1: is not a result record (only the last line may be torn)");
  }
  EXPECT_TRUE(runner::read_results(dir / "none.jsonl", true).empty());
}

TEST_F(Runner, AResultsFileIsReadPastWhatAScenarioReaderTakes) {
  // The paper's 10,000 runs in each of nine cells pass 100 MB; a scenario file is capped at 64 MiB.
  runner::RunRecord big = record(1, 12.5);
  big.command += " " + std::string(4000, 'x');
  const std::string line = runner::to_json_line(big) + "\n";
  const std::size_t lines = (std::size_t{65} << 20) / line.size() + 1;
  {
    std::ofstream out(dir / "big.jsonl", std::ios::binary);
    for (std::size_t i = 0; i < lines; ++i) out << line;
  }
  ASSERT_GT(std::filesystem::file_size(dir / "big.jsonl"), std::uintmax_t{64} << 20);
  const auto records = runner::read_results(dir / "big.jsonl", /*repair=*/true);
  EXPECT_EQ(records.size(), lines);
  EXPECT_EQ(runner::to_json_line(records.back()) + "\n", line);
}

TEST_F(Runner, MalformedExperimentFilesNameTheFileAndTheField) {
  const std::string scenario = (test::kScenarioRoot / "examples/garage.json").string();
  const std::string e = (dir / "e.json").string() + ": ";
  const std::string good_scenarios = R"("scenarios": [")" + scenario + R"("])";
  EXPECT_EQ(error_of("[1]"), e + "(root): must be an object");
  EXPECT_EQ(error_of(R"({"configurations": [{"name": "a"}]})"), e + "/scenarios: is required but missing");
  EXPECT_EQ(error_of("{" + good_scenarios + R"(, "configurations": [{"name": "a"}], "runz": 3})"),
            e + "/runz: unknown key (allowed here: name, description, mode, runs, first_seed, scenarios, configurations)");
  EXPECT_EQ(error_of("{" + good_scenarios + R"(, "mode": "drive", "configurations": [{"name": "a"}]})"),
            e + "/mode: must be \"plan\" or \"run\"");
  EXPECT_EQ(error_of("{" + good_scenarios + R"(, "configurations": [{"planner": {}}]})"),
            e + "/configurations/0/name: is required: a non-empty string that names the configuration in every output");
  EXPECT_EQ(error_of("{" + good_scenarios + R"(, "configurations": [{"name": "a"}, {"name": "a"}]})"),
            e + "/configurations/1/name: 'a' names another configuration too");
  EXPECT_EQ(error_of("{" + good_scenarios + R"(, "configurations": [{"name": "a", "planner": {"nn": "kd"}}]})"),
            e + "/configurations/0/planner/nn: unknown name (known: euclidean | reeds_shepp | reeds_shepp_same_heading)");
  EXPECT_EQ(error_of("{" + good_scenarios + R"(, "configurations": [{"name": "a", "planner": {"planner": "ompl-rrtstar", "nn": "euclidean"}}]})"),
            e + "/configurations/0/planner/nn: applies to planner arrt or portfolio only, not ompl-rrtstar");
  EXPECT_EQ(error_of("{" + good_scenarios + R"(, "configurations": [{"name": "a", "planner": {"cell_size_m": 0.2}}]})"),
            e + "/configurations/0/planner/cell_size_m: applies to planner hybrid-astar or portfolio only, not arrt");
  EXPECT_EQ(error_of("{" + good_scenarios + R"(, "configurations": [{"name": "a", "planner": {"planner": "portfolio", "hybrid_refine_expansions": 10}}]})"),
            e + "/configurations/0/planner/hybrid_refine_expansions: applies to planner arrt only, not portfolio");
  EXPECT_EQ(error_of("{" + good_scenarios + R"(, "configurations": [{"name": "a", "planner": {"planner": "hybrid-astar", "heading_bins": 2}}]})"),
            e + "/configurations/0/planner/heading_bins: must be in [4, 3600]");
  EXPECT_EQ(error_of("{" + good_scenarios + R"(, "configurations": [{"name": "a", "planner": {"planner": "hybrid-astar", "anytime": true}}]})"),
            e + "/configurations/0/planner/anytime: Hybrid A* has no anytime mode: its first path is its answer");
  EXPECT_EQ(error_of("{" + good_scenarios + R"(, "configurations": [{"name": "a", "controller": {"cruise_speed_mps": 99}}]})"),
            e + "/configurations/0/controller/cruise_speed_mps: must be in (0, 10] m/s, got 99");
  EXPECT_EQ(error_of("{" + good_scenarios + R"(, "configurations": [{"name": "a", "tracking": {"wide": 1}}]})"),
            e + "/configurations/0/tracking/wide: unknown key (`parkstack params` lists them)");
  EXPECT_EQ(error_of(R"({"scenarios": ["nothing/*.json"], "configurations": [{"name": "a"}]})"),
            e + "/scenarios/0: the pattern 'nothing/*.json' matches no file");
  EXPECT_EQ(error_of(R"({"scenarios": [{"generator": "city"}], "configurations": [{"name": "a"}]})"),
            e + "/scenarios/0/generator: unknown generator 'city' (known: paper-no-obstacle, paper-random-circle, car-park)");
}

TEST_F(Runner, TheSchemasPlannerSectionIsTheSettingsTables) {
  std::ifstream in(std::filesystem::path(PARKSTACK_SOURCE_DIR) / "runner/experiment.schema.json");
  const auto schema = nlohmann::json::parse(in);
  const auto& configuration = schema["properties"]["configurations"]["items"]["properties"];
  EXPECT_EQ(configuration["planner"], nlohmann::json::parse(planner::planner_schema_json()))
      << "regenerate it: scripts/update-experiment-schema";
  const std::string scenario = (test::kScenarioRoot / "examples/garage.json").string();
  for (const planner::PlannerSetting& row : planner::planner_settings()) {
    // Each key loads with its default value, given with a planner that takes it.
    const planner::SettingValue v = row.get(planner::PlannerOptions{});
    nlohmann::json value;
    if (const double* d = std::get_if<double>(&v)) value = *d;
    else if (const bool* b = std::get_if<bool>(&v)) value = *b;
    else if (const std::string* name = std::get_if<std::string>(&v)) value = *name;
    std::string with;
    for (const std::string& name : planner::planner_names())
      if (with.empty() && planner::applies_to(row, *planner::parse_planner(name))) with = name;
    const std::string text = R"({"scenarios": [")" + scenario + R"("], "configurations": [{"name": "a", "planner": {"planner": ")" + with +
                             R"(", ")" + row.key + "\": " + value.dump() + "}}]}";
    EXPECT_EQ(error_of(text), "no error") << row.key;
  }
  for (const auto section : scenarios::kSettingsSections) EXPECT_TRUE(configuration.contains(std::string(section))) << section;
}

TEST(PaperExperiments, EachFileLoadsAndRunsAtASmallCount) {
  const auto folder = std::filesystem::path(PARKSTACK_SOURCE_DIR) / "experiments/paper";
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.path().extension() != ".json") continue;
    ++files;
    runner::Experiment e = runner::load_experiment(entry.path());
    EXPECT_GE(e.runs, 3) << entry.path();
    e.runs = 2;
    const std::size_t cells = e.scenarios.size() * e.configurations.size();
    const runner::Matrix m(e, [](stack::RunConfig& c) {
      c.planner.max_iterations = 200;  // iteration budgets: the same runs on any machine
      c.planner.time_budget_s = 300.0;
    });
    ASSERT_EQ(m.runs().size(), 2 * cells) << entry.path();
    std::set<std::string> names;
    for (const auto& c : e.configurations) names.insert(c.name);
    EXPECT_EQ(names.size(), e.configurations.size());
    std::vector<runner::RunRecord> records;
    runner::run_all(m, m.runs(), 1, [&](const runner::RunRecord& r) { records.push_back(r); });
    ASSERT_EQ(records.size(), 2 * cells);
    for (const auto& r : records) {
      EXPECT_TRUE(r.seed == e.first_seed || r.seed == e.first_seed + 1) << r.seed;
      EXPECT_LE(r.iterations, 200) << r.configuration;
      EXPECT_NE(r.status, "crash") << r.reasons.front();
    }
  }
  EXPECT_EQ(files, 7);
}

// "quality": true is the preset, under the configuration's other keys wherever
// they are written; a run-mode experiment plans as `parkstack run` does (the quality
// mode by default), and its runs are reproduced with --paper-mode where it says "quality": false.
TEST_F(Runner, TheQualityKeyIsThePresetUnderTheOtherKeys) {
  planner::PlannerOptions preset;
  planner::apply_quality_mode(preset);
  stack::RunConfig config;
  runner::apply_configuration(
      runner::parse_configuration(R"({"planner": {"polish_tries": 10, "quality": true}})", "t.json"), config);
  EXPECT_EQ(config.planner.refine_iterations, preset.refine_iterations);
  EXPECT_EQ(config.planner.arrt, preset.arrt);
  EXPECT_EQ(config.planner.polish_tries, 10);
  const auto error = [](const std::string& text) -> std::string {
    try {
      stack::RunConfig c;
      runner::apply_configuration(runner::parse_configuration(text, "t.json"), c);
    } catch (const core::InputError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_EQ(error(R"({"planner": {"quality": 1}})"), "t.json: /planner/quality: must be true or false");
  EXPECT_EQ(error(R"({"planner": {"planner": "hybrid-astar", "quality": true}})"),
            "t.json: /planner/quality: applies to planner arrt only, not hybrid-astar");

  const std::string scenario = (test::kScenarioRoot / "examples/garage.json").string();
  const auto f = file("e.json", R"({"mode": "run", "runs": 1, "scenarios": [")" + scenario +
                                    R"("], "configurations": [{"name": "default"}, {"name": "quality", "planner": {"quality": true}},)"
                                    R"({"name": "paper", "planner": {"quality": false}}]})");
  const runner::Matrix m(runner::load_experiment(f));
  ASSERT_EQ(m.runs().size(), 3u);
  EXPECT_EQ(m.reproduce_command(m.runs()[0]), "parkstack run " + scenario + " --seed 1");
  EXPECT_EQ(m.reproduce_command(m.runs()[1]), "parkstack run " + scenario + " --quality --seed 1");
  EXPECT_EQ(m.reproduce_command(m.runs()[2]), "parkstack run " + scenario + " --paper-mode --seed 1");
  // The default and "quality": true plan alike, by the closed loop's budget.
  const stack::RunConfig by_default = m.setup(m.runs()[0]).config, asked = m.setup(m.runs()[1]).config;
  EXPECT_EQ(by_default.planner.refine_iterations, preset.refine_iterations);
  EXPECT_EQ(by_default.planner.arrt, asked.planner.arrt);
  EXPECT_EQ(by_default.planner.max_iterations, planner::closed_loop_iterations(planner::PlannerKind::arrt));
  EXPECT_EQ(by_default.planner.time_budget_s, planner::kClosedLoopWallClockCapS);
  EXPECT_EQ(m.setup(m.runs()[2]).config.planner.refine_iterations, 0);
}

TEST_F(Runner, KeysAreStableAndShardsPartitionTheRuns) {
  const std::string scenario = (test::kScenarioRoot / "examples/garage.json").string();
  const auto f = file("e.json", R"({"runs": 5, "first_seed": 7, "scenarios": [")" + scenario +
                                    R"(", {"generator": "paper-random-circle"}], "configurations": [{"name": "a"}, {"name": "b", "planner": {"opt": "none"}}]})");
  const runner::Matrix m1(runner::load_experiment(f)), m2(runner::load_experiment(f));
  ASSERT_EQ(m1.runs().size(), 20u);
  std::set<std::string> keys;
  for (std::size_t i = 0; i < m1.runs().size(); ++i) {
    EXPECT_EQ(m1.runs()[i].key(), m2.runs()[i].key());
    keys.insert(m1.runs()[i].key());
  }
  EXPECT_EQ(keys.size(), 20u);  // configurations differ in hash, generated scenarios in SHA-256
  std::set<std::string> union_of_shards;
  for (int k = 1; k <= 3; ++k)
    for (const auto& r : runner::shard(m1.runs(), k, 3)) EXPECT_TRUE(union_of_shards.insert(r.key()).second);
  EXPECT_EQ(union_of_shards, keys);
  EXPECT_EQ(m1.runs().front().seed, 7u);
}

}  // namespace

// `--quality` and the quality mode measured in docs/planner.md are one: the preset
// (planner::apply_quality_mode) is what experiments/planner/quality.json's
// arrt_quality_polish_goal_tree configures, but for the reverse factor and the long
// reverse penalty, measured after it (docs/closed_loop.md): 2 and 8 in the preset,
// 1 and 0 (the defaults) there.
TEST(QualityExperiment, ItsQualityModeIsThePresetOfQuality) {
  const runner::Experiment e =
      runner::load_experiment(std::filesystem::path(PARKSTACK_SOURCE_DIR) / "experiments/planner/quality.json");
  const auto it = std::find_if(e.configurations.begin(), e.configurations.end(),
                               [](const runner::Configuration& c) { return c.name == "arrt_quality_polish_goal_tree"; });
  ASSERT_NE(it, e.configurations.end());
  stack::RunConfig measured;
  runner::apply_configuration(*it, measured);
  planner::PlannerOptions preset;
  planner::apply_quality_mode(preset);
  const planner::PlannerOptions& m = measured.planner;
  EXPECT_EQ(m.planner, preset.planner);
  EXPECT_EQ(m.time_budget_s, preset.time_budget_s);
  EXPECT_EQ(m.refine_iterations, preset.refine_iterations);
  EXPECT_EQ(m.cusp_penalty_m, preset.cusp_penalty_m);
  EXPECT_EQ(m.reverse_factor, 1.0);
  EXPECT_EQ(preset.reverse_factor, 2.0);
  EXPECT_EQ(m.long_reverse_penalty, 0.0);  // and the forward approach, after both
  EXPECT_EQ(preset.long_reverse_penalty, 8.0);
  EXPECT_EQ(m.long_reverse_m, preset.long_reverse_m);
  EXPECT_EQ(m.hybrid_refine_expansions, preset.hybrid_refine_expansions);
  EXPECT_EQ(m.polish_tries, preset.polish_tries);
  EXPECT_EQ(m.arrt, preset.arrt);
  EXPECT_EQ(m.hybrid, preset.hybrid);
}
