#pragma once
// Model checkpoints (DESIGN.md §4): safetensors with every parameter under its PyTorch
// state_dict key and layout (F32), and every buffer (batch norm's running_mean and running_var
// F32, num_batches_tracked I64), so the twin in scripts/torch_models.py accepts it with
// load_state_dict(strict=True). Metadata:
//   format = "wavedir.model", format_version = "1",
//   model_type = "lstm", model = config() as JSON ({"type", "features", "steps", "hidden", ...}),
//   plus whatever the caller adds (n, rate_hz, feature names, standardization, stage configs).
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "wavedir/io/safetensors.hpp"
#include "wavedir/models/model.hpp"

namespace wavedir::models {

inline constexpr const char* kCheckpointFormat = "wavedir.model";
inline constexpr const char* kCheckpointVersion = "1";
const std::vector<std::string>& supported_checkpoint_versions();

using Metadata = std::map<std::string, std::string>;

struct Checkpoint {
  std::unique_ptr<Model<float>> model;
  Metadata metadata;  // everything in __metadata__, the caller's keys included
};

// The file in memory. It holds the parameters and buffers only (an extra tensor would make
// PyTorch's strict load fail). `extra` may not redefine the four reserved keys (ConfigError).
io::SafetensorsFile checkpoint_file(const Model<float>& model, const Metadata& extra = {});
// Rebuilds the model from the file: DataError (naming the file) for another format, a version
// other than the supported ones (naming both), a missing or misshapen parameter, or a tensor
// that is not a parameter of the model.
Checkpoint checkpoint_from_file(const io::SafetensorsFile& file);

void save_checkpoint(const Model<float>& model, const std::string& path, const Metadata& extra = {});
Checkpoint load_checkpoint(const std::string& path);

}  // namespace wavedir::models
