#include "parkstack/stack/files.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "parkstack/core/error.hpp"
#include "parkstack/core/number_text.hpp"
#include "parkstack/planner/planner_settings.hpp"
#include "parkstack/scenarios/load.hpp"
#include "parkstack/stack/parameters.hpp"

namespace parkstack::stack {

using nlohmann::json;
using ojson = nlohmann::ordered_json;

namespace {

// A value that may be missing is null, never a made-up number.
template <typename T>
ojson or_null(const std::optional<T>& v) {
  return v ? ojson(*v) : ojson(nullptr);
}

ojson path_json(const core::Path& path, const Eigen::Vector2d& off) {
  ojson out = ojson::array();
  for (const auto& p : path.points)
    out.push_back({p.pose.x + off.x(), p.pose.y + off.y(), p.pose.heading, static_cast<int>(p.direction)});
  return out;
}

ojson provenance_json(const Provenance& p) {
  ojson j;
  j["parkstack_version"] = p.parkstack_version;
  j["git_commit"] = p.git_commit;
  j["scenario_file"] = p.scenario.path;
  j["scenario_sha256"] = p.scenario.sha256;
  if (!p.plan.path.empty()) {
    j["plan_file"] = p.plan.path;
    j["plan_sha256"] = p.plan.sha256;
  }
  j["host"] = p.host;
  j["cpu_model"] = p.cpu_model;
  j["started_utc"] = p.started_utc;
  j["wall_time_s"] = p.wall_time_s;
  if (!p.command_line.empty()) j["command_line"] = p.command_line;
  return j;
}

// A setting as plan.json records it: a switch, a name, a whole number, a number, or null (no count).
ojson setting_json(const planner::PlannerSetting& row, const planner::SettingValue& v) {
  if (std::holds_alternative<std::monostate>(v)) return nullptr;
  if (const bool* b = std::get_if<bool>(&v)) return *b;
  if (const std::string* name = std::get_if<std::string>(&v)) return *name;
  if (row.type != planner::SettingType::number) return static_cast<std::int64_t>(std::get<double>(v));
  return std::get<double>(v);
}

// Every option in force, a row of the planner settings table each (an Accelerated RRT* or Hybrid A*
// row only where the planner takes it), and the run's parameter table.
ojson config_json(const RunConfig& c, const core::Scenario& s) {
  const planner::PlannerOptions& o = c.planner;
  ojson p;
  for (const planner::PlannerSetting& row : planner::planner_settings()) {
    const bool of_one_planner = row.group == planner::SettingGroup::arrt || row.group == planner::SettingGroup::hybrid;
    if (of_one_planner && !planner::applies_to(row, o.planner)) continue;
    p[row.key] = setting_json(row, row.get(o));
  }
  ojson j;
  j["seed"] = c.seed;
  j["planner"] = p;
  j["goal_tolerance"] = {{"position_m", s.goal_tolerance.position_m}, {"heading_rad", s.goal_tolerance.heading_rad}};
  const ojson parameters = ojson::parse(parameters_json(c));
  for (const auto& [section, values] : parameters.items()) j[section] = values;
  return j;
}

core::Path path_from_json(const json& j, const std::string& file, const std::string& field, const Eigen::Vector2d& off) {
  core::Path out;
  if (!j.is_array()) throw core::InputError(file, field, "must be an array of [x, y, heading, direction]");
  for (std::size_t i = 0; i < j.size(); ++i) {
    const json& p = j[i];
    const std::string at = field + "/" + std::to_string(i);
    if (!p.is_array() || p.size() != 4) throw core::InputError(file, at, "must be [x, y, heading, direction]");
    for (std::size_t k = 0; k < 4; ++k)
      if (!p[k].is_number() || !std::isfinite(p[k].get<double>()))
        throw core::InputError(file, at + "/" + std::to_string(k), "must be a finite number");
    const double d = p[3].get<double>();
    if (d != 1.0 && d != -1.0) throw core::InputError(file, at + "/3", "direction must be 1 or -1");
    out.points.push_back({{p[0].get<double>() - off.x(), p[1].get<double>() - off.y(), core::normalize_angle(p[2].get<double>())},
                          d > 0 ? core::Direction::forward : core::Direction::reverse, 0.0});
  }
  return out;
}

PlanFile parse_plan_json_text(const std::string& text, const std::string& file, const core::Scenario& s,
                              bool allow_no_path) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw core::invalid_json(file, e.what());
  }
  if (!j.is_object()) throw core::InputError(file, "", "must be an object with a path");
  PlanFile out;
  if (j.contains("status") && j["status"].is_string()) out.status = j["status"].get<std::string>();
  if (!j.contains("path")) throw core::InputError(file, "/path", "is required but missing");
  out.path = path_from_json(j["path"], file, "/path", s.origin_offset);
  if (out.path.points.empty() && !allow_no_path)
    throw core::InputError(file, "/path", "is empty (the plan's status is " + out.status.value_or("not given") + ")");
  // Our own plans carry the curvature each point was sampled with; others' are estimated.
  if (j.contains("curvature")) {
    const json& k = j["curvature"];
    if (!k.is_array() || k.size() != out.path.points.size())
      throw core::InputError(file, "/curvature", "must be an array of numbers, one per path pose");
    for (std::size_t i = 0; i < k.size(); ++i) {
      if (!k[i].is_number()) throw core::InputError(file, "/curvature/" + std::to_string(i), "must be a number");
      out.path.points[i].curvature = k[i].get<double>();
    }
  } else {
    estimate_curvature(out.path);
  }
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

// Splits a CSV line into numbers; nullopt when a field is not a finite number.
std::optional<std::vector<double>> csv_numbers(const std::string& line) {
  std::vector<double> out;
  std::size_t at = 0;
  while (true) {
    const std::size_t comma = line.find(',', at);
    const std::string field = line.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
    const std::optional<double> v = core::finite_number(field.substr(0, field.find_last_not_of(" \t\r") + 1));
    if (!v) return std::nullopt;  // trailing blanks and a CR are allowed
    out.push_back(*v);
    if (comma == std::string::npos) return out;
    at = comma + 1;
  }
}

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

PlanFile parse_plan_csv_text(const std::string& text, const std::string& file, const core::Scenario& s) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw core::InputError(file, "line 1", "is empty: expected the header x,y,heading[,direction]");
  const std::string header = trim(line);
  const bool has_direction = header == "x,y,heading,direction";
  if (!has_direction && header != "x,y,heading")
    throw core::InputError(file, "line 1", "expected the header x,y,heading or x,y,heading,direction");
  const std::size_t columns = has_direction ? 4 : 3;
  std::vector<core::Pose> poses;
  std::vector<double> directions;
  for (int n = 2; std::getline(in, line); ++n) {
    if (trim(line).empty()) continue;
    const auto v = csv_numbers(line);
    if (!v || v->size() != columns)
      throw core::InputError(file, "line " + std::to_string(n), "expected " + std::to_string(columns) + " comma-separated finite numbers");
    // Checked here, where the line number is known (blank lines are skipped).
    if (has_direction && (*v)[3] != 1.0 && (*v)[3] != -1.0)
      throw core::InputError(file, "line " + std::to_string(n), "direction must be 1 or -1");
    poses.push_back({(*v)[0], (*v)[1], (*v)[2]});
    if (has_direction) directions.push_back((*v)[3]);
  }
  if (poses.empty()) throw core::InputError(file, "line 2", "no poses after the header");
  PlanFile out;
  out.path = path_from_poses(poses, directions, s, file);
  return out;
}

}  // namespace

