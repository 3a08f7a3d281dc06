// `parkstack generate FAMILY [--seed N] [-o FILE]`: the paper's scenario families.
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "flag_checks.hpp"
#include "help_text.hpp"
#include "parkstack/core/error.hpp"
#include "parkstack/scenarios/generate.hpp"
#include "parkstack/scenarios/load.hpp"

namespace parkstack::app {

Action add_generate(CLI::App& app) {
  struct Options {
    std::string family;
    std::uint64_t seed = 1;
    std::string out;
    scenarios::ParallelLayout layout;
  };
  auto o = std::make_shared<Options>();
  app.add_option("family", o->family, "paper-no-obstacle | paper-random-circle")
      ->required()
      ->check(CLI::IsMember({"paper-no-obstacle", "paper-random-circle"}));
  app.add_option("--seed", o->seed, with_default("Seed of the random family", "", "1"))->check(seed_check());
  app.add_option("--init-gap", o->layout.init_gap,
                 with_default("Between the slot's front end and the car's rear bumper at init", "m",
                              default_number(scenarios::ParallelLayout{}.init_gap)))
      ->check(CLI::Range(0.0, 12.0));
  app.add_option("-o,--output", o->out, "Output file (default: stdout)")->check(extension_check(".json"));
  return [o] {
    const core::Scenario s = o->family == "paper-no-obstacle" ? scenarios::paper_parallel(std::nullopt, o->layout)
                                                              : scenarios::paper_random_circle(o->seed, o->layout);
    const std::string text = scenarios::to_json(s);
    if (o->out.empty()) {
      std::cout << text;
      return 0;
    }
    std::ofstream f(o->out);
    if (!(f << text)) throw core::InputError(o->out, "", "cannot be written");
    return 0;
  };
}

}  // namespace parkstack::app
