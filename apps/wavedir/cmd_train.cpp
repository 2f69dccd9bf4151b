// train: a checkpoint from window files (docs/design.md §5).
#include <filesystem>

#include "commands.hpp"
#include "common.hpp"
#include "progress.hpp"
#include "wavedir/data/clean.hpp"
#include "wavedir/data/segment.hpp"
#include "wavedir/experiment/train_run.hpp"
#include "wavedir/train/train_params.hpp"

namespace wavedir::app {

void add_train_command(CLI::App& app) {
  struct Options {
    CommonOptions common;
    std::string data;
    experiment::TrainOutputs outputs;
  };
  auto o = std::make_shared<Options>();
  // clean and segment go into the checkpoint: what a raw log must go through before the model.
  const Sections sections = {&train::train_section(), &data::clean_section(), &data::segment_section()};
  auto* cmd = app.add_subcommand("train", "train a model on window files (DIR/train.safetensors)");
  add_config_options(cmd, o->common, sections);
  cmd->add_option("--data,-d", o->data, "folder written by `wavedir window`, or a train.safetensors file")
      ->required()
      ->check(CLI::ExistingPath);
  cmd->add_option("--out,-o", o->outputs.checkpoint, "checkpoint to write (.safetensors)")->required();
  cmd->add_option("--report", o->outputs.report, "also write the report JSON here");
  cmd->add_option("--epochs-log", o->outputs.epochs_log, "write one JSON line per epoch here");
  cmd->add_flag("--resume", o->outputs.resume,
                "continue the interrupted training saved in OUT.resume (same config, data and build), to the same "
                "checkpoint as an uninterrupted run");
  cmd->callback([o, sections] {
    const auto config = resolve_config(sections, o->common);
    auto plan = file_plan(o->common);
    // The file train reads, so that --out beside it in the window folder is fine.
    plan.input("--data", std::filesystem::is_directory(o->data) ? o->data + "/train.safetensors" : o->data);
    plan.output_file("--out", o->outputs.checkpoint);
    plan.output_file("--report", o->outputs.report);
    plan.output_file("--epochs-log", o->outputs.epochs_log);
    io::OutputTransaction outputs(plan);
    ProgressBar bar("train", "batches");
    train::TrainCallbacks callbacks;
    const int epochs = config["train"]["epochs"].get<int>();
    callbacks.on_batch = [&](int epoch, std::int64_t done, std::int64_t per_epoch) {
      bar.update((epoch - 1) * per_epoch + done, epochs * per_epoch);
    };
    const auto result = experiment::run_train_command(config, o->data, o->outputs, callbacks);
    bar.finish();
    outputs.commit();
    print_result(result.to_report());
  });
}

}  // namespace wavedir::app
