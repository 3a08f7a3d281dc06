#include "rs_words.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace parkstack::planner::rs {

namespace {

using T = Turn;
constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kHalfPi = 0.5 * kPi;
// How far below zero a segment length may round and still count as zero (OMPL's ZERO).
constexpr double kZero = 10.0 * std::numeric_limits<double>::epsilon();
constexpr double kTieSlack = 1e-9;  // turning radii

// Into [-pi, pi] like OMPL's fmod-based mod2pi, without fmod for the few
// turns the formulas' sums reach.
double mod2pi(double a) {
  if (!(std::abs(a) < 4.0 * kTwoPi)) a = std::fmod(a, kTwoPi);  // also NaN and infinity
  while (a >= kTwoPi) a -= kTwoPi;
  while (a <= -kTwoPi) a += kTwoPi;
  if (a < -kPi) return a + kTwoPi;
  if (a > kPi) return a - kTwoPi;
  return a;
}

// Into [0, 2 pi).
double positive_mod2pi(double a) {
  const double m = mod2pi(a);
  return m < 0.0 ? m + kTwoPi : m;
}

// False only when atan2(y, x) is certainly below -kZero: saves the arctangent
// of a word whose first segment would run the wrong way.
bool angle_may_be_nonnegative(double y, double x) { return y >= 0.0 || (x > 0.0 && -y <= kZero * x); }

// A turning circle's centre seen from the target, as the formulas use it:
// "minus" (x - sin phi, y - 1 + cos phi) or "plus" (x + sin phi, y - 1 - cos phi).
// A time-flipped target sees the same centre mirrored (xi negated), so its
// radius, angle and the inverse trigonometry of its radius are computed once,
// when a formula first asks, and shared by the two.
class Centre {
 public:
  Centre(double xi, double eta) : xi_(xi), eta_(eta), r_squared_(xi * xi + eta * eta) {}
  double xi() const { return xi_; }
  double eta() const { return eta_; }
  double r_squared() const { return r_squared_; }
  double r() const { return lazy(r_, [&] { return std::sqrt(r_squared_); }); }
  double theta() const { return lazy(theta_, [&] { return std::atan2(eta_, xi_); }); }
  // asin(r / 4) (8.3), acos((2 + r) / 4) (8.7), acos((20 - r^2) / 16) (8.8), sqrt(r^2 - 4) (8.2, 8.9, 8.11).
  double asin_quarter_r() const { return lazy(asin_quarter_r_, [&] { return std::asin(0.25 * r()); }); }
  double acos_ccc_plus() const { return lazy(acos_ccc_plus_, [&] { return std::acos(0.25 * (2.0 + r())); }); }
  double acos_ccc_twin() const { return lazy(acos_ccc_twin_, [&] { return std::acos((20.0 - r_squared_) / 16.0); }); }
  double tangent() const { return lazy(tangent_, [&] { return std::sqrt(r_squared_ - 4.0); }); }

 private:
  template <typename F>
  static double lazy(double& slot, F compute) {
    if (std::isnan(slot)) slot = compute();
    return slot;
  }
  double xi_, eta_, r_squared_;
  mutable double r_ = kNotYet, theta_ = kNotYet, asin_quarter_r_ = kNotYet, acos_ccc_plus_ = kNotYet,
                 acos_ccc_twin_ = kNotYet, tangent_ = kNotYet;
  static constexpr double kNotYet = std::numeric_limits<double>::quiet_NaN();
};

// A centre as one symmetry sees it: itself, or mirrored.
class CentreView {
 public:
  CentreView(const Centre& c, bool mirrored) : c_(&c), mirrored_(mirrored) {}
  double xi() const { return mirrored_ ? -c_->xi() : c_->xi(); }
  double eta() const { return c_->eta(); }
  double theta() const {  // atan2(eta, -xi) = +-pi - atan2(eta, xi), the sign of eta's
    return mirrored_ ? (std::signbit(c_->eta()) ? -kPi : kPi) - c_->theta() : c_->theta();
  }
  const Centre& centre() const { return *c_; }

