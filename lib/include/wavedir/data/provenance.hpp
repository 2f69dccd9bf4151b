#pragma once
// The settings a log went through, kept beside it (docs/design.md §4.1): clean writes
// <out>.provenance.json with its resolved section, segment adds its own to its input's, window
// carries them into the window file and train into the checkpoint, so that eval and predict
// clean and segment a raw log as the model's data was, and a mismatch is said by name.
//
// The sidecar: {"format": "wavedir.provenance", "format_version": 1,
//               "stages": {"clean": {...resolved clean section...}, "segment": {...}}}
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace wavedir::data {

// "<log>.provenance.json".
std::string provenance_path(const std::string& log);

// The stages recorded beside `log`, or an empty object when it has no sidecar. DataError
// naming the sidecar when it is not a provenance file of this or an older version.
nlohmann::json read_provenance(const std::string& log);

// Writes the sidecar of `log` atomically (staged in the command's transaction when the command
// declares provenance_path(log) as an output).
void write_provenance(const std::string& log, const nlohmann::json& stages);

// The stages every one of `logs` records (an empty object when none records any; inputs without
// a sidecar are passed over with a warning). DataError naming two inputs and the first key
// whose settings differ: one window set is one way of cleaning and segmenting.
nlohmann::json common_provenance(const std::vector<std::string>& logs);

// The first key path ("clean.stationary.speed_mps") at which `a` and `b` differ, with both
// values ("clean.stationary.speed_mps: 0.2 against 0.3"), or "" when they are equal.
std::string first_difference(const nlohmann::json& a, const nlohmann::json& b, const std::string& path);

}  // namespace wavedir::data
