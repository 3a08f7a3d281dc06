#include "parkstack/controller/speed_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace parkstack::controller {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}

double lateral_accel_speed_limit(double curvature_per_m, double max_lateral_accel_mps2) {
  const double k = std::abs(curvature_per_m);
  return k > 0.0 ? std::sqrt(max_lateral_accel_mps2 / k) : kInfinity;
}

double proximity_speed_limit(double clearance_m, double near_m, double walking_mps, double cruise_mps) {
  if (clearance_m <= near_m) return walking_mps;
  if (clearance_m >= 2.0 * near_m) return cruise_mps;
  return walking_mps + (cruise_mps - walking_mps) * (clearance_m - near_m) / near_m;
}

double transition_deviation(double curvature_gap_per_m, double length_m, double reach_m) {
  const double k = std::abs(curvature_gap_per_m);
  return k * length_m * reach_m / 8.0 + k * length_m * length_m / 24.0;
}

double transition_length_limit(double curvature_gap_per_m, double reach_m, double allowed_m) {
  // The positive root of dk l^2 / 24 + dk reach l / 8 = allowed.
  const double k = std::abs(curvature_gap_per_m);
  if (allowed_m <= 0.0) return 0.0;
  if (k <= 0.0) return kInfinity;
  const double a = k / 24.0;
  const double b = k * reach_m / 8.0;
  return 2.0 * allowed_m / (b + std::sqrt(b * b + 4.0 * a * allowed_m));
}

double transition_speed_limit(double length_m, double curvature_gap_per_m, double wheelbase_m,
                              double steer_rate_radps) {
  const double steepest = wheelbase_m * std::abs(curvature_gap_per_m);  // rad of wheel angle per metre, times l
  return steepest > 0.0 ? steer_rate_radps * length_m / steepest : kInfinity;
}

std::vector<double> speed_profile(const std::vector<double>& s_m, const std::vector<double>& limit_mps,
                                  double decel_mps2) {
  std::vector<double> v(limit_mps);
  if (v.empty()) return v;
  v.back() = 0.0;
  // Backward: from each point the car must be able to brake to the next one's speed.
  for (std::size_t i = v.size() - 1; i-- > 0;) {
    const double ds = s_m[i + 1] - s_m[i];
    v[i] = std::min(v[i], std::sqrt(v[i + 1] * v[i + 1] + 2.0 * decel_mps2 * ds));
  }
  return v;
}

SpeedProfile::SpeedProfile(std::vector<double> s_m, std::vector<double> limit_mps,
                           const std::vector<SpeedZone>& zones, double decel_mps2)
    : s_m_(std::move(s_m)), limit_mps_(std::move(limit_mps)), zones_(zones), decel_mps2_(decel_mps2) {
  // Knots: every point (with any zone's limit over it) and both ends of every zone.
  std::vector<std::pair<double, double>> knots;
  for (std::size_t i = 0; i < s_m_.size(); ++i) {
    double v = limit_mps_[i];
    for (const SpeedZone& z : zones_) {
      if (s_m_[i] >= z.from_m && s_m_[i] <= z.to_m) v = std::min(v, z.limit_mps);
    }
    knots.emplace_back(s_m_[i], v);
  }
  for (const SpeedZone& z : zones_) {
    knots.emplace_back(z.from_m, z.limit_mps);
    knots.emplace_back(z.to_m, z.limit_mps);
  }
  std::stable_sort(knots.begin(), knots.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [s, v] : knots) {
    knot_s_m_.push_back(s);
    knot_mps_.push_back(v);
  }
  knot_mps_ = speed_profile(knot_s_m_, knot_mps_, decel_mps2_);
}

double SpeedProfile::at(double s_m) const {
  if (s_m_.empty() || s_m >= s_m_.back()) return 0.0;
  const auto point = std::upper_bound(s_m_.begin(), s_m_.end(), s_m);
  const std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(1, point - s_m_.begin()));
  double v = std::min(limit_mps_[i - 1], limit_mps_[i]);
  for (const SpeedZone& z : zones_) {
    if (s_m >= z.from_m && s_m <= z.to_m) v = std::min(v, z.limit_mps);
  }
  const auto knot = std::upper_bound(knot_s_m_.begin(), knot_s_m_.end(), s_m);
  if (knot != knot_s_m_.end()) {
    const std::size_t k = static_cast<std::size_t>(knot - knot_s_m_.begin());
    v = std::min(v, std::sqrt(knot_mps_[k] * knot_mps_[k] + 2.0 * decel_mps2_ * (knot_s_m_[k] - s_m)));
  }
  return v;
}

}  // namespace parkstack::controller
