#pragma once
// CLI11 validators whose messages a user can act on: "1s is not a number",
// not a range with 300 digits.
#include <string>

#include <CLI/CLI.hpp>

namespace parkstack::app {

/// A finite number, optionally at least `min`.
CLI::Validator number_check(double min = -1e300);
/// A non-negative whole number.
CLI::Validator count_check();
/// One of the names.
CLI::Validator name_check(const std::vector<std::string>& names);

}  // namespace parkstack::app
