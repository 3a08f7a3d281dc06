// parkstack: the command line. Exit codes (exit_codes.hpp): 0 success, 1 an
// honest failure, 2 bad input or usage, 3 an internal error, 4 the machine
// lacks something (OpenGL, ffmpeg); every error is one line on stderr that
// starts "parkstack: ".
#include <algorithm>
#include <exception>
#include <iostream>
#include <vector>

#include "command_line.hpp"
#include "usage_errors.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "parkstack/core/error.hpp"
#include "parkstack/stack/provenance.hpp"

namespace {

int run_command(int argc, char** argv) {
  using namespace parkstack;
  CLI::App app{"parkstack: plan parking manoeuvres, execute them in closed loop, render them"};
  app.set_version_flag("--version", "parkstack " + stack::version_text());
  app.require_subcommand(1);
  struct Command {
    const char* name;
    const char* description;
    app::Action (*add)(CLI::App&);
  };
  const Command commands[] = {
      {"validate", "Load and check scenario files (.json, or a TPCAP .csv)", app::add_validate},
      {"info", "Print a short summary of a scenario", app::add_info},
      {"plan", "Plan a path for a scenario", app::add_plan},
      {"run", "Plan (or take --plan), execute in closed loop through the Box2D world, and judge", app::add_run},
      {"check", "Check that a plan from any planner is drivable (start, spacing, heading, curvature, collision, goal)",
       app::add_check},
      {"render", "Draw a scenario with its plan and trace to a PNG (off-screen OpenGL)", app::add_render},
      {"bench", "Monte Carlo over seeds: success rate, time and cost percentiles", app::add_bench},
      {"generate", "Write a generated scenario (the paper's families)", app::add_generate},
      {"params", "List the closed-loop settings: scenario key, flag, default, range", app::add_params},
  };
  std::vector<std::pair<CLI::App*, app::Action>> actions;
  for (const auto& c : commands) {
    CLI::App* sub = app.add_subcommand(c.name, c.description);
    actions.emplace_back(sub, c.add(*sub));
  }
  const bool known = argc > 1 && std::any_of(std::begin(commands), std::end(commands),
                                             [&](const Command& c) { return std::string(argv[1]) == c.name; });
  if (argc > 1 && argv[1][0] != '-' && !known) {
    std::cerr << "parkstack: " << app::unknown_subcommand_text(app, argv[1]) << " (see --help)\n";
    return app::exit_code::bad_input;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "parkstack: " << app::parse_error_text(app, e, std::vector<std::string>(argv + 1, argv + argc)) << " (see --help)\n";
    return app::exit_code::bad_input;
  }
  for (auto& [sub, action] : actions)
    if (sub->parsed()) return action();
  return app::exit_code::bad_input;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace parkstack;
  app::set_command_line(argc, argv);
  try {
    return run_command(argc, argv);
  } catch (const core::InputError& e) {
    std::cerr << "parkstack: " << e.what() << "\n";
    return app::exit_code::bad_input;
  } catch (const core::EnvironmentError& e) {
    std::cerr << "parkstack: environment: " << e.what() << "\n";
    return app::exit_code::environment;
  } catch (const std::exception& e) {
    std::cerr << "parkstack: internal error: " << e.what() << "\n";
    return app::exit_code::internal;
  } catch (...) {
    std::cerr << "parkstack: internal error: an unknown exception\n";
    return app::exit_code::internal;
  }
}
