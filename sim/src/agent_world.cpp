#include "agent_world.hpp"

#include <algorithm>
#include <limits>

namespace parkstack::sim::detail {

namespace {
// An echo is the map's unless it is shorter by more than the sensors' noise can explain (three sigma).
double map_tolerance_m(const core::SensingParams& s) {
  const double noise = std::max(s.ultrasonic.enabled ? s.ultrasonic.noise_m : 0.0, s.lidar.enabled ? s.lidar.noise_m : 0.0);
  return std::max(controller::PerceptionParams{}.map_tolerance_m, 0.1 + 3.0 * noise);
}
}  // namespace

AgentWorld::AgentWorld(const core::Scenario& s, const SimParams& params, World& world)
    : scenario_(s), params_(params), world_(world), director_(s.agents),
      sensors_(s.car, params.sensing, params.dt_s, params.imperfections.seed, map_tolerance_m(params.sensing)) {}

void AgentWorld::equip(controller::Tracker& tracker) const {
  World& world = world_;
  controller::PerceptionParams perception;
  perception.map_tolerance_m = map_tolerance_m(params_.sensing);
  tracker.enable_sensing(sensors_.sensors(), [&world](const Eigen::Vector2d& from, double angle, double range) {
    return world.cast_map_ray(from, angle, range);
  }, perception);
}

double AgentWorld::sensing_latency_s(double dt_s, double actuation_delay_s) const {
  // The worst case: an echo just after a firing waits a whole period, then its
  // latency, then the step that reads it, then the actuators' delay.
  const auto& u = params_.sensing.ultrasonic;
  const auto& l = params_.sensing.lidar;
  double worst = 0.0;
  if (u.enabled) worst = std::max(worst, 1.0 / u.rate_hz + u.latency_s);
  if (l.enabled) worst = std::max(worst, 1.0 / l.rate_hz + l.latency_s);
  return worst + dt_s + actuation_delay_s;
}

std::vector<AgentSample> AgentWorld::move(double t_s, const core::Pose& ego, int gear) {
  std::vector<AgentSample> samples;
  director_.update(t_s, ego, gear);
  for (std::size_t i = 0; i < scenario_.agents.size(); ++i) {
    const core::AgentState a = director_.state(i, t_s);
    world_.place_agent(i, a);
    const auto near = world_.probe_agent(i, ego);
    samples.push_back({a.pose, a.present, near ? near->clearance_m : std::numeric_limits<double>::infinity()});
    if (near && near->contact && !touched_) touched_ = i;
  }
  return samples;
}

std::vector<core::RangeReturn> AgentWorld::sense(std::int64_t k, double t_s, const core::Pose& ego) {
  return sensors_.step(world_, k, t_s, ego);
}

std::vector<CastRay> AgentWorld::rays() const {
  std::vector<CastRay> out;
  for (const auto& sensor : sensors_.rays()) out.insert(out.end(), sensor.begin(), sensor.end());
  return out;
}

std::vector<AgentOutcome> AgentWorld::outcomes(const std::vector<std::vector<AgentSample>>& rows, double dt_s,
                                               double end_s, bool agent_contact) const {
  std::vector<AgentOutcome> out;
  for (std::size_t i = 0; i < scenario_.agents.size(); ++i) {
    AgentOutcome o;
    o.name = scenario_.agents[i].name;
    if (const auto start = director_.start_s(i); start && *start <= end_s) o.start_s = start;
    o.min_distance_m = std::numeric_limits<double>::infinity();
    o.contact = agent_contact && touched_ == i;
    o.first_echo_s = sensors_.first_echo_s(i);
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const double d = rows[k][i].distance_m;
      o.min_distance_m = std::min(o.min_distance_m, d);
      if (k == 0 || !std::isfinite(d) || !std::isfinite(rows[k - 1][i].distance_m)) continue;
      const double closing_mps = (rows[k - 1][i].distance_m - d) / dt_s;
      if (closing_mps <= 1e-6) continue;
      const double ttc = d / closing_mps;
      if (!o.min_time_to_collision_s || ttc < *o.min_time_to_collision_s) o.min_time_to_collision_s = ttc;
    }
    out.push_back(o);
  }
  return out;
}

}  // namespace parkstack::sim::detail
