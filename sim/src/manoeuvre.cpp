#include "parkstack/sim/manoeuvre.hpp"

#include <algorithm>
#include <cmath>

namespace parkstack::sim {

std::span<const ManoeuvreMetric> manoeuvre_metric_table() {
  using M = ManoeuvreMetrics;
  static const ManoeuvreMetric table[] = {
      {"tpcap_score", "", "TPCAP's score: 100 t_f + 10 accel_integral + 10 steer_integral + 5 gear changes (lower is better)",
       [](const M& m) { return m.tpcap_score; }},
      {"drive_time_s", "s", "t_f, the time to drive the manoeuvre", [](const M& m) { return m.drive_time_s; }},
      {"accel_integral", "m^2/s^3", "integral of a^2 + (v omega)^2 dt, omega the steering rate", [](const M& m) { return m.accel_integral; }},
      {"steer_integral", "rad^2 s", "integral of phi^2 dt, phi the front-wheel angle", [](const M& m) { return m.steer_integral; }},
      {"gear_changes", "", "changes of the commanded gear", [](const M& m) { return static_cast<double>(m.gear_changes); }},
      {"reverse_distance_m", "m", "distance driven in reverse", [](const M& m) { return m.reverse_distance_m; }},
      {"longest_reverse_m", "m", "the longest stretch in reverse between two gear changes", [](const M& m) { return m.longest_reverse_m; }},
      {"reverse_share", "", "the share of the distance driven in reverse", [](const M& m) { return m.reverse_share; }},
      {"mean_speed_mps", "m/s", "distance driven over drive time", [](const M& m) { return m.mean_speed_mps; }},
      {"peak_lateral_accel_mps2", "m/s^2", "the largest v^2 tan(phi) / wheelbase", [](const M& m) { return m.peak_lateral_accel_mps2; }},
      {"peak_jerk_mps3", "m/s^3", "the largest |da/dt| between steps", [](const M& m) { return m.peak_jerk_mps3; }},
  };
  return table;
}

ManoeuvreMetrics manoeuvre_metrics(const core::Trace& trace, double wheelbase_m) {
  ManoeuvreMetrics m;
  const auto& rows = trace.rows;
  if (rows.size() < 2) return m;
  double distance_m = 0.0, stretch_m = 0.0, previous_accel = 0.0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const core::TraceRow& a = rows[i - 1];
    const core::TraceRow& b = rows[i];
    const double dt = b.t - a.t;
    if (!(dt > 0.0)) continue;  // a repeated time adds nothing to an integral
    const double accel = (b.speed - a.speed) / dt;
    const double steer_rate = (b.steer - a.steer) / dt;
    m.accel_integral += (accel * accel + b.speed * steer_rate * b.speed * steer_rate) * dt;
    m.steer_integral += b.steer * b.steer * dt;
    if (i >= 2) m.peak_jerk_mps3 = std::max(m.peak_jerk_mps3, std::abs(accel - previous_accel) / dt);
    previous_accel = accel;
    m.peak_lateral_accel_mps2 = std::max(m.peak_lateral_accel_mps2, b.speed * b.speed * std::abs(std::tan(b.steer)) / wheelbase_m);

    const double step_m = std::hypot(b.pose.x - a.pose.x, b.pose.y - a.pose.y);
    distance_m += step_m;
    if (b.gear != a.gear) {
      ++m.gear_changes;
      stretch_m = 0.0;
    }
    if (b.gear < 0) {
      m.reverse_distance_m += step_m;
      stretch_m += step_m;
      m.longest_reverse_m = std::max(m.longest_reverse_m, stretch_m);
    }
  }
  m.drive_time_s = rows.back().t;
  m.reverse_share = distance_m > 0.0 ? m.reverse_distance_m / distance_m : 0.0;
  m.mean_speed_mps = m.drive_time_s > 0.0 ? distance_m / m.drive_time_s : 0.0;
  m.tpcap_score = kTpcapTimeWeight * m.drive_time_s + kTpcapAccelWeight * m.accel_integral +
                  kTpcapSteerWeight * m.steer_integral + kTpcapGearWeight * m.gear_changes;
  return m;
}

}  // namespace parkstack::sim
