// The experiment runner through the binary: a 2 x 2 x 10 matrix run with one
// and two workers, in three shards merged, killed and resumed; its JUnit read
// by Python's XML parser and its OMPL log by OMPL's own benchmark script.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "run_cli.hpp"
#include "test_support.hpp"

using namespace parkstack;
using nlohmann::json;

namespace {

class Bench : public ::testing::Test {
 protected:
  std::filesystem::path dir = std::filesystem::temp_directory_path() / ("parkstack_bench_" + std::to_string(::getpid()));
  void SetUp() override { std::filesystem::create_directories(dir); }
  void TearDown() override { std::filesystem::remove_all(dir); }
  std::string path(const std::string& name) const { return (dir / name).string(); }

  // Two scenarios x two configurations x 10 seeds, closed loop, iteration budgets.
  std::string experiment(const std::string& extra_configuration = "") {
    const std::string text = R"({"name": "small", "mode": "run", "runs": 10, "scenarios": [")" +
                             (test::kScenarioRoot / "examples/garage.json").string() + R"(", ")" +
                             (test::kScenarioRoot / "examples/perpendicular_reverse.json").string() + R"("],
      "configurations": [
        {"name": "dijkstra", "planner": {"quality": false, "max_iterations": 20000, "time_budget_s": 300}},
        {"name": "none", "planner": {"quality": false, "opt": "none", "max_iterations": 20000, "time_budget_s": 300}})" +
                             extra_configuration + "]}";
    std::ofstream(dir / "small.json") << text;
    return path("small.json");
  }
};

// The lines of a results file, sorted, without the fields that measure time.
std::vector<std::string> content(const std::string& file) {
  std::vector<std::string> out;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    json j = json::parse(line);
    for (const char* timing : {"time_to_first_path_s", "wall_time_s", "planner_time_s"}) j.erase(timing);
    out.push_back(j.dump());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::set<std::string> keys(const std::string& file) {
  std::set<std::string> out;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) out.insert(json::parse(line)["key"].get<std::string>());
  return out;
}

