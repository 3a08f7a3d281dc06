// `parkstack params [--schema]`: the table of closed-loop settings (scenario
// key, flag, range, default, doc), or the JSON Schema sections it implies.
#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "parkstack/stack/parameters.hpp"

namespace parkstack::app {

Action add_params(CLI::App& app) {
  auto schema = std::make_shared<bool>(false);
  app.add_flag("--schema", *schema, "Print the schema's settings sections, as scenario.schema.json holds them");
  return [schema] {
    if (*schema) {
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
  };
}

}  // namespace parkstack::app
