#include "parkstack/stack/parameters.hpp"

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "parkstack/core/error.hpp"

namespace parkstack::stack {

namespace {

using C = RunConfig;

// Members are reached through captureless lambdas: a nested member has no
// pointer-to-member of RunConfig.
#define PARKSTACK_NUMBER(expr) +[](C& c) -> double& { return c.expr; }
#define PARKSTACK_BOOLEAN(expr) +[](C& c) -> bool& { return c.expr; }

constexpr bool kOpen = false;  // min_inclusive = false: the minimum itself is excluded
constexpr bool kWhole = true;  // whole = true: a count

const Parameter kParameters[] = {
    // section, key, flag, unit, doc, min, max, min_inclusive, member
    {"controller", "lookahead_min_m", "lookahead-min", "m", "pure-pursuit lookahead at standstill", 0.0, 20.0, kOpen,
     PARKSTACK_NUMBER(controller.lookahead_min_m)},
    {"controller", "lookahead_max_m", "lookahead-max", "m", "largest pure-pursuit lookahead", 0.0, 20.0, kOpen,
     PARKSTACK_NUMBER(controller.lookahead_max_m)},
    {"controller", "lookahead_gain_s", "lookahead-gain", "s", "lookahead = gain x |speed|, within [min, max]", 0.0,
     20.0, kOpen, PARKSTACK_NUMBER(controller.lookahead_gain_s)},
    {"controller", "cruise_speed_mps", "cruise-speed", "m/s", "forward speed on the open stretches of the path", 0.0,
     10.0, kOpen, PARKSTACK_NUMBER(controller.cruise_speed_mps)},
    {"controller", "reverse_speed_mps", "reverse-speed", "m/s", "reverse speed on the open stretches of the path", 0.0,
     10.0, kOpen, PARKSTACK_NUMBER(controller.reverse_speed_mps)},
    {"controller", "walking_speed_mps", "walking-speed", "m/s",
     "speed within the proximity distance of anything (cruise speed from twice that)", 0.0, 10.0, kOpen,
     PARKSTACK_NUMBER(controller.walking_speed_mps)},
    {"controller", "proximity_distance_m", "proximity-distance", "m",
     "clearance within which the car drives at walking speed", 0.0, 20.0, true,
     PARKSTACK_NUMBER(controller.proximity_distance_m)},
    {"controller", "max_lateral_accel_mps2", "max-lateral-accel", "m/s^2", "sideways acceleration limit on arcs", 0.0,
     20.0, kOpen, PARKSTACK_NUMBER(controller.max_lateral_accel_mps2)},
    {"controller", "transition_clearance_share", "transition-share", "",
     "share of the clearance a change of curvature steered while rolling may stray off the path", 0.0, 1.0, true,
     PARKSTACK_NUMBER(controller.transition_clearance_share)},
    {"controller", "max_transition_deviation_m", "transition-max-deviation", "m",
     "most a change of curvature steered while rolling may stray off the path", 0.0, 1.0, true,
     PARKSTACK_NUMBER(controller.max_transition_deviation_m)},
    {"controller", "max_accel_mps2", "max-accel", "m/s^2", "acceleration limit", 0.0, 20.0, kOpen,
     PARKSTACK_NUMBER(controller.max_accel_mps2)},
    {"controller", "max_decel_mps2", "max-decel", "m/s^2", "deceleration limit", 0.0, 20.0, kOpen,
     PARKSTACK_NUMBER(controller.max_decel_mps2)},
    {"controller", "max_steer_rate_radps", "steer-rate", "rad/s", "steering-rate limit of the front wheels", 0.0,
     20.0, kOpen, PARKSTACK_NUMBER(controller.max_steer_rate_radps)},
    {"controller", "creep_speed_mps", "creep-speed", "m/s", "least speed commanded short of a stop", 0.0, 1.0, kOpen,
     PARKSTACK_NUMBER(controller.creep_speed_mps)},
    {"controller", "steer_in_place", "steer-in-place", "", "at a cusp, wait until the wheels reach the next curvature",
     0.0, 0.0, true, nullptr, PARKSTACK_BOOLEAN(controller.steer_in_place)},
    {"controller", "curvature_feedforward", "curvature-feedforward", "",
     "steer the path's curvature and let pure pursuit add only its correction", 0.0, 0.0, true, nullptr,
     PARKSTACK_BOOLEAN(controller.curvature_feedforward)},
    {"controller", "pose_filter", "pose-filter", "",
     "steer on the Kalman-filtered pose (measurement fused with odometry), not the raw one", 0.0, 0.0, true, nullptr,
     PARKSTACK_BOOLEAN(controller.pose_filter)},
    {"controller", "delay_compensation", "delay-compensation", "",
     "steer for the pose predicted over the actuation delay", 0.0, 0.0, true, nullptr,
     PARKSTACK_BOOLEAN(controller.delay_compensation)},
    {"imperfections", "position_noise_m", "noise-position", "m", "std dev of the measured position", 0.0, 1.0, true,
     PARKSTACK_NUMBER(sim.imperfections.position_noise_m)},
    {"imperfections", "heading_noise_rad", "noise-heading", "rad", "std dev of the measured heading", 0.0, 1.0, true,
     PARKSTACK_NUMBER(sim.imperfections.heading_noise_rad)},
    {"imperfections", "actuation_delay_s", "delay", "s", "commands take effect this much later", 0.0, 2.0, true,
     PARKSTACK_NUMBER(sim.imperfections.actuation_delay_s)},
    {"imperfections", "speed_lag_s", "speed-lag", "s", "first-order time constant of speed tracking", 0.0, 5.0, true,
     PARKSTACK_NUMBER(sim.imperfections.speed_lag_s)},
    {"replanning", "enabled", "replan", "", "stop and replan from the car's pose when it leaves the corridor", 0.0, 0.0,
     true, nullptr, PARKSTACK_BOOLEAN(replanning.enabled)},
    {"replanning", "max_cross_track_m", "replan-cross-track", "m", "corridor half-width around the path", 0.0, 5.0,
     kOpen, PARKSTACK_NUMBER(replanning.max_cross_track_m)},
    {"replanning", "max_heading_error_rad", "replan-heading", "rad", "heading error off the path that triggers a replan",
     0.0, 3.2, kOpen, PARKSTACK_NUMBER(replanning.max_heading_error_rad)},
    {"replanning", "min_clearance_m", "replan-clearance", "m",
     "replan when the footprint would stop this close to an obstacle if it braked now", 0.0, 1.0, true,
     PARKSTACK_NUMBER(replanning.min_clearance_m)},
    {"replanning", "cusp_position_error_m", "replan-cusp-position", "m", "replan when stopped this far from a cusp",
     0.0, 5.0, kOpen, PARKSTACK_NUMBER(replanning.cusp_position_error_m)},
    {"replanning", "cusp_heading_error_rad", "replan-cusp-heading", "rad",
     "replan when stopped this far off a cusp's heading", 0.0, 3.2, kOpen,
     PARKSTACK_NUMBER(replanning.cusp_heading_error_rad)},
    {"replanning", "goal_tolerance_fraction", "replan-goal-fraction", "",
     "replan when stopped at the end outside this share of the goal tolerance", 0.0, 1.0, kOpen,
     PARKSTACK_NUMBER(replanning.goal_tolerance_fraction)},
    {"replanning", "max_replans", "max-replans", "", "most replans in one run (a whole number)", 0.0, 100.0, true,
     PARKSTACK_NUMBER(replanning.max_replans), nullptr, kWhole},
    {"sensing", "ultrasonic", "ultrasonic", "", "the ring of 12 ultrasonic sensors (a scenario with agents)", 0.0, 0.0, true,
     nullptr, PARKSTACK_BOOLEAN(sim.sensing.ultrasonic.enabled)},
    {"sensing", "ultrasonic_min_range_m", "ultrasonic-min-range", "m", "ultrasonic blind zone: nothing nearer is reported",
     0.0, 5.0, true, PARKSTACK_NUMBER(sim.sensing.ultrasonic.min_range_m)},
    {"sensing", "ultrasonic_max_range_m", "ultrasonic-range", "m", "ultrasonic range", 0.0, 20.0, kOpen,
     PARKSTACK_NUMBER(sim.sensing.ultrasonic.max_range_m)},
    {"sensing", "ultrasonic_beam_half_angle_rad", "ultrasonic-beam", "rad", "half the opening of an ultrasonic cone", 0.0,
     1.5, kOpen, PARKSTACK_NUMBER(sim.sensing.ultrasonic.beam_half_angle_rad)},
    {"sensing", "ultrasonic_rate_hz", "ultrasonic-rate", "Hz", "ultrasonic firings per second", 0.0, 1000.0, kOpen,
     PARKSTACK_NUMBER(sim.sensing.ultrasonic.rate_hz)},
    {"sensing", "ultrasonic_noise_m", "ultrasonic-noise", "m", "std dev of an ultrasonic echo's range", 0.0, 1.0, true,
     PARKSTACK_NUMBER(sim.sensing.ultrasonic.noise_m)},
    {"sensing", "ultrasonic_dropout", "ultrasonic-dropout", "", "chance that an ultrasonic echo is lost", 0.0, 1.0, true,
     PARKSTACK_NUMBER(sim.sensing.ultrasonic.dropout)},
    {"sensing", "ultrasonic_latency_s", "ultrasonic-latency", "s", "from an ultrasonic echo to the controller", 0.0, 2.0,
     true, PARKSTACK_NUMBER(sim.sensing.ultrasonic.latency_s)},
    {"sensing", "lidar", "lidar", "", "a 2D lidar on the roof (a scenario with agents)", 0.0, 0.0, true, nullptr,
     PARKSTACK_BOOLEAN(sim.sensing.lidar.enabled)},
    {"sensing", "lidar_beams", "lidar-beams", "", "lidar beams over 360 degrees (a whole number)", 0.0, 7200.0, kOpen,
     PARKSTACK_NUMBER(sim.sensing.lidar.beams), nullptr, kWhole},
    {"sensing", "lidar_max_range_m", "lidar-range", "m", "lidar range", 0.0, 200.0, kOpen,
     PARKSTACK_NUMBER(sim.sensing.lidar.max_range_m)},
    {"sensing", "lidar_rate_hz", "lidar-rate", "Hz", "lidar scans per second", 0.0, 1000.0, kOpen,
     PARKSTACK_NUMBER(sim.sensing.lidar.rate_hz)},
    {"sensing", "lidar_noise_m", "lidar-noise", "m", "std dev of a lidar return's range", 0.0, 1.0, true,
     PARKSTACK_NUMBER(sim.sensing.lidar.noise_m)},
    {"sensing", "lidar_dropout", "lidar-dropout", "", "chance that a lidar return is lost", 0.0, 1.0, true,
     PARKSTACK_NUMBER(sim.sensing.lidar.dropout)},
    {"sensing", "lidar_latency_s", "lidar-latency", "s", "from a lidar scan to the controller", 0.0, 2.0, true,
     PARKSTACK_NUMBER(sim.sensing.lidar.latency_s)},
    {"safety", "enabled", "safety", "", "limit the speed to stop short of what the sensors see", 0.0, 0.0, true, nullptr,
     PARKSTACK_BOOLEAN(sim.safety.enabled)},
    {"safety", "standoff_m", "safety-standoff", "m", "stop this far short of a seen object", 0.0, 10.0, true,
     PARKSTACK_NUMBER(sim.safety.standoff_m)},
    {"safety", "lateral_margin_m", "safety-margin", "m", "the swept footprint is this much wider each side", 0.0, 5.0,
     true, PARKSTACK_NUMBER(sim.safety.lateral_margin_m)},
    {"safety", "horizon_m", "safety-horizon", "m", "how far along the path the safety layer looks", 0.0, 100.0, kOpen,
     PARKSTACK_NUMBER(sim.safety.horizon_m)},
    {"safety", "replan_after_s", "safety-replan-after", "s", "blocked this long by something standing: replan around it",
     0.0, 3600.0, kOpen, PARKSTACK_NUMBER(sim.safety.replan_after_s)},
    {"safety", "release_s", "safety-release", "s", "the way must stay clear this long before the car goes on", 0.0, 60.0,
     true, PARKSTACK_NUMBER(sim.safety.release_s)},
    {"simulation", "dt_s", "dt", "s", "simulation step", 1e-4, 0.1, true, PARKSTACK_NUMBER(sim.dt_s)},
    {"simulation", "time_limit_s", "time-limit", "s", "execution time limit; 0: 30 s + 4 s per metre of path + 3 s per cusp", 0.0,
     36000.0, true, PARKSTACK_NUMBER(sim.time_limit_s)},
    {"tracking", "plan_radius_factor", "plan-radius-factor", "",
     "plan with the turning radius times this, to leave the tracker steering authority", 1.0, 2.0, true,
     PARKSTACK_NUMBER(tracking.radius_factor)},
    {"tracking", "plan_margin_m", "plan-margin", "m", "plan with this much extra safety margin for tracking errors",
     0.0, 1.0, true, PARKSTACK_NUMBER(tracking.extra_margin_m)},
    {"tracking", "short_space_margin_m", "short-space-margin", "m",
     "where space is short, plan again with this extra margin and drive the cheaper manoeuvre", 0.0, 1.0, true,
     PARKSTACK_NUMBER(tracking.short_space_margin_m)},
    {"tracking", "short_space_gear_changes", "short-space-gear-changes", "",
     "a plan with more changes of gear than this means space is short (a whole number)", 0.0, 10000.0, true,
     PARKSTACK_NUMBER(tracking.short_space_gear_changes), nullptr, kWhole},
    {"tracking", "short_space_cusp_penalty_m", "short-space-cusp-penalty", "m",
     "where space is short, a change of gear costs at least this in that plan and its replans (none where the plan "
     "charges none, the paper's mode)",
     0.0, 1000.0, true, PARKSTACK_NUMBER(tracking.short_space_cusp_penalty_m)},
};

#undef PARKSTACK_NUMBER
#undef PARKSTACK_BOOLEAN

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

std::string Parameter::range_text() const {
  if (is_boolean()) return "true | false";
  return (min_inclusive ? "[" : "(") + format_number(min) + ", " + format_number(max) + "]" +
         (unit.empty() ? "" : " " + std::string(unit));
}

std::span<const Parameter> parameters() { return kParameters; }

const Parameter* find_parameter(std::string_view section, std::string_view key) {
  for (const auto& p : kParameters)
    if (p.section == section && p.key == key) return &p;
  return nullptr;
}

void set_parameter(const Parameter& p, RunConfig& config, const std::variant<double, bool>& value,
                   const std::string& where, const std::string& field) {
  if (p.is_boolean()) {
    if (!std::holds_alternative<bool>(value)) throw core::InputError(where, field, "must be true or false");
    p.boolean(config) = std::get<bool>(value);
    return;
  }
  if (!std::holds_alternative<double>(value)) throw core::InputError(where, field, "must be a number, not a boolean");
  const double v = std::get<double>(value);
  const bool above_min = p.min_inclusive ? v >= p.min : v > p.min;
  if (!std::isfinite(v) || !above_min || v > p.max)
    throw core::InputError(where, field, "must be in " + p.range_text() + ", got " + format_number(v));
  if (p.whole && v != std::floor(v)) throw core::InputError(where, field, "must be a whole number, got " + format_number(v));
  p.number(config) = v;
}

void apply_settings(const std::vector<scenarios::Setting>& settings, RunConfig& config, const std::string& where) {
  for (const auto& s : settings) {
    const Parameter* p = find_parameter(s.section, s.key);
    if (!p) {
      std::string allowed;
      for (const auto& q : kParameters)
        if (q.section == s.section) allowed += (allowed.empty() ? "" : ", ") + std::string(q.key);
      throw core::InputError(where, s.pointer(), "unknown key (allowed here: " + allowed + ")");
    }
    set_parameter(*p, config, s.value, where, s.pointer());
  }
}

std::string section_schema_json(std::string_view section) {
  nlohmann::ordered_json properties = nlohmann::ordered_json::object();
  RunConfig defaults;
  for (const auto& p : kParameters) {
    if (p.section != section) continue;
    nlohmann::ordered_json prop;
    if (p.is_boolean()) {
      prop["type"] = "boolean";
      prop["default"] = p.boolean(defaults);
    } else {
      prop["type"] = p.whole ? "integer" : "number";
      prop[p.min_inclusive ? "minimum" : "exclusiveMinimum"] = p.min;
      prop["maximum"] = p.max;
      prop["default"] = p.number(defaults);
    }
    prop["description"] = std::string(p.doc) + (p.unit.empty() ? "" : " (" + std::string(p.unit) + ")") +
                          "; flag " + p.flag_name();
    properties[std::string(p.key)] = prop;
  }
  nlohmann::ordered_json out;
  out["type"] = "object";
  out["additionalProperties"] = false;
  out["description"] = "closed-loop " + std::string(section) +
                       " settings (generated by `parkstack params --schema`); command-line flags override them";
  out["properties"] = properties;
  return out.dump(2);
}

std::string parameters_json(const RunConfig& config) {
  RunConfig copy = config;
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const auto& p : kParameters) {
    auto& section = out[std::string(p.section)];
    if (p.is_boolean()) section[std::string(p.key)] = p.boolean(copy);
    else section[std::string(p.key)] = p.number(copy);
  }
  return out.dump();
}

}  // namespace parkstack::stack
