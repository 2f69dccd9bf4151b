#pragma once
// "Did you mean" suggestions for misspelt column names and format-file keys.
#include <string>
#include <string_view>
#include <vector>

namespace wavedir::io::detail {

// The candidate nearest to `name` by edit distance when it is close enough to be a likely
// typo (at most a third of the name's length), else "".
std::string closest_name(std::string_view name, const std::vector<std::string>& candidates);

// " (did you mean 'x'?)" or "" when there is no close candidate.
std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace wavedir::io::detail
