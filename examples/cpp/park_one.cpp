// Loads a scenario, plans with the paper's Accelerated RRT*, drives the path in
// closed loop and prints the verdict: parkstack as a library.
//   park_one SCENARIO [SEED]
#include <cstdlib>
#include <iostream>
#include <string>

#include "parkstack/core/error.hpp"
#include "parkstack/stack/run.hpp"
#include "parkstack/stack/setup.hpp"

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::cerr << "usage: park_one SCENARIO [SEED]\n";
    return 2;
  }
  try {
    parkstack::stack::Setup setup = parkstack::stack::load_setup(argv[1]);
    if (argc == 3) setup.config.seed = std::stoull(argv[2]);
    setup.config.planner.max_iterations = 20000;  // deterministic: the same path on every machine
    const parkstack::stack::RunResult r = parkstack::stack::run(setup.scenario, setup.config);
    std::cout << setup.scenario.name << ": " << (r.pass ? "PASS" : "FAIL");
    if (r.plan && r.plan->cost_m) std::cout << ", path " << *r.plan->cost_m << " m with " << r.plan->path.cusp_count() << " cusps";
    if (r.driven()) std::cout << ", final position error " << r.execution->verdict.final_position_error_m << " m";
    for (const auto& reason : r.reasons) std::cout << "; " << reason;
    std::cout << "\n";
    return r.pass ? 0 : 1;
  } catch (const parkstack::core::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}