core::Path path_from_poses(const std::vector<core::Pose>& poses, const std::vector<double>& directions,
                           const core::Scenario& s, const std::string& where, const std::string& row_name, int first_row) {
  if (!directions.empty() && directions.size() != poses.size())
    throw core::InputError(where, "directions", "must give one direction per pose or none");
  core::Path path;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const core::Pose& p = poses[i];
    const std::string row = row_name + std::to_string(first_row + static_cast<int>(i));
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.heading)) throw core::InputError(where, row, "must be finite numbers");
    core::Direction dir = core::Direction::forward;
    if (!directions.empty()) {
      if (directions[i] != 1.0 && directions[i] != -1.0) throw core::InputError(where, row, "direction must be 1 or -1");
      dir = directions[i] > 0 ? core::Direction::forward : core::Direction::reverse;
    }
    path.points.push_back({{p.x - s.origin_offset.x(), p.y - s.origin_offset.y(), core::normalize_angle(p.heading)}, dir, 0.0});
  }
  if (directions.empty()) {
    // The direction of each step is the sign of its motion along the heading;
    // a pose takes the direction of the step that leaves it (the last, of the one that reaches it).
    auto& pts = path.points;
    core::Direction last = core::Direction::forward;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const Eigen::Vector2d d = pts[i + 1].pose.position() - pts[i].pose.position();
      const Eigen::Vector2d h(std::cos(pts[i].pose.heading), std::sin(pts[i].pose.heading));
      if (d.norm() > 1e-9) last = d.dot(h) >= 0.0 ? core::Direction::forward : core::Direction::reverse;
      pts[i].direction = last;
    }
    if (!pts.empty()) pts.back().direction = last;
  }
  estimate_curvature(path);
  return path;
}

