#include "agents_format.hpp"

#include <string>

namespace parkstack::scenarios::detail {

namespace {

constexpr double kMaxAgentRadius_m = 2.0, kMaxAgentLength_m = 20.0, kMaxAgentWidth_m = 5.0;
constexpr double kMaxAgentSpeed_mps = 30.0, kMaxWait_s = 3600.0;

double at_most(const JsonField& f, double max) {
  const double v = f.positive();
  if (v > max) f.fail("must be at most " + std::to_string(static_cast<int>(max)) + ", got " + f.raw().dump());
  return v;
}

core::AgentTrigger read_start(const JsonField& f, const Eigen::Vector2d& offset) {
  f.expect_object({"time_s", "ego_near", "distance_m", "ego_gear", "delay_s"});
  core::AgentTrigger t;
  const int kinds = int{f.has("time_s")} + int{f.has("ego_near")} + int{f.has("ego_gear")};
  if (kinds != 1) f.fail("needs exactly one of time_s, ego_near (with distance_m) or ego_gear");
  if (f.has("time_s")) {
    t.kind = core::AgentTrigger::Kind::time;
    t.time_s = f["time_s"].non_negative();
  } else if (f.has("ego_near")) {
    t.kind = core::AgentTrigger::Kind::ego_near;
    t.point = f["ego_near"].point() - offset;
    t.distance_m = f["distance_m"].positive();
  } else {
    t.kind = core::AgentTrigger::Kind::ego_gear;
    const JsonField g = f["ego_gear"];
    const std::string gear = g.string();
    if (gear != "forward" && gear != "reverse") g.fail("must be \"forward\" or \"reverse\", got \"" + gear + "\"");
    t.gear = gear == "forward" ? 1 : -1;
  }
  if (f.has("distance_m") && t.kind != core::AgentTrigger::Kind::ego_near)
    f["distance_m"].fail("belongs to an ego_near start");
  if (f.has("delay_s")) t.delay_s = f["delay_s"].non_negative();
  return t;
}

core::Agent read_agent(const JsonField& f, const Eigen::Vector2d& offset) {
  f.expect_object({"name", "kind", "radius_m", "length_m", "width_m", "heading_rad", "waypoints", "start", "at_end"});
  core::Agent a;
  a.name = f["name"].string();
  if (a.name.empty()) f["name"].fail("must not be empty");
  const JsonField kind = f["kind"];
  const auto k = core::agent_kind_from_name(kind.string());
  if (!k) kind.fail("must be \"pedestrian\", \"cyclist\" or \"car\", got " + kind.raw().dump());
  a.kind = *k;
  if (a.kind == core::AgentKind::pedestrian) {
    if (f.has("length_m") || f.has("width_m")) f.fail("a pedestrian is a circle: give radius_m, not length_m or width_m");
    if (f.has("radius_m")) a.radius_m = at_most(f["radius_m"], kMaxAgentRadius_m);
  } else {
    if (f.has("radius_m")) f["radius_m"].fail("a " + kind.string() + " is a rectangle: give length_m and width_m");
    a.length_m = at_most(f["length_m"], kMaxAgentLength_m);
    a.width_m = at_most(f["width_m"], kMaxAgentWidth_m);
  }
  const JsonField list = f["waypoints"];
  if (list.array_size() == 0) list.fail("needs at least one waypoint (where the agent stands until it starts)");
  for (std::size_t i = 0; i < list.array_size(); ++i) {
    const JsonField w = list[i];
    w.expect_object({"x", "y", "speed_mps", "wait_s", "reverse"});
    core::AgentWaypoint p;
    p.position = Eigen::Vector2d(w["x"].number(), w["y"].number()) - offset;
    if (i == 0) {
      if (w.has("speed_mps")) w["speed_mps"].fail("the first waypoint is where the agent stands: no leg ends there");
      if (w.has("reverse")) w["reverse"].fail("the first waypoint is where the agent stands: no leg ends there");
    } else {
      p.speed_mps = at_most(w["speed_mps"], kMaxAgentSpeed_mps);
      if ((p.position - a.waypoints.back().position).norm() < 1e-6)
        w.fail("repeats the previous waypoint (to stand there, give the previous one a wait_s)");
      if (w.has("reverse")) {
        if (!w["reverse"].raw().is_boolean()) w["reverse"].fail("must be true or false");
        p.reverse = w["reverse"].raw().get<bool>();
        if (p.reverse && a.kind != core::AgentKind::car) w["reverse"].fail("only a car drives backwards");
      }
    }
    if (w.has("wait_s")) {
      p.wait_s = w["wait_s"].non_negative();
      if (p.wait_s > kMaxWait_s) w["wait_s"].fail("must be at most 3600, got " + w["wait_s"].raw().dump());
    }
    a.waypoints.push_back(p);
  }
  if (f.has("heading_rad")) {
    a.heading_rad = core::normalize_angle(f["heading_rad"].heading());
  } else if (a.waypoints.size() > 1) {
    const Eigen::Vector2d d = a.waypoints[1].position - a.waypoints[0].position;
    a.heading_rad = core::normalize_angle(std::atan2(d.y(), d.x()) + (a.waypoints[1].reverse ? std::numbers::pi : 0.0));
  }
  if (f.has("start")) a.trigger = read_start(f["start"], offset);
  if (f.has("at_end")) {
    const JsonField e = f["at_end"];
    const std::string end = e.string();
    if (end != "stay" && end != "leave") e.fail("must be \"stay\" or \"leave\", got \"" + end + "\"");
    a.leaves = end == "leave";
  }
  return a;
}

}  // namespace

std::vector<core::Agent> read_agents(const JsonField& list, const Eigen::Vector2d& offset) {
  std::vector<core::Agent> out;
  for (std::size_t i = 0; i < list.array_size(); ++i) out.push_back(read_agent(list[i], offset));
  return out;
}

nlohmann::json agents_json(const std::vector<core::Agent>& agents, const Eigen::Vector2d& offset) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& a : agents) {
    nlohmann::json j;
    j["name"] = a.name;
    j["kind"] = std::string(core::agent_kind_name(a.kind));
    if (a.kind == core::AgentKind::pedestrian) {
      j["radius_m"] = a.radius_m;
    } else {
      j["length_m"] = a.length_m;
      j["width_m"] = a.width_m;
    }
    j["heading_rad"] = a.heading_rad;
    j["waypoints"] = nlohmann::json::array();
    for (std::size_t i = 0; i < a.waypoints.size(); ++i) {
      const auto& w = a.waypoints[i];
      nlohmann::json p{{"x", w.position.x() + offset.x()}, {"y", w.position.y() + offset.y()}};
      if (i > 0) p["speed_mps"] = w.speed_mps;
      if (w.wait_s > 0.0) p["wait_s"] = w.wait_s;
      if (w.reverse) p["reverse"] = true;
      j["waypoints"].push_back(p);
    }
    const auto& t = a.trigger;
    nlohmann::json start;
    switch (t.kind) {
      case core::AgentTrigger::Kind::time: start["time_s"] = t.time_s; break;
      case core::AgentTrigger::Kind::ego_near:
        start["ego_near"] = {t.point.x() + offset.x(), t.point.y() + offset.y()};
        start["distance_m"] = t.distance_m;
        break;
      case core::AgentTrigger::Kind::ego_gear: start["ego_gear"] = t.gear > 0 ? "forward" : "reverse"; break;
    }
    if (t.delay_s > 0.0) start["delay_s"] = t.delay_s;
    j["start"] = start;
    j["at_end"] = a.leaves ? "leave" : "stay";
    out.push_back(j);
  }
  return out;
}

}  // namespace parkstack::scenarios::detail
