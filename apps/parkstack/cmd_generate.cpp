// `parkstack generate FAMILY [--seed N] [layout flags] [-o FILE]`: the scenario
// generators (scenarios/generate.hpp's table): the paper's families and a car park.
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "flag_checks.hpp"
#include "help_text.hpp"
#include "parkstack/core/error.hpp"
#include "parkstack/scenarios/car_park.hpp"
#include "parkstack/scenarios/generate.hpp"
#include "parkstack/scenarios/load.hpp"

namespace parkstack::app {

namespace {
constexpr const char* kParallelGroup = "The paper's families";
constexpr const char* kCarParkGroup = "car-park";
}  // namespace

Action add_generate(CLI::App& app) {
  struct Options {
    std::string family;
    std::uint64_t seed = 1;
    std::string out;
    scenarios::ParallelLayout layout;
    scenarios::CarParkLayout car_park;
    bool reverse_in = false;
    std::map<std::string, std::string> flag_of;  // a layout field (as the generator names it) -> its flag
  };
  auto o = std::make_shared<Options>();
  std::vector<std::string> names;
  std::string help = "The family:";
  for (const scenarios::Generator& g : scenarios::generators()) {
    names.emplace_back(g.name);
    help += std::string("\n  ") + g.name + ": " + g.doc;
  }
  app.add_option("family", o->family, help)->required()->check(CLI::IsMember(names));
  app.add_option("--seed", o->seed, with_default("Seed of the random family", "", "1"))->check(seed_check());
  app.add_option("--init-gap", o->layout.init_gap,
                 with_default("Between the slot's front end and the car's rear bumper at init", "m",
                              default_number(scenarios::ParallelLayout{}.init_gap)))
      ->check(CLI::Range(0.0, 12.0))
      ->group(kParallelGroup);
  // One call a layout field: its flag, and the flag an error about the field names.
  const scenarios::CarParkLayout d;
  scenarios::CarParkLayout& c = o->car_park;
  const auto layout_flag = [&](const char* field, const char* flag, auto& member, auto default_value, const char* doc,
                               const char* unit, double lo, double hi) {
    o->flag_of[field] = flag;
    app.add_option(flag, member, with_default(doc, unit, default_number(static_cast<double>(default_value))))
        ->check(CLI::Range(lo, hi))
        ->group(kCarParkGroup);
  };
  layout_flag("width_m", "--lot-width", c.width_m, d.width_m, "Width of the lot, cross aisle included", "m", 10.0, 2000.0);
  layout_flag("aisles", "--aisles", c.aisles, d.aisles, "Aisles, each with a row of bays on either side", "", 1, 50);
  layout_flag("occupancy", "--occupancy", c.occupancy, d.occupancy, "Share of the bays with a car parked", "", 0.0, 1.0);
  layout_flag("aisle_width_m", "--aisle-width", c.aisle_width_m, d.aisle_width_m, "Between the bays' open ends", "m", 3.0, 20.0);
  layout_flag("bay_width_m", "--bay-width", c.bay_width_m, d.bay_width_m, "Width of a bay", "m", 2.0, 5.0);
  layout_flag("min_goal_distance_m", "--min-goal-distance", c.min_goal_distance_m, d.min_goal_distance_m,
              "Nearest the goal bay may be to the entry", "m", 0.0, 5000.0);
  layout_flag("max_goal_distance_m", "--max-goal-distance", c.max_goal_distance_m, d.max_goal_distance_m,
              "Farthest the goal bay may be from the entry", "m", 0.0, 5000.0);
  app.add_flag("--reverse-in", o->reverse_in, with_default("Park reversed into the bay, facing out", "", "nose in"))
      ->group(kCarParkGroup);
  app.add_option("-o,--output", o->out, "Output file (default: stdout)")->check(extension_check(".json"));
  return [o] {
    core::Scenario s;
    if (o->family == "car-park") {
      o->car_park.nose_in = !o->reverse_in;
      try {
        s = scenarios::car_park(o->seed, o->car_park);
      } catch (const std::invalid_argument& e) {
        // "FIELD: what": the field named as its flag.
        const std::string text = e.what();
        const std::size_t colon = text.find(": ");
        const auto flag = o->flag_of.find(text.substr(0, colon));
        if (colon == std::string::npos || flag == o->flag_of.end()) throw core::InputError("command line", "generate car-park", text);
        throw core::InputError("command line", flag->second, text.substr(colon + 2));
      }
    } else {
      s = o->family == "paper-no-obstacle" ? scenarios::paper_parallel(std::nullopt, o->layout)
                                           : scenarios::paper_random_circle(o->seed, o->layout);
    }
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
