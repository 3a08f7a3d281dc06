#pragma once
// The report of an experiment's results file (DIR/index.html, drawn by
// bench/report.py): the summary, the histograms and percentiles, and the worst
// closed-loop runs, each re-run in process through the experiment's matrix with
// a run report of its own (`parkstack bench ... --report DIR`, `bench report`).
#include <cstddef>
#include <string>

#include "parkstack/report/run_pictures.hpp"
#include "parkstack/runner/matrix.hpp"

namespace parkstack::report {

struct ExperimentReportOptions {
  std::size_t worst_runs = 3;  // re-run with their own reports: the failures, else the costliest
  MediaOptions media{render::Backend::osmesa, 960, 540, 10.0, 4.0, false};
};

/// Writes DIR: summary.json / .csv, worst.json, runs/NAME/report for each worst run
/// `matrix` holds (nullptr, or a run it does not hold: listed with its command, not
/// re-run), and index.html. Throws core::EnvironmentError when a script fails.
void write_experiment_report(const std::string& results_file, const std::string& dir, const runner::Matrix* matrix,
                             const ExperimentReportOptions& options = {});

}  // namespace parkstack::report
