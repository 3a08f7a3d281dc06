#pragma once
// How fast the car may drive along one single-direction piece of a path. Each
// limit is a small pure function, as in Nav2's regulated pure pursuit
// (Macenski et al., "Regulated Pure Pursuit for Robot Path Tracking", 2023),
// whose proximity rule the clearance limit follows; speed_profile() meets them
// all within the braking limit.
//
// A change of curvature (a Reeds-Shepp path turns from an arc to a straight or
// to the opposite lock at a point) is steered while rolling: the wheels start
// turning half a transition before the change and finish half a transition
// after it, so the car drives a clothoid centred on the change
// instead of stopping there. A centred ramp of the curvature of length l over a curvature gap
// dk restores the heading exactly; on the way it turns the car at most
// dk l / 8 off the path's heading and moves the rear axle dk l^2 / 24 aside.
// Its length is chosen so that the footprint strays no further than the
// clearance allows (transition_length_limit), and the speed at the change so
// that the wheels, at their rate limit, turn through the ramp in time
// (transition_speed_limit).
#include <vector>

namespace parkstack::controller {

/// No faster than `max_lateral_accel_mps2` sideways on an arc of
/// `curvature_per_m` (v^2 |k| <= a).
double lateral_accel_speed_limit(double curvature_per_m, double max_lateral_accel_mps2);

/// Nav2's proximity rule with clearance for cost: `walking_mps` within `near_m`
/// of anything, rising linearly to `cruise_mps` at twice that distance.
double proximity_speed_limit(double clearance_m, double near_m, double walking_mps, double cruise_mps);

/// How far the footprint strays off the path's (m) while a centred transition
/// of `length_m` over `curvature_gap_per_m` is driven: the heading error
/// (dk l / 8) swung at `reach_m` (the farthest corner from the rear axle) plus
/// the rear axle's sideways offset (dk l^2 / 24).
double transition_deviation(double curvature_gap_per_m, double length_m, double reach_m);

/// The longest transition (m) whose transition_deviation is at most `allowed_m`.
double transition_length_limit(double curvature_gap_per_m, double reach_m, double allowed_m);

/// The speed at which wheels turning at `steer_rate_radps` keep up with a
/// transition of `length_m` over `curvature_gap_per_m` on a car of
/// `wheelbase_m`: the curvature ramps linearly (so the heading is restored
/// exactly), and the wheel angle, atan(L k), moves fastest where the
/// curvature is nil, at L dk / l per metre.
double transition_speed_limit(double length_m, double curvature_gap_per_m, double wheelbase_m,
                              double steer_rate_radps);

/// The fastest speed at each arc length `s_m` (increasing) that is within
/// `limit_mps` there and from which braking at `decel_mps2` meets every limit
/// ahead, down to rest at the last point. Acceleration is left to the caller,
/// who starts from the car's own speed.
std::vector<double> speed_profile(const std::vector<double>& s_m, const std::vector<double>& limit_mps,
                                  double decel_mps2);

/// An interval of a piece with a speed limit of its own (a transition).
struct SpeedZone {
  double from_m, to_m;
  double limit_mps;
};

/// A piece's limits, asked at any arc length: the limit at each point (between
/// two points, the lesser of theirs), the zones' (over the whole zone), and
/// braking in time for every limit ahead, down to rest at the last point.
class SpeedProfile {
 public:
  SpeedProfile() = default;
  /// `s_m` increasing, one limit per point; zones within [s_m.front(), s_m.back()].
  SpeedProfile(std::vector<double> s_m, std::vector<double> limit_mps, const std::vector<SpeedZone>& zones,
               double decel_mps2);
  /// The fastest speed at `s_m` (nil from the last point on).
  double at(double s_m) const;

 private:
  std::vector<double> s_m_, limit_mps_;     // the points
  std::vector<SpeedZone> zones_;
  std::vector<double> knot_s_m_, knot_mps_;  // points and zone ends, braked for (speed_profile)
  double decel_mps2_ = 1.0;
};

}  // namespace parkstack::controller