 private:
  const Centre* c_;
  bool mirrored_;
};

// The target in the frame of one symmetry: phi, its sine and cosine, the two
// centres, and the heading change every word must turn through, |mod2pi(phi)|
// (the arcs of a word add up to at least that much, which bounds a word
// before its arctangents; the same for every symmetry).
struct Target {
  double phi, sin_phi, cos_phi, turn;
  CentreView minus, plus;
};

// The three free lengths (t, u, v) of a base formula, in turning radii.
struct Tuv {
  double t, u, v;
};

// OMPL's tauOmega(u, v, ...) for the two cases the CCCC formulas use, with
// the sines and cosines of u, v and delta = u - v from cos u alone (no trig).
void tau_omega(double u, double v, double sin_u, double cos_u, double sin_delta, double cos_delta, double cos_v,
               double xi, double eta, double phi, double& tau, double& omega) {
  const double a = sin_u - sin_delta, b = cos_u - cos_delta - 1.0;
  const double t1 = std::atan2(eta * a - xi * b, xi * a + eta * b);
  const double t2 = 2.0 * (cos_delta - cos_v - cos_u) + 3.0;
  tau = t2 < 0.0 ? mod2pi(t1 + kPi) : mod2pi(t1);
  omega = mod2pi(tau - u + v - phi);
}

// The base formulas. Each returns false when its word does not exist for the
// target or when a part of its length already reaches `limit`.

// 8.1: L+ S+ L+
bool lp_sp_lp(const Target& p, double limit, Tuv& r) {
  const CentreView& c = p.minus;
  if (!angle_may_be_nonnegative(c.eta(), c.xi())) return false;
  r.u = c.centre().r();
  // t and v lie in [0, pi] and add up to phi modulo 2 pi: the length is known before atan2.
  if (r.u + positive_mod2pi(p.phi) >= limit) return false;
  r.t = c.theta();
  if (r.t < -kZero) return false;
  r.v = mod2pi(p.phi - r.t);
  return r.v >= -kZero;
}

// 8.2: L+ S+ R+
bool lp_sp_rp(const Target& p, double limit, Tuv& r) {
  const CentreView& c = p.plus;
  if (c.centre().r_squared() < 4.0) return false;
  r.u = c.centre().tangent();
  if (r.u + p.turn >= limit) return false;
  // atan2(eta, xi) + atan2(2, u) as one angle: that of (xi + i eta)(u + 2i).
  const double xi = c.xi(), eta = c.eta();
  r.t = mod2pi(std::atan2(eta * r.u + 2.0 * xi, xi * r.u - 2.0 * eta));
  r.v = mod2pi(r.t - p.phi);
  return r.t >= -kZero && r.v >= -kZero;
}

// 8.3/8.4 (corrected): L+ R- L
bool lp_rm_l(const Target& p, double limit, Tuv& r) {
  const CentreView& c = p.minus;
  const double u1 = c.centre().r();
  if (u1 > 4.0 || 0.5 * u1 >= limit) return false;  // |u| = 2 asin(u1 / 4) >= u1 / 2
  r.u = -2.0 * c.centre().asin_quarter_r();
  // t - u + v = phi (mod 2 pi): |t| + |v| is at least the turn left for them.
  if (-r.u + std::abs(mod2pi(p.phi + r.u)) >= limit) return false;
  r.t = mod2pi(c.theta() + 0.5 * r.u + kPi);
  r.v = mod2pi(p.phi - r.t + r.u);
  return r.t >= -kZero && r.u <= kZero;
}

// 8.7: L+ R+ L- R-, the middle two of equal length u
bool lp_rup_lum_rm(const Target& p, double limit, Tuv& r) {
  const CentreView& c = p.plus;
  const double rho = 0.25 * (2.0 + c.centre().r());
  if (rho > 1.0) return false;
  r.u = c.centre().acos_ccc_plus();
  // t - 2u - v = phi (mod 2 pi), t >= 0 >= v.
  if (2.0 * r.u + std::abs(mod2pi(p.phi + 2.0 * r.u)) >= limit) return false;
  // v = -u and delta = 2u (u is at most pi/3): double-angle formulas.
  const double cos_u = rho, sin_u = std::sqrt(1.0 - rho * rho);
  tau_omega(r.u, -r.u, sin_u, cos_u, 2.0 * sin_u * cos_u, 2.0 * cos_u * cos_u - 1.0, cos_u, c.xi(), c.eta(), p.phi,
            r.t, r.v);
  return r.t >= -kZero && r.v <= kZero;
}

// 8.8: L+ R- L- R+, the middle two of equal length u
bool lp_rum_lum_rp(const Target& p, double limit, Tuv& r) {
  const CentreView& c = p.plus;
  const double rho = (20.0 - c.centre().r_squared()) / 16.0;
  if (rho < 0.0 || rho > 1.0) return false;
  r.u = -c.centre().acos_ccc_twin();
  // t - v = phi (mod 2 pi), t, v >= 0.
  if (r.u < -kHalfPi || -2.0 * r.u + p.turn >= limit) return false;
  // v = u and delta = 0.
  const double cos_u = rho, sin_u = -std::sqrt(1.0 - rho * rho);
  tau_omega(r.u, r.u, sin_u, cos_u, 0.0, 1.0, cos_u, c.xi(), c.eta(), p.phi, r.t, r.v);
  return r.t >= -kZero && r.v >= -kZero;
}

// 8.9: L+ R-(pi/2) S- L-
bool lp_rm_sm_lm(const Target& p, double limit, Tuv& r) {
  const CentreView& c = p.minus;
  if (c.centre().r_squared() < 4.0) return false;
  const double root = c.centre().tangent();
  r.u = 2.0 - root;
  // t + v = phi - pi/2 (mod 2 pi), t >= 0 >= v.
  if (r.u > kZero || -r.u + std::abs(mod2pi(p.phi - kHalfPi)) >= limit) return false;
  // atan2(eta, xi) + atan2(root, -2) as one angle: that of (xi + i eta)(-2 + i root).
  const double xi = c.xi(), eta = c.eta();
  r.t = mod2pi(std::atan2(xi * root - 2.0 * eta, -2.0 * xi - eta * root));
  r.v = mod2pi(p.phi - kHalfPi - r.t);
  return r.t >= -kZero && r.v <= kZero;
}

// 8.10: L+ R-(pi/2) S- R-
bool lp_rm_sm_rm(const Target& p, double limit, Tuv& r) {
  const CentreView& c = p.plus;
  if (c.centre().r_squared() < 4.0 || !angle_may_be_nonnegative(c.xi(), -c.eta())) return false;
  r.u = 2.0 - c.centre().r();
  // t - v = phi - pi/2 (mod 2 pi), t >= 0 >= v: their lengths add up to it in [0, 2 pi).
  if (-r.u + positive_mod2pi(p.phi - kHalfPi) >= limit) return false;
  r.t = std::atan2(c.xi(), -c.eta());
  r.v = mod2pi(r.t + kHalfPi - p.phi);
  return r.t >= -kZero && r.u <= kZero && r.v <= kZero;
}

// 8.11 (corrected): L+ R-(pi/2) S- L-(pi/2) R+
bool lp_rm_s_lm_rp(const Target& p, double limit, Tuv& r) {
  const CentreView& c = p.plus;
  if (c.centre().r_squared() < 4.0) return false;
  r.u = 4.0 - c.centre().tangent();
  // The two quarter turns cancel: t - v = phi (mod 2 pi), t, v >= 0.
  if (r.u > kZero || -r.u + p.turn >= limit) return false;
  const double xi = c.xi(), eta = c.eta();
  const double sine_part = (4.0 - r.u) * xi - 2.0 * eta, cosine_part = -2.0 * xi + (r.u - 4.0) * eta;
  if (!angle_may_be_nonnegative(sine_part, cosine_part)) return false;
  r.t = std::atan2(sine_part, cosine_part);
  r.v = mod2pi(r.t - p.phi);
  return r.t >= -kZero && r.v >= -kZero;
}

// The changes of direction between a word's segments of non-zero length.
int cusps_of(const std::array<double, 5>& lengths) {
  int cusps = 0;
  double last = 0.0;
  for (double l : lengths) {
    if (l == 0.0) continue;
    if (last != 0.0 && (l < 0.0) != (last < 0.0)) ++cusps;
    last = l;
  }
  return cusps;
}

// The best word so far; a candidate replaces it only when strictly cheaper
// (the order of the tries below is OMPL's, so ties resolve the same way). Its
// cost is its length, plus cusp_cost per cusp when that is not 0.
class Search {
 public:
  Search(double bound, double cusp_cost, double reverse_factor)
      : best_cost_(bound), cusp_cost_(cusp_cost), reverse_factor_(reverse_factor) {}
  // A word is skipped only when its known part exceeds the best by more than
  // rounding: a word exactly as short is still computed and compared, so that
  // ties go the way OMPL's rounding sends them rather than always to the first.
  // A word's cost is at least its length (reverse_factor >= 1), so a length bound is a cost bound.
  double limit(double fixed_part) const { return best_cost_ - fixed_part + kTieSlack; }
  void offer(int type, const std::array<double, 5>& lengths) {
    double total = 0.0, reverse = 0.0;
    for (double l : lengths) {
      total += std::abs(l);
      if (l < 0.0) reverse -= l;
    }
    double cost = total;
    if (cusp_cost_ != 0.0) cost += cusp_cost_ * cusps_of(lengths);
    if (reverse_factor_ != 1.0) cost += (reverse_factor_ - 1.0) * reverse;
    if (cost < best_cost_) best_ = {total, type, lengths}, best_cost_ = cost;
  }
  const Word& best() const { return best_; }

