#include "wavedir/models/checkpoint.hpp"

#include <algorithm>
#include <cstring>

#include "wavedir/core/error.hpp"

namespace wavedir::models {

const std::vector<std::string>& supported_checkpoint_versions() {
  static const std::vector<std::string> versions = {kCheckpointVersion};
  return versions;
}

namespace {

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

std::string where(const io::SafetensorsFile& file) { return file.source.empty() ? "checkpoint" : file.source; }

}  // namespace

io::SafetensorsFile checkpoint_file(const Model<float>& model, const Metadata& extra) {
  io::SafetensorsFile file;
  for (const auto& [key, value] : extra) {
    if (key == "format" || key == "format_version" || key == "model_type" || key == "model")
      throw ConfigError("checkpoint metadata key '" + key + "' is reserved");
    file.metadata[key] = value;
  }
  file.metadata["format"] = kCheckpointFormat;
  file.metadata["format_version"] = kCheckpointVersion;
  file.metadata["model_type"] = model.type();
  file.metadata["model"] = model.config().dump();
  for (const auto& e : model.parameter_table()) file.add_f32(e.name, e.shape, model.params() + e.offset);
  // Buffers (batch norm's running statistics, F32, and num_batches_tracked, I64), as in PyTorch's state_dict.
  for (const auto& e : model.buffer_table()) {
    if (e.int64) file.add_i64(e.name, e.shape, model.counters() + e.offset);
    else file.add_f32(e.name, e.shape, model.buffers() + e.offset);
  }
  return file;
}

Checkpoint checkpoint_from_file(const io::SafetensorsFile& file) {
  const std::string src = where(file);
  auto meta = [&](const char* key) -> const std::string& {
    auto it = file.metadata.find(key);
    if (it == file.metadata.end()) throw DataError(src + ": not a wavedir model checkpoint (metadata '" + key + "' missing)");
    return it->second;
  };
  if (meta("format") != kCheckpointFormat)
    throw DataError(src + ": format is '" + meta("format") + "', expected '" + kCheckpointFormat + "'");
  const std::string& version = meta("format_version");
  const auto& supported = supported_checkpoint_versions();
  if (std::find(supported.begin(), supported.end(), version) == supported.end())
    throw DataError(src + ": checkpoint format_version '" + version + "' is not supported (this build reads " +
                    joined(supported) + ")");
  nlohmann::json config;
  try {
    config = nlohmann::json::parse(meta("model"));
  } catch (const nlohmann::json::exception& e) {
    throw DataError(src + ": metadata 'model' is not valid JSON: " + e.what());
  }
  Checkpoint ck;
  try {
    ck.model = make_model<float>(config);
  } catch (const ConfigError& e) {
    throw DataError(src + ": " + e.what());
  }
  for (const auto& e : ck.model->parameter_table()) {
    const std::vector<float> values = file.get_f32(e.name, e.shape);
    std::memcpy(ck.model->params() + e.offset, values.data(), sizeof(float) * values.size());
  }
  for (const auto& e : ck.model->buffer_table()) {
    if (e.int64) {
      const std::vector<std::int64_t> values = file.get_i64(e.name, e.shape);
      if (Index(values.size()) != e.size) throw DataError(src + ": tensor '" + e.name + "' has the wrong size");
      std::memcpy(ck.model->counters() + e.offset, values.data(), sizeof(std::int64_t) * values.size());
    } else {
      const std::vector<float> values = file.get_f32(e.name, e.shape);
      if (Index(values.size()) != e.size) throw DataError(src + ": tensor '" + e.name + "' has the wrong size");
      std::memcpy(ck.model->buffers() + e.offset, values.data(), sizeof(float) * values.size());
    }
  }
  // A tensor the model does not know means the file is not what its metadata claims.
  for (const auto& [name, tensor] : file.tensors) {
    (void)tensor;
    const auto& t = ck.model->parameter_table();
    const auto& bt = ck.model->buffer_table();
    if (std::none_of(t.begin(), t.end(), [&](const ParamEntry& e) { return e.name == name; }) &&
        std::none_of(bt.begin(), bt.end(), [&](const BufferEntry& e) { return e.name == name; }))
      throw DataError(src + ": tensor '" + name + "' is not a parameter of model type '" + ck.model->type() + "'");
  }
  ck.metadata = file.metadata;
  return ck;
}

void save_checkpoint(const Model<float>& model, const std::string& path, const Metadata& extra) {
  checkpoint_file(model, extra).save(path);
}

Checkpoint load_checkpoint(const std::string& path) {
  io::SafetensorsFile file = io::SafetensorsFile::load(path);
  if (file.source.empty()) file.source = path;
  return checkpoint_from_file(file);
}

}  // namespace wavedir::models