std::string config_json_text(const RunConfig& config, const core::Scenario& scenario) {
  return config_json(config, scenario).dump();
}

std::string plan_json(const planner::PlanResult& r, const RunConfig& config, const core::Scenario& s,
                      const Provenance& provenance) {
  const Eigen::Vector2d& off = s.origin_offset;
  ojson j;
  j["scenario"] = s.name;
  j["status"] = planner::to_string(r.status);
  j["cost_m"] = or_null(r.cost_m);
  j["cost_before_opt_m"] = or_null(r.cost_before_opt_m);
  j["time_to_first_path_s"] = or_null(r.stats.time_to_first_path_s);
  j["iterations"] = r.stats.iterations;
  j["tree_size"] = r.stats.tree_size;
  j["rs_solves"] = r.stats.rs_solves;
  j["collision_checks"] = r.stats.collision_checks;
  j["elapsed_s"] = r.stats.elapsed_s;
  j["stopped_by_clock"] = r.stats.stopped_by_clock;  // true: the wall-clock cap, not the counts, ended a stage
  j["cusps"] = r.path.cusp_count();
  j["config"] = config_json(config, s);
  j["provenance"] = provenance_json(provenance);
  j["path"] = path_json(r.path, off);
  ojson k = ojson::array();
  for (const auto& p : r.path.points) k.push_back(p.curvature);
  j["curvature"] = k;
  j["path_before_opt"] = path_json(r.path_before_opt, off);
  ojson wp = ojson::array();
  for (const auto& p : r.waypoints) wp.push_back({p.x + off.x(), p.y + off.y(), p.heading});
  j["waypoints"] = wp;
  std::string text = j.dump(1);
  if (!r.tree_edges.empty()) {
    // The tree is for drawing: one edge per line, to the millimetre. Indented
    // like the rest, a 300,000-node tree would pass the 64 MiB a reader takes.
    text.pop_back();  // the closing brace
    text += ",\n \"tree\": [";
    char number[64];
    for (std::size_t e = 0; e < r.tree_edges.size(); ++e) {
      text += e ? ",\n  [" : "\n  [";
      for (std::size_t i = 0; i < r.tree_edges[e].size(); ++i) {
        const core::Pose& p = r.tree_edges[e][i];
        std::snprintf(number, sizeof number, "%s[%.3f,%.3f]", i ? "," : "", p.x + off.x(), p.y + off.y());
        text += number;
      }
      text += "]";
    }
    text += "\n ]\n}";
  }
  return text + "\n";
}

TraceValues trace_values(const core::TraceRow& r, const core::Scenario& s) {
  const Eigen::Vector2d& off = s.origin_offset;
  return {r.t,     r.pose.x + off.x(), r.pose.y + off.y(), r.pose.heading, r.speed,       r.steer,
          static_cast<double>(r.gear), r.clearance, r.contact ? 1.0 : 0.0, r.steer_cmd, r.cross_track,
          r.heading_error, static_cast<double>(r.replans)};
}

core::TraceRow trace_row(const TraceValues& x, const core::Scenario& s) {
  const Eigen::Vector2d& off = s.origin_offset;
  return {x[0],   {x[1] - off.x(), x[2] - off.y(), x[3]}, x[4], x[5], static_cast<int>(x[6]), x[7], x[8] != 0.0,
          x[9],   x[10], x[11], static_cast<int>(x[12])};
}

std::string trace_csv(const core::Trace& trace, const core::Scenario& s) {
  std::string out = std::string(kTraceHeader) + '\n';
  for (const auto& r : trace.rows) {
    const TraceValues v = trace_values(r, s);
    for (std::size_t c = 0; c < v.size(); ++c) out += (c ? "," : "") + core::exact_text(v[c]);
    out += '\n';
  }
  return out;
}

