#pragma once
// "did you mean ...?": the known name nearest to a mistyped one, for errors.
#include <optional>
#include <string>
#include <vector>

namespace parkstack::core {

/// Levenshtein distance: the edits (insert, delete, replace) from a to b.
std::size_t edit_distance(const std::string& a, const std::string& b);

/// The name fewest edits from `word`, if one is at most `max_edits` away (the first of a tie).
std::optional<std::string> closest_name(const std::string& word, const std::vector<std::string>& names, std::size_t max_edits = 2);

}  // namespace parkstack::core
