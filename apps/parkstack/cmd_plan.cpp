// `parkstack plan FILE [opts] [-o plan.json] [--tree]`.
#include <cstdio>
#include <iostream>
#include <memory>

#include "command_line.hpp"
#include "commands.hpp"
#include "flag_checks.hpp"
#include "help_text.hpp"
#include "exit_codes.hpp"
#include "plan_options.hpp"
#include "parkstack/stack/files.hpp"
#include "parkstack/stack/setup.hpp"

namespace parkstack::app {

std::string plan_summary(const planner::PlanResult& r, const planner::PlannerOptions& o) {
  if (r.status != planner::PlanStatus::found) return "no path (" + planner::failure_reason(r, o) + ")";
  char buf[256];
  const int cusps = r.path.cusp_count();
  std::snprintf(buf, sizeof buf, "found: cost %.2f m (%.2f before optimisation), %d cusp%s, first path %.3f s, %lld iterations, %lld nodes",
                *r.cost_m, *r.cost_before_opt_m, cusps, cusps == 1 ? "" : "s", *r.stats.time_to_first_path_s,
                static_cast<long long>(r.stats.iterations), static_cast<long long>(r.stats.tree_size));
  return buf;
}

Action add_plan(CLI::App& app) {
  struct Options {
    std::string file, out;
    bool tree = false;
    PlanFlags flags;
  };
  auto o = std::make_shared<Options>();
  app.add_option("file", o->file, "Scenario file")->required();
  app.add_option("-o,--output", o->out, "Write plan.json here")->check(extension_check(".json"))->group(kOutputsGroup);
  app.add_flag("--tree", o->tree, "Include the planner's tree in plan.json (for rendering)")->group(kOutputsGroup);
  add_plan_flags(app, o->flags, /*with_seed=*/true, PlanCommand::plan);
  return [o] {
    stack::Setup setup = stack::load_setup(o->file);
    apply_plan_flags(o->flags, setup.config);
    setup.config.planner.record_tree = o->tree;
    stack::Provenance provenance = stack::collect_provenance(o->file);
    provenance.command_line = command_line();
    const planner::PlannerOptions options = stack::planner_options(setup.config);
    const planner::PlanResult r = planner::plan(setup.scenario, options);
    provenance.wall_time_s = r.stats.elapsed_s;
    if (!o->out.empty()) stack::write_text(o->out, stack::plan_json(r, setup.config, setup.scenario, provenance));
    std::cout << setup.scenario.name << ": " << plan_summary(r, options) << " [" << mode_text(options) << "]\n";
    return r.status == planner::PlanStatus::found ? exit_code::ok : exit_code::failure;
  };
}

}  // namespace parkstack::app
