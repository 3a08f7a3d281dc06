#pragma once
// Each subcommand registers its options on the CLI11 app and returns the
// action to run once parsing succeeded; the action returns the exit code.
#include <functional>

#include <CLI/CLI.hpp>

namespace parkstack::app {

using Action = std::function<int()>;

Action add_validate(CLI::App& app);
Action add_info(CLI::App& app);
Action add_generate(CLI::App& app);
Action add_plan(CLI::App& app);
Action add_bench(CLI::App& app);
Action add_run(CLI::App& app);
Action add_render(CLI::App& app);

}  // namespace parkstack::app
