// `parkstack validate FILE...` and `parkstack info FILE`.
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "parkstack/core/collision.hpp"
#include "parkstack/core/error.hpp"
#include "parkstack/scenarios/load.hpp"
#include "parkstack/stack/setup.hpp"

namespace parkstack::app {

Action add_validate(CLI::App& app) {
  auto files = std::make_shared<std::vector<std::string>>();
  app.add_option("files", *files, "Scenario files")->required();
  return [files] {
    int bad = 0;
    for (const auto& f : *files) {
      try {
        if (f.ends_with(".schema.json")) {
          scenarios::check_json_schema_file(f);
          std::cout << f << ": ok (a JSON Schema, not a scenario)\n";
          continue;
        }
        (void)stack::load_setup(f);  // the scenario and its settings
        std::cout << f << ": ok\n";
      } catch (const core::InputError& e) {
        std::cerr << "parkstack: " << e.what() << "\n";
        ++bad;
      }
    }
    return bad == 0 ? exit_code::ok : exit_code::bad_input;
  };
}

Action add_info(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  app.add_option("file", *file, "Scenario file")->required();
  return [file] {
    const scenarios::ScenarioFile loaded = scenarios::load_file(*file);
    const core::Scenario& s = loaded.scenario;
    const core::CollisionChecker checker(s.car, s.bounds, s.obstacles);
    std::cout << std::fixed << std::setprecision(3)
              << "name:      " << s.name << "\n"
              << "car:       length " << s.car.length << " m, width " << s.car.width << " m, wheelbase "
              << s.car.wheelbase << " m, rear overhang " << s.car.rear_overhang << " m, min turning radius "
              << s.car.min_turning_radius << " m (max steer " << s.car.max_steer_rad() << " rad)\n"
              << "bounds:    x [" << s.bounds.x_min << ", " << s.bounds.x_max << "], y [" << s.bounds.y_min
              << ", " << s.bounds.y_max << "]\n"
              << "init:      (" << s.init.x << ", " << s.init.y << ", " << s.init.heading << "), clearance "
              << checker.clearance(s.init) << " m\n"
              << "goal:      (" << s.goal.x << ", " << s.goal.y << ", " << s.goal.heading << "), clearance "
              << checker.clearance(s.goal) << " m, tolerance " << s.goal_tolerance.position_m << " m / "
              << s.goal_tolerance.heading_rad << " rad\n"
              << "obstacles: " << s.obstacles.circles.size() << " circles, " << s.obstacles.segments.size()
              << " segments, " << s.obstacles.polygons.size() << " polygons\n"
              << "distance:  " << core::distance(s.init, s.goal) << " m straight line init to goal\n";
    if (s.origin_offset != Eigen::Vector2d::Zero())
      std::cout << "recentred: file coordinates = these + (" << s.origin_offset.x() << ", "
                << s.origin_offset.y() << ")\n";
    if (s.seed) std::cout << "seed:      " << *s.seed << "\n";
    for (const auto& a : s.agents)
      std::cout << "agent:     " << a.name << " (" << core::agent_kind_name(a.kind) << "), " << a.waypoints.size()
                << " waypoint" << (a.waypoints.size() == 1 ? "" : "s") << ", done " << core::agent_duration_s(a)
                << " s after it starts\n";
    for (const auto& note : loaded.notes) std::cout << "cleaned:   " << note << "\n";
    return exit_code::ok;
  };
}

}  // namespace parkstack::app