 private:
  Word best_;
  double best_cost_;
  double cusp_cost_;
  double reverse_factor_;
};

// The target (x, y, phi) in its four symmetries: as written, time-flipped
// (-x, y, -phi), reflected (x, -y, -phi) and both (-x, -y, phi). Their
// centres pair up: a time flip mirrors the centre of the unflipped target.
class Frame {
 public:
  Frame(double x, double y, double phi, double sin_phi, double cos_phi, double turn)
      : phi_(phi), sin_phi_(sin_phi), cos_phi_(cos_phi), turn_(turn),
        minus_{{Centre(x - sin_phi, y - 1.0 + cos_phi), Centre(x + sin_phi, -y - 1.0 + cos_phi)}},
        plus_{{Centre(x + sin_phi, y - 1.0 - cos_phi), Centre(x - sin_phi, -y - 1.0 - cos_phi)}} {}
  Target variant(int k) const {
    const bool reflected = k >= 2, flipped = k % 2 == 1;
    const double sign = reflected != flipped ? -1.0 : 1.0;  // phi -> -phi
    const auto i = static_cast<std::size_t>(reflected);
    return {sign * phi_, sign * sin_phi_, cos_phi_, turn_, {minus_[i], flipped}, {plus_[i], flipped}};
  }

 private:
  double phi_, sin_phi_, cos_phi_, turn_;
  std::array<Centre, 2> minus_, plus_;  // [0]: as written and flipped; [1]: reflected and both
};

using Formula = bool (*)(const Target&, double, Tuv&);
// Where a base formula's (t, u, v) go in the word's five lengths, given the
// sign s (-1 when time-flipped).
using Layout = std::array<double, 5> (*)(double s, const Tuv& r);

// One base formula in its four symmetries; reflection swaps left and right
// (the word `reflected_type`), a time flip reverses every segment.
void four_ways(Search& search, const Frame& frame, Formula formula, double fixed_part, int type, int reflected_type,
               Layout layout) {
  for (int k = 0; k < 4; ++k) {
    Tuv r{};
    if (formula(frame.variant(k), search.limit(fixed_part), r))
      search.offer(k < 2 ? type : reflected_type, layout(k % 2 == 0 ? 1.0 : -1.0, r));
  }
}

std::array<double, 5> three(double s, const Tuv& r) { return {s * r.t, s * r.u, s * r.v, 0.0, 0.0}; }
std::array<double, 5> three_backwards(double s, const Tuv& r) { return {s * r.v, s * r.u, s * r.t, 0.0, 0.0}; }
std::array<double, 5> four_u_minus_u(double s, const Tuv& r) { return {s * r.t, s * r.u, -s * r.u, s * r.v, 0.0}; }
std::array<double, 5> four_u_u(double s, const Tuv& r) { return {s * r.t, s * r.u, s * r.u, s * r.v, 0.0}; }
std::array<double, 5> quarter_second(double s, const Tuv& r) { return {s * r.t, -s * kHalfPi, s * r.u, s * r.v, 0.0}; }
std::array<double, 5> quarter_third(double s, const Tuv& r) { return {s * r.v, s * r.u, -s * kHalfPi, s * r.t, 0.0}; }
std::array<double, 5> two_quarters(double s, const Tuv& r) {
  return {s * r.t, -s * kHalfPi, s * r.u, -s * kHalfPi, s * r.v};
}

}  // namespace

