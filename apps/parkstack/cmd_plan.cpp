// `parkstack plan FILE [opts] [-o plan.json] [--tree]`.
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "plan_io.hpp"
#include "plan_options.hpp"
#include "parkstack/scenarios/load.hpp"

namespace parkstack::app {

Action add_plan(CLI::App& app) {
  struct Options {
    std::string file, out;
    bool tree = false;
    PlanFlags flags;
  };
  auto o = std::make_shared<Options>();
  app.add_option("file", o->file, "Scenario file")->required();
  app.add_option("-o,--output", o->out, "Write plan.json here");
  app.add_flag("--tree", o->tree, "Include the planner's tree in plan.json (for rendering)");
  add_plan_flags(app, o->flags);
  return [o] {
    const core::Scenario s = scenarios::load(o->file);
    planner::PlannerOptions options = to_options(o->flags, s);
    options.record_tree = o->tree;
    const planner::PlanResult r = planner::plan(s, options);
    if (!o->out.empty()) write_text(o->out, plan_to_json(r, options, s));
    std::cout << s.name << ": " << plan_summary(r) << "\n";
    return r.status == planner::PlanStatus::found ? 0 : 1;
  };
}

}  // namespace parkstack::app
