#include "wavedir/experiment/train_run.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <vector>

#include <spdlog/spdlog.h>

#include "wavedir/core/angles.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/core/sha256.hpp"
#include "wavedir/core/version.hpp"
#include "wavedir/data/clean.hpp"
#include "wavedir/data/provenance.hpp"
#include "wavedir/data/schema.hpp"
#include "wavedir/data/segment.hpp"
#include "wavedir/io/atomic_file.hpp"
#include "wavedir/io/output_plan.hpp"
#include "wavedir/models/checkpoint.hpp"
#include "wavedir/train/train_params.hpp"
#include "wavedir/train/train_state.hpp"

namespace wavedir::experiment {

TrainingDirections training_directions(const data::WindowSet& s) {
  CircularMean rel, wave;
  for (std::int64_t i = 0; i < s.count; ++i) {
    const double r = std::atan2(s.y[2 * i + 1], s.y[2 * i]);
    rel.add(r);
    wave.add(s.yaw[static_cast<std::size_t>(i)] - r);
  }
  return {rel.mean(), wave.mean()};
}

namespace {

models::Metadata as_metadata(const nlohmann::json& meta) {
  models::Metadata out;
  for (auto it = meta.begin(); it != meta.end(); ++it) out[it.key()] = it.value().get<std::string>();
  return out;
}

long long test_stop_after_step() {
  const char* v = std::getenv(kTestStopAfterStepEnv);
  if (!v || !*v) return 0;
  char* end = nullptr;
  const long long k = std::strtoll(v, &end, 10);
  if (*end != '\0' || k < 1) throw ConfigError(std::string(kTestStopAfterStepEnv) + "=" + v + ": expected an integer >= 1");
  return k;
}

// The state at resume.path when it may be continued; else nullopt after a warning (a trial), or
// an error naming the file (train --resume).
std::optional<train::LoadedTrainState> usable_state(const TrainResume& resume, const train::StateIdentity& identity) {
  std::error_code ec;
  if (!std::filesystem::exists(resume.path, ec)) {
    if (resume.required)
      throw ConfigError(resume.path + ": no training state to resume (it is written when a training is interrupted; "
                        "run without --resume to start)");
    return std::nullopt;
  }
  const auto refuse = [&](const std::string& why) -> std::optional<train::LoadedTrainState> {
    if (resume.required) throw ConfigError(resume.path + ": cannot resume: " + why);
    spdlog::warn("{}: not resumed ({}); training from the start", resume.path, why);
    return std::nullopt;
  };
  train::LoadedTrainState loaded;
  try {
    loaded = train::load_train_state(resume.path);
  } catch (const DataError& e) {
    if (resume.required) throw;
    return refuse(e.what());
  }
  if (const auto why = train::identity_mismatch(loaded.identity, identity); !why.empty()) return refuse(why);
  if (!loaded.state) {
    const auto it = loaded.checkpoint.metadata.find("incomplete");
    return refuse("it holds no training to continue, only the last good parameters (" +
                  (it == loaded.checkpoint.metadata.end() ? std::string("stopped") : it->second) + ")");
  }
  return loaded;
}

// The clean or segment settings the checkpoint records, so that eval and predict treat a raw
// log as the model's data was treated: those the windows' logs went through (their provenance,
// data/provenance.hpp) when recorded, else the config's. A config that gives other settings
// than the data's own is refused by name; one that gives none (or only the defaults) defers.
nlohmann::json stage_settings(const nlohmann::json& config, const data::WindowSet& train_set, const params::Section& section) {
  const std::string& stage = section.name;
  const nlohmann::json given = config.value(stage, nlohmann::json::object());
  const nlohmann::json recorded = train_set.info.contains("provenance") && train_set.info["provenance"].contains(stage)
                                      ? train_set.info["provenance"][stage]
                                      : nlohmann::json();
  if (recorded.is_null()) {
    if (train_set.info.contains("provenance"))  // written by a window that reads provenance: the logs had none
      spdlog::warn("the windows do not record how their logs went through {}; the checkpoint records the config's {} "
                   "section, which eval and predict will use on raw logs",
                   stage, stage);
    return given;
  }
  if (given.empty() || given == recorded || given == params::with_defaults(section, nlohmann::json::object()))
    return recorded;
  throw ConfigError("/" + stage + ": the windows' logs went through other " + stage + " settings than the config gives (" +
                    data::first_difference(recorded, given, stage) +
                    ", recorded against given); give none, and the checkpoint records the data's own");
}

}  // namespace

TrainingResult run_train(const nlohmann::json& config, const data::WindowSet& train_set, const train::TrainCallbacks& callbacks,
                   const TrainResume& resume) {
  const auto train_config = train::train_binder().read_checked(config.at("train"), "train config");
  TrainingResult run;
  const auto dirs = training_directions(train_set);
  nlohmann::json window_config = train_set.info.contains("window_config") ? train_set.info["window_config"] : nlohmann::json();
  run.checkpoint_meta = {
      {"n", std::to_string(train_set.n)},
      {"rate_hz", nlohmann::json(train_set.rate_hz).dump()},
      {"feature_names", nlohmann::json(train_set.feature_names).dump()},
      {"standardization", nlohmann::json{{"mode", train_set.info.value("standardize", "train")},
                                         {"mean", train_set.feature_mean},
                                         {"std", train_set.feature_std}}
                              .dump()},
      {"train_config", config.at("train").dump()},
      {"clean_config", stage_settings(config, train_set, data::clean_section()).dump()},
      {"segment_config", stage_settings(config, train_set, data::segment_section()).dump()},
      {"window_config", window_config.dump()},
      {"training_mean_rel_deg", nlohmann::json(rad_to_deg(dirs.mean_rel)).dump()},
      {"training_mean_wave_dir_deg", nlohmann::json(wrap360(rad_to_deg(dirs.mean_wave_dir))).dump()},
      {"windows_info", train_set.info.dump()},
  };
  const train::StateIdentity identity{resume.config_sha256, resume.data_sha256, version_line()};
  std::optional<train::TrainState> from;
  // The interrupted training's own state first, then a rung's pause to continue.
  std::vector<TrainResume> sources;
  if (resume.resume && !resume.path.empty()) sources.push_back(resume);
  if (!resume.start_from.empty()) {
    TrainResume rung = resume;
    rung.path = resume.start_from;
    rung.required = false;
    sources.push_back(rung);
  }
  for (const auto& source : sources) {
    if (auto loaded = usable_state(source, identity)) {
      run.model = std::move(loaded->checkpoint.model);
      from = std::move(loaded->state);
      spdlog::info("resuming {} at epoch {}, batch {}", source.path, from->epoch, from->batches_done + 1);
      run.resumed_from = nlohmann::json{{"epoch", from->epoch}, {"batches_done", from->batches_done}};
      break;
    }
  }
  if (!run.model)
    run.model = models::make_model<float>(train::model_config(train_config, train_set),
                                          train_config.seed);
  train::Trainer trainer(*run.model, train_config);
  train::ResumeHooks hooks;
  hooks.from = from ? &*from : nullptr;
  hooks.stop_after_step = test_stop_after_step();
  const auto meta = as_metadata(run.checkpoint_meta);
  bool stopping = false;  // on_stop ran: an error after it is the stop's, not a non-finite loss
  if (!resume.path.empty())
    hooks.on_stop = [&](const train::TrainState& st) {
      stopping = true;
      auto m = meta;
      m["incomplete"] = "interrupted after epoch " + std::to_string(st.epoch) + ", batch " +
                        std::to_string(st.batches_done) + " (continue with --resume)";
      try {
        train::save_train_state(resume.path, *run.model, m, identity, &st);
      } catch (const std::exception& e) {
        // Said by name: a stop on a full disk must not read like one that kept the work.
        throw DataError(resume.path + ": the training state could not be saved (" + e.what() +
                        "); this training cannot be resumed");
      }
      spdlog::warn("interrupted: the training state is saved in {}", resume.path);
    };
  hooks.pause_after_epoch = resume.pause_after_epoch;
  if (resume.pause_after_epoch > 0)
    hooks.on_pause = [&](const train::TrainState& st) {
      auto m = meta;
      m["incomplete"] = "paused after epoch " + std::to_string(st.epoch - 1) + " (a rung of a sweep's successive halving)";
      train::save_train_state(resume.pause_path, *run.model, m, identity, &st);
    };
  bool stepped = false;  // a DataError before the first step (data that does not fit) saves nothing
  train::TrainCallbacks wrapped = callbacks;
  wrapped.on_batch = [&](int epoch, std::int64_t done, std::int64_t per_epoch) {
    stepped = true;
    if (callbacks.on_batch) callbacks.on_batch(epoch, done, per_epoch);
  };
  spdlog::info("training {} on {} windows for {} epochs", run.model->type(), train_set.count, train_config.epochs);
  try {
    run.training = trainer.fit(train_set, nullptr, wrapped, hooks);
  } catch (const DataError& e) {
    // A non-finite loss: the model holds the last parameters that gave a finite loss. Keep them,
    // marked incomplete, so hours of training are not lost (never at the checkpoint path).
    if (!resume.path.empty() && stepped && !stopping) {
      auto m = meta;
      m["incomplete"] = e.what();
      train::save_train_state(resume.path, *run.model, m, identity, nullptr);
      spdlog::warn("training stopped ({}); the last good parameters are saved in {}", e.what(), resume.path);
    }
    throw;
  }
  nlohmann::json history = nlohmann::json::array();
  double wps = 0.0;
  for (const auto& e : run.training.history) {
    history.push_back(train::epoch_record(e));
    wps += e.windows_per_s;
  }
  run.report_results = {{"history", history},
                 {"final_train_loss", run.training.history.empty() ? nlohmann::json() : nlohmann::json(run.training.history.back().train_loss)},
                 {"train_windows", run.training.train_windows},
                 {"val_windows", run.training.val_windows},
                 {"parameters", run.model->num_params()},
                 {"model", run.model->config()},
                 {"stopped_early", run.training.stopped_early},
                 {"features", train_set.feature_names},
                 {"features_carry_heading", data::features_carry_heading(train_set.feature_names)},
                 {"training_mean_rel_deg", rad_to_deg(dirs.mean_rel)},
                 {"training_mean_wave_dir_deg", wrap360(rad_to_deg(dirs.mean_wave_dir))}};
  if (const auto& k = run.training.kappa) {
    // Read back by eval and predict (format_version 3: an older reader refuses the file).
    run.checkpoint_meta["kappa_scale"] = nlohmann::json(k->scale).dump();
    run.checkpoint_meta["kappa_outlier"] = nlohmann::json(k->outlier).dump();
    run.report_results["kappa_calibration"] = {
        {"scale", k->scale},
        {"outlier", k->outlier},
        {"validation_windows", k->windows},
        {"validation_coverage_68_pct", {{"before", k->coverage_before_pct[0]}, {"after", k->coverage_after_pct[0]}}},
        {"validation_coverage_95_pct", {{"before", k->coverage_before_pct[1]}, {"after", k->coverage_after_pct[1]}}}};
  }
  run.timings = {{"train_s", run.training.seconds},
                 {"windows_per_s", run.training.history.empty() ? 0.0 : wps / static_cast<double>(run.training.history.size())}};
  return run;
}

void save_train_run(const TrainingResult& run, const std::string& path) {
  models::save_checkpoint(*run.model, path, as_metadata(run.checkpoint_meta));
}

std::string resume_path(const std::string& checkpoint) { return checkpoint + ".resume"; }

TrainRun run_train_command(const nlohmann::json& config, const std::string& data, const TrainOutputs& outputs,
                                     const train::TrainCallbacks& callbacks) {
  train::train_binder().read_checked(config.at("train"), "train config");  // every config error before any work
  const std::string path = std::filesystem::is_directory(data) ? data + "/train.safetensors" : data;
  std::string data_sha256;  // hashed as it is loaded: the file is read once
  const auto set = data::load_windows(path, &data_sha256);
  // Before any training, so that nothing (not even an incomplete checkpoint) is written.
  if (set.count == 0) throw DataError(path + ": no training window to train on");
  TrainResume resume;
  resume.path = resume_path(outputs.checkpoint);
  resume.resume = outputs.resume;
  resume.required = true;
  resume.config_sha256 = sha256_hex(io::canonical_dump(config));
  resume.data_sha256 = data_sha256;
  std::error_code ec;
  if (!outputs.resume && std::filesystem::exists(resume.path, ec))
    spdlog::warn("{} holds an interrupted training (continue it with --resume); this run starts afresh and replaces it "
                 "if it is interrupted too",
                 resume.path);
  TrainRun out;
  const auto run = run_train(config, set, callbacks, resume);
  std::string epoch_lines;  // every epoch, those before a resume included
  for (const auto& e : run.training.history) epoch_lines += train::epoch_record(e).dump() + "\n";
  save_train_run(run, outputs.checkpoint);
  if (!outputs.epochs_log.empty()) io::write_file_atomic(outputs.epochs_log, epoch_lines);
  auto& report = out.report;
  report.set_config(config);
  report.add_input_read(path, data_sha256, set.count);
  report.set_seed(config["train"]["seed"].get<std::uint64_t>());
  report.set_threads(config["train"]["threads"].get<int>());
  report.results() = run.report_results;
  report.results()["checkpoint"] = outputs.checkpoint;
  if (!run.resumed_from.is_null()) report.results()["resumed_from"] = run.resumed_from;
  report.timings() = run.timings;
  report.finish();
  if (!outputs.report.empty()) report.write(outputs.report);
  // The finished checkpoint supersedes the state it continued.
  if (outputs.resume) std::filesystem::remove(resume.path, ec);
  return out;
}

}  // namespace wavedir::experiment
