#pragma once
// "Did you mean" suggestions for misspelt keys, column names and choices: the one place every
// area takes them from.
#include <string>
#include <string_view>
#include <vector>

namespace wavedir {

// The candidate nearest to `name` by case-insensitive edit distance when it is close enough
// to be a likely typo (names of three or more characters, at most max(2, length / 3) edits),
// else "".
std::string closest_name(std::string_view name, const std::vector<std::string>& candidates);

// " (did you mean 'x'?)" or "" when there is no close candidate.
std::string did_you_mean_suffix(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace wavedir
