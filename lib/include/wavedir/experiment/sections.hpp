#pragma once
// Every config section wavedir knows, in pipeline order: the one list that validation of whole
// pipeline files, --help and docs/parameters.md come from.
#include <vector>

#include "wavedir/core/params.hpp"

namespace wavedir::experiment {

std::vector<const params::Section*> all_sections();

}  // namespace wavedir::experiment
