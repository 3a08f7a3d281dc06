#include "plan_io.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "parkstack/core/error.hpp"
#include "parkstack/scenarios/load.hpp"

namespace parkstack::app {

using nlohmann::json;

namespace {
json path_json(const core::Path& path, const Eigen::Vector2d& offset) {
  json out = json::array();
  for (const auto& p : path.points)
    out.push_back({p.pose.x + offset.x(), p.pose.y + offset.y(), p.pose.heading, static_cast<int>(p.direction)});
  return out;
}
}  // namespace

std::string plan_to_json(const planner::PlanResult& r, const planner::PlannerOptions& o, const core::Scenario& s) {
  const Eigen::Vector2d& off = s.origin_offset;
  json j;
  j["scenario"] = s.name;
  j["status"] = planner::to_string(r.status);
  j["planner"] = planner::to_string(o.planner);
  j["nn"] = planner::to_string(o.nn);
  j["opt"] = planner::to_string(o.opt);
  j["seed"] = o.seed;
  j["cost_m"] = r.cost_m;
  j["cost_before_opt_m"] = r.cost_before_opt_m;
  j["time_to_first_path_s"] = r.stats.time_to_first_path_s;
  j["iterations"] = r.stats.iterations;
  j["tree_size"] = r.stats.tree_size;
  j["rs_solves"] = r.stats.rs_solves;
  j["collision_checks"] = r.stats.collision_checks;
  j["elapsed_s"] = r.stats.elapsed_s;
  j["cusps"] = r.path.cusp_count();
  j["path"] = path_json(r.path, off);
  j["path_before_opt"] = path_json(r.path_before_opt, off);
  json wp = json::array();
  for (const auto& p : r.waypoints) wp.push_back({p.x + off.x(), p.y + off.y(), p.heading});
  j["waypoints"] = wp;
  if (!r.tree_edges.empty()) {
    json tree = json::array();
    for (const auto& edge : r.tree_edges) {
      json line = json::array();
      for (const auto& p : edge) line.push_back({p.x + off.x(), p.y + off.y()});
      tree.push_back(line);
    }
    j["tree"] = tree;
  }
  return j.dump(1) + "\n";
}

void write_text(const std::string& file, const std::string& text) {
  std::ofstream f(file, std::ios::binary);
  if (!(f << text)) throw core::InputError(file, "", "cannot be written");
}

std::string plan_summary(const planner::PlanResult& r) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s: cost %.2f m (%.2f before optimisation), %d cusps, first path %.3f s, %lld iterations, %lld nodes",
                planner::to_string(r.status), r.cost_m, r.cost_before_opt_m, r.path.cusp_count(),
                r.stats.time_to_first_path_s, static_cast<long long>(r.stats.iterations),
                static_cast<long long>(r.stats.tree_size));
  return buf;
}

}  // namespace parkstack::app

namespace parkstack::app {

namespace {
core::Path path_from_json(const json& j, const std::string& file, const std::string& field, const Eigen::Vector2d& off) {
  core::Path out;
  if (!j.is_array()) throw core::InputError(file, field, "must be an array of [x, y, heading, direction]");
  for (std::size_t i = 0; i < j.size(); ++i) {
    const json& p = j[i];
    if (!p.is_array() || p.size() != 4 || !p[0].is_number() || !p[1].is_number() || !p[2].is_number() || !p[3].is_number())
      throw core::InputError(file, field + "/" + std::to_string(i), "must be [x, y, heading, direction]");
    const int d = p[3].get<int>();
    if (d != 1 && d != -1) throw core::InputError(file, field + "/" + std::to_string(i) + "/3", "direction must be 1 or -1");
    out.points.push_back({{p[0].get<double>() - off.x(), p[1].get<double>() - off.y(), p[2].get<double>()},
                          static_cast<core::Direction>(d), 0.0});
  }
  return out;
}
}  // namespace

PlanFile read_plan_json(const std::string& file, const core::Scenario& s) {
  json j;
  try {
    j = json::parse(scenarios::read_text_file(file));
  } catch (const json::exception& e) {
    throw core::InputError(file, "", std::string("invalid JSON: ") + e.what());
  }
  if (!j.is_object() || !j.contains("path")) throw core::InputError(file, "/path", "is required but missing");
  PlanFile out;
  out.path = path_from_json(j["path"], file, "/path", s.origin_offset);
  if (j.contains("path_before_opt")) out.path_before_opt = path_from_json(j["path_before_opt"], file, "/path_before_opt", s.origin_offset);
  if (j.contains("tree") && j["tree"].is_array())
    for (const json& edge : j["tree"]) {
      std::vector<core::Pose> line;
      for (const json& p : edge)
        if (p.is_array() && p.size() == 2 && p[0].is_number() && p[1].is_number())
          line.push_back({p[0].get<double>() - s.origin_offset.x(), p[1].get<double>() - s.origin_offset.y(), 0.0});
      out.tree.push_back(std::move(line));
    }
  return out;
}

core::Trace read_trace_csv(const std::string& file, const core::Scenario& s) {
  std::istringstream in(scenarios::read_text_file(file));
  std::string line;
  if (!std::getline(in, line) || line.rfind("t,x,y,heading,speed,steer,gear,clearance,contact", 0) != 0)
    throw core::InputError(file, "line 1", "expected the header t,x,y,heading,speed,steer,gear,clearance,contact");
  core::Trace trace;
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.empty() || line == "\r") continue;
    double v[9];
    std::istringstream row(line);
    char comma = ',';
    bool ok = static_cast<bool>(row >> v[0]);
    for (int i = 1; i < 9 && ok; ++i) ok = (row >> comma >> v[i]) && comma == ',';
    if (!ok) throw core::InputError(file, "line " + std::to_string(n), "expected 9 comma-separated numbers");
    trace.rows.push_back({v[0], {v[1] - s.origin_offset.x(), v[2] - s.origin_offset.y(), v[3]}, v[4], v[5],
                          static_cast<int>(v[6]), v[7], v[8] != 0.0});
  }
  return trace;
}

}  // namespace parkstack::app