const std::array<WordType, 18> kWordTypes = {{
    {{T::left, T::right, T::left}, 3},                            // 0
    {{T::right, T::left, T::right}, 3},                           // 1
    {{T::left, T::right, T::left, T::right}, 4},                  // 2
    {{T::right, T::left, T::right, T::left}, 4},                  // 3
    {{T::left, T::right, T::straight, T::left}, 4},               // 4
    {{T::right, T::left, T::straight, T::right}, 4},              // 5
    {{T::left, T::straight, T::right, T::left}, 4},               // 6
    {{T::right, T::straight, T::left, T::right}, 4},              // 7
    {{T::left, T::right, T::straight, T::right}, 4},              // 8
    {{T::right, T::left, T::straight, T::left}, 4},               // 9
    {{T::right, T::straight, T::right, T::left}, 4},              // 10
    {{T::left, T::straight, T::left, T::right}, 4},               // 11
    {{T::left, T::straight, T::right}, 3},                        // 12
    {{T::right, T::straight, T::left}, 3},                        // 13
    {{T::left, T::straight, T::left}, 3},                         // 14
    {{T::right, T::straight, T::right}, 3},                       // 15
    {{T::left, T::right, T::straight, T::left, T::right}, 5},     // 16
    {{T::right, T::left, T::straight, T::right, T::left}, 5},     // 17
}};

