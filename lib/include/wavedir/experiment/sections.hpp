#pragma once
// Every config section wavedir knows, in pipeline order: the one list that validation of whole
// pipeline files, --help and docs/parameters.md come from.
#include <vector>

#include <nlohmann/json.hpp>

#include "wavedir/core/params.hpp"

namespace wavedir::experiment {

std::vector<const params::Section*> all_sections();

// The rules across sections, on a resolved config, for `wavedir check`: sweep.grid's keys and
// values against the sections a trial varies (when the grid is not empty) and compare's models
// against the train section. ConfigError listing every problem.
void check_across_sections(const nlohmann::json& resolved);

}  // namespace wavedir::experiment
