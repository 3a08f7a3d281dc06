#pragma once
// What a set of runs says, per scenario x configuration: found %, closed-loop
// pass % with a 95% Wilson interval, time to the first path and cost
// percentiles (nearest rank), and the 95th percentile of cost after / before
// optimisation. As text, CSV and JSON; and as JUnit XML and OMPL's benchmark log.
#include <optional>
#include <string>
#include <vector>

#include "parkstack/runner/results.hpp"

namespace parkstack::runner {

struct Cell {
  std::string scenario, configuration, mode;
  int runs = 0, found = 0, crashed = 0;
  std::optional<int> passed;                  // mode run
  std::optional<double> pass_low, pass_high;  // 95% Wilson interval of the pass rate
  std::optional<double> time_median_s, time_p95_s, time_max_s;
  std::optional<double> cost_median_m, cost_p95_m;
  std::optional<double> ratio_p95;            // cost after / before optimisation, per run
  // Per metric of sim/manoeuvre.hpp's table, in its order: the median over the driven runs (none when none drove).
  std::vector<std::pair<std::string, std::optional<double>>> manoeuvre_median;
};

/// Nearest rank: the smallest value with at least q of the sample at or below it.
std::optional<double> percentile(std::vector<double> values, double q);
/// The 95% Wilson score interval of k successes in n trials.
std::pair<double, double> wilson_interval(int k, int n);

/// Cells sorted by scenario, then configuration.
std::vector<Cell> summarize(const std::vector<RunRecord>& records);
std::string summary_text(const std::vector<Cell>& cells);
std::string summary_csv(const std::vector<Cell>& cells);
std::string summary_json(const std::vector<Cell>& cells);

/// JUnit XML: a testcase per cell; a failure per failed closed-loop run (its
/// seed, reasons and the command that reproduces it), an error per crash.
std::string junit_xml(const std::string& suite, const std::vector<RunRecord>& records);

/// OMPL's benchmark log (ompl_benchmark_statistics.py reads it into the
/// database Planner Arena plots) for the runs of one scenario: one "planner"
/// per configuration.
std::string ompl_log(const std::string& experiment, const std::string& scenario, const std::vector<RunRecord>& records,
                     double total_time_s);

}  // namespace parkstack::runner
