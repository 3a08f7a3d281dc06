#pragma once
// How a driven trace rates as a manoeuvre: the score of the Trajectory Planning
// Competition for Automated Parking (TPCAP, IEEE ITSC 2022; ../shared/tpcap/README.md)
// and what a driver minds besides: distance in reverse, the longest reverse
// stretch, pace, lateral acceleration and jerk. Pure functions of the trace.
#include <span>

#include "parkstack/core/trace.hpp"

namespace parkstack::sim {

/// The TPCAP score's weights: 100 t_f + 10 accel_integral + 10 steer_integral + 5 gear changes (lower is better).
inline constexpr double kTpcapTimeWeight = 100.0, kTpcapAccelWeight = 10.0, kTpcapSteerWeight = 10.0,
                        kTpcapGearWeight = 5.0;

struct ManoeuvreMetrics {
  double drive_time_s = 0.0;            // t_f: the trace's last time
  double accel_integral = 0.0;          // m^2/s^3: integral of a^2 + (v omega)^2 dt (omega the steering rate, rad/s)
  double steer_integral = 0.0;          // rad^2 s: integral of phi^2 dt (phi the front-wheel angle)
  int gear_changes = 0;                 // changes of the commanded gear
  double tpcap_score = 0.0;             // the competition's score of the trace, from the four above
  double reverse_distance_m = 0.0;      // driven with the reverse gear engaged
  double longest_reverse_m = 0.0;       // the longest stretch in reverse between two gear changes
  double reverse_share = 0.0;           // reverse_distance_m / distance driven (0 when nothing was driven)
  double mean_speed_mps = 0.0;          // distance driven / drive time
  double peak_lateral_accel_mps2 = 0.0; // max of v^2 tan(phi) / wheelbase
  double peak_jerk_mps3 = 0.0;          // max |da/dt|, by differences over the trace's steps
};

/// One row per metric: where verdict.json, the results file, the summaries and the reports
/// take their names, units and docs from (key with its unit suffix, e.g. "reverse_distance_m").
struct ManoeuvreMetric {
  const char* key;
  const char* unit;  // "" for a count or a ratio
  const char* doc;
  double (*get)(const ManoeuvreMetrics&);
};
std::span<const ManoeuvreMetric> manoeuvre_metric_table();

/// The metrics of a trace of a car with this wheelbase (m). Rates are differences between
/// consecutive rows (the simulation's step); an empty or one-row trace rates all zero.
ManoeuvreMetrics manoeuvre_metrics(const core::Trace& trace, double wheelbase_m);

}  // namespace parkstack::sim
