// The scenario JSON format (scenarios/README.md, scenario.schema.json).
#include <string_view>

#include <nlohmann/json.hpp>

#include "agents_format.hpp"
#include "json_reader.hpp"
#include "parkstack/core/error.hpp"
#include "parkstack/scenarios/load.hpp"
#include "parkstack/scenarios/validate.hpp"

namespace parkstack::scenarios {

using detail::JsonField;
using nlohmann::json;

namespace {

core::CarParams read_car(const JsonField& f) {
  f.expect_object({"length", "width", "wheelbase", "rear_overhang", "min_turning_radius", "safety_margin"});
  core::CarParams car;
  car.length = f["length"].positive();
  car.width = f["width"].positive();
  car.wheelbase = f["wheelbase"].positive();
  car.rear_overhang = f["rear_overhang"].non_negative();
  car.min_turning_radius = f["min_turning_radius"].positive();
  car.safety_margin = f.has("safety_margin") ? f["safety_margin"].non_negative() : 0.0;
  return car;
}

core::Bounds read_bounds(const JsonField& f) {
  f.expect_object({"x_min", "x_max", "y_min", "y_max"});
  return {f["x_min"].number(), f["x_max"].number(), f["y_min"].number(), f["y_max"].number()};
}

core::Pose read_pose(const JsonField& f) {
  core::Pose p = f.pose();
  p.heading = core::normalize_angle(p.heading);
  return p;
}

core::GoalTolerance read_tolerance(const JsonField& f) {
  f.expect_object({"position_m", "heading_rad"});
  core::GoalTolerance t;
  if (f.has("position_m")) t.position_m = f["position_m"].positive();
  if (f.has("heading_rad")) t.heading_rad = f["heading_rad"].positive();
  return t;
}

void read_obstacles(const JsonField& root, core::Obstacles& out) {
  if (root.has("circles")) {
    const JsonField list = root["circles"];
    for (std::size_t i = 0; i < list.array_size(); ++i) {
      const JsonField c = list[i];
      c.expect_object({"x", "y", "radius"});
      out.circles.push_back({{c["x"].number(), c["y"].number()}, c["radius"].positive()});
    }
  }
  if (root.has("segments")) {
    const JsonField list = root["segments"];
    for (std::size_t i = 0; i < list.array_size(); ++i) {
      const JsonField s = list[i];
      s.expect_object({"x1", "y1", "x2", "y2"});
      out.segments.push_back({{s["x1"].number(), s["y1"].number()}, {s["x2"].number(), s["y2"].number()}});
    }
  }
  if (root.has("polygons")) {
    const JsonField list = root["polygons"];
    for (std::size_t i = 0; i < list.array_size(); ++i) {
      const JsonField p = list[i];
      p.expect_object({"points"});
      const JsonField pts = p["points"];
      core::Polygon poly;
      for (std::size_t k = 0; k < pts.array_size(); ++k) poly.points.push_back(pts[k].point());
      out.polygons.push_back(std::move(poly));
    }
  }
}

// The settings sections: objects of numbers and booleans, checked against
// their table by the stack module, which knows what each key means.
void read_settings(const JsonField& root, std::vector<Setting>& out) {
  for (const std::string_view section : kSettingsSections) {
    const std::string name(section);
    if (!root.has(name.c_str())) continue;
    const JsonField f = root[name.c_str()];
    if (!f.raw().is_object()) f.fail(std::string("must be an object, not ") + f.raw().type_name());
    for (const auto& [key, value] : f.raw().items()) {
      if (value.is_boolean()) out.push_back({name, key, value.get<bool>()});
      else out.push_back({name, key, f[key.c_str()].number()});
    }
  }
}

}  // namespace

ScenarioFile parse_json_file(const std::string& text, const std::string& where) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {  // parse errors, and number overflow (out_of_range)
    throw core::invalid_json(where, e.what());
  }
  const JsonField root(doc, "", where);
  std::vector<std::string_view> keys = {"name", "description", "seed", "car", "bounds", "init", "goal",
                                        "goal_tolerance", "circles", "segments", "polygons", "agents"};
  keys.insert(keys.end(), kSettingsSections.begin(), kSettingsSections.end());
  if (doc.is_object() && doc.contains("agents") && !doc.contains("car"))
    throw core::InputError(where, "", "is an agents file, not a scenario: add it to one with `parkstack run SCENARIO --agents FILE`");
  root.expect_object(keys);
  ScenarioFile file{where, {}, {}, {}};
  core::Scenario& s = file.scenario;
  if (root.has("name")) s.name = root["name"].string();
  if (root.has("description")) (void)root["description"].string();
  if (root.has("seed")) s.seed = root["seed"].unsigned_integer();
  s.car = read_car(root["car"]);
  s.bounds = read_bounds(root["bounds"]);
  s.init = read_pose(root["init"]);
  s.goal = read_pose(root["goal"]);
  if (root.has("goal_tolerance")) s.goal_tolerance = read_tolerance(root["goal_tolerance"]);
  read_obstacles(root, s.obstacles);
  if (root.has("agents")) s.agents = detail::read_agents(root["agents"], s.origin_offset);
  read_settings(root, file.settings);
  validate(s, where);
  return file;
}

