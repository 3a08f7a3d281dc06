// `parkstack bench SCENARIO... | EXPERIMENT.json [flags]`: the experiment
// runner (runner/README.md); `bench merge OUT IN...`; `bench report RESULTS [EXPERIMENT] -o DIR`.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "flag_checks.hpp"
#include "help_text.hpp"
#include "plan_options.hpp"
#include "run_flags.hpp"
#include "parkstack/core/error.hpp"
#include "parkstack/runner/experiment.hpp"
#include "parkstack/runner/matrix.hpp"
#include "parkstack/runner/pool.hpp"
#include "parkstack/report/experiment_report.hpp"
#include "parkstack/runner/progress.hpp"
#include "parkstack/runner/resume.hpp"
#include "parkstack/runner/summary.hpp"
#include "parkstack/scenarios/load.hpp"
#include "parkstack/stack/files.hpp"

namespace parkstack::app {

namespace {

struct BenchOptions {
  std::vector<std::string> inputs;
  std::string mode = "plan", results, shard, junit, ompl_log, summary_csv, summary_json, name, report;
  std::vector<std::string> only;            // configurations to keep, by name
  std::vector<std::string> only_scenarios;  // scenarios to keep, by name
  int runs = 100;
  std::uint64_t first_seed = 1;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool quiet = false, require_found = false;
  const CLI::Option *runs_option = nullptr, *first_seed_option = nullptr, *mode_option = nullptr;
  PlanFlags plan_flags;
  RunFlags run_flags;
};

bool is_experiment_file(const std::string& file) {
  if (!file.ends_with(".json")) return false;
  try {
    const auto j = nlohmann::json::parse(scenarios::read_text_file(file));
    return j.is_object() && j.contains("configurations");
  } catch (const nlohmann::json::exception&) {
    return false;  // the scenario loader will say what is wrong with it
  }
}

std::pair<int, int> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  const bool digits = slash != std::string::npos && slash > 0 && slash + 1 < text.size() && slash < 9 &&
                      text.size() - slash < 10 && text.find_first_not_of("0123456789/") == std::string::npos &&
                      text.find('/', slash + 1) == std::string::npos;
  if (digits) {
    const int k = std::stoi(text.substr(0, slash)), n = std::stoi(text.substr(slash + 1));
    if (n >= 1 && k >= 1 && k <= n) return {k, n};
  }
  throw core::InputError("command line", "--shard", "must be K/N with 1 <= K <= N, got '" + text + "'");
}

// The items of `all` named in `wanted`, in the order asked for (--only, --scenarios).
template <class Named>
std::vector<Named> keep_named(const std::vector<Named>& all, const std::vector<std::string>& wanted, const std::string& flag,
                              const std::string& what) {
  std::vector<Named> kept;
  for (const auto& want : wanted) {
    const auto it = std::find_if(all.begin(), all.end(), [&](const Named& item) { return item.name == want; });
    if (it == all.end()) throw core::InputError("command line", flag, "no " + what + " is named '" + want + "'");
    kept.push_back(*it);
  }
  return kept;
}

// The planner --name a bench without an experiment file gets: the --planner given, else the default's.
std::string planner_name(const PlanFlags& flags) {
  for (const planner::GivenSetting& g : flags.given())
    if (g.key == "planner") return std::get<std::string>(g.value);
  return planner::to_string(planner::PlannerOptions{}.planner);
}

// A flag that does not fit the configuration it is laid over fails as the flag's error,
// not as one of the experiment file's.
void check_flags_over(const runner::Configuration& c, const std::vector<planner::GivenSetting>& flags, runner::Mode mode) {
  stack::RunConfig config;
  runner::apply_configuration(c, config, mode);
  planner::SettingsRequest request;
  request.given = flags;
  if (const planner::SettingProblem p = planner::apply_settings(config.planner, request, "--planner"))
    throw core::InputError("command line", flag_of(p.key), p.problem);
}

runner::Experiment experiment_of(const BenchOptions& o) {
  const bool from_file = o.inputs.size() == 1 && is_experiment_file(o.inputs[0]);
  runner::Experiment e;
  if (from_file) {
    e = runner::load_experiment(o.inputs[0]);
  } else {
    e.scenarios = runner::scenario_sources(o.inputs, "", "command line");
    for (const auto& s : e.scenarios)
      if (!s.file.empty()) (void)scenarios::load(s.file);  // a bad scenario fails before any run
    runner::Configuration c;
    c.name = o.name.empty() ? planner_name(o.plan_flags) : o.name;
    c.where = "command line";
    e.configurations = {c};
    e.name = "bench";
  }
  // The command line's values win over the file's; without a file they are the experiment.
  if (!from_file || o.runs_option->count() > 0) e.runs = o.runs;
  if (!from_file || o.first_seed_option->count() > 0) e.first_seed = o.first_seed;
  if (!from_file || o.mode_option->count() > 0) e.mode = o.mode == "run" ? runner::Mode::run : runner::Mode::plan;
  if (!o.name.empty()) e.name = o.name;
  if (!o.only.empty()) e.configurations = keep_named(e.configurations, o.only, "--only", "configuration");
  if (!o.only_scenarios.empty()) e.scenarios = keep_named(e.scenarios, o.only_scenarios, "--scenarios", "scenario");
  // The command line's settings are the last layer of every configuration: the mode's rule
  // then sees the planner they end with, and each run's reproduce command carries them.
  const std::vector<planner::GivenSetting> planner_flags = o.plan_flags.given();
  const std::vector<scenarios::Setting> run_flags = o.run_flags.given();
  stack::RunConfig probe;
  apply_run_flags(o.run_flags, probe);  // a value out of range fails as the flag's error
  for (runner::Configuration& c : e.configurations) {
    check_flags_over(c, planner_flags, e.mode);
    c.planner.insert(c.planner.end(), planner_flags.begin(), planner_flags.end());
    c.settings.insert(c.settings.end(), run_flags.begin(), run_flags.end());
  }
  return e;
}

void write_file(const std::string& file, const std::string& text) {
  if (!file.empty()) stack::write_text(file, text);
}

int bench(const BenchOptions& o) {
  const runner::Experiment experiment = experiment_of(o);
  const runner::Matrix matrix(experiment);
  std::vector<runner::PlannedRun> runs = matrix.runs();
  if (!o.shard.empty()) {
    const auto [k, n] = parse_shard(o.shard);
    runs = runner::shard(runs, k, n);
  }
  // Resume: what the results file holds is done; a torn last line is cut off and redone.
  runner::Resume resumed = runner::resume(runs, o.results);
  std::vector<runner::RunRecord>& records = resumed.done;
  const std::vector<runner::PlannedRun>& pending = resumed.pending;

  std::unique_ptr<runner::ResultsAppender> appender;
  if (!o.results.empty()) appender = std::make_unique<runner::ResultsAppender>(o.results);
  runner::Progress progress(pending.size(), records.size(), o.quiet);
  const auto start = std::chrono::steady_clock::now();
  runner::run_all(matrix, pending, o.jobs, [&](const runner::RunRecord& r) {
    if (appender) appender->append(r);
    progress.add(r);
    records.push_back(r);
  });
  progress.finish();
  const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const auto cells = runner::summarize(records);
  std::cout << runner::summary_text(cells);
  write_file(o.summary_csv, runner::summary_csv(cells));
  write_file(o.summary_json, runner::summary_json(cells));
  write_file(o.junit, runner::junit_xml(experiment.name, records));
  if (!o.ompl_log.empty()) {
    // One OMPL experiment a scenario: FILE, or FILE with the scenario's name before its extension.
    std::set<std::string> names;
    for (const auto& r : records) names.insert(r.scenario);
    for (const auto& name : names) {
      std::filesystem::path file = o.ompl_log;
      if (names.size() > 1) file.replace_filename(file.stem().string() + "." + name + file.extension().string());
      stack::write_text(file, runner::ompl_log(experiment.name, name, records, total_s));
    }
  }
  if (!o.report.empty()) {
    // The report reads a results file: --results, else the records written beside it.
    std::string results = o.results;
    if (results.empty()) {
      results = (stack::make_dir(o.report) / "results.jsonl").string();
      runner::write_results(results, runner::sorted_unique(records));
    }
    report::write_experiment_report(results, o.report, &matrix);
    std::cout << o.report << "/index.html: the report of " << records.size() << " runs\n";
  }
  bool failed = false, missing = false;
  for (const auto& r : records) {
    failed = failed || r.status == "crash" || (r.pass && !*r.pass);
    missing = missing || !r.found();
  }
  return failed || (o.require_found && missing) ? exit_code::failure : exit_code::ok;
}

int merge(const std::string& out, const std::vector<std::string>& inputs) {
  std::vector<runner::RunRecord> all;
  for (const auto& in : inputs) {
    if (!std::filesystem::exists(in)) throw core::InputError(in, "", "no such file");
    for (auto& r : runner::read_results(in, /*repair=*/false)) all.push_back(std::move(r));
  }
  const std::size_t total = all.size();
  const auto merged = runner::sorted_unique(std::move(all));
  runner::write_results(out, merged);
  std::cout << out << ": " << merged.size() << " runs from " << inputs.size() << " files (" << total - merged.size()
            << " duplicates dropped)\n";
  return exit_code::ok;
}

int report(const std::string& results, const std::string& dir, const std::string& experiment_file) {
  if (!std::filesystem::exists(results)) throw core::InputError(results, "", "no such file");
  const std::size_t runs = runner::read_results(results, /*repair=*/false).size();
  if (runs == 0) throw core::InputError(results, "", "holds no runs");
  // With the experiment, the worst runs are run again in process through its matrix.
  std::optional<runner::Matrix> matrix;
  if (!experiment_file.empty()) matrix.emplace(runner::load_experiment(experiment_file));
  report::write_experiment_report(results, dir, matrix ? &*matrix : nullptr);
  std::cout << dir << "/index.html: the report of " << runs << " runs\n";
  return exit_code::ok;
}

}  // namespace

