#pragma once
// CLI11 validators whose messages a user can act on: "1s is not a number",
// not a range with 300 digits.
#include <string>

#include <CLI/CLI.hpp>

namespace parkstack::app {

/// A finite number, optionally at least `min`.
CLI::Validator number_check(double min = -1e300);
/// A finite number above zero (a time budget: zero would plan nothing).
CLI::Validator positive_check();
/// A non-negative whole number.
CLI::Validator count_check();
/// A seed: a whole number from 0 to 2^64 - 1 (not negative, which CLI11 would wrap).
CLI::Validator seed_check();
/// A file name ending in `extension` (".json"): an output in the wrong format is refused, not written.
CLI::Validator extension_check(const std::string& extension);
/// One of the names.
CLI::Validator name_check(const std::vector<std::string>& names);

}  // namespace parkstack::app
