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
    CommonOptions common;  // its files: the flags declared with the command, added by the driver
    std::string merge_out;
    std::vector<std::string> shards;
    int merge_rung = 0;
    bool plan = false;
    CommonOptions merge_common;  // merge reads no config: always empty
  };
  auto o = std::make_shared<Options>();
  const auto& spec = experiment::command_spec("sweep");
  const auto& merge_spec = experiment::command_spec("sweep merge");
  auto* cmd = add_command(app, spec, "train and score every configuration of a hyperparameter grid (the paper's Table II)",
                          o->common);
  cmd->get_option("--input")->excludes(cmd->get_option("--data"));
  add_param_alias(cmd, o->common, "--jobs,-j", "sweep.jobs");
  add_param_alias(cmd, o->common, "--shard", "sweep.shard");
  add_param_alias(cmd, o->common, "--rung", "sweep.rung");
  cmd->add_flag("--plan", o->plan,
                "print what the config plans (configurations, trials; for halving each rung's epochs and the most "
                "configurations it trains) as JSON and exit: nothing trained or written");

  auto* merge = cmd->add_subcommand("merge", "combine the outputs of a sweep's shards into the table of an unsharded run");
  merge->add_option("--out,-o", o->merge_out, "output folder: sweep.json, sweep.csv, sweep.md and trials/")->required();
  merge->add_option("shards", o->shards, "the shards' output folders (SHARD_OUT...; with --rung, default OUT/rung-R/shard-*)")
      ->check(CLI::ExistingDirectory);
  auto* merge_rung = merge->add_option("--rung", o->merge_rung,
                                       "merge rung R of successive halving: its shards' trials ranked, OUT/rung-R.json "
                                       "written (the last rung: the table too)");
  merge->callback([o, &merge_spec, merge_rung] {
    const bool rung = merge_rung->count() > 0;
    if (!rung && o->shards.empty())
      throw ConfigError("sweep merge: give the shards' output folders (SHARD_OUT...), or --rung R for a rung of successive halving");
    run_command(
        merge_spec, o->merge_common,
        [&](const nlohmann::json&) {
          return (rung ? experiment::merge_sweep_rung(o->merge_out, o->merge_rung, o->shards)
                       : experiment::merge_sweeps(o->merge_out, o->shards))
              .to_report();
        },
        {{"shard", o->shards}, {"--out", {o->merge_out}}});
  });

  cmd->callback([o, &spec, merge] {
    if (merge->parsed()) return;
    if (o->plan) {
      print_result(experiment::sweep_plan_summary(resolve_config(spec.sections, o->common)));
      return;
    }
    const auto& f = o->common.files;
    if (f.path("--out").empty()) throw ConfigError("sweep: --out is required");
    if (f.path("--data").empty() && f.paths("--input").empty())
      throw ConfigError("sweep: give --data WINDOW_DIR or --input SEG.csv ...");
    // A shard of a rung writes its own folder inside --out (OUT/rung-R/shard-K): that folder is
    // the one locked, made and removed again on failure, so the shards of a rung run at once.
    CommonOptions common = o->common;
    common.files.one["--out"] = experiment::sweep_output_dir(resolve_config(spec.sections, o->common), f.path("--out"));
    run_command(spec, common, [&](const nlohmann::json& config) {
      ProgressBar bar("sweep", "epochs");
      experiment::SweepCallbacks callbacks;
      callbacks.on_epoch = [&](std::int64_t done, std::int64_t total) { bar.update(done, total); };
      const auto run = experiment::run_sweep(config, {f.path("--data"), f.paths("--input")}, f.path("--out"), callbacks);
      bar.finish();
      return run.to_report();
    });
  });
}

}  // namespace wavedir::app