Action add_bench(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  app.add_option("inputs", o->inputs, "Scenario files, globs or generators (paper-random-circle), or one experiment file");
  o->mode_option = app.add_option("--mode", o->mode, with_default("plan: the planner alone; run: plan, check and drive in closed loop, as `parkstack run`", "", "plan"))
                       ->check(name_check({"plan", "run"}));
  o->runs_option = app.add_option("--runs", o->runs, with_default("Seeds per scenario and configuration (overrides the file's)", "", "100"))
                       ->check(CLI::Range(1, 10'000'000));
  o->first_seed_option = app.add_option("--first-seed", o->first_seed, with_default("Seed of the first run; run i uses first_seed + i", "", "1"))->check(seed_check());
  app.add_option("--results", o->results, "Append one JSON line per run here->group(kOutputsGroup); run again to resume")->check(extension_check(".jsonl"));
  app.add_option("--jobs", o->jobs, with_default("Worker processes", "", "the number of cores"))->check(CLI::Range(1, 1024));
  app.add_option("--shard", o->shard, "Take shard K of N of the runs (K/N), for a cluster");
  app.add_option("--junit", o->junit, "Write JUnit XML: a testcase per scenario x configuration")->check(extension_check(".xml"))->group(kOutputsGroup);
  app.add_option("--ompl-log", o->ompl_log, "Write OMPL's benchmark log (one file per scenario)")->group(kOutputsGroup);
  app.add_option("--summary-csv", o->summary_csv, "Write the summary table as CSV")->check(extension_check(".csv"))->group(kOutputsGroup);
  app.add_option("--summary-json", o->summary_json, "Write the summary table as JSON")->check(extension_check(".json"))->group(kOutputsGroup);
  app.add_option("--report", o->report, "Write an HTML report here: summary, histograms, and the worst closed-loop runs run again with their reports")
      ->group(kOutputsGroup);
  app.add_option("--name", o->name, "Name of the experiment (and of the configuration given by flags)");
  app.add_option("--only", o->only, "Run only these configurations of the experiment file (names, comma-separated)")->delimiter(',');
  app.add_option("--scenarios", o->only_scenarios, "Run only these scenarios of the experiment file (names, comma-separated)")
      ->delimiter(',');
  app.add_flag("--quiet", o->quiet, "No progress on stderr");
  app.add_flag("--require-found", o->require_found, "Exit 1 when any run found no path (mode plan)");
  // One seed option: a --seed would be overridden by every run's own seed.
  app.add_option("--seed", "Not used by bench: runs use --first-seed S, S + 1, ...")
      ->check(CLI::Validator([](std::string&) { return std::string("bench runs seeds S, S + 1, ...: give --first-seed S"); }, ""));
  add_plan_flags(app, o->plan_flags, /*with_seed=*/false, PlanCommand::bench);
  add_run_flags(app, o->run_flags);

  auto merge_out = std::make_shared<std::string>();
  auto merge_in = std::make_shared<std::vector<std::string>>();
  CLI::App* m = app.add_subcommand("merge", "Merge results files (shards) into one, sorted by key, one line per run");
  m->add_option("out", *merge_out, "The merged results file")->required();
  m->add_option("inputs", *merge_in, "Results files")->required();
  auto report_in = std::make_shared<std::string>();
  auto report_dir = std::make_shared<std::string>();
  auto report_experiment = std::make_shared<std::string>();
  CLI::App* r = app.add_subcommand("report", "An HTML report of a results file: summary, histograms, the worst runs");
  r->add_option("results", *report_in, "A results file")->required();
  r->add_option("experiment", *report_experiment,
                "The experiment file that made it: its worst runs are run again, each with its report (without: listed)");
  r->add_option("-o,--output", *report_dir, "The report's folder")->required();

  return [o, m, r, merge_out, merge_in, report_in, report_dir, report_experiment] {
    if (m->parsed()) return merge(*merge_out, *merge_in);
    if (r->parsed()) return report(*report_in, *report_dir, *report_experiment);
    if (o->inputs.empty()) throw core::InputError("command line", "bench", "give scenario files, generators or an experiment file");
    return bench(*o);
  };
}

}  // namespace parkstack::app
