// parkstack: the command line. Exit codes: 0 success, 1 an honest failure
// (no path, run failed), 2 bad input or usage (one line on stderr).
#include <iostream>
#include <vector>

#include "commands.hpp"
#include "parkstack/core/error.hpp"

int main(int argc, char** argv) {
  using namespace parkstack;
  CLI::App app{"parkstack: plan parking manoeuvres, execute them in closed loop, render them"};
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
      {"run", "Plan, execute in closed loop through the Box2D world, and judge", app::add_run},
      {"render", "Draw a scenario with its plan and trace to a PNG (off-screen OpenGL)", app::add_render},
      {"bench", "Monte Carlo over seeds: success rate, time and cost percentiles", app::add_bench},
      {"generate", "Write a generated scenario (the paper's families)", app::add_generate},
  };
  std::vector<std::pair<CLI::App*, app::Action>> actions;
  for (const auto& c : commands) {
    CLI::App* sub = app.add_subcommand(c.name, c.description);
    actions.emplace_back(sub, c.add(*sub));
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "parkstack: " << e.what() << " (see --help)\n";
    return 2;
  }
  for (auto& [sub, action] : actions) {
    if (!sub->parsed()) continue;
    try {
      return action();
    } catch (const core::InputError& e) {
      std::cerr << e.what() << "\n";
      return 2;
    }
  }
  return 2;
}
