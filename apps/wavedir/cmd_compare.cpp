// compare: every model of the `compare` section trained and scored on the same windows, over
// seeds, beside the training-free rows (the paper's Table III).
#include "commands.hpp"
#include "common.hpp"
#include "progress.hpp"
#include "wavedir/experiment/compare.hpp"
#include "wavedir/experiment/compare_params.hpp"
#include "wavedir/metrics/eval_params.hpp"
#include "wavedir/train/train_params.hpp"

namespace wavedir::app {

void add_compare_command(CLI::App& app) {
  struct Options {
    CommonOptions common;
    std::string data, out;
  };
  auto o = std::make_shared<Options>();
  const Sections sections = {&experiment::compare_section(), &train::train_section(), &metrics::eval_section()};
  auto* cmd = app.add_subcommand("compare", "train and compare every model on the same windows (the paper's Table III)");
  add_config_options(cmd, o->common, sections);
  cmd->add_option("--data,-d", o->data, "folder written by `wavedir window` (train.safetensors, test.safetensors)")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--out,-o", o->out,
                  "output folder: compare.json, compare.csv, compare.md and trials/ (a rerun reuses finished trials)")
      ->required();
  add_param_alias(cmd, o->common, "--jobs,-j", "compare.jobs");
  cmd->callback([o, sections] {
    const auto config = resolve_config(sections, o->common);
    auto plan = file_plan(o->common);
    plan.input("--data", o->data + "/train.safetensors");
    plan.input("--data", o->data + "/test.safetensors");
    plan.output_folder("--out", o->out);
    io::OutputTransaction outputs(plan);  // compare.json, .csv, .md (trials/ are kept as they finish)
    // Over the epochs of all trials, so that a long trial moves the bar too; the log says when
    // each trial ends.
    ProgressBar bar("compare", "epochs");
    experiment::CompareCallbacks callbacks;
    callbacks.on_epoch = [&](std::int64_t done, std::int64_t total) { bar.update(done, total); };
    const auto run = experiment::run_compare(o->data, config, o->out, callbacks);
    bar.finish();
    outputs.commit();
    print_result(run.to_report());
  });
}

}  // namespace wavedir::app