std::string agents_csv(const sim::RunResult& x, const core::Scenario& s) {
  if (s.agents.empty()) return "";
  std::string out = std::string(kAgentsHeader) + '\n';
  const Eigen::Vector2d& off = s.origin_offset;
  for (std::size_t k = 0; k < x.agent_rows.size(); ++k) {
    const std::string t = core::exact_text(x.trace.rows[k].t);
    for (std::size_t i = 0; i < x.agent_rows[k].size(); ++i) {
      const sim::AgentSample& a = x.agent_rows[k][i];
      out += t + ',' + s.agents[i].name + ',' + core::exact_text(a.pose.x + off.x()) + ',' +
             core::exact_text(a.pose.y + off.y()) + ',' + core::exact_text(a.pose.heading) + ',' +
             (a.present ? "1," + core::exact_text(a.distance_m) : std::string("0,")) + '\n';
    }
  }
  return out;
}

std::string verdict_json(const RunResult& r, const RunConfig& config, const core::Scenario& s,
                         const Provenance& provenance) {
  ojson j;
  j["scenario"] = s.name;
  j["pass"] = r.pass;
  j["reasons"] = r.reasons;
  j["plan_source"] = r.plan ? "planned" : "file";
  j["plan_status"] = r.plan ? ojson(planner::to_string(r.plan->status)) : ojson(nullptr);
  j["plan_margin_m"] = r.plan_margin_m ? ojson(*r.plan_margin_m) : ojson(nullptr);
  const bool has_path = !r.plan || r.plan->status == planner::PlanStatus::found;
  j["plan_check"] = has_path ? ojson{{"pass", r.check.pass}, {"reasons", r.check.reasons}} : ojson(nullptr);
  j["driven"] = r.driven();
  const sim::Verdict* v = r.driven() ? &r.execution->verdict : nullptr;
  auto metric = [&](auto member) { return v ? ojson(v->*member) : ojson(nullptr); };
  j["drive_pass"] = metric(&sim::Verdict::pass);
  j["final_position_error_m"] = metric(&sim::Verdict::final_position_error_m);
  j["final_heading_error_rad"] = metric(&sim::Verdict::final_heading_error_rad);
  j["min_clearance_m"] = v && std::isfinite(v->min_clearance_m) ? ojson(v->min_clearance_m) : ojson(nullptr);
  j["contacts"] = metric(&sim::Verdict::contacts);
  j["duration_s"] = metric(&sim::Verdict::duration_s);
  j["gear_changes"] = metric(&sim::Verdict::gear_changes);
  j["max_cross_track_m"] = metric(&sim::Verdict::max_cross_track_m);
  j["distance_driven_m"] = metric(&sim::Verdict::distance_driven_m);
  j["contact_time_s"] = v && v->contact_time_s ? ojson(*v->contact_time_s) : ojson(nullptr);
  j["contact_obstacle"] = v && v->contact_time_s ? ojson(v->contact_obstacle) : ojson(nullptr);
  j["replans"] = metric(&sim::Verdict::replans);
  j["replan_log"] = metric(&sim::Verdict::replan_log);
  j["agents"] = ojson::array();
  if (v)
    for (const sim::AgentOutcome& a : v->agents)
      j["agents"].push_back({{"name", a.name},
                             {"start_s", a.start_s ? ojson(*a.start_s) : ojson(nullptr)},
                             {"first_echo_s", a.first_echo_s ? ojson(*a.first_echo_s) : ojson(nullptr)},
                             {"min_distance_m", std::isfinite(a.min_distance_m) ? ojson(a.min_distance_m) : ojson(nullptr)},
                             {"min_time_to_collision_s", a.min_time_to_collision_s ? ojson(*a.min_time_to_collision_s) : ojson(nullptr)},
                             {"contact", a.contact},
                             {"contact_speed_mps", a.contact_speed_mps ? ojson(*a.contact_speed_mps) : ojson(nullptr)}});
  j["safety_stops"] = metric(&sim::Verdict::safety_stops);
  j["held_s"] = metric(&sim::Verdict::held_s);
  j["agent_replans"] = metric(&sim::Verdict::agent_replans);
  j["manoeuvre"] = nullptr;  // sim/manoeuvre.hpp's table, one key a metric
  if (v) {
    j["manoeuvre"] = ojson::object();
    for (const sim::ManoeuvreMetric& m : sim::manoeuvre_metric_table()) j["manoeuvre"][m.key] = m.get(v->manoeuvre);
  }
  j["config"] = config_json(config, s);
  j["provenance"] = provenance_json(provenance);
  return j.dump(2) + "\n";
}

