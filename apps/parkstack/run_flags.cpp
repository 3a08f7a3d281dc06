#include "run_flags.hpp"

#include "flag_checks.hpp"
#include "help_text.hpp"
#include "parkstack/stack/parameters.hpp"

namespace parkstack::app {

void add_run_flags(CLI::App& app, RunFlags& flags) {
  const auto params = stack::parameters();
  const stack::RunConfig defaults;
  flags.values.assign(params.size(), std::nullopt);
  for (std::size_t i = 0; i < params.size(); ++i) {
    const stack::Parameter& p = params[i];
    auto& slot = flags.values[i];
    const std::string group = p.section == "imperfections" ? kImperfectionsGroup : kClosedLoopGroup;
    const std::string doc = std::string(p.doc) + ", " + p.range_text() + " (scenario " + p.scenario_pointer() + ")";
    stack::RunConfig probe = defaults;
    if (p.is_boolean()) {
      // Two flags, each saying what it does: CLI11's "--x,--no-x{false}" reads as if false were the default.
      const bool on = p.boolean(probe);
      app.add_flag_function(p.flag_name(), [&slot](std::int64_t) { slot = true; },
                            with_default(doc, "", on ? "on" : "off"))->group(group);
      app.add_flag_function("--no-" + std::string(p.flag), [&slot](std::int64_t) { slot = false; },
                            "turn " + p.flag_name() + " off")->group(group);
    } else {
      const std::string help = with_default(doc, std::string(p.unit), default_number(p.number(probe)));
      if (p.whole)  // a count is typed as one: "2.5" is refused by the flag itself
        app.add_option_function<std::int64_t>(p.flag_name(), [&slot](std::int64_t v) { slot = static_cast<double>(v); }, help)
            ->check(count_check())->group(group);
      else
        app.add_option_function<double>(p.flag_name(), [&slot](double v) { slot = v; }, help)->check(number_check())->group(group);
    }
  }
}

std::vector<scenarios::Setting> RunFlags::given() const {
  const auto params = stack::parameters();
  std::vector<scenarios::Setting> out;
  for (std::size_t i = 0; i < params.size(); ++i)
    if (values[i]) out.push_back({std::string(params[i].section), std::string(params[i].key), *values[i]});
  return out;
}

void apply_run_flags(const RunFlags& flags, stack::RunConfig& config) {
  const auto params = stack::parameters();
  for (std::size_t i = 0; i < params.size(); ++i)
    if (flags.values[i]) stack::set_parameter(params[i], config, *flags.values[i], "command line", params[i].flag_name());
  stack::check_consistency(config, "command line");
}

}  // namespace parkstack::app
