// train: a checkpoint from window files (docs/design.md §5).
#include "commands.hpp"
#include "driver.hpp"
#include "progress.hpp"
#include "wavedir/experiment/train_run.hpp"

namespace wavedir::app {

void add_train_command(CLI::App& app) {
  struct Options {
    CommonOptions common;
    std::string data;
    experiment::TrainOutputs outputs;
  };
  auto o = std::make_shared<Options>();
  const auto& spec = experiment::command_spec("train");
  auto* cmd = add_command(app, spec, "train a model on window files (DIR/train.safetensors)", o->common);
  cmd->add_option("--data,-d", o->data, "folder written by `wavedir window`, or a train.safetensors file")
      ->required()
      ->check(CLI::ExistingPath);
  cmd->add_option("--out,-o", o->outputs.checkpoint, "checkpoint to write (.safetensors)")->required();
  cmd->add_option("--report", o->outputs.report, "also write the report JSON here");
  cmd->add_option("--epochs-log", o->outputs.epochs_log, "write one JSON line per epoch here");
  cmd->add_flag("--resume", o->outputs.resume,
                "continue the interrupted training saved in OUT.resume (same config, data and build), to the same "
                "checkpoint as an uninterrupted run");
  cmd->callback([o, &spec] {
    run_command(spec, o->common,
                {{"--data", {o->data}}, {"--out", {o->outputs.checkpoint}}, {"--report", {o->outputs.report}},
                 {"--epochs-log", {o->outputs.epochs_log}}},
                [&](const nlohmann::json& config) {
                  ProgressBar bar("train", "batches");
                  train::TrainCallbacks callbacks;
                  const int epochs = config["train"]["epochs"].get<int>();
                  callbacks.on_batch = [&](int epoch, std::int64_t done, std::int64_t per_epoch) {
                    bar.update((epoch - 1) * per_epoch + done, epochs * per_epoch);
                  };
                  const auto result = experiment::run_train_command(config, o->data, o->outputs, callbacks);
                  bar.finish();
                  return result.to_report();
                });
  });
}

}  // namespace wavedir::app
