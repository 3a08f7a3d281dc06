#pragma once
// Hybrid A*'s settings as one table: the CLI flags, the experiment keys, the
// plan.json record and the range checks are all made from it.
#include <cmath>
#include <cstdio>
#include <string>
#include <variant>

#include "parkstack/planner/plan.hpp"

namespace parkstack::planner {

struct HybridSetting {
  const char* key;   // experiment key and plan.json key
  const char* flag;  // command-line flag
  const char* help;
  std::variant<double HybridAstarOptions::*, int HybridAstarOptions::*, bool HybridAstarOptions::*> member;
  double min = 0.0;  // inclusive range of a number
  double max = 0.0;
};

inline const HybridSetting kHybridSettings[] = {
    {"heading_bins", "--heading-bins", "Heading cells over a full turn (hybrid-astar only)",
     &HybridAstarOptions::heading_bins, 4, 3600},
    {"cell_size_m", "--cell-size", "x and y cell of the search (m, hybrid-astar only)", &HybridAstarOptions::cell_size_m,
     0.01, 10.0},
    {"contact_refinement", "--contact-refinement",
     "Lattice refinement for poses reached by a shortened primitive; 1: none (hybrid-astar only)",
     &HybridAstarOptions::contact_refinement, 1, 100},
    {"reverse_penalty", "--reverse-penalty", "Cost multiplier of driving in reverse, >= 1 (hybrid-astar only)",
     &HybridAstarOptions::reverse_penalty, 1.0, 100.0},
    {"turn_penalty", "--turn-penalty", "Cost multiplier of driving on an arc, >= 1 (hybrid-astar only)",
     &HybridAstarOptions::turn_penalty, 1.0, 100.0},
    {"steer_change_penalty_m", "--steer-change-penalty", "Cost added when the steering changes (m, hybrid-astar only)",
     &HybridAstarOptions::steer_change_penalty_m, 0.0, 1000.0},
    {"gear_change_penalty_m", "--gear-change-penalty", "Cost added at every cusp (m, hybrid-astar only)",
     &HybridAstarOptions::gear_change_penalty_m, 0.0, 1000.0},
    {"analytic_ratio", "--analytic-ratio", "Try the RS shot every h / (ratio x cell) expansions (hybrid-astar only)",
     &HybridAstarOptions::analytic_ratio, 1e-3, 1e6},
    {"heuristic_cell_m", "--heuristic-cell", "Cell of the 2D obstacle-distance heuristic (m, hybrid-astar only)",
     &HybridAstarOptions::heuristic_cell_m, 0.01, 10.0},
    {"from_tighter_end", "--from-tighter-end",
     "Search from whichever of init and goal has less clearance: true or false (hybrid-astar only)",
     &HybridAstarOptions::from_tighter_end},
};

/// The row of kHybridSettings with this key; nullptr when there is none.
inline const HybridSetting* hybrid_setting(const std::string& key) {
  for (const auto& s : kHybridSettings)
    if (key == s.key) return &s;
  return nullptr;
}

/// A value as given (a number, or true/false for a switch).
using SettingValue = std::variant<double, bool>;

/// Sets one setting; returns what is wrong with the value ("" when it is taken).
inline std::string apply_setting(HybridAstarOptions& o, const HybridSetting& s, const SettingValue& v) {
  if (auto* b = std::get_if<bool HybridAstarOptions::*>(&s.member)) {
    if (!std::holds_alternative<bool>(v)) return "must be true or false";
    o.**b = std::get<bool>(v);
    return "";
  }
  if (!std::holds_alternative<double>(v)) return "must be a number";
  const double x = std::get<double>(v);
  if (!(x >= s.min && x <= s.max)) {
    char range[64];
    std::snprintf(range, sizeof range, "must be in [%g, %g]", s.min, s.max);
    return range;
  }
  if (auto* i = std::get_if<int HybridAstarOptions::*>(&s.member)) {
    if (x != std::floor(x)) return "must be a whole number";
    o.**i = static_cast<int>(x);
  } else {
    o.*std::get<double HybridAstarOptions::*>(s.member) = x;
  }
  return "";
}

/// The setting's value in o.
inline SettingValue setting_value(const HybridAstarOptions& o, const HybridSetting& s) {
  if (auto* b = std::get_if<bool HybridAstarOptions::*>(&s.member)) return o.**b;
  if (auto* i = std::get_if<int HybridAstarOptions::*>(&s.member)) return static_cast<double>(o.**i);
  return o.*std::get<double HybridAstarOptions::*>(s.member);
}

}  // namespace parkstack::planner
