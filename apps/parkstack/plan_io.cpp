#include "plan_io.hpp"

#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "parkstack/core/error.hpp"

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
