#include "parkstack/report/experiment_report.hpp"

#include <cstdlib>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "parkstack/core/error.hpp"
#include "parkstack/report/run_report.hpp"
#include "parkstack/report/scripts.hpp"
#include "parkstack/runner/resume.hpp"
#include "parkstack/runner/summary.hpp"
#include "parkstack/stack/files.hpp"
#include "parkstack/stack/provenance.hpp"
#include "parkstack/stack/run.hpp"

namespace parkstack::report {

namespace fs = std::filesystem;

namespace {

// The run again, in this process, as the matrix made it, with its report in dir.
void rerun_with_report(const runner::Matrix& matrix, const runner::PlannedRun& run, const fs::path& dir, const MediaOptions& media) {
  stack::Setup setup = matrix.setup(run);
  setup.config.planner.record_tree = true;  // the report draws it
  // A generated scenario is identified by its own text, as the matrix keys it.
  stack::Provenance provenance = setup.file.empty()
                                     ? stack::collect_provenance(stack::FileIdentity{setup.scenario.name + " (generated)", run.scenario_sha256})
                                     : stack::collect_provenance(setup.file);
  provenance.command_line = matrix.reproduce_command(run) + " --report " + (dir / "report").string();
  const stack::RunResult result = stack::run(setup.scenario, setup.config);
  provenance.wall_time_s = result.wall_time_s;
  const RunFiles files = run_files(result, setup.config, setup.scenario, provenance);
  const stack::PlanFile none;
  write_report({setup.scenario, result, none}, {provenance, setup.config, files}, (dir / "report").string(), media);
}

}  // namespace

void write_experiment_report(const std::string& results_file, const std::string& dir, const runner::Matrix* matrix,
                             const ExperimentReportOptions& options) {
  if (!fs::exists(results_file)) throw core::InputError(results_file, "", "no such file");
  const std::vector<runner::RunRecord> records = runner::read_results(results_file, /*repair=*/false);
  stack::make_dir(fs::path(dir) / "runs");
  const auto cells = runner::summarize(records);
  stack::write_text(fs::path(dir) / "summary.json", runner::summary_json(cells));
  stack::write_text(fs::path(dir) / "summary.csv", runner::summary_csv(cells));
  nlohmann::json links = nlohmann::json::array();
  for (const runner::RunRecord& r : runner::worst_runs(records, options.worst_runs)) {
    const std::string name = r.scenario + "_" + r.configuration + "_" + std::to_string(r.seed);
    const std::optional<runner::PlannedRun> run = matrix ? matrix->find(r.key()) : std::nullopt;
    nlohmann::json link = {{"name", name}, {"command", r.command}, {"pass", r.pass.value_or(false)},
                           {"reason", r.reasons.empty() ? "" : r.reasons.front()}};
    if (run) {
      rerun_with_report(*matrix, *run, stack::make_dir(fs::path(dir) / "runs" / name), options.media);
      link["href"] = "runs/" + name + "/report/index.html";
    }
    links.push_back(link);
  }
  stack::write_text(fs::path(dir) / "worst.json", links.dump(1));
  // $PARKSTACK_REPORT_SCRIPT, else the shipped bench/report.py.
  const char* script = std::getenv("PARKSTACK_REPORT_SCRIPT");
  run_script(script ? script : shipped_script("report.py", PARKSTACK_REPORT_SCRIPT), {results_file, dir}, "bench report");
}

}  // namespace parkstack::report
