#include "parkstack/planner/dubins.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/DubinsStateSpace.h>

namespace parkstack::planner {

namespace {
double mod2pi(double x) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  x = std::fmod(x, kTwoPi);
  return x < 0.0 ? x + kTwoPi : x;
}
}  // namespace

double dubins_length(const core::Pose& a, const core::Pose& b, double rho_m) {
  // In units of the radius, in the frame of the line from a to b.
  const double dx = (b.x - a.x) / rho_m, dy = (b.y - a.y) / rho_m;
  const double d = std::hypot(dx, dy);
  const double theta = d > 0.0 ? std::atan2(dy, dx) : 0.0;
  const double al = mod2pi(a.heading - theta), be = mod2pi(b.heading - theta);
  const double sa = std::sin(al), sb = std::sin(be), ca = std::cos(al), cb = std::cos(be), cab = std::cos(al - be);
  double best = std::numeric_limits<double>::infinity();
  {  // LSL
    const double p2 = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sa - sb);
    if (p2 >= 0.0) {
      const double tmp = std::atan2(cb - ca, d + sa - sb);
      best = std::min(best, mod2pi(tmp - al) + std::sqrt(p2) + mod2pi(be - tmp));
    }
  }
  {  // RSR
    const double p2 = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sb - sa);
    if (p2 >= 0.0) {
      const double tmp = std::atan2(ca - cb, d - sa + sb);
      best = std::min(best, mod2pi(al - tmp) + std::sqrt(p2) + mod2pi(tmp - be));
    }
  }
  {  // LSR
    const double p2 = -2.0 + d * d + 2.0 * cab + 2.0 * d * (sa + sb);
    if (p2 >= 0.0) {
      const double p = std::sqrt(p2);
      const double tmp = std::atan2(-ca - cb, d + sa + sb) - std::atan2(-2.0, p);
      best = std::min(best, mod2pi(tmp - al) + p + mod2pi(tmp - be));
    }
  }
  {  // RSL
    const double p2 = d * d - 2.0 + 2.0 * cab - 2.0 * d * (sa + sb);
    if (p2 >= 0.0) {
      const double p = std::sqrt(p2);
      const double tmp = std::atan2(ca + cb, d - sa - sb) - std::atan2(2.0, p);
      best = std::min(best, mod2pi(al - tmp) + p + mod2pi(be - tmp));
    }
  }
  {  // RLR
    const double c = (6.0 - d * d + 2.0 * cab + 2.0 * d * (sa - sb)) / 8.0;
    if (std::abs(c) <= 1.0) {
      const double p = mod2pi(2.0 * std::numbers::pi - std::acos(c));
      const double t = mod2pi(al - std::atan2(ca - cb, d - sa + sb) + p / 2.0);
      best = std::min(best, t + p + mod2pi(al - be - t + p));
    }
  }
  {  // LRL
    const double c = (6.0 - d * d + 2.0 * cab + 2.0 * d * (sb - sa)) / 8.0;
    if (std::abs(c) <= 1.0) {
      const double p = mod2pi(2.0 * std::numbers::pi - std::acos(c));
      const double t = mod2pi(-al - std::atan2(ca - cb, d + sa - sb) + p / 2.0);
      best = std::min(best, t + p + mod2pi(be - al - t + p));
    }
  }
  return best * rho_m;
}

double dubins_length_ompl(const core::Pose& a, const core::Pose& b, double rho_m) {
  namespace ob = ompl::base;
  const auto space = std::make_shared<ob::DubinsStateSpace>(rho_m);
  ob::ScopedState<ob::SE2StateSpace> from(space), to(space);
  from->setXY(a.x, a.y);
  from->setYaw(a.heading);
  to->setXY(b.x, b.y);
  to->setYaw(b.heading);
  return space->distance(from.get(), to.get());
}

}  // namespace parkstack::planner
