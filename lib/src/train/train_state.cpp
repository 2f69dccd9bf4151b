#include "wavedir/train/train_state.hpp"

#include <charconv>

#include "wavedir/core/error.hpp"

namespace wavedir::train {
namespace {

using Json = nlohmann::json;

Json position_json(const TrainState& st) {
  return {{"epoch", st.epoch},
          {"batches_done", st.batches_done},
          {"epoch_loss_sum", st.epoch_loss_sum},
          {"adam_steps", st.adam_steps},
          {"best_epoch", st.best_epoch},
          {"best_val_loss", st.best_val_loss ? Json(*st.best_val_loss) : Json()},
          {"since_best", st.since_best},
          {"seconds", st.seconds}};
}

EpochStats epoch_from_json(const Json& j) {
  EpochStats e;
  e.epoch = j.at("epoch").get<int>();
  e.train_loss = j.at("train_loss").get<double>();
  if (!j.at("val_loss").is_null()) e.val_loss = j.at("val_loss").get<double>();
  e.windows_per_s = j.at("windows_per_s").get<double>();
  e.seconds = j.at("seconds").get<double>();
  return e;
}

const std::string& required(const models::Metadata& meta, const std::string& key, const std::string& path) {
  const auto it = meta.find(key);
  if (it == meta.end()) throw DataError(path + ": not a wavedir training state (metadata '" + key + "' missing)");
  return it->second;
}

}  // namespace

void save_train_state(const std::string& path, const models::Model<float>& model, const models::Metadata& checkpoint_meta,
                      const StateIdentity& identity, const TrainState* state) {
  models::Metadata meta = checkpoint_meta;
  meta["resume_format"] = kTrainStateFormat;
  meta["resume_format_version"] = std::to_string(kTrainStateFormatVersion);
  meta["resume_config_sha256"] = identity.config_sha256;
  meta["resume_data_sha256"] = identity.data_sha256;
  meta["resume_build"] = identity.build;
  io::SafetensorsFile file = models::checkpoint_file(model, meta);
  if (state) {
    const TrainState& st = *state;
    file.metadata["resume_position"] = position_json(st).dump();
    Json history = Json::array();
    for (const auto& e : st.history) history.push_back(epoch_record(e));
    file.metadata["resume_history"] = history.dump();
    const auto n = [](std::size_t size) { return std::vector<std::int64_t>{std::int64_t(size)}; };
    file.add_i64("resume/order", n(st.order.size()), st.order.data());
    file.add_f32("resume/adam_m", n(st.adam_m.size()), st.adam_m.data());
    file.add_f32("resume/adam_v", n(st.adam_v.size()), st.adam_v.data());
    if (!st.best_params.empty()) file.add_f32("resume/best_params", n(st.best_params.size()), st.best_params.data());
    if (!st.best_buffers.empty()) file.add_f32("resume/best_buffers", n(st.best_buffers.size()), st.best_buffers.data());
    if (!st.best_counters.empty())
      file.add_i64("resume/best_counters", n(st.best_counters.size()), st.best_counters.data());
  }
  file.save(path);
}

LoadedTrainState load_train_state(const std::string& path) {
  io::SafetensorsFile file = io::SafetensorsFile::load(path);
  if (file.source.empty()) file.source = path;
  const auto& meta = file.metadata;
  if (required(meta, "resume_format", path) != kTrainStateFormat)
    throw DataError(path + ": resume_format is '" + meta.at("resume_format") + "', expected '" + kTrainStateFormat + "'");
  const std::string& version = required(meta, "resume_format_version", path);
  int v = 0;
  const auto [ptr, ec] = std::from_chars(version.data(), version.data() + version.size(), v);
  if (version.empty() || ec != std::errc() || ptr != version.data() + version.size() || v < 1)
    throw DataError(path + ": resume_format_version must be an integer >= 1, got \"" + version + "\"");
  if (v > kTrainStateFormatVersion)
    throw DataError(path + ": training state resume_format_version " + version + " is newer than this build reads (" +
                    std::to_string(kTrainStateFormatVersion) + "): resume it with a newer wavedir");
  LoadedTrainState out;
  out.identity = {required(meta, "resume_config_sha256", path), required(meta, "resume_data_sha256", path),
                  required(meta, "resume_build", path)};
  out.checkpoint = models::checkpoint_from_file(file);
  const auto pos_it = meta.find("resume_position");
  if (pos_it == meta.end()) return out;

  TrainState st;
  try {
    const Json pos = Json::parse(pos_it->second);
    st.epoch = pos.at("epoch").get<int>();
    st.batches_done = pos.at("batches_done").get<std::int64_t>();
    st.epoch_loss_sum = pos.at("epoch_loss_sum").get<double>();
    st.adam_steps = pos.at("adam_steps").get<long long>();
    st.best_epoch = pos.at("best_epoch").get<int>();
    if (!pos.at("best_val_loss").is_null()) st.best_val_loss = pos.at("best_val_loss").get<double>();
    st.since_best = pos.at("since_best").get<int>();
    st.seconds = pos.at("seconds").get<double>();
    for (const auto& e : Json::parse(required(meta, "resume_history", path))) st.history.push_back(epoch_from_json(e));
  } catch (const Json::exception& e) {
    throw DataError(path + ": training state metadata 'resume_position' or 'resume_history' is malformed (" +
                    std::string(e.what()) + ")");
  }
  const auto params = std::int64_t(out.checkpoint.model->num_params());
  st.order = file.get_i64("resume/order", {-1});
  st.adam_m = file.get_f32("resume/adam_m", {params});
  st.adam_v = file.get_f32("resume/adam_v", {params});
  if (file.has("resume/best_params")) {
    st.best_params = file.get_f32("resume/best_params", {params});
    if (out.checkpoint.model->num_buffers() > 0)
      st.best_buffers = file.get_f32("resume/best_buffers", {std::int64_t(out.checkpoint.model->num_buffers())});
    if (out.checkpoint.model->num_counters() > 0)
      st.best_counters = file.get_i64("resume/best_counters", {std::int64_t(out.checkpoint.model->num_counters())});
  }
  if (st.epoch < 1 || st.batches_done < 0 || st.adam_steps < 0 || st.order.empty())
    throw DataError(path + ": training state position is out of range (epoch " + std::to_string(st.epoch) + ", batch " +
                    std::to_string(st.batches_done) + ")");
  out.state = std::move(st);
  return out;
}

std::string identity_mismatch(const StateIdentity& found, const StateIdentity& expected) {
  if (found.config_sha256 != expected.config_sha256) return "it was written for another config";
  if (found.data_sha256 != expected.data_sha256) return "it was written for other training data";
  if (found.build != expected.build)
    return "it was written by another build (" + found.build + "; this is " + expected.build + ")";
  return "";
}

}  // namespace wavedir::train