Word shortest_word(double x, double y, double phi, double bound, double cusp_cost, double reverse_factor) {
  const double sin_phi = std::sin(phi), cos_phi = std::cos(phi), turn = std::abs(mod2pi(phi));
  // Nothing can beat a bound that the straight line or the heading change already reaches.
  if (std::max(std::sqrt(x * x + y * y), turn) >= bound) return {};
  const Frame p(x, y, phi, sin_phi, cos_phi, turn);
  // The word read backwards reaches the target seen from the target.
  const Frame back(x * cos_phi + y * sin_phi, x * sin_phi - y * cos_phi, phi, sin_phi, cos_phi, turn);

  Search s(bound, cusp_cost, reverse_factor);
  // CSC
  four_ways(s, p, lp_sp_lp, 0.0, 14, 15, three);
  four_ways(s, p, lp_sp_rp, 0.0, 12, 13, three);
  // CCC
  four_ways(s, p, lp_rm_l, 0.0, 0, 1, three);
  four_ways(s, back, lp_rm_l, 0.0, 0, 1, three_backwards);
  // CCCC
  four_ways(s, p, lp_rup_lum_rm, 0.0, 2, 3, four_u_minus_u);
  four_ways(s, p, lp_rum_lum_rp, 0.0, 2, 3, four_u_u);
  // CCSC, with its quarter turn
  four_ways(s, p, lp_rm_sm_lm, kHalfPi, 4, 5, quarter_second);
  four_ways(s, p, lp_rm_sm_rm, kHalfPi, 8, 9, quarter_second);
  four_ways(s, back, lp_rm_sm_lm, kHalfPi, 6, 7, quarter_third);
  four_ways(s, back, lp_rm_sm_rm, kHalfPi, 10, 11, quarter_third);
  // CCSCC, with its two quarter turns
  four_ways(s, p, lp_rm_s_lm_rp, kPi, 16, 17, two_quarters);
  return s.best();
}

}  // namespace parkstack::planner::rs
