// sweep: every configuration of a hyperparameter grid trained and scored over seeds (the
// paper's Table II), in parallel, resumable and shardable trials; `sweep merge` combines shards.
// Which files survive a failure or Ctrl-C (finished trials and window sets) is declared in the
// library with the command (experiment/command_spec.hpp).
#include "commands.hpp"
#include "driver.hpp"
#include "progress.hpp"
#include "wavedir/core/error.hpp"
#include "wavedir/experiment/sweep.hpp"

namespace wavedir::app {

void add_sweep_command(CLI::App& app) {
  struct Options {
    CommonOptions common;
    std::string data, out, merge_out;
    std::vector<std::string> inputs, shards;
    CommonOptions merge_common;  // merge reads no config: always empty
  };
  auto o = std::make_shared<Options>();
  const auto& spec = experiment::command_spec("sweep");
  const auto& merge_spec = experiment::command_spec("sweep merge");
  auto* cmd = add_command(app, spec, "train and score every configuration of a hyperparameter grid (the paper's Table II)",
                          o->common);
  auto* data = cmd->add_option("--data,-d", o->data,
                               "folder written by `wavedir window` (grids over train and eval keys only)")
                   ->check(CLI::ExistingDirectory);
  cmd->add_option("--input,-i", o->inputs,
                  "segmented CSV (repeat for several trajectories): windowed once per distinct window section")
      ->check(CLI::ExistingFile)
      ->excludes(data);
  // Not CLI11-required: `sweep merge` has an --out of its own. The help says so instead.
  cmd->add_option("--out,-o", o->out,
                  "REQUIRED (but with merge): output folder: sweep.json, sweep.csv, sweep.md and trials/ (a rerun "
                  "reuses finished trials)");
  add_param_alias(cmd, o->common, "--jobs,-j", "sweep.jobs");
  add_param_alias(cmd, o->common, "--shard", "sweep.shard");

  auto* merge = cmd->add_subcommand("merge", "combine the outputs of a sweep's shards into the table of an unsharded run");
  merge->add_option("--out,-o", o->merge_out, "output folder: sweep.json, sweep.csv, sweep.md and trials/")->required();
  merge->add_option("shards", o->shards, "the shards' output folders (SHARD_OUT...)")->required()->check(CLI::ExistingDirectory);
  merge->callback([o, &merge_spec] {
    run_command(merge_spec, o->merge_common, {{"shard", o->shards}, {"--out", {o->merge_out}}},
                [&](const nlohmann::json&) { return experiment::merge_sweeps(o->merge_out, o->shards).to_report(); });
  });

  cmd->callback([o, &spec, merge] {
    if (merge->parsed()) return;
    if (o->out.empty()) throw ConfigError("sweep: --out is required");
    if (o->data.empty() && o->inputs.empty()) throw ConfigError("sweep: give --data WINDOW_DIR or --input SEG.csv ...");
    run_command(spec, o->common, {{"--data", {o->data}}, {"--input", o->inputs}, {"--out", {o->out}}},
                [&](const nlohmann::json& config) {
                  ProgressBar bar("sweep", "epochs");
                  experiment::SweepCallbacks callbacks;
                  callbacks.on_epoch = [&](std::int64_t done, std::int64_t total) { bar.update(done, total); };
                  const auto run = experiment::run_sweep(config, {o->data, o->inputs}, o->out, callbacks);
                  bar.finish();
                  return run.to_report();
                });
  });
}

}  // namespace wavedir::app