PlanFile read_plan(const std::filesystem::path& file, const core::Scenario& scenario, bool allow_no_path) {
  const std::string ext = file.extension().string();
  if (ext == ".json") return parse_plan(scenarios::read_text_file(file), file.string(), scenario, allow_no_path);
  if (ext == ".csv") return parse_plan(scenarios::read_text_file(file), file.string(), scenario);
  (void)scenarios::read_text_file(file);  // says "no such file" or "is a directory" first
  throw core::InputError(file.string(), "", "unknown plan extension '" + ext + "' (expected .json or .csv)");
}

core::Trace read_trace_csv(const std::filesystem::path& file, const core::Scenario& s) {
  return parse_trace_csv(scenarios::read_text_file(file), file.string(), s);
}

PlanFile parse_plan(const std::string& text, const std::string& where, const core::Scenario& scenario,
                    bool allow_no_path) {
  if (where.ends_with(".csv")) return parse_plan_csv_text(text, where, scenario);
  return parse_plan_json_text(text, where, scenario, allow_no_path);
}

core::Trace parse_trace_csv(const std::string& text, const std::string& where, const core::Scenario& s) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || trim(line) != kTraceHeader)
    throw core::InputError(where, "line 1", std::string("expected the header ") + kTraceHeader);
  core::Trace trace;
  for (int n = 2; std::getline(in, line); ++n) {
    if (trim(line).empty()) continue;
    const auto v = csv_numbers(line);
    if (!v || v->size() != kTraceColumnCount)
      throw core::InputError(where, "line " + std::to_string(n),
                             "expected " + std::to_string(kTraceColumnCount) + " comma-separated numbers");
    TraceValues x;
    std::copy(v->begin(), v->end(), x.begin());
    const std::string at = "line " + std::to_string(n);
    for (std::size_t c = 0; c < x.size(); ++c)
      if (!std::isfinite(x[c])) throw core::InputError(where, at, "column " + std::to_string(c + 1) + " must be finite");
    // The whole-number columns, before they become ints (found by fuzz/fuzz_trace).
    if (x[6] != 1.0 && x[6] != -1.0) throw core::InputError(where, at, "gear must be 1 or -1");
    if (x[8] != 0.0 && x[8] != 1.0) throw core::InputError(where, at, "contact must be 0 or 1");
    if (x[12] < 0.0 || x[12] > 1e6 || x[12] != std::floor(x[12]))
      throw core::InputError(where, at, "replans must be a whole number from 0 to 1000000");
    trace.rows.push_back(trace_row(x, s));
  }
  return trace;
}

VerdictFile read_verdict_json(const std::filesystem::path& file) {
  const std::string where = file.string();
  json j;
  try {
    j = json::parse(scenarios::read_text_file(file));
  } catch (const json::exception& e) {
    throw core::invalid_json(where, e.what());
  }
  VerdictFile out;
  try {
    out.pass = j.at("pass").get<bool>();
    out.reasons = j.at("reasons").get<std::vector<std::string>>();
    auto number = [&](const char* key) -> std::optional<double> {
      return j.contains(key) && j[key].is_number() ? std::optional(j[key].get<double>()) : std::nullopt;
    };
    out.final_position_error_m = number("final_position_error_m");
    out.final_heading_error_rad = number("final_heading_error_rad");
    out.min_clearance_m = number("min_clearance_m");
    out.scenario_sha256 = j.at("provenance").at("scenario_sha256").get<std::string>();
  } catch (const json::exception& e) {
    throw core::InputError(where, "", std::string("not a verdict.json: ") + e.what());
  }
  return out;
}

void write_text(const std::filesystem::path& file, const std::string& text) {
  errno = 0;
  std::ofstream f(file, std::ios::binary);
  if (f) f << text;
  if (f) f.flush();
  // The system's reason ("No such file or directory", "Permission denied", "No space left on device").
  if (!f) throw core::InputError(file.string(), "", std::string("cannot be written: ") + (errno ? std::strerror(errno) : "the write failed"));
}

std::filesystem::path make_dir(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw core::InputError(dir.string(), "", "cannot create the directory: " + ec.message());
  return dir;
}

}  // namespace parkstack::stack