core::Scenario parse_json(const std::string& text, const std::string& where) {
  return parse_json_file(text, where).scenario;
}

std::vector<core::Agent> parse_agents(const std::string& text, const std::string& where, const Eigen::Vector2d& origin) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {
    throw core::invalid_json(where, e.what());
  }
  const JsonField root(doc, "", where);
  root.expect_object({"description", "agents"});
  if (root.has("description")) (void)root["description"].string();
  return detail::read_agents(root["agents"], origin);
}

void add_agents_file(core::Scenario& scenario, const std::filesystem::path& file) {
  const std::string where = file.string();
  auto agents = parse_agents(read_text_file(file), where, scenario.origin_offset);
  const std::size_t first = scenario.agents.size();
  scenario.agents.insert(scenario.agents.end(), agents.begin(), agents.end());
  validate_agents(scenario, where, first);
}

void check_json_schema_file(const std::filesystem::path& file) {
  if (!json::accept(read_text_file(file))) throw core::InputError(file.string(), "", "invalid JSON");
}

std::string to_json(const core::Scenario& s) {
  json j;
  if (!s.name.empty()) j["name"] = s.name;
  if (s.seed) j["seed"] = *s.seed;
  j["car"] = {{"length", s.car.length},
              {"width", s.car.width},
              {"wheelbase", s.car.wheelbase},
              {"rear_overhang", s.car.rear_overhang},
              {"min_turning_radius", s.car.min_turning_radius},
              {"safety_margin", s.car.safety_margin}};
  j["bounds"] = {{"x_min", s.bounds.x_min}, {"x_max", s.bounds.x_max},
                 {"y_min", s.bounds.y_min}, {"y_max", s.bounds.y_max}};
  auto pose = [](const core::Pose& p) { return json{{"x", p.x}, {"y", p.y}, {"heading", p.heading}}; };
  j["init"] = pose(s.init);
  j["goal"] = pose(s.goal);
  j["goal_tolerance"] = {{"position_m", s.goal_tolerance.position_m},
                         {"heading_rad", s.goal_tolerance.heading_rad}};
  j["circles"] = json::array();
  for (const auto& c : s.obstacles.circles)
    j["circles"].push_back({{"x", c.center.x()}, {"y", c.center.y()}, {"radius", c.radius}});
  j["segments"] = json::array();
  for (const auto& g : s.obstacles.segments)
    j["segments"].push_back({{"x1", g.a.x()}, {"y1", g.a.y()}, {"x2", g.b.x()}, {"y2", g.b.y()}});
  j["polygons"] = json::array();
  for (const auto& p : s.obstacles.polygons) {
    json pts = json::array();
    for (const auto& v : p.points) pts.push_back({v.x(), v.y()});
    j["polygons"].push_back({{"points", pts}});
  }
  if (!s.agents.empty()) j["agents"] = detail::agents_json(s.agents, Eigen::Vector2d::Zero());
  return j.dump(2) + "\n";
}

}  // namespace parkstack::scenarios
