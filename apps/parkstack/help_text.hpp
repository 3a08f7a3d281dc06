#pragma once
// How --help shows an option: its doc, then its unit and default in one form
// ("[m; default 1]"), under one of a few groups, so that every subcommand's help
// reads the same and a default is never guessed from CLI11's own notation.
#include <string>

#include <CLI/CLI.hpp>

namespace parkstack::app {

inline constexpr const char* kPlannerGroup = "Planner";
inline constexpr const char* kClosedLoopGroup = "Closed loop";
inline constexpr const char* kImperfectionsGroup = "Imperfections";
inline constexpr const char* kOutputsGroup = "Outputs";

/// "doc [unit; default value]", or "doc [default value]" without a unit.
std::string with_default(const std::string& doc, const std::string& unit, const std::string& default_text);

/// A number as a default is shown: "0.05", "25000", "1e-06".
std::string default_number(double v);

}  // namespace parkstack::app
