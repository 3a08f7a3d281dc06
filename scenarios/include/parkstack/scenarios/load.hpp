#pragma once
// Loading and saving scenarios. Every failure throws core::InputError naming
// the file, the field (a JSON pointer) and the problem.
#include <filesystem>
#include <string>
#include <vector>

#include "parkstack/core/scenario.hpp"
#include "parkstack/scenarios/settings.hpp"

namespace parkstack::scenarios {

/// Loads a scenario by extension: .json (our format) or .csv (a TPCAP case).
/// The settings sections are read but not interpreted: stack::load_setup does that.
core::Scenario load(const std::filesystem::path& file);
/// The scenario and the settings its file carries.
ScenarioFile load_file(const std::filesystem::path& file);

/// Parses our JSON format; `where` names the source in error messages.
core::Scenario parse_json(const std::string& text, const std::string& where);
ScenarioFile parse_json_file(const std::string& text, const std::string& where);
/// Parses a TPCAP case (scenarios/README.md, "TPCAP"), recentred on its initial
/// pose, its polygons cleaned (core::clean_polygon); the notes say what was cleaned.
ScenarioFile parse_tpcap_file(const std::string& text, const std::string& where);
core::Scenario parse_tpcap(const std::string& text, const std::string& where);

/// Reads an agents file ({"agents": [...]}, the list of the scenario format) whose
/// coordinates are in a scenario file's own frame (`origin`: its recentring, subtracted).
std::vector<core::Agent> parse_agents(const std::string& text, const std::string& where, const Eigen::Vector2d& origin);
/// Adds an agents file's agents to a scenario (`--agents`): names must be new, and
/// each is checked against the scenario as the file's own agents are.
void add_agents_file(core::Scenario& scenario, const std::filesystem::path& file);

/// Serialises to our JSON format (in the scenario's own, possibly recentred, coordinates).
std::string to_json(const core::Scenario& scenario);

/// Checks that a *.schema.json file (the format's own schema) is well-formed JSON.
void check_json_schema_file(const std::filesystem::path& file);

/// Reads a whole file, refusing directories and files over 64 MiB.
std::string read_text_file(const std::filesystem::path& file);

}  // namespace parkstack::scenarios
