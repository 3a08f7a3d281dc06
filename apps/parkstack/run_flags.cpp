#include "run_flags.hpp"

#include "flag_checks.hpp"
#include "parkstack/stack/parameters.hpp"

namespace parkstack::app {

void add_run_flags(CLI::App& app, RunFlags& flags) {
  const auto params = stack::parameters();
  flags.values.assign(params.size(), std::nullopt);
  for (std::size_t i = 0; i < params.size(); ++i) {
    const stack::Parameter& p = params[i];
    auto& slot = flags.values[i];
    const std::string help = std::string(p.doc) + ", " + p.range_text() + " (scenario " + p.scenario_pointer() + ")";
    if (p.is_boolean()) {
      app.add_flag_function(
          p.flag_name() + ",!--no-" + std::string(p.flag), [&slot](std::int64_t count) { slot = count > 0; }, help);
    } else {
      app.add_option_function<double>(p.flag_name(), [&slot](double v) { slot = v; }, help)->check(number_check());
    }
  }
}

void apply_run_flags(const RunFlags& flags, stack::RunConfig& config) {
  const auto params = stack::parameters();
  for (std::size_t i = 0; i < params.size(); ++i)
    if (flags.values[i]) stack::set_parameter(params[i], config, *flags.values[i], "command line", params[i].flag_name());
  stack::check_consistency(config, "command line");
}

}  // namespace parkstack::app
