#pragma once
// Hybrid A*'s settings as one table (setting_table.hpp says what is made from it).
#include <string>

#include "parkstack/planner/options.hpp"
#include "parkstack/planner/setting_table.hpp"

namespace parkstack::planner {

using HybridSetting = Setting<HybridAstarOptions>;

inline const HybridSetting kHybridSettings[] = {
    {"heading_bins", "--heading-bins", "Heading cells over a full turn (hybrid-astar, portfolio)",
     &HybridAstarOptions::heading_bins, 4, 3600},
    {"cell_size_m", "--cell-size", "x and y cell of the search (m, hybrid-astar, portfolio)", &HybridAstarOptions::cell_size_m,
     0.01, 10.0},
    {"contact_refinement", "--contact-refinement",
     "Lattice refinement for poses reached by a shortened primitive; 1: none (hybrid-astar, portfolio)",
     &HybridAstarOptions::contact_refinement, 1, 100},
    {"reverse_penalty", "--reverse-penalty", "Cost multiplier of driving in reverse, >= 1 (hybrid-astar, portfolio)",
     &HybridAstarOptions::reverse_penalty, 1.0, 100.0},
    {"turn_penalty", "--turn-penalty", "Cost multiplier of driving on an arc, >= 1 (hybrid-astar, portfolio)",
     &HybridAstarOptions::turn_penalty, 1.0, 100.0},
    {"steer_change_penalty_m", "--steer-change-penalty", "Cost added when the steering changes (m, hybrid-astar, portfolio)",
     &HybridAstarOptions::steer_change_penalty_m, 0.0, 1000.0},
    {"gear_change_penalty_m", "--gear-change-penalty", "Cost added at every cusp (m, hybrid-astar, portfolio)",
     &HybridAstarOptions::gear_change_penalty_m, 0.0, 1000.0},
    {"analytic_ratio", "--analytic-ratio", "Try the RS shot every h / (ratio x cell) expansions (hybrid-astar, portfolio)",
     &HybridAstarOptions::analytic_ratio, 1e-3, 1e6},
    {"heuristic_cell_m", "--heuristic-cell", "Cell of the 2D obstacle-distance heuristic (m, hybrid-astar, portfolio)",
     &HybridAstarOptions::heuristic_cell_m, 0.01, 10.0},
    {"from_tighter_end", "--from-tighter-end",
     "Search from whichever of init and goal has less clearance: true or false (hybrid-astar, portfolio)",
     &HybridAstarOptions::from_tighter_end},
};

/// The row of kHybridSettings with this key; nullptr when there is none.
inline const HybridSetting* hybrid_setting(const std::string& key) { return find_setting(kHybridSettings, key); }

}  // namespace parkstack::planner
