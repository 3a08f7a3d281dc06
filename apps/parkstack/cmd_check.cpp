// `parkstack check FILE --plan PLAN`: is a plan, from any planner, drivable by
// this scenario's car? The feasibility rules of stack/plan_check.hpp; nothing is driven.
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "parkstack/stack/files.hpp"
#include "parkstack/stack/plan_check.hpp"
#include "parkstack/stack/setup.hpp"

namespace parkstack::app {

Action add_check(CLI::App& app) {
  struct Options {
    std::string file, plan;
  };
  auto o = std::make_shared<Options>();
  app.add_option("file", o->file, "Scenario file")->required();
  app.add_option("--plan", o->plan, "plan.json, or a CSV x,y,heading[,direction]")->required();
  return [o] {
    const stack::Setup setup = stack::load_setup(o->file);
    const stack::PlanFile plan = stack::read_plan(o->plan, setup.scenario);
    const stack::PlanCheck check = stack::check_plan(setup.scenario, plan.path);
    std::cout << o->plan << ": " << (check.pass ? "ok" : "FAIL") << " (" << plan.path.points.size() << " poses, "
              << plan.path.cusp_count() << (plan.path.cusp_count() == 1 ? " cusp, " : " cusps, ") << plan.path.length() << " m)\n";
    for (const auto& reason : check.reasons) std::cout << "  " << reason << "\n";
    return check.pass ? exit_code::ok : exit_code::failure;
  };
}

}  // namespace parkstack::app