std::vector<std::string> lines_of(const std::string& file) {
  std::ifstream in(file);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

int line_count_of(const std::string& file) { return static_cast<int>(lines_of(file).size()); }

TEST_F(Bench, JobsShardsMergeAndResumeGiveTheSameResults) {
  const std::string e = experiment();
  const CliResult one = run_cli("bench " + e + " --jobs 1 --quiet --results " + path("one.jsonl"));
  ASSERT_EQ(one.exit_code, 0) << one.out << one.err;
  ASSERT_EQ(line_count_of(path("one.jsonl")), 40);
  EXPECT_EQ(keys(path("one.jsonl")).size(), 40u);
  EXPECT_NE(one.out.find("garage                   dijkstra                    10   100.0 100.0 [72.2, 100.0]"), std::string::npos)
      << one.out;

  ASSERT_EQ(run_cli("bench " + e + " --jobs 2 --quiet --results " + path("two.jsonl")).exit_code, 0);
  EXPECT_EQ(content(path("two.jsonl")), content(path("one.jsonl")));

  for (int k = 1; k <= 3; ++k)
    ASSERT_EQ(run_cli("bench " + e + " --jobs 2 --quiet --shard " + std::to_string(k) + "/3 --results " +
                      path("shard" + std::to_string(k) + ".jsonl")).exit_code, 0);
  const CliResult merged = run_cli("bench merge " + path("merged.jsonl") + " " + path("shard1.jsonl") + " " +
                                   path("shard2.jsonl") + " " + path("shard3.jsonl"));
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_EQ(content(path("merged.jsonl")), content(path("one.jsonl")));
  EXPECT_LT(line_count_of(path("shard1.jsonl")), 40);

  // Killed half-way with SIGKILL, then a torn line as a power loss leaves it; resumed.
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl(PARKSTACK_BINARY, PARKSTACK_BINARY, "bench", e.c_str(), "--jobs", "2", "--quiet", "--results",
            path("killed.jsonl").c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (line_count_of(path("killed.jsonl")) < 8 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it could be killed";
  const int before = line_count_of(path("killed.jsonl"));
  EXPECT_LT(before, 40);
  std::ofstream(path("killed.jsonl"), std::ios::app) << R"({"key": "torn)";
  const CliResult resumed = run_cli("bench " + e + " --jobs 2 --results " + path("killed.jsonl"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("runs already in the results file, resuming"), std::string::npos) << resumed.err;
  EXPECT_NE(resumed.err.find("/" + std::to_string(40 - before) + " runs, "), std::string::npos) << resumed.err;  // progress
  EXPECT_NE(resumed.err.find(" runs/s, ETA "), std::string::npos) << resumed.err;
  EXPECT_EQ(line_count_of(path("killed.jsonl")), 40);
  EXPECT_EQ(keys(path("killed.jsonl")).size(), 40u);
  EXPECT_EQ(content(path("killed.jsonl")), content(path("one.jsonl")));
  // Nothing left to do: a third run adds nothing.
  ASSERT_EQ(run_cli("bench " + e + " --quiet --results " + path("killed.jsonl")).exit_code, 0);
  EXPECT_EQ(line_count_of(path("killed.jsonl")), 40);
}

TEST_F(Bench, JUnitListsTheFailuresOfAConfigurationMadeToFail) {
  const std::string e = experiment(R"(, {"name": "starved", "planner": {"quality": false, "max_iterations": 1}})");
  const CliResult r = run_cli("bench " + e + " --runs 3 --quiet --junit " + path("junit.xml"));
  EXPECT_EQ(r.exit_code, 1) << "a closed-loop failure fails the bench";
  // An independent parser: Python's.
  const CliResult parsed = run_shell(
      "/usr/bin/python3 -c \"import xml.etree.ElementTree as E; s = E.parse('" + path("junit.xml") +
      "').getroot(); print(s.get('tests'), s.get('failures'), s.get('errors')); "
      "[print(c.get('classname'), c.get('name'), len(c.findall('failure'))) for c in s.findall('testcase')]; "
      "print(s.find(\\\"testcase[@name='starved']/failure\\\").text)\"");
  ASSERT_EQ(parsed.exit_code, 0) << parsed.err;
  EXPECT_EQ(parsed.out.substr(0, parsed.out.find('\n')), "6 2 0");
  EXPECT_NE(parsed.out.find("small.garage starved 3"), std::string::npos) << parsed.out;
  EXPECT_NE(parsed.out.find("small.garage dijkstra 0"), std::string::npos) << parsed.out;
  EXPECT_NE(parsed.out.find("no path: no path within 1 iterations"), std::string::npos) << parsed.out;
  EXPECT_NE(parsed.out.find("reproduce: parkstack run "), std::string::npos) << parsed.out;
  // `run` plans in the quality mode by default; these runs say "quality": false.
  EXPECT_NE(parsed.out.find("--iterations 1 --paper-mode --seed 1"), std::string::npos) << parsed.out;
}

TEST_F(Bench, TheOmplLogLoadsIntoOmplsDatabase) {
  const std::string e = experiment();
  ASSERT_EQ(run_cli("bench " + e + " --runs 4 --quiet --results " + path("r.jsonl") + " --ompl-log " + path("run.log")).exit_code, 0);
  const std::string tools = PARKSTACK_OMPL_TOOLS;
  ASSERT_TRUE(std::filesystem::exists(tools + "/benchmark_statistics.py")) << "configure with -DPARKSTACK_OMPL_TOOLS=<OMPL's tools>";
  const std::string log = path("run.garage.log");
  ASSERT_TRUE(std::filesystem::exists(log));
  const CliResult db = run_shell("cd " + dir.string() + " && /usr/bin/python3 " + tools + "/benchmark_statistics.py " + log +
                                 " -d " + path("b.db"));
  ASSERT_EQ(db.exit_code, 0) << db.out << db.err;
  const CliResult q = run_shell(
      "/usr/bin/python3 -c \"import sqlite3; c = sqlite3.connect('" + path("b.db") + "'); "
      "print(c.execute('select name, runcount from experiments').fetchall()); "
      "print(c.execute('select p.name, count(*), sum(r.solved), round(sum(r.best_cost), 6) from runs r join plannerConfigs p on "
      "r.plannerid = p.id group by p.name order by p.name').fetchall()); "
      "print(c.execute('select count(*) from runs where time > 0 and time_to_first_solution > 0').fetchall())\"");
  ASSERT_EQ(q.exit_code, 0) << q.err;
  // The same numbers from the results file.
  double cost[2] = {0, 0};
  std::ifstream in(path("r.jsonl"));
  for (std::string line; std::getline(in, line);) {
    const json j = json::parse(line);
    if (j["scenario"] == "garage") cost[j["configuration"] == "none"] += j["cost_m"].get<double>();
  }
  char expected[256];
  std::snprintf(expected, sizeof expected, "[('small.garage', 4)]\n[('dijkstra', 4, 4, %.6f), ('none', 4, 4, %.6f)]\n[(8,)]\n",
                cost[0], cost[1]);
  EXPECT_EQ(q.out, expected);
}

TEST_F(Bench, TheReportDrawsTheHistogramsAndLinksTheWorstRunsReports) {
  const std::string e = experiment(R"(, {"name": "starved", "planner": {"quality": false, "max_iterations": 1}})");
  ASSERT_EQ(run_cli("bench " + e + " --runs 2 --quiet --results " + path("r.jsonl")).exit_code, 1);
  const CliResult r = run_cli("bench report " + path("r.jsonl") + " " + e + " -o " + path("report"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string html = slurp(path("report/index.html"));
  EXPECT_NE(html.find("<td>garage</td><td>starved</td><td>2</td><td>0.0</td>"), std::string::npos) << html;
  // How the driven runs drove: the median drive time of garage's dijkstra runs, from the records.
  std::vector<double> drive_times;
  for (const auto& line : lines_of(path("r.jsonl"))) {
    const json rec = json::parse(line);
    if (rec["scenario"] == "garage" && rec["configuration"] == "dijkstra")
      drive_times.push_back(rec["manoeuvre"]["drive_time_s"].get<double>());
  }
  ASSERT_EQ(drive_times.size(), 2u);
  char median[32];
  std::snprintf(median, sizeof median, "%.1f", std::min(drive_times[0], drive_times[1]));  // nearest rank of two
  EXPECT_NE(html.find(std::string("<tr><td>garage</td><td>dijkstra</td><td>") + median + "</td>"), std::string::npos) << html;
  EXPECT_EQ(html.find("<tr><td>garage</td><td>starved</td><td>&ndash;</td>"), std::string::npos);  // nothing drove: no row
  for (const char* png : {"report/garage.png", "report/perpendicular_reverse.png"}) {
    const std::string bytes = slurp(path(png));
    ASSERT_GT(bytes.size(), 1000u) << png;
    EXPECT_EQ(bytes.substr(1, 3), "PNG") << png;
  }
  // The worst runs are the starved configuration's failures, each re-run with its own report.
  const json worst = json::parse(slurp(path("report/worst.json")));
  ASSERT_EQ(worst.size(), 3u);
  for (const auto& w : worst) {
    EXPECT_FALSE(w["pass"].get<bool>());
    EXPECT_NE(html.find(w["href"].get<std::string>()), std::string::npos);
    EXPECT_TRUE(std::filesystem::exists(path("report/" + w["href"].get<std::string>()))) << w.dump();
  }
  // Re-run in process through the experiment's matrix: the run's report holds the record's verdict.
  const std::string first = worst[0]["href"].get<std::string>();
  const json verdict = json::parse(slurp(path("report/" + first.substr(0, first.size() - std::string("index.html").size()) + "verdict.json")));
  EXPECT_FALSE(verdict["pass"].get<bool>());
  EXPECT_EQ(verdict["config"]["planner"]["max_iterations"], 1);
  // Without the experiment the worst runs are listed with their commands, not run again.
  ASSERT_EQ(run_cli("bench report " + path("r.jsonl") + " -o " + path("listed")).exit_code, 0);
  const json listed = json::parse(slurp(path("listed/worst.json")));
  ASSERT_EQ(listed.size(), 3u);
  EXPECT_FALSE(listed[0].contains("href"));
  EXPECT_NE(slurp(path("listed/index.html")).find("not run again"), std::string::npos);
}

TEST_F(Bench, ItsReportFlagWritesTheReportOfTheRunsItMade) {
  const std::string e = experiment(R"(, {"name": "starved", "planner": {"quality": false, "max_iterations": 1}})");
  const CliResult r = run_cli("bench " + e + " --runs 1 --only starved --quiet --report " + path("report"));
  ASSERT_EQ(r.exit_code, 1) << r.err;  // the starved runs fail
  EXPECT_EQ(line_count_of(path("report/results.jsonl")), 2);
  const json worst = json::parse(slurp(path("report/worst.json")));
  ASSERT_EQ(worst.size(), 2u);
  for (const auto& w : worst) EXPECT_TRUE(std::filesystem::exists(path("report/" + w["href"].get<std::string>()))) << w.dump();
}

// One set of defaults: `bench --mode run` with nothing said plans and drives as
// `run` does (the quality mode, the closed loop's counts): the same plan and verdict.
TEST_F(Bench, ARunModeBenchPlansAsRunDoes) {
  const std::string scenario = (test::kScenarioRoot / "examples/parallel_tight.json").string();
  ASSERT_EQ(run_cli("bench " + scenario + " --mode run --runs 1 --first-seed 3 --quiet --results " + path("r.jsonl")).exit_code, 0);
  ASSERT_EQ(run_cli("run " + scenario + " --seed 3 --out " + path("run")).exit_code, 0);
  const json bench = json::parse(slurp(path("r.jsonl")));
  const json plan = json::parse(slurp(path("run/plan.json")));
  const json verdict = json::parse(slurp(path("run/verdict.json")));
  EXPECT_EQ(bench["cost_m"].get<double>(), plan["cost_m"].get<double>());
  EXPECT_EQ(bench["iterations"].get<std::int64_t>(), plan["iterations"].get<std::int64_t>());
  EXPECT_EQ(plan["config"]["planner"]["refine_iterations"], 5000) << "the quality mode";
  EXPECT_EQ(bench["pass"], verdict["pass"]);
  EXPECT_EQ(bench["command"].get<std::string>(), "parkstack run " + scenario + " --seed 3");
}

// The command line's flags are the last layer of the configuration: the quality mode a run-mode
// bench defaults to follows the planner they end with, and the reproduce command carries every flag.
TEST_F(Bench, FlagsAreTheConfigurationsLastLayerAndTheReproduceCommandCarriesThem) {
  const std::string scenario = (test::kScenarioRoot / "examples/garage.json").string();
  const CliResult r = run_cli("bench " + scenario + " --mode run --planner hybrid-astar --runs 1 --quiet --cell-size 0.2 "
                              "--noise-position 0.01 --results " + path("h.jsonl"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json record = json::parse(slurp(path("h.jsonl")));
  EXPECT_EQ(record["configuration"], "hybrid-astar");
  EXPECT_EQ(record["command"].get<std::string>(),
            "parkstack run " + scenario + " --planner hybrid-astar --cell-size 0.2 --noise-position 0.01 --seed 1");
  // A flag that does not fit the configuration is the flag's error.
  const CliResult wrong = run_cli("bench " + scenario + " --planner hybrid-astar --goal-bias 0.5 --runs 1");
  EXPECT_EQ(wrong.exit_code, 2);
  EXPECT_EQ(wrong.err, "parkstack: command line: --goal-bias: applies to --planner arrt or portfolio only, not hybrid-astar\n");
}

TEST_F(Bench, FlagsAloneMakeOneConfigurationAndBadShardsAreErrors) {
  const std::string garage = (test::kScenarioRoot / "examples/garage.json").string();
  const CliResult r = run_cli("bench " + garage + " paper-no-obstacle --runs 3 --iterations 20000 --time-budget 300 --quiet "
                              "--results " + path("f.jsonl") + " --summary-csv " + path("s.csv") + " --summary-json " + path("s.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(line_count_of(path("f.jsonl")), 6);
  EXPECT_EQ(line_count_of(path("s.csv")), 3);  // header and two cells
  EXPECT_EQ(json::parse(slurp(path("s.json"))).size(), 2u);
  const CliResult shard = run_cli("bench " + garage + " --shard 4/3");
  EXPECT_EQ(shard.exit_code, 2);
  EXPECT_EQ(shard.err, "parkstack: command line: --shard: must be K/N with 1 <= K <= N, got '4/3'\n");
  const CliResult missing = run_cli("bench merge " + path("m.jsonl") + " " + path("nope.jsonl"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(missing.err, "parkstack: " + path("nope.jsonl") + ": (root): no such file\n");
}

// A subset run by --only and --scenarios has the keys of the full run's cell, so
// that it resumes into, and is resumed by, the full experiment's results file.
TEST_F(Bench, OnlyAndScenariosSelectCellsWithTheFullRunsKeys) {
  const std::string file = experiment();
  const std::string flags = " --mode plan --runs 3 --jobs 1 --quiet --results ";
  ASSERT_EQ(run_cli("bench " + file + flags + path("all.jsonl")).exit_code, 0);
  const CliResult subset = run_cli("bench " + file + flags + path("subset.jsonl") + " --only none --scenarios garage");
  ASSERT_EQ(subset.exit_code, 0) << subset.err;
  std::set<std::string> expected;
  std::ifstream in(path("all.jsonl"));
  for (std::string line; std::getline(in, line);) {
    const json j = json::parse(line);
    if (j["configuration"] == "none" && j["scenario"] == "garage") expected.insert(j["key"].get<std::string>());
  }
  EXPECT_EQ(expected.size(), 3u);
  EXPECT_EQ(keys(path("subset.jsonl")), expected);
  // Resuming the full run from the subset's file runs only the rest.
  std::filesystem::copy_file(path("subset.jsonl"), path("resumed.jsonl"));
  ASSERT_EQ(run_cli("bench " + file + flags + path("resumed.jsonl")).exit_code, 0);
  EXPECT_EQ(keys(path("resumed.jsonl")), keys(path("all.jsonl")));
  EXPECT_EQ(line_count_of(path("resumed.jsonl")), 12);

  const CliResult bad_configuration = run_cli("bench " + file + " --only nope");
  EXPECT_EQ(bad_configuration.exit_code, 2);
  EXPECT_EQ(bad_configuration.err, "parkstack: command line: --only: no configuration is named 'nope'\n");
  const CliResult bad_scenario = run_cli("bench " + file + " --scenarios garage,nope");
  EXPECT_EQ(bad_scenario.exit_code, 2);
  EXPECT_EQ(bad_scenario.err, "parkstack: command line: --scenarios: no scenario is named 'nope'\n");
}

}  // namespace
