// `parkstack params [--schema]`: the table of closed-loop settings (scenario
// key, flag, range, default, doc), or the JSON Schema sections it implies;
// `parkstack params --planner [--schema]`: the planner settings table, or the
// planner object of experiment.schema.json.
#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "parkstack/planner/planner_settings.hpp"
#include "parkstack/stack/parameters.hpp"

namespace parkstack::app {

namespace {

int print_closed_loop(bool schema) {
  if (schema) {
    std::cout << "{\n";
    bool first = true;
    for (const auto section : scenarios::kSettingsSections) {
      std::cout << (first ? "" : ",\n") << "\"" << section << "\": " << stack::section_schema_json(section);
      first = false;
    }
    std::cout << "\n}\n";
    return exit_code::ok;
  }
  stack::RunConfig defaults;
  for (const auto& p : stack::parameters()) {
    const std::string value = p.is_boolean() ? (p.boolean(defaults) ? "true" : "false") : [&] {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%g", p.number(defaults));
      return std::string(buf);
    }();
    std::printf("%-36s %-22s %-7s %-22s %s\n", p.scenario_pointer().c_str(), p.flag_name().c_str(), value.c_str(),
                p.range_text().c_str(), std::string(p.doc).c_str());
  }
  return exit_code::ok;
}

int print_planner(bool schema) {
  if (schema) {
    std::cout << planner::planner_schema_json() << "\n";
    return exit_code::ok;
  }
  const planner::PlannerOptions defaults;
  for (const planner::PlannerSetting& r : planner::planner_settings()) {
    const std::string unit = r.unit.empty() ? "" : " " + r.unit;
    std::printf("%-26s %-26s %-10s %-24s %-28s %s\n", r.key.c_str(), r.flag.c_str(),
                (planner::value_text(r.get(defaults)) + unit).c_str(), planner::range_text(r).c_str(),
                planner::applies_text(r).c_str(), r.doc.c_str());
  }
  return exit_code::ok;
}

}  // namespace

Action add_params(CLI::App& app) {
  auto schema = std::make_shared<bool>(false);
  auto of_planner = std::make_shared<bool>(false);
  app.add_flag("--schema", *schema, "Print the schema's settings sections, as scenario.schema.json holds them");
  app.add_flag("--planner", *of_planner,
               "The planner's settings (experiment key, flag, default, range, planners, doc); with --schema the planner "
               "object of experiment.schema.json");
  return [schema, of_planner] { return *of_planner ? print_planner(*schema) : print_closed_loop(*schema); };
}

}  // namespace parkstack::app
