#pragma once
// The `agents` list of the scenario JSON format (scenarios/README.md, "Agents"):
// read with every field checked, and written back.
#include <vector>

#include <nlohmann/json.hpp>

#include "json_reader.hpp"
#include "parkstack/core/agents.hpp"

namespace parkstack::scenarios::detail {

/// Reads an array of agents; `offset` is subtracted from every coordinate (a recentred scenario's origin).
std::vector<core::Agent> read_agents(const JsonField& list, const Eigen::Vector2d& offset);
/// The agents as the format writes them, `offset` added back.
nlohmann::json agents_json(const std::vector<core::Agent>& agents, const Eigen::Vector2d& offset);

}  // namespace parkstack::scenarios::detail
