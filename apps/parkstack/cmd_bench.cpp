// `parkstack bench FILE... --runs N [opts] [--csv FILE]`: the paper's Monte
// Carlo experiment. Each run plans with seed first_seed + i; prints success
// rate and percentiles of the time to the first path and of the cost.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <vector>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "plan_options.hpp"
#include "parkstack/core/error.hpp"
#include "parkstack/stack/setup.hpp"

namespace parkstack::app {

namespace {
double percentile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  // Nearest rank: the smallest value with at least q of the sample at or below it.
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[std::clamp<std::size_t>(rank, 1, v.size()) - 1];
}

std::string or_empty(const std::optional<double>& v) { return v ? std::to_string(*v) : ""; }
}  // namespace

Action add_bench(CLI::App& app) {
  struct Options {
    std::vector<std::string> files;
    int runs = 100;
    std::uint64_t first_seed = 1;
    std::string csv;
    PlanFlags flags;
  };
  auto o = std::make_shared<Options>();
  app.add_option("files", o->files, "Scenario files")->required();
  app.add_option("--runs", o->runs, "Runs per scenario")->check(CLI::PositiveNumber);
  app.add_option("--first-seed", o->first_seed, "Seed of the first run; run i uses first_seed + i");
  app.add_option("--csv", o->csv, "Write one row per run here");
  // One seed option: a --seed would be overridden by every run's own seed.
  app.add_option("--seed", "Not used by bench: runs use --first-seed S, S + 1, ...")
      ->check(CLI::Validator([](std::string&) { return std::string("bench runs seeds S, S + 1, ...: give --first-seed S"); }, ""));
  add_plan_flags(app, o->flags, /*with_seed=*/false);
  return [o] {
    std::ofstream csv;
    if (!o->csv.empty()) {
      csv.open(o->csv);
      if (!csv) throw core::InputError(o->csv, "", "cannot be written");
      csv << "scenario,planner,nn,opt,seed,status,time_to_first_path_s,cost_m,cost_before_opt_m,iterations,"
             "tree_size,rs_solves,collision_checks,elapsed_s,cusps\n";
    }
    for (const auto& file : o->files) {
      stack::Setup setup = stack::load_setup(file);
      apply_plan_flags(o->flags, setup.config);
      const core::Scenario& s = setup.scenario;
      std::vector<double> times, costs, costs_before;
      for (int i = 0; i < o->runs; ++i) {
        setup.config.seed = o->first_seed + static_cast<std::uint64_t>(i);
        const planner::PlannerOptions options = stack::planner_options(setup.config);
        const planner::PlanResult r = planner::plan(s, options);
        if (r.status == planner::PlanStatus::found) {
          times.push_back(*r.stats.time_to_first_path_s);
          costs.push_back(*r.cost_m);
          costs_before.push_back(*r.cost_before_opt_m);
        }
        const bool arrt = options.planner == planner::PlannerKind::arrt;
        if (csv.is_open())
          csv << s.name << ',' << planner::to_string(options.planner) << ',' << (arrt ? planner::to_string(options.arrt.nn) : "")
              << ',' << planner::to_string(options.opt) << ',' << options.seed << ',' << planner::to_string(r.status) << ','
              << or_empty(r.stats.time_to_first_path_s) << ',' << or_empty(r.cost_m) << ',' << or_empty(r.cost_before_opt_m) << ','
              << r.stats.iterations << ',' << r.stats.tree_size << ',' << r.stats.rs_solves << ','
              << r.stats.collision_checks << ',' << r.stats.elapsed_s << ',' << r.path.cusp_count() << '\n';
      }
      std::printf("%s planner=%s nn=%s opt=%s runs=%d found=%zu (%.1f%%) | time to first path s: median %.4f p95 %.4f "
                  "max %.4f | cost m: median %.2f p95 %.2f | cost before opt m: median %.2f p95 %.2f\n",
                  s.name.c_str(), o->flags.planner.c_str(), o->flags.nn.c_str(), o->flags.opt.c_str(), o->runs,
                  times.size(), 100.0 * static_cast<double>(times.size()) / o->runs, percentile(times, 0.5),
                  percentile(times, 0.95), percentile(times, 1.0), percentile(costs, 0.5), percentile(costs, 0.95),
                  percentile(costs_before, 0.5), percentile(costs_before, 0.95));
      std::fflush(stdout);
    }
    return exit_code::ok;
  };
}

}  // namespace parkstack::app
