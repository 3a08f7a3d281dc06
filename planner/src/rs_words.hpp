#pragma once
// Our Reeds-Shepp solver: the shortest of the 48 words of
//   J. A. Reeds and L. A. Shepp, "Optimal paths for a car that goes both
//   forwards and backwards", Pacific J. Math. 145(2), 1990, section 8,
// with the corrections to formulas 8.3/8.4 and 8.11 that OMPL's
// ReedsSheppStateSpace makes (OMPL stays in the build as the oracle:
// tests/planner/rs_oracle_test.cpp). The 48 words come from 8 base formulas,
// each tried as written, time-flipped (x, y, phi) -> (-x, y, -phi), reflected
// (x, -y, -phi) and both (-x, -y, phi); the CCC and CCSC formulas also
// backwards (the word read in reverse order).
//
// What makes it faster than OMPL's: sin and cos of phi are computed once, not
// in every formula; mod2pi needs no fmod for the angles that occur; and a
// bound (the best cost so far) rejects a word before its arctangents when a
// part of its length already reaches the bound.
#include <array>
#include <limits>

namespace parkstack::planner::rs {

enum class Turn : unsigned char { left, straight, right };

/// One of the 18 segment-type sequences (OMPL's reedsSheppPathType table).
struct WordType {
  std::array<Turn, 5> turns;
  int count;  // 3, 4 or 5 segments
};
extern const std::array<WordType, 18> kWordTypes;

/// The shortest word found, in units of the turning radius.
struct Word {
  double length = std::numeric_limits<double>::infinity();
  int type = -1;  // index into kWordTypes; -1 when none beats the bound
  std::array<double, 5> lengths{};  // signed: negative is reverse
};

/// The shortest word from (0, 0, 0) to (x, y, phi), lengths in turning radii,
/// considering only words shorter than `bound` (none found: type -1). With a
/// cusp_cost (turning radii per change of direction) or a reverse_factor (a
/// reverse segment's length counts that many times), neither in Reeds & Shepp, the
/// cheapest of the same candidate words by forward length + reverse_factor x
/// reverse length + cusp_cost per cusp, its cost below `bound`. The candidates are
/// the shortest of each family, so with these costs the answer is the cheapest of
/// them, not always the cheapest path of all.
Word shortest_word(double x, double y, double phi, double bound = std::numeric_limits<double>::infinity(),
                   double cusp_cost = 0.0, double reverse_factor = 1.0);

}  // namespace parkstack::planner::rs
