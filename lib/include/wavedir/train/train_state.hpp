#pragma once
// The resumable state of a stopped training (`M.resume` beside `wavedir train --out M`, and
// DIR/<id>.resume of a compare or sweep trial): one safetensors file that is at the same time a
// loadable checkpoint of the parameters it stopped with (models::load_checkpoint and `wavedir
// eval --model` read it; metadata `incomplete` says why it stopped) and the rest of the
// TrainState under tensor names "resume/..." and metadata keys "resume_...":
//   resume_format = "wavedir.train_state", resume_format_version = "1" (kTrainStateFormatVersion),
//   resume_config_sha256, resume_data_sha256, resume_build (what must match to continue),
//   resume_position (JSON: epoch, batches_done, epoch_loss_sum, adam_steps, best_epoch,
//   best_val_loss, since_best, seconds), resume_history (JSON: epoch records); tensors
//   resume/order (I64: the epoch's shuffled order, which the seeded shuffles regenerate and a
//   resume checks), resume/adam_m, resume/adam_v (F32), and with early stopping's best-so-far
//   resume/best_params, resume/best_buffers (F32), resume/best_counters (I64).
// A state written after a non-finite loss holds the last good parameters but no resume_position:
// a checkpoint to inspect, not a training to continue.
#include <optional>
#include <string>

#include "wavedir/models/checkpoint.hpp"
#include "wavedir/train/trainer.hpp"

namespace wavedir::train {

inline constexpr const char* kTrainStateFormat = "wavedir.train_state";
// The layout this build writes and the newest it reads; a newer file is refused by name.
inline constexpr int kTrainStateFormatVersion = 1;

// What a state belongs to: a resume continues only the same config, data and build (another
// binary may round differently and would not reach the same parameters).
struct StateIdentity {
  std::string config_sha256, data_sha256, build;
  bool operator==(const StateIdentity& o) const {
    return config_sha256 == o.config_sha256 && data_sha256 == o.data_sha256 && build == o.build;
  }
};

// Writes the file atomically (io::AtomicFile: a kill at any moment leaves the previous file).
// `checkpoint_meta` is what the finished checkpoint would carry, plus `incomplete` = the reason.
// Without `state` only the parameters and the identity are written (a non-finite loss).
void save_train_state(const std::string& path, const models::Model<float>& model,
                      const models::Metadata& checkpoint_meta, const StateIdentity& identity,
                      const TrainState* state);

struct LoadedTrainState {
  models::Checkpoint checkpoint;    // the model with the parameters and buffers it stopped with
  StateIdentity identity;
  std::optional<TrainState> state;  // absent: stopped on a non-finite loss, nothing to continue
};
// DataError naming the file: not a train state, unreadable or inconsistent, or a
// resume_format_version newer than this build reads.
LoadedTrainState load_train_state(const std::string& path);

// Why `found` may not be continued as `expected` ("its config differs", ...), or "" when it may.
std::string identity_mismatch(const StateIdentity& found, const StateIdentity& expected);

}  // namespace wavedir::train
